// COLMAP binary models against the text reader (same records, same frames) and malformed files:
// every error names the file, the offset and the field, and nothing crashes or allocates from an
// unchecked count.
#include "offline/capture/cameras_colmap_binary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "capture_test_files.h"
#include "colmap_test_models.h"
#include "offline/capture/cameras_colmap.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using testing_colmap::BinaryCamera;
using testing_colmap::BinaryImage;
using testing_colmap::camerasBin;
using testing_colmap::imagesBin;
using testing_colmap::writeBytes;
using testing_files::freshTempFolder;
using testing_files::writeGreyPng;
using testing_files::writeTextFile;

// The reference camera of cameras_colmap_test.cpp: PINHOLE 64×48, f 50, centre (32, 24), pose
// q = (0.5, 0.5, −0.5, 0.5), t = (2, 3, −1), i.e. centre (1, 2, 3).
BinaryImage referenceImage() {
  BinaryImage image;
  image.qvec = {0.5, 0.5, -0.5, 0.5};
  image.tvec = {2, 3, -1};
  return image;
}

struct Scene {
  fs::path folder, model, images;
};

Scene writeScene(const std::string& cameras, const std::string& images) {
  const fs::path folder = freshTempFolder();
  writeBytes(folder / "sparse" / "cameras.bin", cameras);
  writeBytes(folder / "sparse" / "images.bin", images);
  writeGreyPng(folder / "images" / "r_0.png", 64, 48);
  return {folder, folder / "sparse", folder / "images"};
}

Result<std::vector<CaptureFrame>> load(const Scene& scene) {
  return loadColmapBinary(scene.model.string(), scene.images.string());
}

Result<std::vector<CaptureFrame>> load(const std::string& cameras, const std::string& images) {
  return load(writeScene(cameras, images));
}

void expectError(const Result<std::vector<CaptureFrame>>& result, const std::string& fragment) {
  ASSERT_FALSE(result.isOk()) << "expected an error containing: " << fragment;
  EXPECT_NE(result.status().message().find(fragment), std::string::npos) << result.status().message();
}

