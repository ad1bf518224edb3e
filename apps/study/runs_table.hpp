#pragma once
/// @file
/// A study's runs.csv read back: its columns by role (the header says which are factors and which metrics:
/// factors sit between `seed` and `state`, metrics between `success` and `reason`), with quoted fields
/// (RFC 4180) as the study host writes them.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

class RunsTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunsTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each as long as the header
  std::vector<std::size_t> factor_columns, metric_columns;
  std::size_t state_column = 0, success_column = 0;

  /// The column named `name`, if there is one.
  std::optional<std::size_t> column(const std::string& name) const;
};

/// The finite number a cell holds, or none (empty, text, NaN or infinite).
std::optional<double> cellNumber(const std::string& text);

/// Splits CSV text into records of fields (quoted fields may hold separators, quotes and line breaks).
std::vector<std::vector<std::string>> parseCsv(const std::string& text);

/// Reads DIR/runs.csv. Throws RunsTableError naming the file and line for a table that is not a study's.
RunsTable readRunsTable(const std::filesystem::path& study_dir);

}  // namespace stylet
