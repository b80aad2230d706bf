#include "offline/capture/cameras_nerf.h"

#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "capture_test_files.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing_files::freshTempFolder;
using testing_files::writeGreyPng;
using testing_files::writeTextFile;

// The physical camera of camera_test.cpp in NeRF form. OpenGL camera-to-world: camera x (right)
// = world (0, −1, 0), camera y (up) = world (0, 0, 1), camera z (backward) = world (−1, 0, 0),
// centre (1, 2, 3). 64×48 pixels, f = 50 px, so camera_angle_x = 2 · atan(32 / 50).
json referenceMatrix() { return json{{0, 0, -1, 1}, {-1, 0, 0, 2}, {0, 1, 0, 3}, {0, 0, 0, 1}}; }
const double kReferenceAngleX = 2 * std::atan(32.0 / 50.0);

std::string writeTransforms(const fs::path& folder, const json& root) {
  fs::path path = folder / "transforms.json";
  writeTextFile(path, root.dump(2));
  return path.string();
}

// A one-frame transforms.json over a 64×48 image "train/r_0.png" (file_path without extension).
json referenceScene(const fs::path& folder) {
  writeGreyPng(folder / "train" / "r_0.png", 64, 48);
  return json{{"camera_angle_x", kReferenceAngleX},
              {"frames", json::array({json{{"file_path", "./train/r_0"}, {"transform_matrix", referenceMatrix()}}})}};
}

// World (3, 1.5, 2.5) is 2 ahead, 0.5 right and 0.5 below the centre: camera (0.5, 0.5, 2) in OpenCV
// axes, u = 50 · 0.25 + 32 = 44.5, v = 50 · 0.25 + 24 = 36.5 (the centre of pixel (44, 36)).
void expectReferencePixel(const Camera& camera) {
  double u = 0, v = 0;
  ASSERT_TRUE(projectToPixel(camera, {3, 1.5, 2.5}, &u, &v));
  // camera_angle_x goes through tan/atan: 1e-9 px is far above that rounding and far below any real error.
  EXPECT_NEAR(u, 44.5, 1e-9);
  EXPECT_NEAR(v, 36.5, 1e-9);
}

Status loadStatus(const fs::path& folder, const json& root) {
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(writeTransforms(folder, root));
  return frames.isOk() ? Status::ok() : frames.status();
}

void expectError(const Status& status, const std::string& fragment) {
  EXPECT_FALSE(status.isOk());
  EXPECT_NE(status.message().find(fragment), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("transforms.json"), std::string::npos) << status.message();
}

TEST(NerfTransforms, CameraAngleFormProjectsKnownPointToKnownPixel) {
  fs::path folder = freshTempFolder();
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(writeTransforms(folder, referenceScene(folder)));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  ASSERT_EQ(frames.value().size(), 1u);
  const CaptureFrame& frame = frames.value()[0];
  EXPECT_EQ(frame.camera.intrinsics.width, 64u);  // no w/h: read from the image header
  EXPECT_EQ(frame.camera.intrinsics.height, 48u);
  EXPECT_NEAR(frame.camera.intrinsics.fx, 50, 1e-12);
  EXPECT_NEAR(frame.camera.intrinsics.fy, 50, 1e-12);
  EXPECT_EQ(frame.camera.intrinsics.cx, 32);
  EXPECT_EQ(frame.camera.intrinsics.cy, 24);
  expectReferencePixel(frame.camera);
}

TEST(NerfTransforms, FocalLengthFormProjectsKnownPointToKnownPixel) {
  fs::path folder = freshTempFolder();
  writeGreyPng(folder / "images" / "a.png", 64, 48);
  json root{{"fl_x", 50},
            {"fl_y", 50},
            {"cx", 32},
            {"cy", 24},
            {"w", 64},
            {"h", 48},
            {"frames", json::array({json{{"file_path", "images/a.png"}, {"transform_matrix", referenceMatrix()}}})}};
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(writeTransforms(folder, root));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  expectReferencePixel(frames.value()[0].camera);
  EXPECT_EQ(frames.value()[0].image_path, (folder / "images" / "a.png").string());
}