TEST(ColmapBinary, ReferenceCameraProjectsKnownPointToKnownPixel) {
  Result<std::vector<CaptureFrame>> frames = load(camerasBin({BinaryCamera{}}), imagesBin({referenceImage()}));
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  ASSERT_EQ(frames.value().size(), 1u);
  // World (3, 1.5, 2.5) lands on the centre of pixel (44, 36) (derivation in cameras_colmap_test.cpp).
  double u = 0, v = 0;
  ASSERT_TRUE(projectToPixel(frames.value()[0].camera, {3, 1.5, 2.5}, &u, &v));
  EXPECT_NEAR(u, 44.5, 1e-12);  // exact quaternion and focal: only rounding in the projection
  EXPECT_NEAR(v, 36.5, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(frames.value()[0].camera.position[size_t(i)], 1.0 + i, 1e-15);
}

// The same model in both encodings gives the same frames, to the bit: every supported model,
// points to skip, and records out of NAME order (both readers sort by NAME).
TEST(ColmapBinary, SameFramesAsTheTextEncoding) {
  const std::vector<BinaryCamera> cameras = {
      {7, 0, 64, 48, {40, 31, 23}},
      {2, 2, 64, 48, {41, 32, 24, 0.1}},
      {3, 3, 64, 48, {42, 33, 25, 0.1, -0.02}},
      {4, 4, 64, 48, {43, 44, 34, 26, 0.1, -0.02, 0.003, -0.004}},
      {1, 1, 64, 48, {50, 51, 32.5, 24.25}},
  };
  const std::string text_cameras =
      "7 SIMPLE_PINHOLE 64 48 40 31 23\n2 SIMPLE_RADIAL 64 48 41 32 24 0.1\n3 RADIAL 64 48 42 33 25 0.1 -0.02\n"
      "4 OPENCV 64 48 43 44 34 26 0.1 -0.02 0.003 -0.004\n1 PINHOLE 64 48 50 51 32.5 24.25\n";
  std::vector<BinaryImage> images;
  std::string text_images;
  const uint32_t camera_of[] = {7, 2, 3, 4, 1};
  for (uint32_t i = 0; i < 5; ++i) {
    BinaryImage image = referenceImage();
    image.id = 10 - i;
    image.camera_id = camera_of[i];
    image.tvec[0] = 0.25 * i;
    image.name = "v" + std::to_string(4 - i) + ".png";
    image.points2d = i;
    images.push_back(image);
    text_images += std::to_string(image.id) + " 0.5 0.5 -0.5 0.5 " + testing_colmap::exact(image.tvec[0]) + " 3 -1 " +
                   std::to_string(image.camera_id) + " " + image.name + "\n" + std::string(i ? "1 2 -1\n" : "\n");
  }
  const Scene scene = writeScene(camerasBin(cameras), imagesBin(images));
  writeTextFile(scene.folder / "text" / "cameras.txt", text_cameras);
  writeTextFile(scene.folder / "text" / "images.txt", text_images);
  for (uint32_t i = 0; i < 5; ++i) writeGreyPng(scene.images / images[i].name, 64, 48);
  Result<std::vector<CaptureFrame>> binary = load(scene);
  Result<std::vector<CaptureFrame>> text = loadColmapText((scene.folder / "text").string(), scene.images.string());
  ASSERT_TRUE(binary.isOk()) << binary.status().toString();
  ASSERT_TRUE(text.isOk()) << text.status().toString();
  ASSERT_EQ(binary.value().size(), 5u);
  ASSERT_EQ(text.value().size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    SCOPED_TRACE(i);
    const Camera& a = binary.value()[i].camera;
    const Camera& b = text.value()[i].camera;
    EXPECT_EQ(fs::path(binary.value()[i].image_path).filename(), "v" + std::to_string(i) + ".png");
    EXPECT_EQ(binary.value()[i].image_path, text.value()[i].image_path);
    EXPECT_EQ(a.rotation, b.rotation);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.intrinsics.width, b.intrinsics.width);
    EXPECT_EQ(a.intrinsics.height, b.intrinsics.height);
    for (auto [x, y] : {std::pair{a.intrinsics.fx, b.intrinsics.fx},
                        {a.intrinsics.fy, b.intrinsics.fy},
                        {a.intrinsics.cx, b.intrinsics.cx},
                        {a.intrinsics.cy, b.intrinsics.cy},
                        {a.intrinsics.k1, b.intrinsics.k1},
                        {a.intrinsics.k2, b.intrinsics.k2},
                        {a.intrinsics.p1, b.intrinsics.p1},
                        {a.intrinsics.p2, b.intrinsics.p2}})
      EXPECT_EQ(x, y);
  }
  EXPECT_EQ(binary.value()[4].camera.intrinsics.fx, 40);  // v4.png: SIMPLE_PINHOLE camera 7
  EXPECT_EQ(binary.value()[0].camera.intrinsics.p2, 0);   // v0.png: PINHOLE camera 1
  EXPECT_EQ(binary.value()[1].camera.intrinsics.p2, -0.004);
}

// Every truncation of a valid pair is an error naming the truncated file, never a crash.
TEST(ColmapBinaryErrors, EveryTruncationIsNamed) {
  BinaryImage image = referenceImage();
  image.points2d = 2;
  const std::string cameras = camerasBin({BinaryCamera{}});
  const std::string images = imagesBin({image});
  for (size_t length = 0; length < cameras.size(); ++length) {
    SCOPED_TRACE("cameras.bin of " + std::to_string(length) + " bytes");
    expectError(load(cameras.substr(0, length), images), "cameras.bin");
  }
  for (size_t length = 0; length < images.size(); ++length) {
    SCOPED_TRACE("images.bin of " + std::to_string(length) + " bytes");
    expectError(load(cameras, images.substr(0, length)), "images.bin");
  }
  // NAME runs to the end of a file long enough for the count.
  expectError(load(cameras, images.substr(0, 79) + std::string(20, 'x')),
              "images.bin at offset 72: image 0: NAME: no terminating NUL");
  expectError(load(cameras.substr(0, 58), images), "cameras.bin at offset 56: camera 0: PARAMS[3]: needs 8 bytes");
}

TEST(ColmapBinaryErrors, AbsurdCountsAreRefusedBeforeAllocating) {
  std::string cameras = camerasBin({BinaryCamera{}});
  std::string images = imagesBin({referenceImage()});
  const std::string huge = camerasBin(std::vector<BinaryCamera>{}).replace(0, 8, std::string(7, '\xff') + '\x0f');
  expectError(
      load(huge + cameras.substr(8), images),
      "cameras.bin at offset 0: number of cameras: 1152921504606846975 needs at least 48 bytes each, but only 56");
  expectError(load(cameras, huge + images.substr(8)), "images.bin at offset 0: number of images: 1152921504606846975");
  std::string many = imagesBin({referenceImage()});
  many.resize(many.size() - 8);  // the POINTS2D count, replaced by one whose × 24 bytes overflows 64 bits
  testing_colmap::appendRaw(&many, uint64_t(1) << 62);
  expectError(load(cameras, many), "image 0: number of POINTS2D: 4611686018427387904 needs 24 bytes each");
  expectError(load(camerasBin({}), images), "cameras.bin: no cameras");
  expectError(load(cameras, imagesBin({})), "images.bin: no images");
}

