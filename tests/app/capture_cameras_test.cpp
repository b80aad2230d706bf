// lfmview's capture cameras: the converter's loadNerfTransforms turned into renderer cameras. Both
// must describe the same cameras, on a generated capture and on hand-written files of each
// intrinsics style, and COLMAP folders in both encodings; bad fields are named in the error, lens
// distortion is kept as the pinhole part and named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/capture_cameras.h"
#include "app/png_io.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/colmap_test_models.h"
#include "offline/synth/synth_dataset.h"

namespace lfm::app {
namespace {

namespace fs = std::filesystem;

class CaptureCamerasTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("lfmview_capture_views_" + std::to_string(::getpid()));
    fs::create_directories(folder_);
    // A 40 × 30 image so files without w/h take their size from it.
    Rgba8Image image{40, 30, std::vector<uint8_t>(40 * 30 * 4, 128)};
    ASSERT_TRUE(writePng((folder_ / "r_0.png").string(), image).isOk());
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (folder_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  fs::path folder_;
};

// The conversion copies the camera; 1e-9 is far below any difference a pixel could show and
// leaves room for nothing but rounding.
constexpr double kTolerance = 1e-9;

void expectSameCameras(const std::string& path) {
  Result<std::vector<CaptureCamera>> ours = loadCaptureCameras(path);
  Result<std::vector<CaptureFrame>> offline = loadNerfTransforms(path);
  ASSERT_TRUE(ours.isOk()) << ours.status().toString();
  ASSERT_TRUE(offline.isOk()) << offline.status().toString();
  ASSERT_EQ(ours.value().size(), offline.value().size());
  for (size_t i = 0; i < ours.value().size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const renderer::ViewCamera& a = ours.value()[i].camera;
    const Camera& b = offline.value()[i].camera;
    EXPECT_EQ(a.width, b.intrinsics.width);
    EXPECT_EQ(a.height, b.intrinsics.height);
    EXPECT_NEAR(a.fx, b.intrinsics.fx, kTolerance * b.intrinsics.fx);
    EXPECT_NEAR(a.fy, b.intrinsics.fy, kTolerance * b.intrinsics.fy);
    EXPECT_NEAR(a.cx, b.intrinsics.cx, kTolerance * b.intrinsics.width);
    EXPECT_NEAR(a.cy, b.intrinsics.cy, kTolerance * b.intrinsics.height);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(a.rotation[k], b.rotation[k], kTolerance) << "rotation " << k;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.position[k], b.position[k], kTolerance) << "position " << k;
    EXPECT_EQ(fs::weakly_canonical(ours.value()[i].image_path), fs::weakly_canonical(offline.value()[i].image_path));
  }
}

TEST_F(CaptureCamerasTest, GeneratedCaptureMatchesOfflineReader) {
  SynthDatasetOptions options;
  options.train_views = 2;
  options.test_views = 3;
  options.width = 24;
  options.height = 20;
  options.samples_per_pixel = 1;
  options.detail.segments = 8;
  options.quiet = true;
  Result<SynthDatasetReport> made = writeSynthDataset((folder_ / "synth").string(), options);
  ASSERT_TRUE(made.isOk()) << made.status().toString();
  expectSameCameras((folder_ / "synth" / "transforms_test.json").string());
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras((folder_ / "synth" / "transforms_test.json").string());
  ASSERT_TRUE(views.isOk());
  EXPECT_EQ(views.value().size(), 3u);
  EXPECT_EQ(views.value()[0].camera.width, 24u);
  EXPECT_EQ(views.value()[0].camera.height, 20u);
}

// A camera at (1, 2, 3) looking down −Z with OpenGL axes: identity rotation.
const char* kPose = R"("transform_matrix": [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])";

TEST_F(CaptureCamerasTest, CameraAngleOnlyTakesTheImageSize) {
  const std::string path =
      write("angle.json", std::string(R"({"camera_angle_x": 0.8, "frames": [{"file_path": "r_0", )") + kPose + "}]}");
  expectSameCameras(path);
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras(path);
  ASSERT_TRUE(views.isOk()) << views.status().toString();
  const renderer::ViewCamera& camera = views.value()[0].camera;
  EXPECT_EQ(camera.width, 40u);
  EXPECT_EQ(camera.height, 30u);
  EXPECT_NEAR(camera.fx, 20 / std::tan(0.4), 1e-12);
  EXPECT_NEAR(camera.fy, camera.fx, 1e-12);  // square pixels when only the x angle is given
  EXPECT_DOUBLE_EQ(camera.cx, 20);
  EXPECT_DOUBLE_EQ(camera.cy, 15);
  // OpenGL → OpenCV: camera y and z columns negated.
  EXPECT_EQ(camera.rotation, (std::array<double, 9>{1, 0, 0, 0, -1, 0, 0, 0, -1}));
  EXPECT_EQ(camera.position, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(fs::path(views.value()[0].image_path).filename(), "r_0.png");
}

TEST_F(CaptureCamerasTest, FocalLengthsAndPrincipalPoint) {
  const std::string path =
      write("focal.json", std::string(R"({"fl_x": 50, "fl_y": 52, "cx": 19.5, "cy": 14, "w": 40, )") +
                              R"("h": 30, "frames": [{"file_path": "r_0.png", )" + kPose + "}]}");
  expectSameCameras(path);
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras(path);
  ASSERT_TRUE(views.isOk());
  EXPECT_DOUBLE_EQ(views.value()[0].camera.fx, 50);
  EXPECT_DOUBLE_EQ(views.value()[0].camera.fy, 52);
  EXPECT_DOUBLE_EQ(views.value()[0].camera.cx, 19.5);
}

TEST_F(CaptureCamerasTest, PerFrameIntrinsicsOverrideTheTopLevel) {
  const std::string path =
      write("per_frame.json", std::string(R"({"camera_angle_x": 0.5, "frames": [)") +
                                  R"({"file_path": "r_0.png", "fl_x": 70, "fl_y": 71, "cx": 21, "cy": 16, )" + kPose +
                                  "}, " + R"({"file_path": "r_0.png", )" + kPose + "}]}");
  expectSameCameras(path);
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras(path);
  ASSERT_TRUE(views.isOk());
  EXPECT_DOUBLE_EQ(views.value()[0].camera.fx, 70);
  EXPECT_DOUBLE_EQ(views.value()[0].camera.cy, 16);
  EXPECT_NEAR(views.value()[1].camera.fx, 20 / std::tan(0.25), 1e-12);  // the top level's angle
}

TEST_F(CaptureCamerasTest, ErrorsNameTheField) {
  const std::pair<std::string, std::string> cases[] = {
      {R"({"frames": [{"file_path": "r_0.png", "transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0]]}], "fl_x": 9})",
       "frames[0].transform_matrix: expected 4 rows of 4 numbers"},
      {R"({"fl_x": "wide", "frames": []})", "fl_x: expected a number"},
      {R"({"fl_x": 10})", "frames: missing field"},
      {std::string(R"({"frames": [{"file_path": "r_0.png", )") + kPose + "}]}", "missing field: none of fl_x"},
      {std::string(R"({"fl_x": 10, "frames": [{)") + kPose + "}]}", "frames[0].file_path: missing field"},
      {R"({"fl_x": 10, "frames": [{"file_path": "r_0.png", "transform_matrix": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]})",
       "frames[0].transform_matrix: rotation part is not orthonormal"},
      {R"({"fl_x": 10, "frames": [{"file_path": "r_0.png", "transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}]})",
       "frames[0].transform_matrix: last row is 0 0 1 1"},
      {std::string(R"({"fl_x": 10, "w": 3.5, "h": 2, "frames": [{"file_path": "r_0.png", )") + kPose + "}]}", "w: 3.5"},
      {"{not json", "not valid JSON"},
  };
  for (const auto& [text, names] : cases) {
    const std::string path = write("bad.json", text);
    Result<std::vector<CaptureCamera>> views = loadCaptureCameras(path);
    ASSERT_FALSE(views.isOk()) << text;
    EXPECT_NE(views.status().message().find(names), std::string::npos)
        << views.status().message() << "\nshould contain: " << names;
    EXPECT_NE(views.status().message().find(path), std::string::npos) << "the file is named";
  }
}

