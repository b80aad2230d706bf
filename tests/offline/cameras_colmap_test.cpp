#include "offline/capture/cameras_colmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "capture_test_files.h"
#include "offline/capture/cameras_nerf.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using testing_files::freshTempFolder;
using testing_files::writeGreyPng;
using testing_files::writeTextFile;

// The physical camera of camera_test.cpp in COLMAP form. world_from_camera (OpenCV axes) has
// columns x = (0, −1, 0), y = (0, 0, −1), z = (1, 0, 0) and centre C = (1, 2, 3). COLMAP stores
// camera_from_world R = its transpose, [[0, −1, 0], [0, 0, −1], [1, 0, 0]], and t = −R·C = (2, 3, −1).
// R's quaternion: trace 0, so w = 0.5 · sqrt(1 + 0) = 0.5, x = (R21 − R12) / (4w) = 0.5,
// y = (R02 − R20) / (4w) = −0.5, z = (R10 − R01) / (4w) = 0.5.
// COLMAP's principal point uses the same corner convention (centre of the top-left pixel at
// (0.5, 0.5)), so the centred principal point is (32, 24) as in the NeRF form.
const char kReferenceCameras[] =
    "# Camera list with one line of data per camera:\n"
    "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
    "1 PINHOLE 64 48 50 50 32 24\n";
const char kReferencePose[] = "0.5 0.5 -0.5 0.5 2 3 -1";

struct ColmapScene {
  fs::path model;
  fs::path images;
};

ColmapScene writeScene(const std::string& cameras, const std::string& images) {
  fs::path folder = freshTempFolder();
  writeTextFile(folder / "sparse" / "cameras.txt", cameras);
  writeTextFile(folder / "sparse" / "images.txt", images);
  writeGreyPng(folder / "images" / "r_0.png", 64, 48);
  return {folder / "sparse", folder / "images"};
}

Result<std::vector<CaptureFrame>> load(const ColmapScene& scene) {
  return loadColmapText(scene.model.string(), scene.images.string());
}

std::string referenceImages() { return std::string("1 ") + kReferencePose + " 1 r_0.png\n\n"; }

// World (3, 1.5, 2.5): R·(3, 1.5, 2.5) + t = (−1.5, −2.5, 3) + (2, 3, −1) = (0.5, 0.5, 2), so
// u = 50 · 0.5 / 2 + 32 = 44.5 and v = 50 · 0.5 / 2 + 24 = 36.5: the centre of pixel (44, 36).
void expectReferencePixel(const Camera& camera) {
  double u = 0, v = 0;
  ASSERT_TRUE(projectToPixel(camera, {3, 1.5, 2.5}, &u, &v));
  EXPECT_NEAR(u, 44.5, 1e-9);  // the NeRF camera_angle_x form goes through tan/atan
  EXPECT_NEAR(v, 36.5, 1e-9);
}

void expectError(const Result<std::vector<CaptureFrame>>& result, const std::string& fragment) {
  ASSERT_FALSE(result.isOk());
  EXPECT_NE(result.status().message().find(fragment), std::string::npos) << result.status().message();
}

TEST(ColmapText, PinholeProjectsKnownPointToKnownPixel) {
  Result<std::vector<CaptureFrame>> frames = load(writeScene(kReferenceCameras, referenceImages()));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  ASSERT_EQ(frames.value().size(), 1u);
  const Camera& camera = frames.value()[0].camera;
  expectReferencePixel(camera);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(camera.position[i], 1.0 + i, 1e-15);
  EXPECT_TRUE(frames.value()[0].mask_path.empty());
}

