#include "apps/run/log_columns.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <thread>

namespace stylet {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The whole file, mapped read-only (a 10^5-step log is about 30 MB: no copy of it is made).
class MappedFile final {
 public:
  explicit MappedFile(const std::filesystem::path& file) {
    // O_NONBLOCK: a FIFO is opened without waiting for a writer, and then refused as not a file.
    const int fd = open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    struct stat status {};
    if (fd < 0 || fstat(fd, &status) != 0) {
      if (fd >= 0) close(fd);
      throw LogColumnsError(file.string() + ": cannot be read");
    }
    if (!S_ISREG(status.st_mode)) {
      close(fd);
      throw LogColumnsError(file.string() + ": not a regular file (a folder, a FIFO or a device)");
    }
    size_ = static_cast<std::size_t>(status.st_size);
    if (size_ > 0) {
      void* data = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
      if (data == MAP_FAILED) {
        close(fd);
        throw LogColumnsError(file.string() + ": cannot be read");
      }
      data_ = static_cast<const char*>(data);
    }
    close(fd);
  }
  ~MappedFile() {
    if (data_) munmap(const_cast<char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view text() const { return {data_ ? data_ : "", size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

constexpr double kPowersOfTen[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

bool isDigit(char c) { return static_cast<unsigned>(c - '0') < 10u; }

// Most cells are short decimals ("0", "42", "-19.06286253"): m / 10^k with m < 2^53 and k <= 15 is one
// correctly rounded division of two exact doubles, the number itself (Clinger's fast path). Reads such a
// decimal from `begin` up to the first character that is not part of it; returns where that is, and the value
// in `value` when the decimal qualifies (else nullptr: exponents, long mantissas, text).
const char* fastDecimal(const char* begin, const char* stop, double& value) {
  const bool negative = begin < stop && *begin == '-';
  const char* p = begin + (negative ? 1 : 0);
  const char* const digits_begin = p;
  std::uint64_t mantissa = 0;  // wraps past 19 digits: such a cell is longer than 15 and not taken
  while (p < stop && isDigit(*p)) mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p++ - '0');
  long digits = p - digits_begin, decimals = 0;
  if (p < stop && *p == '.') {
    const char* const fraction = ++p;
    while (p < stop && isDigit(*p)) mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p++ - '0');
    decimals = p - fraction;
    digits += decimals;
  }
  if (digits == 0 || digits > 15) return nullptr;
  const double whole = static_cast<double>(mantissa);
  const double magnitude = decimals == 0 ? whole : whole / kPowersOfTen[decimals];
  value = negative ? -magnitude : magnitude;
  return p;
}

// The whole of [begin, end) as a number.
bool parseNumber(const char* begin, const char* end, double& value) {
  if (fastDecimal(begin, end, value) == end) return true;
  const auto [stop, error] = std::from_chars(begin, end, value);
  return error == std::errc() && stop == end;
}

// Reads the numeric cell starting at `cell` and ending at the next ',' or at `stop` (the line's end):
// returns where it ends, its value in `value` (NaN for an empty or unreadable cell). A decimal needs no
// search for the comma first.
const char* readNumericCell(const char* cell, const char* stop, double& value) {
  const char* p = fastDecimal(cell, stop, value);
  if (p && (p == stop || *p == ',')) return p;
  const char* comma = static_cast<const char*>(std::memchr(cell, ',', static_cast<std::size_t>(stop - cell)));
  const char* end = comma ? comma : stop;
  if (!parseNumber(cell, end, value)) value = kNaN;
  return end;
}

// A row of the wrong width: its line, counted from the first row parsed (0), and its field count.
struct RowProblem {
  std::size_t line = 0, fields = 0;
};

// Parses the rows in [at, end) into `columns` (sized already, their kinds known) from row `first`; returns
// the rows it parsed, or the problem of a row of the wrong width.
struct ParsedRows {
  std::size_t rows = 0;
  std::optional<RowProblem> problem;
};
ParsedRows parseRows(const char* at, const char* end, std::vector<LogColumn>& columns, std::size_t first) {
  ParsedRows parsed;
  std::size_t row = first;
  for (std::size_t line = 0; at < end; ++line) {
    const char* line_end =
        static_cast<const char*>(std::memchr(at, '\n', static_cast<std::size_t>(end - at)));
    if (!line_end) line_end = end;
    const char* stop = line_end > at && line_end[-1] == '\r' ? line_end - 1 : line_end;
    if (stop == at) {  // an empty line
      at = line_end + 1;
      continue;
    }
    std::size_t c = 0;
    for (const char* field = at;; ++c) {
      if (c >= columns.size()) break;
      LogColumn& column = columns[c];
      const char* field_end;
      if (column.text) {
        const char* comma =
            static_cast<const char*>(std::memchr(field, ',', static_cast<std::size_t>(stop - field)));
        field_end = comma ? comma : stop;
        column.texts[row] = {field, field_end};
      } else {
        field_end = readNumericCell(field, stop, column.numbers[row]);
      }
      if (field_end == stop) break;
      field = field_end + 1;
    }
    if (c + 1 != columns.size()) {
      parsed.problem = RowProblem{line, c + 1};
      return parsed;
    }
    ++row;
    at = line_end + 1;
  }
  parsed.rows = row - first;
  return parsed;
}

// Line breaks in [begin, end), by memchr (vectorised), a call a line.
std::size_t countLines(const char* begin, const char* end) {
  std::size_t lines = 0;
  for (const char* p = begin; p < end; ++lines) {
    p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!p) break;
    ++p;
  }
  return lines;
}

// Past this size (some 7000 rows of a closed loop's log) the file is read by two threads.
constexpr std::size_t kBytesForTwoThreads = 2u << 20;

}  // namespace

std::vector<LogColumn> readLogColumns(const std::filesystem::path& log_csv) {
  const auto file = std::make_shared<const MappedFile>(log_csv);
  const std::string_view text = file->text();
  const char* const end = text.data() + text.size();
  std::vector<LogColumn> columns;
  // The header: the columns' names.
  const char* line_end = static_cast<const char*>(std::memchr(text.data(), '\n', text.size()));
  if (!line_end) line_end = end;
  std::string_view header(text.data(), static_cast<std::size_t>(line_end - text.data()));
  if (!header.empty() && header.back() == '\r') header.remove_suffix(1);
  if (header.empty()) throw LogColumnsError(log_csv.string() + ": empty (no header)");
  for (std::size_t start = 0;;) {
    const std::size_t comma = header.find(',', start);
    columns.push_back({std::string(header.substr(start, comma - start)), false, {}, {}, {}});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const char* const rows_begin = line_end < end ? line_end + 1 : end;
  // A column is text when the first row's cell is neither a number nor empty.
  const char* first_end =
      static_cast<const char*>(std::memchr(rows_begin, '\n', static_cast<std::size_t>(end - rows_begin)));
  if (!first_end) first_end = end;
  for (std::size_t c = 0, field = 0; c < columns.size() && rows_begin + field <= first_end; ++c) {
    const char* cell = rows_begin + field;
    const char* comma =
        static_cast<const char*>(std::memchr(cell, ',', static_cast<std::size_t>(first_end - cell)));
    const char* cell_end = comma ? comma : first_end;
    if (cell_end > cell && cell_end[-1] == '\r') --cell_end;
    double value = 0.0;
    columns[c].text = cell_end != cell && !parseNumber(cell, cell_end, value);
    if (!comma) break;
    field = static_cast<std::size_t>(comma + 1 - rows_begin);
  }
  // Two halves at a line boundary, parsed at once, each into its own rows of the same columns (an empty line,
  // which takes no row, leaves a gap that is closed afterwards).
  // A long file is split in two halves at the first line break past its middle, each counted and then parsed
  // by a thread of its own (the first pass over a mapped file is mostly page faults).
  const char* middle = end;
  if (static_cast<std::size_t>(end - rows_begin) >= kBytesForTwoThreads) {
    const char* half = rows_begin + (end - rows_begin) / 2;
    half = static_cast<const char*>(std::memchr(half, '\n', static_cast<std::size_t>(end - half)));
    middle = half ? half + 1 : end;
  }
  std::size_t lines_after_middle = 0;
  std::thread counter;
  if (middle < end) counter = std::thread([&] { lines_after_middle = countLines(middle, end); });
  const std::size_t lines_before_middle = countLines(rows_begin, middle);
  if (counter.joinable()) counter.join();
  const std::size_t first_lines = lines_before_middle + lines_after_middle;
  const std::size_t capacity = first_lines + 1;
  const auto numeric = static_cast<std::size_t>(
      std::count_if(columns.begin(), columns.end(), [](const LogColumn& c) { return !c.text; }));
  const auto memory = std::make_shared<const ColumnMemory>(numeric * capacity * sizeof(double));
  auto* next_cells = static_cast<double*>(memory->data());
  for (LogColumn& c : columns) {
    if (c.text) {
      c.texts.resize(capacity);
    } else {
      c.numbers = NumberColumn(memory, next_cells, capacity);
      next_cells += capacity;
    }
  }
  // Each thread first maps in its half of the numeric block (the columns lie one after another, so a half
  // of the block is not a half of the rows: only which thread takes a page's fault differs).
  const std::size_t half_bytes = memory->bytes() / 2;
  ParsedRows second;
  std::thread other;
  if (middle < end)
    other = std::thread([&] {
      memory->populate(half_bytes, memory->bytes());
      second = parseRows(middle, end, columns, lines_before_middle);
    });
  memory->populate(0, middle < end ? half_bytes : memory->bytes());
  const ParsedRows first = parseRows(rows_begin, middle, columns, 0);
  if (other.joinable()) other.join();
  if (first.problem || second.problem) {
    const std::size_t line =
        first.problem ? 2 + first.problem->line : 2 + lines_before_middle + second.problem->line;
    const std::size_t fields = first.problem ? first.problem->fields : second.problem->fields;
    throw LogColumnsError(log_csv.string() + ":" + std::to_string(line) + ": " + std::to_string(fields) +
                          " fields, the header has " + std::to_string(columns.size()));
  }
  for (LogColumn& c : columns) {
    const auto close = [&](auto& cells) {
      if (first.rows < lines_before_middle)  // empty lines in the first half
        std::move(cells.begin() + static_cast<long>(lines_before_middle),
                  cells.begin() + static_cast<long>(lines_before_middle + second.rows),
                  cells.begin() + static_cast<long>(first.rows));
      cells.resize(first.rows + second.rows);
    };
    if (c.text) {
      close(c.texts);
      c.text_source = file;
    } else {
      close(c.numbers);
    }
  }
  return columns;
}

}  // namespace stylet