TEST(NerfTransforms, ExtensionlessFilePathAssumesPngRelativeToJsonFolder) {
  fs::path folder = freshTempFolder();
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(writeTransforms(folder, referenceScene(folder)));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  EXPECT_EQ(frames.value()[0].image_path, (folder / "train" / "r_0.png").string());
}

TEST(NerfTransforms, CameraAngleYGivesVerticalFocal) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["camera_angle_y"] = 2 * std::atan(24.0 / 60.0);  // fy = 0.5 · 48 / tan(0.5 · angle) = 60
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(writeTransforms(folder, root));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  EXPECT_NEAR(frames.value()[0].camera.intrinsics.fx, 50, 1e-12);
  EXPECT_NEAR(frames.value()[0].camera.intrinsics.fy, 60, 1e-12);
}

TEST(NerfTransforms, PerFrameIntrinsicsOverrideGlobalOnes) {
  fs::path folder = freshTempFolder();
  writeGreyPng(folder / "a.png", 64, 48);
  writeGreyPng(folder / "b.png", 32, 16);
  json root{{"fl_x", 50}, {"cx", 30}, {"k1", 0.1}};
  root["frames"] = json::array({json{{"file_path", "a"}, {"transform_matrix", referenceMatrix()}},
                                json{{"file_path", "b"},
                                     {"fl_x", 70},
                                     {"fl_y", 80},
                                     {"cx", 16.5},
                                     {"k1", -0.2},
                                     {"p2", 0.01},
                                     {"transform_matrix", referenceMatrix()}}});
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(writeTransforms(folder, root));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  const CameraIntrinsics& a = frames.value()[0].camera.intrinsics;
  const CameraIntrinsics& b = frames.value()[1].camera.intrinsics;
  EXPECT_EQ(a.fx, 50);
  EXPECT_EQ(a.fy, 50);  // only fl_x given: square pixels
  EXPECT_EQ(a.cx, 30);
  EXPECT_EQ(a.cy, 24);  // default: the image centre
  EXPECT_EQ(a.k1, 0.1);
  EXPECT_EQ(b.width, 32u);
  EXPECT_EQ(b.fx, 70);
  EXPECT_EQ(b.fy, 80);
  EXPECT_EQ(b.cx, 16.5);
  EXPECT_EQ(b.cy, 8);
  EXPECT_EQ(b.k1, -0.2);
  EXPECT_EQ(b.p2, 0.01);
}

TEST(NerfTransforms, MaskPathIsResolvedAndChecked) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  writeGreyPng(folder / "masks" / "r_0.png", 64, 48);
  root["frames"][0]["mask_path"] = "masks/r_0";
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(writeTransforms(folder, root));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  EXPECT_EQ(frames.value()[0].mask_path, (folder / "masks" / "r_0.png").string());

  writeGreyPng(folder / "masks" / "small.png", 8, 8);
  root["frames"][0]["mask_path"] = "masks/small.png";
  expectError(loadStatus(folder, root), "frames[0].mask_path: mask");
}

