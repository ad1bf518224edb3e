#include "apps/camera/image_header.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>

#include "apps/camera/image_io.hpp"

namespace stylet {
namespace {

namespace fs = std::filesystem;

class ImageHeader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("stylet_image_header_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // An image of 37 x 23 px in the format the extension names (OpenCV's encoders).
  fs::path written(const std::string& name) {
    RgbImage image;
    image.resize(37, 23);
    writePngFile(dir_ / name, image);
    return dir_ / name;
  }
  fs::path bytes(const std::string& name, const std::string& content) {
    std::ofstream(dir_ / name, std::ios::binary) << content;
    return dir_ / name;
  }
  std::string firstBytes(const fs::path& file, std::size_t n) {
    std::ifstream in(file, std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return all.substr(0, n);
  }
  fs::path dir_;
};

TEST_F(ImageHeader, EachFormatDeclaresItsSize) {
  for (const char* name : {"a.png", "a.jpg", "a.bmp", "a.tif"}) {
    const ImageHeaderSize size = readImageHeaderSize(written(name));
    EXPECT_EQ(size.width_px, 37) << name;
    EXPECT_EQ(size.height_px, 23) << name;
  }
}

TEST_F(ImageHeader, AHeaderCutShortOrAnotherFormatIsNamed) {
  for (const auto& [name, keep] :
       std::vector<std::pair<std::string, std::size_t>>{{"a.png", 20}, {"a.jpg", 30}, {"a.bmp", 20}}) {
    const fs::path cut = bytes("cut_" + name, firstBytes(written(name), keep));
    try {
      readImageHeaderSize(cut);
      FAIL() << name;
    } catch (const ImageFileError& e) {
      EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(readImageHeaderSize(bytes("text.png", "width: 10\nheight: 10\n")), ImageFileError);
  EXPECT_THROW(readImageHeaderSize(bytes("empty.png", "")), ImageFileError);
  EXPECT_THROW(readImageHeaderSize(dir_ / "missing.png"), ImageFileError);
  // A TIFF whose first directory lies past the end of the file.
  EXPECT_THROW(readImageHeaderSize(bytes("far.tif", std::string("II*\0\xff\xff\xff\x7f", 8))),
               ImageFileError);
}

// A PNG header that claims 100000 x 100000 px: refused from the header, before a decoder would allocate
// 30 GB for it.
TEST_F(ImageHeader, AnImageOverTheBudgetIsRefusedBeforeDecoding) {
  std::string png = firstBytes(written("a.png"), 33);  // signature and IHDR
  const unsigned char huge[8] = {0, 1, 0x86, 0xa0, 0, 1, 0x86, 0xa0};
  png.replace(16, 8, reinterpret_cast<const char*>(huge), 8);
  const fs::path file = bytes("huge.png", png);
  EXPECT_EQ(readImageHeaderSize(file).pixels(), 10'000'000'000);
  try {
    readImageFile(file);
    FAIL();
  } catch (const ImageFileError& e) {
    EXPECT_NE(std::string(e.what()).find("over the pixel budget of 25.0 Mpx"), std::string::npos) << e.what();
  }
  ImageReadLimits limits;
  limits.max_pixels = 37 * 23 - 1;
  EXPECT_THROW(readImageFile(written("b.png"), limits), ImageFileError);
  limits.max_pixels = 37 * 23;
  EXPECT_EQ(readImageFile(written("c.png"), limits).width, 37);
}

}  // namespace
}  // namespace stylet
