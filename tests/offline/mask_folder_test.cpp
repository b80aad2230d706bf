#include "offline/capture/mask_folder.h"

#include <gtest/gtest.h>

#include "capture_test_files.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using testing_files::freshTempFolder;
using testing_files::writeGreyPng;

TEST(MaskFolder, CandidatesAreColmapsNameDotPngThenTheSameStem) {
  EXPECT_EQ(maskCandidates("m", "sub/photo.jpg"), (std::vector<std::string>{"m/sub/photo.jpg.png", "m/sub/photo.png"}));
  EXPECT_EQ(maskCandidates("m", "a.png"), (std::vector<std::string>{"m/a.png.png", "m/a.png"}));
  EXPECT_EQ(maskCandidates("m", "noext"), (std::vector<std::string>{"m/noext.png"}));
}

// Frames over images/NAME (64×48) with masks in masks/.
struct MaskedCapture {
  fs::path dir = freshTempFolder();
  std::vector<CaptureFrame> frames;
  explicit MaskedCapture(const std::vector<std::string>& names) {
    for (const std::string& name : names) {
      CaptureFrame frame;
      frame.image_path = (dir / "images" / name).string();
      writeGreyPng(frame.image_path, 64, 48);
      frame.camera.intrinsics = {.width = 64, .height = 48, .fx = 50, .fy = 50, .cx = 32, .cy = 24};
      frames.push_back(frame);
    }
    fs::create_directories(dir / "masks");
  }
  Status assign() { return assignMaskFolder((dir / "masks").string(), (dir / "images").string(), &frames); }
};

TEST(MaskFolder, EachImageGetsItsMaskByEitherRule) {
  MaskedCapture c({"a.jpg", "sub/b.JPG"});
  writeGreyPng(c.dir / "masks" / "a.jpg.png", 64, 48);
  writeGreyPng(c.dir / "masks" / "sub" / "b.png", 64, 48);
  ASSERT_TRUE(c.assign().isOk()) << c.assign().toString();
  EXPECT_EQ(c.frames[0].mask_path, (c.dir / "masks" / "a.jpg.png").string());
  EXPECT_EQ(c.frames[1].mask_path, (c.dir / "masks" / "sub" / "b.png").string());
}

TEST(MaskFolder, ColmapsNameWinsWhenBothExist) {
  MaskedCapture c({"a.jpg"});
  writeGreyPng(c.dir / "masks" / "a.jpg.png", 64, 48);
  writeGreyPng(c.dir / "masks" / "a.png", 64, 48);
  ASSERT_TRUE(c.assign().isOk());
  EXPECT_EQ(c.frames[0].mask_path, (c.dir / "masks" / "a.jpg.png").string());
}

TEST(MaskFolder, AMissingMaskNamesTheImageAndEveryPathTried) {
  MaskedCapture c({"a.jpg", "b.jpg"});
  writeGreyPng(c.dir / "masks" / "a.png", 64, 48);
  const Status status = c.assign();
  EXPECT_EQ(status.code(), StatusCode::IoError);
  EXPECT_NE(status.message().find("image b.jpg: no mask"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("b.jpg.png or "), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("masks/b.png"), std::string::npos) << status.message();
}

TEST(MaskFolder, AMaskOfAnotherSizeIsInvalidData) {
  MaskedCapture c({"a.jpg"});
  writeGreyPng(c.dir / "masks" / "a.png", 32, 24);
  const Status status = c.assign();
  EXPECT_EQ(status.code(), StatusCode::InvalidData);
  EXPECT_NE(status.message().find("32x24"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("64x48"), std::string::npos) << status.message();
}

TEST(MaskFolder, NoFolderOrASecondMaskIsAnError) {
  MaskedCapture c({"a.jpg"});
  EXPECT_EQ(assignMaskFolder((c.dir / "nothing").string(), (c.dir / "images").string(), &c.frames).code(),
            StatusCode::IoError);
  writeGreyPng(c.dir / "masks" / "a.png", 64, 48);
  c.frames[0].mask_path = (c.dir / "masks" / "a.png").string();
  EXPECT_EQ(c.assign().code(), StatusCode::InvalidData);
}

}  // namespace
}  // namespace lfm
