#pragma once
/// @file
/// A run's log.csv read whole into columns: each column that holds numbers as doubles (an empty or
/// unreadable cell is NaN), each that holds text (status, sensor_status) as its strings. For the Python
/// package, which hands the columns to NumPy without a Python object per row.

#include <filesystem>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "apps/run/column_memory.hpp"

namespace stylet {

class LogColumnsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Leaves new elements uninitialised (value-initialisation still zeroes): the parse writes every cell.
template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
/// A numeric column: its cells, a stretch of the block that all numeric columns of its log share (and keep
/// alive: a NumPy array made of `data()` holds `memory()`).
class NumberColumn {
 public:
  NumberColumn() = default;
  NumberColumn(std::shared_ptr<const ColumnMemory> memory, double* cells, std::size_t size)
      : memory_(std::move(memory)), cells_(cells), size_(size) {}
  double* data() const { return cells_; }
  std::size_t size() const { return size_; }
  double& operator[](std::size_t i) const { return cells_[i]; }
  double* begin() const { return cells_; }
  double* end() const { return cells_ + size_; }
  double& back() const { return cells_[size_ - 1]; }
  /// Keeps the first `size` cells.
  void resize(std::size_t size) { size_ = size < size_ ? size : size_; }
  const std::shared_ptr<const ColumnMemory>& memory() const { return memory_; }

 private:
  std::shared_ptr<const ColumnMemory> memory_;
  double* cells_ = nullptr;
  std::size_t size_ = 0;
};
/// A text cell: where it lies in the mapped file (no initialiser, so that a column of them needs none).
struct TextCell {
  const char* begin;
  const char* end;
  std::string_view view() const { return {begin, static_cast<std::size_t>(end - begin)}; }
};
using TextColumn = std::vector<TextCell, UninitialisedAllocator<TextCell>>;

struct LogColumn {
  std::string name;
  bool text = false;     ///< the first row's cell was not a number
  NumberColumn numbers;  ///< numeric columns
  TextColumn texts;      ///< text columns: views of the file, which `text_source` keeps mapped
  std::shared_ptr<const void> text_source;
};

/// Throws LogColumnsError naming the file and line for a file that cannot be read or a row whose field
/// count differs from the header's.
std::vector<LogColumn> readLogColumns(const std::filesystem::path& log_csv);

}  // namespace stylet