TEST(ColmapText, SameCameraAsNerfTransformsInBothFormsGivesSamePixel) {
  ColmapScene scene = writeScene(kReferenceCameras, referenceImages());
  Result<std::vector<CaptureFrame>> colmap = load(scene);
  ASSERT_TRUE(colmap.isOk()) << colmap.status().toString();
  // transform_matrix: OpenGL camera-to-world, i.e. columns x, −y, −z of the OpenCV one.
  const std::string matrix = R"([[0, 0, -1, 1], [-1, 0, 0, 2], [0, 1, 0, 3], [0, 0, 0, 1]])";
  char angle[32];
  std::snprintf(angle, sizeof angle, "%.17g", 2 * std::atan(0.64));  // camera_angle_x = 2 · atan(32 / 50)
  const std::string angle_form = R"({"camera_angle_x": )" + std::string(angle) +
                                 R"(, "frames": [{"file_path": "r_0", "transform_matrix": )" + matrix + "}]}";
  const std::string focal_form = R"({"fl_x": 50, "fl_y": 50, "cx": 32, "cy": 24, "w": 64, "h": 48,
      "frames": [{"file_path": "r_0.png", "transform_matrix": )" +
                                 matrix + "}]}";
  for (const std::string& text : {angle_form, focal_form}) {
    writeTextFile(scene.images / "transforms.json", text);
    Result<std::vector<CaptureFrame>> nerf = loadNerfTransforms((scene.images / "transforms.json").string());
    ASSERT_TRUE(nerf.isOk()) << nerf.status().toString();
    const Camera& a = nerf.value()[0].camera;
    const Camera& b = colmap.value()[0].camera;
    expectReferencePixel(a);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(a.rotation[i], b.rotation[i], 1e-15);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.position[i], b.position[i], 1e-15);
    EXPECT_NEAR(a.intrinsics.fx, b.intrinsics.fx, 1e-12);
    EXPECT_EQ(a.intrinsics.cx, b.intrinsics.cx);
    EXPECT_EQ(a.intrinsics.cy, b.intrinsics.cy);
  }
  expectReferencePixel(colmap.value()[0].camera);
}

TEST(ColmapText, EverySupportedModelMapsToIntrinsics) {
  const char cameras[] =
      "1 SIMPLE_PINHOLE 64 48 40 31 23\n"
      "2 SIMPLE_RADIAL 64 48 41 32 24 0.1\n"
      "3 RADIAL 64 48 42 33 25 0.1 -0.02\n"
      "4 OPENCV 64 48 43 44 34 26 0.1 -0.02 0.003 -0.004\n";
  std::string images;
  for (int id = 1; id <= 4; ++id) {
    images += std::to_string(id) + " " + kReferencePose + " " + std::to_string(id) + " r_0.png\n\n";
  }
  Result<std::vector<CaptureFrame>> frames = load(writeScene(cameras, images));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  ASSERT_EQ(frames.value().size(), 4u);
  auto k = [&](int i) { return frames.value()[size_t(i)].camera.intrinsics; };
  EXPECT_EQ(k(0).fx, 40);
  EXPECT_EQ(k(0).fy, 40);
  EXPECT_EQ(k(0).cx, 31);
  EXPECT_EQ(k(0).cy, 23);
  EXPECT_FALSE(k(0).hasDistortion());
  EXPECT_EQ(k(1).fy, 41);
  EXPECT_EQ(k(1).cx, 32);
  EXPECT_EQ(k(1).k1, 0.1);
  EXPECT_EQ(k(1).k2, 0);
  EXPECT_EQ(k(2).fx, 42);
  EXPECT_EQ(k(2).k1, 0.1);
  EXPECT_EQ(k(2).k2, -0.02);
  EXPECT_EQ(k(3).fx, 43);
  EXPECT_EQ(k(3).fy, 44);
  EXPECT_EQ(k(3).cx, 34);
  EXPECT_EQ(k(3).cy, 26);
  EXPECT_EQ(k(3).k1, 0.1);
  EXPECT_EQ(k(3).k2, -0.02);
  EXPECT_EQ(k(3).p1, 0.003);
  EXPECT_EQ(k(3).p2, -0.004);
}