// The renderer draws pinhole cameras: a distorted camera is kept as its pinhole part and says
// which coefficients it leaves out (callers warn, or refuse it as a benchmark reference).
TEST_F(CaptureCamerasTest, LensDistortionKeepsThePinholePartAndNamesTheCoefficients) {
  for (const char* field : {R"("k1": 0.1)", R"("p2": -0.01)"}) {
    for (bool per_frame : {false, true}) {
      const std::string frame =
          std::string(R"({"file_path": "r_0.png", )") + (per_frame ? std::string(field) + ", " : "") + kPose + "}";
      const std::string text = std::string(R"({"fl_x": 30, )") + (per_frame ? "" : std::string(field) + ", ") +
                               R"("frames": [)" + frame + "]}";
      const std::string path = write("distorted.json", text);
      expectSameCameras(path);  // the pinhole part is the converter's camera without k1..p2
      Result<std::vector<CaptureCamera>> views = loadCaptureCameras(path);
      ASSERT_TRUE(views.isOk()) << views.status().toString();
      const std::string expected = std::string(field).substr(1, 2) + " = " + (field[2] == '1' ? "0.1" : "-0.01");
      EXPECT_EQ(views.value()[0].distortion, expected);
      EXPECT_EQ(distortionWarning(views.value()[0]), path + ": frames[0]: lens distortion (" + expected +
                                                         ") is not drawn; rendering the camera's pinhole part");
    }
  }
  // Zero coefficients are a pinhole camera.
  const std::string zero =
      write("zero.json",
            std::string(R"({"fl_x": 30, "k1": 0, "p1": 0, "frames": [{"file_path": "r_0.png", )") + kPose + "}]}");
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras(zero);
  ASSERT_TRUE(views.isOk());
  EXPECT_EQ(views.value()[0].distortion, "");
  CameraIntrinsics every;
  every.k1 = 0.125;
  every.k2 = -0.5;
  every.p1 = 1e-7;
  every.p2 = 3;
  EXPECT_EQ(distortionText(every), "k1 = 0.125, k2 = -0.5, p1 = 1e-07, p2 = 3");
}