// Cameras a writer must reproduce: varied poses (rotations about tilted axes), intrinsics and distortion.
std::vector<CaptureFrame> varietyOfFrames(const fs::path& folder) {
  std::vector<CaptureFrame> frames;
  for (int i = 0; i < 4; ++i) {
    CaptureFrame frame;
    frame.image_path = (folder / "img" / ("v" + std::to_string(i) + ".png")).string();
    writeGreyPng(frame.image_path, 40 + 8 * uint32_t(i), 30);
    frame.camera.intrinsics = {40 + 8 * uint32_t(i), 30,         41.25 + i, 39.5 - i, 20.1 + i, 15.3, 0.01 * i,
                               -0.002 * i,           0.0003 * i, 0};
    // Rodrigues rotation about the unit axis a by angle t.
    double t = 0.7 + 1.3 * i, ax = 0.48, ay = 0.6 * (i % 2 ? 1 : -1), az = 0.64;
    double c = std::cos(t), s = std::sin(t), k = 1 - c;
    frame.camera.rotation = {c + ax * ax * k,      ax * ay * k - az * s, ax * az * k + ay * s,
                             ay * ax * k + az * s, c + ay * ay * k,      ay * az * k - ax * s,
                             az * ax * k - ay * s, az * ay * k + ax * s, c + az * az * k};
    frame.camera.position = {0.1 * i - 1.7, 3.14159 * i, -2.5e-3 * i};
    frames.push_back(frame);
  }
  frames[2].mask_path = (folder / "masks" / "v2.png").string();
  writeGreyPng(frames[2].mask_path, frames[2].camera.intrinsics.width, 30);
  return frames;
}

TEST(NerfTransforms, WriteThenLoadReproducesCamerasTo1e9) {
  fs::path folder = freshTempFolder();
  std::vector<CaptureFrame> written = varietyOfFrames(folder);
  std::string json_path = (folder / "out" / "transforms.json").string();
  fs::create_directories(folder / "out");
  ASSERT_TRUE(writeNerfTransforms(json_path, written).isOk());
  Result<std::vector<CaptureFrame>> read = loadNerfTransforms(json_path);
  ASSERT_TRUE(read.isOk()) << read.status().toString();
  ASSERT_EQ(read.value().size(), written.size());
  for (size_t i = 0; i < written.size(); ++i) {
    const Camera& a = written[i].camera;
    const Camera& b = read.value()[i].camera;
    EXPECT_EQ(b.intrinsics.width, a.intrinsics.width);
    EXPECT_EQ(b.intrinsics.height, a.intrinsics.height);
    for (auto [x, y] : {std::pair{a.intrinsics.fx, b.intrinsics.fx}, std::pair{a.intrinsics.fy, b.intrinsics.fy},
                        std::pair{a.intrinsics.cx, b.intrinsics.cx}, std::pair{a.intrinsics.cy, b.intrinsics.cy},
                        std::pair{a.intrinsics.k1, b.intrinsics.k1}, std::pair{a.intrinsics.k2, b.intrinsics.k2},
                        std::pair{a.intrinsics.p1, b.intrinsics.p1}, std::pair{a.intrinsics.p2, b.intrinsics.p2}}) {
      EXPECT_NEAR(x, y, 1e-9);
    }
    for (int j = 0; j < 9; ++j) EXPECT_NEAR(a.rotation[j], b.rotation[j], 1e-9) << "frame " << i;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.position[j], b.position[j], 1e-9) << "frame " << i;
    EXPECT_EQ(fs::path(read.value()[i].image_path).lexically_normal(), fs::path(written[i].image_path));
  }
  EXPECT_EQ(fs::path(read.value()[2].mask_path).lexically_normal(), fs::path(written[2].mask_path));
  // The file names images relative to its own folder, with extension.
  std::ifstream file(json_path);
  json root = json::parse(file);
  EXPECT_EQ(root["frames"][0]["file_path"], "../img/v0.png");
  EXPECT_FALSE(root.contains("camera_angle_x"));  // intrinsics differ between frames
}

TEST(NerfTransforms, SharedIntrinsicsAlsoWriteCameraAngleX) {
  fs::path folder = freshTempFolder();
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(writeTransforms(folder, referenceScene(folder)));
  ASSERT_TRUE(frames.isOk());
  std::string json_path = (folder / "copy.json").string();
  ASSERT_TRUE(writeNerfTransforms(json_path, frames.value()).isOk());
  std::ifstream file(json_path);
  json root = json::parse(file);
  EXPECT_NEAR(root["camera_angle_x"].get<double>(), kReferenceAngleX, 1e-15);
  EXPECT_EQ(root["frames"][0]["file_path"], "train/r_0.png");
  EXPECT_EQ(root["frames"][0]["transform_matrix"], referenceMatrix());
}

