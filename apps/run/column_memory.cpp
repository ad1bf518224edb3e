#include "apps/run/column_memory.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <new>

namespace stylet {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kHugePagesFrom = std::size_t{4} << 20;  // as NumPy does for its own arrays

std::size_t pageSize() { return static_cast<std::size_t>(sysconf(_SC_PAGESIZE)); }

std::size_t roundUp(std::size_t bytes, std::size_t unit) { return (bytes + unit - 1) / unit * unit; }

}  // namespace

ColumnMemory::ColumnMemory(std::size_t bytes) : bytes_(bytes) {
  if (bytes == 0) return;
  const bool large = bytes >= kHugePagesFrom;
  const std::size_t length = roundUp(bytes, large ? kHugePage : pageSize());
  // A large block is mapped a huge page longer than it needs, then trimmed to start on a 2 MB boundary.
  const std::size_t asked = large ? length + kHugePage : length;
  void* mapped = mmap(nullptr, asked, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) throw std::bad_alloc();
  auto* start = static_cast<char*>(mapped);
  if (large) {
    const auto address = reinterpret_cast<std::uintptr_t>(start);
    const std::size_t head = roundUp(address, kHugePage) - address;
    if (head > 0) munmap(start, head);
    const std::size_t tail = asked - head - length;
    if (tail > 0) munmap(start + head + length, tail);
    start += head;
    huge_pages_ = madvise(start, length, MADV_HUGEPAGE) == 0;
  }
  data_ = start;
  mapped_bytes_ = length;
}

ColumnMemory::~ColumnMemory() {
  if (data_) munmap(data_, mapped_bytes_);
}

void ColumnMemory::populate(std::size_t begin, std::size_t end) const {
  if (end > bytes_) end = bytes_;
  const std::size_t page = pageSize();
  const std::size_t first = begin / page * page, last = roundUp(end, page);
  if (!data_ || last <= first) return;
  madvise(static_cast<char*>(data_) + first, last - first, MADV_POPULATE_WRITE);
}

}  // namespace stylet
