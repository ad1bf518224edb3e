#pragma once
/// @file
/// PNG plots of a run's log.csv, like the paper's figures, drawn by gnuplot.

#include <filesystem>
#include <string>
#include <vector>

#include "apps/run/organ_plot_outlines.hpp"

namespace stylet {

/// What a run's folder holds beyond log.csv, so what to plot.
struct RunPlotContent {
  bool reference = true;         ///< plot the reference and the error (closed loop)
  bool shape = false;            ///< centerline.csv and twist.csv exist
  bool insertion_force = false;  ///< log.csv's insertion_force_N column is filled
  /// Organs at risk in clearance.csv's column order (clearance.png; drawn in path_3d.png).
  std::vector<OrganPlotOutlines> organs;
};

/// Writes path_3d.png, error.png, virtual_inputs.png and tensions.png (and shape.png, twist.png,
/// insertion_force.png, clearance.png when there are data for them) into run_dir from run_dir/log.csv.
/// Returns an empty string on success, else why not (e.g. gnuplot missing); the run's data are unaffected.
/// Throws OutputError when the script cannot be written.
std::string writeRunPlots(const std::filesystem::path& run_dir, const std::string& title,
                          const RunPlotContent& content);

}  // namespace stylet