TEST(ColmapBinaryErrors, ModelsAndFields) {
  const std::string images = imagesBin({referenceImage()});
  BinaryCamera camera;
  camera.model_id = 42;
  expectError(load(camerasBin({camera}), images),
              "cameras.bin at offset 12: camera 0: MODEL_ID: 42 is not a COLMAP camera model id");
  camera.model_id = -1;
  expectError(load(camerasBin({camera}), images), "MODEL_ID: -1 is not a COLMAP camera model id");
  camera.model_id = 6;
  camera.params.assign(12, 0.0);
  Result<std::vector<CaptureFrame>> unsupported = load(camerasBin({camera}), images);
  expectError(unsupported, "camera 0: MODEL_ID: unsupported camera model 6 (FULL_OPENCV; supported: SIMPLE_PINHOLE");
  EXPECT_EQ(unsupported.status().code(), StatusCode::Unsupported);
  camera = BinaryCamera{};
  camera.params[2] = std::numeric_limits<double>::quiet_NaN();
  expectError(load(camerasBin({camera}), images), "cameras.bin at offset 48: camera 0: PARAMS[2]: NaN or infinite");
  camera = BinaryCamera{};
  camera.width = uint64_t(1) << 32;
  expectError(load(camerasBin({camera}), images), "camera 0: WIDTH: 4294967296, expected at most 4294967295");
  camera = BinaryCamera{};
  camera.params[0] = -50;
  expectError(load(camerasBin({camera}), images), "cameras.bin at offset 8: camera 0: focal length fx -50");
  BinaryImage image = referenceImage();
  image.qvec[3] = std::numeric_limits<double>::infinity();
  expectError(load(camerasBin({BinaryCamera{}}), imagesBin({image})), "image 0: QZ: NaN or infinite");
  image = referenceImage();
  image.qvec[0] = 0.55;
  expectError(load(camerasBin({BinaryCamera{}}), imagesBin({image})),
              "images.bin at offset 8: image 0: QW QX QY QZ has norm 1.02");
  image = referenceImage();
  image.name = "";
  expectError(load(camerasBin({BinaryCamera{}}), imagesBin({image})), "image 0: NAME: empty");
  expectError(load(camerasBin({BinaryCamera{}}), images + "x"),
              "images.bin at offset " + std::to_string(images.size()) + ": 1 bytes after the last image");
}

TEST(ColmapBinaryErrors, DuplicatedAndMissingIds) {
  const std::string images = imagesBin({referenceImage()});
  expectError(load(camerasBin({BinaryCamera{}, BinaryCamera{}}), images),
              "cameras.bin at offset 64: camera 1: CAMERA_ID 1 is defined twice (first by camera 0)");
  BinaryImage second = referenceImage();
  second.name = "r_1.png";
  expectError(load(camerasBin({BinaryCamera{}}), imagesBin({referenceImage(), second})),
              ": image 1: IMAGE_ID 1 appears twice (first in image 0)");
  BinaryImage orphan = referenceImage();
  orphan.camera_id = 9;
  expectError(load(camerasBin({BinaryCamera{}}), imagesBin({orphan})),
              "images.bin at offset 8: image 0: CAMERA_ID 9 is not in ");
}

TEST(ColmapBinaryErrors, MissingMismatchedAndFolderFiles) {
  BinaryImage missing = referenceImage();
  missing.name = "r_5.png";
  expectError(load(camerasBin({BinaryCamera{}}), imagesBin({missing})), "image 0: NAME: ");
  BinaryCamera small;
  small.width = 32;
  small.params = {50, 50, 16, 24};
  expectError(load(camerasBin({small}), imagesBin({referenceImage()})), "image 0: NAME: image ");
  const Scene scene = writeScene(camerasBin({BinaryCamera{}}), imagesBin({referenceImage()}));
  fs::remove(scene.model / "images.bin");
  fs::create_directories(scene.model / "images.bin");
  expectError(load(scene), "images.bin is a folder, not a COLMAP binary file");
  Result<std::vector<CaptureFrame>> none = loadColmapBinary((freshTempFolder() / "none").string(), "");
  expectError(none, "cameras.bin: cannot open");
  EXPECT_EQ(none.status().code(), StatusCode::IoError);
}

}  // namespace
}  // namespace lfm
