// Against COLMAP itself (Debian's `colmap`, a test dependency in scripts/install-deps.sh): a text
// model of a generated capture, turned into a binary one by `colmap model_converter`, converts to
// the same .lfm as the text model, META's provenance (the model folder's path) aside; and the
// binary model turned back into text reads as the same cameras. Skipped, with a message, when
// colmap is not installed.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "capture_test_files.h"
#include "colmap_test_models.h"
#include "lfmformat/reader.h"
#include "offline/capture/cameras_colmap.h"
#include "offline/capture/cameras_colmap_binary.h"
#include "offline/capture/cameras_nerf.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

bool haveColmap() { return std::system("command -v colmap > /dev/null 2>&1") == 0; }

// `colmap model_converter` from in to out (TXT or BIN). COLMAP links Qt; offscreen keeps it from
// looking for a display it does not use.
void convertModel(const fs::path& in, const fs::path& out, const char* type) {
  fs::create_directories(out);
  const std::string command = "QT_QPA_PLATFORM=offscreen colmap model_converter --input_path " + in.string() +
                              " --output_path " + out.string() + " --output_type " + type + " > " +
                              (out / "colmap.log").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

int runLfmconvert(const std::string& arguments, std::string* output) {
  const fs::path log = testing_files::freshTempFolder() / "log";
  const std::string command = std::string(LFMCONVERT_PATH) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  output->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct ColmapCapture {
  fs::path capture;             // lfmsynth's folder: mesh.glb, train/r_*.png
  fs::path text, binary, back;  // our text model, colmap's binary one, and colmap's text of that
  std::vector<CaptureFrame> frames;
};

ColmapCapture makeColmapCapture() {
  ColmapCapture c;
  const fs::path folder = testing_files::freshTempFolder();
  c.capture = folder / "cap";
  const std::string synth = std::string(LFMSYNTH_PATH) + " --scene torus --segments 12 --views 16 --test-views 0" +
                            " --size 40x40 --spp 1 --quiet --out " + c.capture.string();
  EXPECT_EQ(std::system(synth.c_str()), 0) << synth;
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms((c.capture / "transforms_train.json").string());
  EXPECT_TRUE(frames.isOk()) << frames.status().toString();
  if (!frames.isOk()) return c;
  c.frames = frames.value();
  std::vector<std::string> names;
  for (const CaptureFrame& frame : c.frames) names.push_back(fs::relative(frame.image_path, c.capture).string());
  c.text = folder / "text";
  c.binary = folder / "binary";
  c.back = folder / "back";
  testing_colmap::writeColmapText(c.text, c.frames, names);
  convertModel(c.text, c.binary, "BIN");
  convertModel(c.binary, c.back, "TXT");
  return c;
}

// Every chunk but META byte for byte, and META's JSON with provenance.cameras removed.
void expectSameFileButProvenance(const fs::path& a, const fs::path& b) {
  Result<std::vector<uint8_t>> bytes_a = readFileBytes(a.string()), bytes_b = readFileBytes(b.string());
  ASSERT_TRUE(bytes_a.isOk() && bytes_b.isOk());
  Result<FileDirectory> dir_a = readDirectory(bytes_a.value()), dir_b = readDirectory(bytes_b.value());
  ASSERT_TRUE(dir_a.isOk() && dir_b.isOk());
  ASSERT_EQ(dir_a.value().chunks.size(), dir_b.value().chunks.size());
  for (size_t i = 0; i < dir_a.value().chunks.size(); ++i) {
    const ChunkEntry& x = dir_a.value().chunks[i];
    const ChunkEntry& y = dir_b.value().chunks[i];
    ASSERT_EQ(x.typeName(), y.typeName());
    if (x.typeName() == "META") continue;
    SCOPED_TRACE(x.typeName());
    ASSERT_EQ(x.size, y.size);
    EXPECT_TRUE(std::equal(bytes_a.value().begin() + std::ptrdiff_t(x.offset),
                           bytes_a.value().begin() + std::ptrdiff_t(x.offset + x.size),
                           bytes_b.value().begin() + std::ptrdiff_t(y.offset)));
  }
  Result<std::string> meta_a = readMetadataJson(bytes_a.value(), dir_a.value());
  Result<std::string> meta_b = readMetadataJson(bytes_b.value(), dir_b.value());
  ASSERT_TRUE(meta_a.isOk() && meta_b.isOk());
  nlohmann::json json_a = nlohmann::json::parse(meta_a.value()), json_b = nlohmann::json::parse(meta_b.value());
  EXPECT_NE(json_a["provenance"]["cameras"], json_b["provenance"]["cameras"]);  // the two folders
  json_a["provenance"].erase("cameras");
  json_b["provenance"].erase("cameras");
  EXPECT_EQ(json_a, json_b);
}

// COLMAP renormalises quaternions on the way (on this capture 3 of the 16 change in their last
// bit), so the cameras are equal to 1e-15, not to the bit; the file is still the same bytes.
TEST(ColmapModelConverter, BinaryModelConvertsToTheTextModelsFile) {
  if (!haveColmap()) GTEST_SKIP() << "colmap is not installed (scripts/install-deps.sh installs it)";
  const ColmapCapture c = makeColmapCapture();
  ASSERT_FALSE(c.frames.empty());
  ASSERT_TRUE(fs::exists(c.binary / "cameras.bin") && fs::exists(c.binary / "images.bin"));
  ASSERT_FALSE(fs::exists(c.binary / "cameras.txt"));
  const std::string common = "--mesh " + (c.capture / "mesh.glb").string() + " --images " + c.capture.string() +
                             " --terms 2 --quiet --colmap ";
  const fs::path from_text = c.capture.parent_path() / "text.lfm", from_binary = c.capture.parent_path() / "binary.lfm";
  std::string output;
  ASSERT_EQ(runLfmconvert(common + c.text.string() + " --out " + from_text.string(), &output), 0) << output;
  ASSERT_EQ(runLfmconvert(common + c.binary.string() + " --out " + from_binary.string(), &output), 0) << output;
  expectSameFileButProvenance(from_text, from_binary);
}

// COLMAP normalises each quaternion as it reads and as it writes, which can move its last bit, so
// rotations agree to 1e-15 (a few units in the last place of entries ≤ 1) and positions, which
// are −Rᵀt with |t| ≈ 4, to 1e-14; intrinsics are copied and must agree exactly.
void expectSameCameras(const std::vector<CaptureFrame>& a, const std::vector<CaptureFrame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(a[i].image_path, b[i].image_path);
    for (size_t k = 0; k < 9; ++k) EXPECT_NEAR(a[i].camera.rotation[k], b[i].camera.rotation[k], 1e-15);
    for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(a[i].camera.position[k], b[i].camera.position[k], 1e-14);
    const CameraIntrinsics &x = a[i].camera.intrinsics, &y = b[i].camera.intrinsics;
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    EXPECT_EQ(x.fx, y.fx);
    EXPECT_EQ(x.fy, y.fy);
    EXPECT_EQ(x.cx, y.cx);
    EXPECT_EQ(x.cy, y.cy);
  }
}

TEST(ColmapModelConverter, BinaryAndBackToTextReadAsTheSameCameras) {
  if (!haveColmap()) GTEST_SKIP() << "colmap is not installed (scripts/install-deps.sh installs it)";
  const ColmapCapture c = makeColmapCapture();
  ASSERT_FALSE(c.frames.empty());
  const std::string images = c.capture.string();
  Result<std::vector<CaptureFrame>> text = loadColmapText(c.text.string(), images);
  Result<std::vector<CaptureFrame>> binary = loadColmapBinary(c.binary.string(), images);
  Result<std::vector<CaptureFrame>> back = loadColmapText(c.back.string(), images);
  ASSERT_TRUE(text.isOk()) << text.status().toString();
  ASSERT_TRUE(binary.isOk()) << binary.status().toString();
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  ASSERT_EQ(binary.value().size(), c.frames.size());
  expectSameCameras(text.value(), binary.value());
  expectSameCameras(binary.value(), back.value());
}

}  // namespace
}  // namespace lfm
