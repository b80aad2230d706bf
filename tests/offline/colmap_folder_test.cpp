// A COLMAP model folder is read in the encoding its file names say; both encodings: the binary
// one, with a note; neither, or half a pair: an error naming what was looked for.
#include "offline/capture/colmap_folder.h"

#include <gtest/gtest.h>

#include "capture_test_files.h"
#include "colmap_test_models.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using testing_files::freshTempFolder;
using testing_files::writeTextFile;

const char kTextCameras[] = "1 PINHOLE 64 48 50 50 32 24\n";
const char kTextImages[] = "1 0.5 0.5 -0.5 0.5 2 3 -1 1 text.png\n\n";

void writeText(const fs::path& folder) {
  writeTextFile(folder / "cameras.txt", kTextCameras);
  writeTextFile(folder / "images.txt", kTextImages);
}

void writeBinary(const fs::path& folder) {
  testing_colmap::BinaryImage image;
  image.name = "binary.png";
  testing_colmap::writeBytes(folder / "cameras.bin", testing_colmap::camerasBin({testing_colmap::BinaryCamera{}}));
  testing_colmap::writeBytes(folder / "images.bin", testing_colmap::imagesBin({image}));
}

// Which image the folder's one frame names: text.png or binary.png.
std::string loadedName(const fs::path& folder, std::string* note) {
  Result<std::vector<CaptureFrame>> frames = loadColmapModel(folder.string(), {"images", false}, note);
  EXPECT_TRUE(frames.isOk()) << frames.status().toString();
  return frames.isOk() ? fs::path(frames.value()[0].image_path).filename().string() : "";
}

TEST(ColmapFolder, EachEncodingByItsFileNames) {
  const fs::path text = freshTempFolder() / "text", binary = freshTempFolder() / "binary";
  writeText(text);
  writeBinary(binary);
  std::string note = "stale";
  EXPECT_EQ(loadedName(text, &note), "text.png");
  EXPECT_EQ(note, "");
  EXPECT_EQ(loadedName(binary, &note), "binary.png");
  EXPECT_EQ(note, "");
  EXPECT_EQ(findColmapModel(binary.string()).value().encoding, ColmapEncoding::Binary);
}

TEST(ColmapFolder, BothEncodingsReadTheBinaryOneAndSaySo) {
  const fs::path folder = freshTempFolder();
  writeText(folder);
  writeBinary(folder);
  std::string note;
  EXPECT_EQ(loadedName(folder, &note), "binary.png");
  EXPECT_NE(note.find("holds a text and a binary COLMAP model; reading the binary one"), std::string::npos) << note;
  EXPECT_NE(note.find(folder.string()), std::string::npos) << note;
}

TEST(ColmapFolder, WithoutImageChecksTheImagesNeedNotExist) {
  const fs::path folder = freshTempFolder();
  writeText(folder);
  Result<std::vector<CaptureFrame>> unchecked = loadColmapModel(folder.string(), {"nowhere", false});
  ASSERT_TRUE(unchecked.isOk()) << unchecked.status().toString();
  EXPECT_EQ(unchecked.value()[0].image_path, "nowhere/text.png");
  Result<std::vector<CaptureFrame>> checked = loadColmapModel(folder.string(), {"nowhere", true});
  ASSERT_FALSE(checked.isOk());
  EXPECT_NE(checked.status().message().find("images.txt:1: NAME: "), std::string::npos) << checked.status().message();
}

TEST(ColmapFolder, NoModelOrHalfAPairIsNamed) {
  const fs::path empty = freshTempFolder();
  Result<ColmapFolder> none = findColmapModel(empty.string());
  ASSERT_FALSE(none.isOk());
  EXPECT_EQ(none.status().code(), StatusCode::IoError);
  EXPECT_EQ(none.status().message(),
            empty.string() + ": no COLMAP model (cameras.txt+images.txt or cameras.bin+images.bin)");
  writeTextFile(empty / "images.bin", "");
  EXPECT_EQ(findColmapModel(empty.string()).status().message(),
            empty.string() + ": incomplete COLMAP model: images.bin without cameras.bin");
  const fs::path half_text = freshTempFolder();
  writeTextFile(half_text / "cameras.txt", kTextCameras);
  EXPECT_EQ(findColmapModel(half_text.string()).status().message(),
            half_text.string() + ": incomplete COLMAP model: cameras.txt without images.txt");
  EXPECT_NE(findColmapModel((empty / "absent").string()).status().message().find("absent: no such folder"),
            std::string::npos);
  EXPECT_NE(findColmapModel((half_text / "cameras.txt").string()).status().message().find("is not a folder"),
            std::string::npos);
}

TEST(ColmapFolder, ModelFilesListBothEncodings) {
  const std::vector<std::string> files = colmapModelFiles("sparse/0");
  for (const char* name : {"sparse/0/cameras.txt", "sparse/0/images.bin", "sparse/0/points3D.bin"})
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name;
}

}  // namespace
}  // namespace lfm