TEST(NerfErrors, MissingImageFile) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["frames"][0]["file_path"] = "train/r_9";
  expectError(loadStatus(folder, root), "frames[0].file_path: image file");
}

TEST(NerfErrors, NonFiniteMatrixEntry) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  // JSON cannot hold NaN; Python's json.dump writes it anyway, as a bare NaN.
  writeTextFile(folder / "transforms.json",
                R"({"camera_angle_x": 1.0, "frames": [{"file_path": "train/r_0",
                    "transform_matrix": [[0, 0, -1, 1], [-1, 0, NaN, 2], [0, 1, 0, 3], [0, 0, 0, 1]]}]})");
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms((folder / "transforms.json").string());
  ASSERT_FALSE(frames.isOk());
  EXPECT_NE(frames.status().message().find("not valid JSON (NaN"), std::string::npos) << frames.status().message();

  writeTextFile(folder / "transforms.json", R"({"camera_angle_x": 1e999, "frames": []})");
  frames = loadNerfTransforms((folder / "transforms.json").string());
  ASSERT_FALSE(frames.isOk());
  EXPECT_NE(frames.status().message().find("number overflow"), std::string::npos) << frames.status().message();

  root["frames"][0]["transform_matrix"][1][2] = nullptr;  // what some converters write for NaN instead
  expectError(loadStatus(folder, root), "frames[0].transform_matrix[1][2]: expected a number, got null");
}

TEST(NerfErrors, MatrixWithScaleIsNotARotation) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["frames"][0]["transform_matrix"] = json{{0, 0, -2, 1}, {-2, 0, 0, 2}, {0, 2, 0, 3}, {0, 0, 0, 1}};
  expectError(loadStatus(folder, root),
              "transforms.json: frames[0].transform_matrix: rotation part is not orthonormal");
}

TEST(NerfErrors, ReflectionIsRejected) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["frames"][0]["transform_matrix"] = json{{0, 0, 1, 1}, {-1, 0, 0, 2}, {0, 1, 0, 3}, {0, 0, 0, 1}};
  expectError(loadStatus(folder, root), "frames[0].transform_matrix: rotation part has determinant -1");
}

TEST(NerfErrors, BadLastRow) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["frames"][0]["transform_matrix"][3] = json{0, 0, 0.5, 1};
  expectError(loadStatus(folder, root), "frames[0].transform_matrix: last row is 0 0 0.5 1, expected 0 0 0 1");
}

TEST(NerfErrors, MissingFields) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["frames"][0].erase("transform_matrix");
  expectError(loadStatus(folder, root), "frames[0].transform_matrix: missing field");

  root = referenceScene(folder);
  root.erase("camera_angle_x");
  expectError(loadStatus(folder, root), "frames[0]: missing field: none of fl_x");

  root = referenceScene(folder);
  root["frames"][0].erase("file_path");
  expectError(loadStatus(folder, root), "frames[0].file_path: missing field");

  expectError(loadStatus(folder, json{{"camera_angle_x", 0.5}}), "frames: missing field");
}

TEST(NerfErrors, ImageSizeDisagreesWithJson) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["w"] = 800;
  root["h"] = 48;
  expectError(loadStatus(folder, root), "frames[0]: w x h is 800x48 but the image");
}

