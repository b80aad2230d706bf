#include "app/png_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace lfm::app {
namespace {

namespace fs = std::filesystem;

TEST(PngIo, EncodedBytesReadBack) {
  const Rgba8Image image{2, 1, {255, 0, 0, 255, 0, 0, 255, 128}};
  Result<std::vector<uint8_t>> bytes = encodePng(image);
  ASSERT_TRUE(bytes.isOk()) << bytes.status().toString();
  const fs::path path = fs::path(::testing::TempDir()) / ("png_io_" + std::to_string(::getpid()) + ".png");
  ASSERT_TRUE(writePng(path.string(), image).isOk());
  Result<Rgba8Image> read = readImageRgba8(path.string());
  ASSERT_TRUE(read.isOk()) << read.status().toString();
  EXPECT_EQ(read.value().pixels, image.pixels);
  EXPECT_EQ(encodePng(Rgba8Image{2, 2, {0}}).status().code(), StatusCode::InvalidArgument);
  fs::remove(path);
}

// A reference image path that is a folder used to read as "image file not found".
TEST(PngIo, AFolderIsNamedAsOne) {
  const fs::path folder = fs::path(::testing::TempDir()) / ("png_io_folder_" + std::to_string(::getpid()) + ".png");
  fs::create_directories(folder);
  Result<Rgba8Image> read = readImageRgba8(folder.string());
  ASSERT_FALSE(read.isOk());
  EXPECT_EQ(read.status().code(), StatusCode::IoError);
  EXPECT_NE(read.status().message().find(" is a folder, not an image file"), std::string::npos)
      << read.status().message();
  fs::remove(folder);
}

}  // namespace
}  // namespace lfm::app