// A COLMAP project as COLMAP lays it out: project/images/ and project/sparse/0/ in each encoding,
// holding the cameras of a transforms.json (image NAMEs relative to images/).
struct ColmapProject {
  fs::path transforms, text, binary;
};

ColmapProject writeColmapProject(const fs::path& folder) {
  SynthDatasetOptions options;
  options.train_views = 1;
  options.test_views = 4;
  options.width = 24;
  options.height = 20;
  options.samples_per_pixel = 1;
  options.detail.segments = 8;
  options.quiet = true;
  ColmapProject project;
  const fs::path images = folder / "project" / "images";
  Result<SynthDatasetReport> made = writeSynthDataset(images.string(), options);
  EXPECT_TRUE(made.isOk()) << made.status().toString();
  project.transforms = images / "transforms_test.json";
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(project.transforms.string());
  EXPECT_TRUE(frames.isOk()) << frames.status().toString();
  std::vector<std::string> names;
  for (const CaptureFrame& frame : frames.value()) names.push_back(fs::relative(frame.image_path, images).string());
  const testing_colmap::ColmapRecords records = testing_colmap::colmapRecordsOf(frames.value(), names);
  project.text = folder / "project" / "sparse" / "0";
  project.binary = folder / "project" / "sparse" / "1";
  testing_colmap::writeColmapText(project.text, records);
  testing_colmap::writeColmapBinary(project.binary, records);
  return project;
}

// The cameras of a transforms.json and of the same cameras as a COLMAP model agree far below a
// pixel: the pose went through a quaternion (1e-9, as kTolerance), the intrinsics were copied.
TEST_F(CaptureCamerasTest, ColmapFoldersInBothEncodingsGiveTheTransformsCameras) {
  const ColmapProject project = writeColmapProject(folder_);
  Result<std::vector<CaptureCamera>> nerf = loadCaptureCameras(project.transforms.string());
  ASSERT_TRUE(nerf.isOk()) << nerf.status().toString();
  for (const fs::path& model : {project.text, project.binary}) {
    SCOPED_TRACE(model.string());
    CaptureCameraOptions read;
    read.need_images = true;  // found by the default layout: <model>/../../images
    Result<std::vector<CaptureCamera>> colmap = loadCaptureCameras(model.string(), read);
    ASSERT_TRUE(colmap.isOk()) << colmap.status().toString();
    ASSERT_EQ(colmap.value().size(), nerf.value().size());
    for (size_t i = 0; i < nerf.value().size(); ++i) {
      // test/r_0.png ... test/r_3.png: NAME order is the JSON's order.
      const renderer::ViewCamera &a = colmap.value()[i].camera, &b = nerf.value()[i].camera;
      EXPECT_EQ(fs::weakly_canonical(colmap.value()[i].image_path), fs::weakly_canonical(nerf.value()[i].image_path));
      EXPECT_EQ(colmap.value()[i].name, model.string() + ": image test/r_" + std::to_string(i) + ".png");
      EXPECT_EQ(a.width, b.width);
      EXPECT_EQ(a.height, b.height);
      EXPECT_EQ(a.fx, b.fx);
      EXPECT_EQ(a.cy, b.cy);
      for (int k = 0; k < 9; ++k) EXPECT_NEAR(a.rotation[k], b.rotation[k], kTolerance);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.position[k], b.position[k], kTolerance);
    }
  }
}