TEST(NerfErrors, MalformedJsonAndWrongTypes) {
  fs::path folder = freshTempFolder();
  writeTextFile(folder / "transforms.json", "{\"frames\": [1, 2,,]}");
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms((folder / "transforms.json").string());
  ASSERT_FALSE(frames.isOk());
  EXPECT_NE(frames.status().message().find("line 1"), std::string::npos) << frames.status().message();

  json root = referenceScene(folder);
  root["camera_angle_x"] = "wide";
  expectError(loadStatus(folder, root), "transforms.json: camera_angle_x: expected a number, got string");
  root["camera_angle_x"] = 4.0;
  expectError(loadStatus(folder, root), "camera_angle_x: field of view");
  root = referenceScene(folder);
  root["frames"][0]["transform_matrix"][2] = json{0, 1, 0};
  expectError(loadStatus(folder, root), "frames[0].transform_matrix[2]: expected a row of 4 numbers");
}

TEST(NerfErrors, UnsupportedDistortionModel) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["k3"] = 0.01;
  Status status = loadStatus(folder, root);
  EXPECT_EQ(status.code(), StatusCode::Unsupported);
  expectError(status, "k3: only k1, k2, p1, p2");
  root.erase("k3");
  root["camera_model"] = "OPENCV_FISHEYE";
  expectError(loadStatus(folder, root), "camera_model: \"OPENCV_FISHEYE\" is not supported");
}

// A folder opens as an empty stream: it used to read as "not valid JSON ... unexpected end of input".
TEST(NerfErrors, FoldersAreNamedAsFolders) {
  fs::path folder = freshTempFolder();
  const fs::path json_folder = folder / "named" / "transforms.json";
  fs::create_directories(json_folder);
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(json_folder.string());
  ASSERT_FALSE(frames.isOk());
  EXPECT_EQ(frames.status().code(), StatusCode::IoError);
  expectError(frames.status(), json_folder.string() + " is a folder, not a transforms file");
  json root = referenceScene(folder);
  fs::create_directories(folder / "train" / "folder.png");
  root["frames"][0]["file_path"] = "train/folder.png";
  const Status image = loadStatus(folder, root);
  EXPECT_EQ(image.code(), StatusCode::IoError);
  expectError(image, "frames[0].file_path: image file " + (folder / "train" / "folder.png").string() + " is a folder");
}

TEST(NerfErrors, MissingJsonFile) {
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms((freshTempFolder() / "transforms.json").string());
  ASSERT_FALSE(frames.isOk());
  EXPECT_EQ(frames.status().code(), StatusCode::IoError);
}

// nerfstudio's axis swap (x ↔ y, z negated: a proper rotation) and a translation, as
// ns-process-data records it: the frames' matrices are this times the reconstruction's.
const double kApplied[3][4] = {{0, 1, 0, 5}, {1, 0, 0, -1}, {0, 0, -1, 2}};

json appliedTransformJson() {
  json rows = json::array();
  for (const auto& row : kApplied) rows.push_back(json{row[0], row[1], row[2], row[3]});
  return rows;
}

// The reference scene with its one pose moved by kApplied and the transform recorded.
json appliedScene(const fs::path& folder) {
  json root = referenceScene(folder);
  const json m = referenceMatrix();
  json moved = json::array();
  for (int r = 0; r < 3; ++r) {
    json row = json::array();
    for (int c = 0; c < 4; ++c) {
      double value = c == 3 ? kApplied[r][3] : 0.0;
      for (int k = 0; k < 3; ++k) value += kApplied[r][k] * double(m[k][c]);
      row.push_back(value);
    }
    moved.push_back(row);
  }
  moved.push_back(json{0, 0, 0, 1});
  root["frames"][0]["transform_matrix"] = moved;
  root["applied_transform"] = appliedTransformJson();
  return root;
}

