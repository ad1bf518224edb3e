#include "apps/camera/image_header.hpp"

#include <array>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "apps/camera/image_io.hpp"

namespace stylet {
namespace {

// The bytes of a file read on demand: headers sit at the start (TIFF's first directory may be anywhere).
class HeaderBytes {
 public:
  explicit HeaderBytes(const std::filesystem::path& file) : in_(file, std::ios::binary) {
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::int64_t>(in_.tellg());
    in_.seekg(0);
  }
  bool opened() const { return static_cast<bool>(in_); }
  std::int64_t size() const { return size_; }
  // n bytes at offset, or nothing past the end.
  std::optional<std::vector<unsigned char>> at(std::int64_t offset, int n) {
    if (offset < 0 || n < 0 || offset + n > size_) return std::nullopt;
    std::vector<unsigned char> bytes(static_cast<std::size_t>(n));
    in_.clear();
    in_.seekg(offset);
    if (!in_.read(reinterpret_cast<char*>(bytes.data()), n)) return std::nullopt;
    return bytes;
  }

 private:
  std::ifstream in_;
  std::int64_t size_ = 0;
};

std::uint32_t bigEndian(const unsigned char* p, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

std::uint32_t littleEndian(const unsigned char* p, int n) {
  std::uint32_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::optional<ImageHeaderSize> pngSize(HeaderBytes& bytes) {
  const auto h = bytes.at(0, 24);  // signature, IHDR length and name, width, height
  if (!h || bigEndian(&(*h)[12], 4) != bigEndian(reinterpret_cast<const unsigned char*>("IHDR"), 4))
    return std::nullopt;
  return ImageHeaderSize{bigEndian(&(*h)[16], 4), bigEndian(&(*h)[20], 4)};
}

std::optional<ImageHeaderSize> jpegSize(HeaderBytes& bytes) {
  std::int64_t offset = 2;  // after SOI
  while (true) {
    const auto marker = bytes.at(offset, 2);
    if (!marker || (*marker)[0] != 0xFF) return std::nullopt;
    const unsigned code = (*marker)[1];
    if (code == 0xFF) {  // fill byte
      ++offset;
      continue;
    }
    if (code == 0x01 || (code >= 0xD0 && code <= 0xD7)) {  // markers without a length
      offset += 2;
      continue;
    }
    if (code == 0xD9 || code == 0xDA) return std::nullopt;  // the image ends or its data starts: no frame
    const auto segment = bytes.at(offset + 2, 7);
    if (!segment) return std::nullopt;
    const std::uint32_t length = bigEndian(&(*segment)[0], 2);
    if (length < 2) return std::nullopt;
    // SOF0..SOF15 carry the frame size, except DHT (C4), JPG (C8) and DAC (CC).
    if (code >= 0xC0 && code <= 0xCF && code != 0xC4 && code != 0xC8 && code != 0xCC)
      return ImageHeaderSize{bigEndian(&(*segment)[5], 2), bigEndian(&(*segment)[3], 2)};
    offset += 2 + length;
  }
}

std::optional<ImageHeaderSize> bmpSize(HeaderBytes& bytes) {
  const auto h = bytes.at(0, 26);
  if (!h) return std::nullopt;
  const std::uint32_t info_size = littleEndian(&(*h)[14], 4);
  if (info_size == 12)  // OS/2 BITMAPCOREHEADER: 16-bit sizes
    return ImageHeaderSize{littleEndian(&(*h)[18], 2), littleEndian(&(*h)[20], 2)};
  if (info_size < 40) return std::nullopt;
  const auto width = static_cast<std::int32_t>(littleEndian(&(*h)[18], 4));
  const auto height = static_cast<std::int32_t>(littleEndian(&(*h)[22], 4));  // negative: stored top-down
  if (width < 0 || height == INT32_MIN) return std::nullopt;
  return ImageHeaderSize{width, height < 0 ? -static_cast<std::int64_t>(height) : height};
}

std::optional<ImageHeaderSize> tiffSize(HeaderBytes& bytes) {
  const auto h = bytes.at(0, 8);
  if (!h) return std::nullopt;
  const bool little = (*h)[0] == 'I';
  const auto number = [little](const unsigned char* p, int n) {
    return little ? littleEndian(p, n) : bigEndian(p, n);
  };
  const std::int64_t directory = number(&(*h)[4], 4);
  const auto count_bytes = bytes.at(directory, 2);
  if (!count_bytes) return std::nullopt;
  const std::uint32_t entries = number(count_bytes->data(), 2);
  std::optional<std::int64_t> width, height;
  for (std::uint32_t i = 0; i < entries; ++i) {
    const auto entry = bytes.at(directory + 2 + 12 * static_cast<std::int64_t>(i), 12);
    if (!entry) return std::nullopt;
    const std::uint32_t tag = number(&(*entry)[0], 2), type = number(&(*entry)[2], 2);
    if (tag != 256 && tag != 257) continue;           // ImageWidth, ImageLength
    if (type != 3 && type != 4) return std::nullopt;  // SHORT or LONG, as the standard allows
    const std::int64_t value = type == 3 ? number(&(*entry)[8], 2) : number(&(*entry)[8], 4);
    (tag == 256 ? width : height) = value;
  }
  if (!width || !height) return std::nullopt;
  return ImageHeaderSize{*width, *height};
}

}  // namespace

ImageHeaderSize readImageHeaderSize(const std::filesystem::path& file) {
  HeaderBytes bytes(file);
  if (!bytes.opened()) throw ImageFileError(file.string() + ": cannot be opened");
  const auto start = bytes.at(0, 4);
  if (!start) throw ImageFileError(file.string() + ": too short to be an image");
  const auto& s = *start;
  std::optional<ImageHeaderSize> size;
  const char* format = nullptr;
  if (s[0] == 0x89 && s[1] == 'P' && s[2] == 'N' && s[3] == 'G') {
    format = "PNG";
    size = pngSize(bytes);
  } else if (s[0] == 0xFF && s[1] == 0xD8) {
    format = "JPEG";
    size = jpegSize(bytes);
  } else if (s[0] == 'B' && s[1] == 'M') {
    format = "BMP";
    size = bmpSize(bytes);
  } else if ((s[0] == 'I' && s[1] == 'I' && s[2] == 42 && s[3] == 0) ||
             (s[0] == 'M' && s[1] == 'M' && s[2] == 0 && s[3] == 42)) {
    format = "TIFF";
    size = tiffSize(bytes);
  } else {
    throw ImageFileError(file.string() + ": not a PNG, JPEG, BMP or TIFF image");
  }
  if (!size || size->width_px <= 0 || size->height_px <= 0)
    throw ImageFileError(file.string() + ": a damaged " + std::string(format) +
                         " header (no image size in it)");
  return *size;
}

}  // namespace stylet