TEST_F(CaptureCamerasTest, ColmapImageFolderIsFoundGivenOrNamedWhenMissing) {
  const ColmapProject project = writeColmapProject(folder_);
  // Without need_images the images are not looked at, wherever they are.
  CaptureCameraOptions elsewhere;
  elsewhere.images = (folder_ / "absent").string();
  Result<std::vector<CaptureCamera>> unchecked = loadCaptureCameras(project.binary.string(), elsewhere);
  ASSERT_TRUE(unchecked.isOk()) << unchecked.status().toString();
  EXPECT_EQ(unchecked.value()[0].image_path, (folder_ / "absent" / "test" / "r_0.png").string());
  elsewhere.need_images = true;
  Result<std::vector<CaptureCamera>> missing = loadCaptureCameras(project.binary.string(), elsewhere);
  ASSERT_FALSE(missing.isOk());
  EXPECT_NE(missing.status().message().find("--images " + elsewhere.images + ": no such folder"), std::string::npos)
      << missing.status().message();
  // A model whose project has no images/ folder: both places looked at are named.
  const fs::path lonely = folder_ / "lonely" / "sparse" / "0";
  fs::create_directories(lonely.parent_path());
  fs::copy(project.binary, lonely);
  CaptureCameraOptions found;
  found.need_images = true;
  Result<std::vector<CaptureCamera>> none = loadCaptureCameras(lonely.string(), found);
  ASSERT_FALSE(none.isOk());
  EXPECT_EQ(none.status().code(), StatusCode::IoError);
  EXPECT_NE(none.status().message().find("no folder of the COLMAP model's images (looked for " +
                                         (folder_ / "lonely" / "sparse" / "images").string() + " and " +
                                         (folder_ / "lonely" / "images").string() + "); give it with --images DIR"),
            std::string::npos)
      << none.status().message();
  // A folder without a model says what it looked for.
  Result<std::vector<CaptureCamera>> empty = loadCaptureCameras(folder_.string());
  ASSERT_FALSE(empty.isOk());
  EXPECT_NE(empty.status().message().find("no COLMAP model (cameras.txt+images.txt or cameras.bin+images.bin)"),
            std::string::npos)
      << empty.status().message();
}

TEST_F(CaptureCamerasTest, ColmapFolderWithBothEncodingsIsNotedAndFilesAreListed) {
  const ColmapProject project = writeColmapProject(folder_);
  for (const char* name : {"cameras.bin", "images.bin"}) fs::copy(project.binary / name, project.text / name);
  std::vector<std::string> notes;
  CaptureCameraOptions read;
  read.note = [&](const std::string& note) { notes.push_back(note); };
  ASSERT_TRUE(loadCaptureCameras(project.text.string(), read).isOk());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("reading the binary one"), std::string::npos) << notes[0];
  EXPECT_EQ(captureCameraFiles("--camera", project.transforms.string()).size(), 1u);
  EXPECT_EQ(captureCameraFiles("--camera", project.text.string()).size(), 6u);  // both encodings, points3D too
  EXPECT_TRUE(captureCameraFiles("--camera", "").empty());
}

TEST_F(CaptureCamerasTest, MissingFileIsAnIoError) {
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras((folder_ / "absent.json").string());
  ASSERT_FALSE(views.isOk());
  EXPECT_EQ(views.status().code(), StatusCode::IoError);
}

}  // namespace
}  // namespace lfm::app