TEST(NerfTransforms, AnAppliedTransformIsRefusedByDefaultWithBothWaysOut) {
  fs::path folder = freshTempFolder();
  const Status status = loadStatus(folder, appliedScene(folder));
  expectError(status, "applied_transform");
  EXPECT_NE(status.message().find("--pose-keys undo"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("--pose-keys ignore"), std::string::npos) << status.message();
}

TEST(NerfTransforms, UndoMapsThePosesBackToTheReconstructionsFrame) {
  fs::path folder = freshTempFolder();
  const std::string path = writeTransforms(folder, appliedScene(folder));
  Result<std::vector<CaptureFrame>> undone = loadNerfTransforms(path, PoseKeys::Undo);
  ASSERT_TRUE(undone.isOk()) << undone.status().toString();
  expectReferencePixel(undone.value()[0].camera);
  EXPECT_NEAR(undone.value()[0].camera.position[0], 1, 1e-12);
  EXPECT_NEAR(undone.value()[0].camera.position[1], 2, 1e-12);
  EXPECT_NEAR(undone.value()[0].camera.position[2], 3, 1e-12);

  Result<std::vector<CaptureFrame>> as_given = loadNerfTransforms(path, PoseKeys::Ignore);
  ASSERT_TRUE(as_given.isOk()) << as_given.status().toString();
  // (1, 2, 3) through kApplied: (2 + 5, 1 − 1, −3 + 2).
  EXPECT_NEAR(as_given.value()[0].camera.position[0], 7, 1e-12);
  EXPECT_NEAR(as_given.value()[0].camera.position[1], 0, 1e-12);
  EXPECT_NEAR(as_given.value()[0].camera.position[2], -1, 1e-12);
}

TEST(NerfTransforms, IdentityPoseKeysAreAcceptedOthersNeedAChoice) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["applied_transform"] = json{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
  root["scale"] = 1;
  root["offset"] = json{0, 0, 0};
  root["aabb_scale"] = 16;  // instant-ngp's training box: does not move the cameras
  EXPECT_TRUE(loadStatus(folder, root).isOk()) << loadStatus(folder, root).toString();

  json rescaled = root;
  rescaled["scale"] = 0.33;
  expectError(loadStatus(folder, rescaled), "--pose-keys ignore");
  rescaled = root;
  rescaled["offset"] = json{0.5, 0.5, 0.5};
  expectError(loadStatus(folder, rescaled), "scale/offset");
  EXPECT_TRUE(loadNerfTransforms(writeTransforms(folder, rescaled), PoseKeys::Ignore).isOk());
  // undo knows nerfstudio's transform, not instant-ngp's rescaling.
  EXPECT_FALSE(loadNerfTransforms(writeTransforms(folder, rescaled), PoseKeys::Undo).isOk());
}

TEST(NerfTransforms, MalformedPoseKeysAreErrorsEvenWhenIgnored) {
  fs::path folder = freshTempFolder();
  json root = referenceScene(folder);
  root["applied_transform"] = json{{1, 0, 0, 0}, {0, 1, 0, 0}};
  expectError(loadStatus(folder, root), "applied_transform: expected 3 (or 4) rows");
  EXPECT_FALSE(loadNerfTransforms(writeTransforms(folder, root), PoseKeys::Ignore).isOk());
  root["applied_transform"] = json{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, -1, 0}};  // a mirror
  expectError(loadStatus(folder, root), "determinant");
  root["applied_transform"] = json{{1, 0.5, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};  // a shear
  expectError(loadStatus(folder, root), "applied_transform");
  root.erase("applied_transform");
  root["offset"] = json{1, 2};
  expectError(loadStatus(folder, root), "offset: expected 3 numbers");
  root["offset"] = "far";
  expectError(loadStatus(folder, root), "offset");
  root.erase("offset");
  root["scale"] = "big";
  expectError(loadStatus(folder, root), "scale");
}

TEST(NerfTransforms, PoseKeysOptionValues) {
  EXPECT_EQ(parsePoseKeys("reject").value(), PoseKeys::Reject);
  EXPECT_EQ(parsePoseKeys("ignore").value(), PoseKeys::Ignore);
  EXPECT_EQ(parsePoseKeys("undo").value(), PoseKeys::Undo);
  EXPECT_EQ(parsePoseKeys("apply").status().code(), StatusCode::InvalidArgument);
}

}  // namespace
}  // namespace lfm
