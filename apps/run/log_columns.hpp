#pragma once
/// @file
/// A run's log.csv read whole into columns: each column that holds numbers as doubles (an empty or
/// unreadable cell is NaN), each that holds text (status, sensor_status) as its strings. For the Python
/// package, which hands the columns to NumPy without a Python object per row.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

class LogColumnsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LogColumn {
  std::string name;
  bool text = false;            ///< the first row's cell was not a number
  std::vector<double> numbers;  ///< numeric columns
  std::vector<std::string> texts;
};

/// Throws LogColumnsError naming the file and line for a file that cannot be read or a row whose field
/// count differs from the header's.
std::vector<LogColumn> readLogColumns(const std::filesystem::path& log_csv);

}  // namespace stylet
