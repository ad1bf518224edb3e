#pragma once
/// @file
/// New memory for a log's columns: one block for all its numeric columns, column after column (and, in the
/// Python package, one for its str arrays).

#include <cstddef>

namespace stylet {

/// A block of fresh anonymous memory, not initialised (every cell is written by the parse). A large block
/// (>= 4 MB) is aligned to 2 MB and asked of the kernel in transparent huge pages (MADV_HUGEPAGE: honoured
/// where /sys/kernel/mm/transparent_hugepage/enabled is "madvise" or "always"): a 10^5-row log's 32 MB are
/// then 16 huge pages, not 8192 small ones each faulted in, which on a VM was most of a cold load
/// (docs/python.md).
class ColumnMemory final {
 public:
  /// Throws std::bad_alloc when the system has no such memory.
  explicit ColumnMemory(std::size_t bytes);
  ~ColumnMemory();
  ColumnMemory(const ColumnMemory&) = delete;
  ColumnMemory& operator=(const ColumnMemory&) = delete;

  void* data() const { return data_; }
  std::size_t bytes() const { return bytes_; }
  /// Whether the block was given huge-page advice (large enough, and the kernel took the advice).
  bool hugePages() const { return huge_pages_; }
  /// Maps in the pages under bytes [begin, end) now, one system call rather than a fault a page (a hint:
  /// without MADV_POPULATE_WRITE, Linux < 5.14, the pages fault as they are first written).
  void populate(std::size_t begin, std::size_t end) const;

 private:
  void* data_ = nullptr;
  std::size_t bytes_ = 0;
  std::size_t mapped_bytes_ = 0;
  bool huge_pages_ = false;
};

}  // namespace stylet
