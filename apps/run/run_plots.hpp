#pragma once
/// @file
/// PNG plots of a run's log.csv, like the paper's figures, drawn by gnuplot.

#include <filesystem>
#include <string>

namespace stylet {

/// Writes path_3d.png, error.png, virtual_inputs.png and tensions.png into run_dir from run_dir/log.csv.
/// Returns an empty string on success, else why not (e.g. gnuplot missing); the run's data are unaffected.
/// has_reference: plot the reference and the error; has_shape: centerline.csv and twist.csv exist.
std::string writeRunPlots(const std::filesystem::path& run_dir, const std::string& title, bool has_reference,
                          bool has_shape);

}  // namespace stylet