TEST(ColmapText, CommentsBlankLinesAndPointLinesAreSkipped) {
  std::string images =
      "# Image list with two lines of data per image:\r\n"
      "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\r\n"
      "\r\n"
      "7 1 0 0 0 0 0 0 1 r_0.png\r\n"
      "10.5 20.5 -1 30.5 40.5 12\r\n"
      "\r\n"
      "3 " +
      std::string(kReferencePose) +
      " 1 r_0.png\r\n"
      "\r\n";  // an image without 2D points has an empty points line
  Result<std::vector<CaptureFrame>> frames = load(writeScene(kReferenceCameras, images));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  ASSERT_EQ(frames.value().size(), 2u);
  // Both are r_0.png, so the frames come in IMAGE_ID order: 3 (the reference pose), then 7.
  expectReferencePixel(frames.value()[0].camera);
  EXPECT_EQ(frames.value()[1].camera.rotation, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
}

TEST(ColmapText, SlightlyNonUnitQuaternionIsNormalised) {
  // 1.0004 · (0.5, 0.5, −0.5, 0.5): norm 1.0004, inside the 1e-3 allowance.
  Result<std::vector<CaptureFrame>> frames =
      load(writeScene(kReferenceCameras, "1 0.5002 0.5002 -0.5002 0.5002 2 3 -1 1 r_0.png\n\n"));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  EXPECT_TRUE(checkRotation(frames.value()[0].camera.rotation, "test").isOk());
  expectReferencePixel(frames.value()[0].camera);
}

TEST(ColmapErrors, UnsupportedCameraModel) {
  Result<std::vector<CaptureFrame>> frames =
      load(writeScene("1 FULL_OPENCV 64 48 50 50 32 24 0 0 0 0 0 0 0 0\n", referenceImages()));
  expectError(frames, "cameras.txt:1: MODEL: unsupported camera model FULL_OPENCV");
  EXPECT_EQ(frames.status().code(), StatusCode::Unsupported);
}

TEST(ColmapErrors, MalformedLines) {
  expectError(load(writeScene("# header\n1 PINHOLE sixty 48 50 50 32 24\n", referenceImages())),
              "cameras.txt:2: WIDTH: 'sixty' is not a whole number");
  expectError(load(writeScene("1 PINHOLE 64 48 50 50 32\n", referenceImages())),
              "cameras.txt:1: PARAMS: PINHOLE expects 4 parameters (fx fy cx cy), got 3");
  expectError(load(writeScene("1 PINHOLE 64 48 50 50 32 2x4\n", referenceImages())),
              "cameras.txt:1: PARAMS[3]: '2x4' is not a finite number");
  expectError(load(writeScene("1 PINHOLE\n", referenceImages())), "cameras.txt:1: expected CAMERA_ID MODEL");
  expectError(load(writeScene(kReferenceCameras, "1 0.5 0.5 -0.5 0.5 2 3 1 r_0.png\n\n")),
              "images.txt:1: expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, got 9 fields");
  expectError(load(writeScene(kReferenceCameras, "1 0.5 0.5 -0.5 nan 2 3 -1 1 r_0.png\n\n")),
              "images.txt:1: QZ: 'nan' is not a finite number");
  expectError(load(writeScene(kReferenceCameras + std::string("1 PINHOLE 64 48 50 50 32 24\n"), referenceImages())),
              "cameras.txt:4: CAMERA_ID 1 is defined twice (first at line 3)");
}

TEST(ColmapErrors, NonUnitQuaternion) {
  expectError(load(writeScene(kReferenceCameras, "1 0.55 0.5 -0.5 0.5 2 3 -1 1 r_0.png\n\n")),
              "images.txt:1: QW QX QY QZ has norm 1.02");
}

TEST(ColmapErrors, UnknownCameraId) {
  expectError(load(writeScene(kReferenceCameras, std::string("1 ") + kReferencePose + " 7 r_0.png\n\n")),
              "images.txt:1: CAMERA_ID 7 is not in");
}

TEST(ColmapErrors, MissingOrMismatchedImage) {
  expectError(load(writeScene(kReferenceCameras, std::string("1 ") + kReferencePose + " 1 r_5.png\n\n")),
              "images.txt:1: NAME: ");
  expectError(load(writeScene("1 PINHOLE 32 48 50 50 16 24\n", referenceImages())), "images.txt:1: NAME: image ");
  Result<std::vector<CaptureFrame>> missing = loadColmapText((freshTempFolder() / "none").string(), "");
  expectError(missing, "cameras.txt: cannot open file");
  EXPECT_EQ(missing.status().code(), StatusCode::IoError);
}

TEST(ColmapErrors, FoldersAreNamedAsFolders) {
  const ColmapScene scene = writeScene(kReferenceCameras, referenceImages());
  fs::remove(scene.model / "images.txt");
  fs::create_directories(scene.model / "images.txt");
  Result<std::vector<CaptureFrame>> frames = load(scene);
  expectError(frames, "images.txt is a folder, not a COLMAP text file");
  EXPECT_EQ(frames.status().code(), StatusCode::IoError);
  const ColmapScene image_folder = writeScene(kReferenceCameras, std::string("1 ") + kReferencePose + " 1 dir.png\n\n");
  fs::create_directories(image_folder.images / "dir.png");
  expectError(load(image_folder), "dir.png is a folder, not an image file");
}

}  // namespace
}  // namespace lfm
