// runConversion: lfmconvert's whole job from files on disk to the .lfm and the report.

#include "offline/convert/run_conversion.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "capture_test_files.h"
#include "lfmformat/reader.h"
#include "offline/capture/mesh_gltf.h"
#include "offline/capture/mesh_loader.h"
#include "offline/synth/synth_dataset.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

// A tiny torus capture (16 × 8 facets, 12 views at 32² unless asked, 1 sample per pixel) in a fresh folder.
fs::path writeTinyCapture(uint32_t views = 12, uint32_t size = 32, bool blob = false) {
  const fs::path dir = testing_files::freshTempFolder();
  SceneDetail detail;
  detail.segments = 16;
  detail.rings = 8;
  SynthDatasetOptions options;
  options.train_views = views;
  options.test_views = 0;
  options.width = options.height = size;
  options.samples_per_pixel = 1;
  options.quiet = true;
  Result<SynthDatasetReport> written =
      writeSynthDatasetForScene(dir.string(), blob ? makeTexturedScene(detail) : makeTorusScene(detail), options);
  EXPECT_TRUE(written.isOk()) << written.status().toString();
  return dir;
}

TEST(RunConversion, WritesTheLfmAndReportAndTimesEveryStageInOrder) {
  const fs::path dir = writeTinyCapture();
  ConvertInputs inputs;
  inputs.mesh = (dir / "mesh.glb").string();
  inputs.cameras = (dir / "transforms_train.json").string();
  inputs.out = (dir / "out.lfm").string();
  inputs.report = (dir / "report.json").string();
  ConvertOptions options;
  options.max_terms = 1;
  Result<ConvertRun> run = runConversion(inputs, options);
  ASSERT_TRUE(run.isOk()) << run.status().toString();

  std::vector<std::string> names;
  for (const StageReport& stage : run.value().report.stages) names.push_back(stage.name);
  const std::vector<std::string> expected = {"load images", "mesh preparation", "visibility", "resample and factorise",
                                             "maps",        "compression",      "write .lfm"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(run.value().totals.lfm_file_bytes, fs::file_size(inputs.out));
  EXPECT_GT(run.value().totals.total_seconds, 0.0);

  Result<LfmFile> file = readLfmFile(inputs.out);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  const nlohmann::json meta = nlohmann::json::parse(file.value().metadata_json);
  EXPECT_EQ(meta["provenance"]["cameras"], inputs.cameras);
  EXPECT_EQ(meta["settings"]["terms"], 1);
  EXPECT_FALSE(meta["stats"].contains("stages"));  // no timings in the file

  std::ifstream report(inputs.report);
  const nlohmann::json json = nlohmann::json::parse(report, nullptr, /*allow_exceptions=*/false);
  ASSERT_FALSE(json.is_discarded());
  EXPECT_EQ(json["stages"].size(), expected.size());
}

nlohmann::json readJsonFile(const fs::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file, nullptr, /*allow_exceptions=*/false);
}

// Turns the capture in `dir` (mesh.glb, transforms_train.json) by 90 degrees about X, taking world
// +Z to −Y: (x, y, z) → (x, −z, y). Mesh and cameras turn together, so the images still fit.
void turnCaptureZToMinusY(const fs::path& dir) {
  Result<TriangleMesh> mesh = loadMesh((dir / "mesh.glb").string());
  ASSERT_TRUE(mesh.isOk()) << mesh.status().toString();
  for (std::vector<float>* values : {&mesh.value().positions, &mesh.value().normals}) {
    for (size_t i = 0; i + 2 < values->size(); i += 3) {
      const float y = (*values)[i + 1], z = (*values)[i + 2];
      (*values)[i + 1] = -z;
      (*values)[i + 2] = y;
    }
  }
  ASSERT_TRUE(writeGlb((dir / "mesh.glb").string(), mesh.value()).isOk());
  nlohmann::json transforms = readJsonFile(dir / "transforms_train.json");
  for (auto& frame : transforms["frames"]) {
    nlohmann::json& m = frame["transform_matrix"];  // rows of camera-to-world: turn every column
    for (int c = 0; c < 4; ++c) {
      const double y = m[1][c].get<double>(), z = m[2][c].get<double>();
      m[1][c] = -z;
      m[2][c] = y;
    }
  }
  std::ofstream(dir / "transforms_train.json") << transforms.dump(2);
}

// META records the capture's up: the cameras' mean up snapped to an axis (+Z for lfmsynth's
// captures, −Y once the same capture is turned so).
TEST(RunConversion, MetaRecordsTheCamerasUpAxis) {
  for (const bool turned : {false, true}) {
    SCOPED_TRACE(turned ? "turned to -y" : "as synthesised");
    const fs::path dir = writeTinyCapture();
    if (turned) turnCaptureZToMinusY(dir);
    ConvertInputs inputs;
    inputs.mesh = (dir / "mesh.glb").string();
    inputs.cameras = (dir / "transforms_train.json").string();
    inputs.out = (dir / "out.lfm").string();
    ConvertOptions options;
    options.max_terms = 1;
    Result<ConvertRun> run = runConversion(inputs, options);
    ASSERT_TRUE(run.isOk()) << run.status().toString();
    Result<LfmFile> file = readLfmFile(inputs.out);
    ASSERT_TRUE(file.isOk()) << file.status().toString();
    const nlohmann::json meta = nlohmann::json::parse(file.value().metadata_json);
    EXPECT_EQ(meta["capture"]["up_axis"], turned ? "-y" : "+z") << meta["capture"];
  }
}

TEST(RunConversion, CameraFileWithoutFramesIsInvalidDataAndWritesNothing) {
  const fs::path dir = writeTinyCapture();
  const fs::path empty = dir / "empty.json";
  std::ofstream(empty) << R"({"camera_angle_x": 0.7, "frames": []})";
  ConvertInputs inputs;
  inputs.mesh = (dir / "mesh.glb").string();
  inputs.cameras = empty.string();
  inputs.out = (dir / "out.lfm").string();
  Result<ConvertRun> run = runConversion(inputs, ConvertOptions{});
  ASSERT_FALSE(run.isOk());
  EXPECT_EQ(run.status().code(), StatusCode::InvalidData) << run.status().toString();
  EXPECT_FALSE(fs::exists(inputs.out));
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The tiny capture's inputs, with an existing good output that every failed run must leave alone.
struct CaptureRun {
  fs::path dir;
  ConvertInputs inputs;
  std::string good = "a good .lfm from an earlier run";
  explicit CaptureRun(uint32_t views = 12, uint32_t size = 32, bool blob = false)
      : dir(writeTinyCapture(views, size, blob)) {
    inputs.mesh = (dir / "mesh.glb").string();
    inputs.cameras = (dir / "transforms_train.json").string();
    inputs.out = (dir / "out.lfm").string();
    std::ofstream(inputs.out) << good;
  }
  bool outUntouched() const { return contents(inputs.out) == good; }
  size_t filesInFolder() const { return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())); }
};

TEST(RunConversion, AnOutputThatIsAnInputIsRefusedBeforeAnyWork) {
  CaptureRun c;
  const std::string mesh_bytes = contents(c.inputs.mesh), image_bytes = contents(c.dir / "train" / "r_0.png");
  for (const std::string& out :
       {c.inputs.mesh, c.inputs.cameras, (c.dir / "train" / ".." / "train" / "r_0.png").string()}) {
    ConvertInputs inputs = c.inputs;
    inputs.out = out;
    Result<ConvertRun> run = runConversion(inputs, ConvertOptions{});
    ASSERT_FALSE(run.isOk()) << out;
    EXPECT_EQ(run.status().code(), StatusCode::InvalidArgument) << run.status().toString();
  }
  EXPECT_EQ(contents(c.inputs.mesh), mesh_bytes);
  EXPECT_EQ(contents(c.dir / "train" / "r_0.png"), image_bytes);
  ConvertInputs same = c.inputs;
  same.report = c.inputs.out;
  EXPECT_EQ(runConversion(same, ConvertOptions{}).status().code(), StatusCode::InvalidArgument);
  EXPECT_TRUE(c.outUntouched());
}

// Regression: with --report unusable, the .lfm used to be replaced first and the run failed after.
TEST(RunConversion, AnUnusableReportPathFailsBeforeTheLfmIsTouched) {
  CaptureRun c;
  fs::create_directory(c.dir / "folder");
  for (const fs::path& report : {c.dir / "folder", c.dir / "missing" / "r.json"}) {
    ConvertInputs inputs = c.inputs;
    inputs.report = report.string();
    Result<ConvertRun> run = runConversion(inputs, ConvertOptions{});
    ASSERT_FALSE(run.isOk());
    EXPECT_EQ(run.status().code(), StatusCode::IoError) << run.status().toString();
    EXPECT_TRUE(c.outUntouched());
  }
}

// Regression: cameras that see none of the mesh gave an all-black file, exit 0, over the good one.
TEST(RunConversion, CamerasThatSeeTooLittleOfTheMeshAreInvalidDataAndWriteNothing) {
  CaptureRun c;
  std::ifstream in(c.inputs.cameras);
  nlohmann::json cameras = nlohmann::json::parse(in);
  for (nlohmann::json& frame : cameras["frames"]) {
    // Turned round (x and z axes negated, still a rotation): every camera looks away from the mesh.
    for (int row = 0; row < 3; ++row) {
      for (int column : {0, 2})
        frame["transform_matrix"][row][column] = -double(frame["transform_matrix"][row][column]);
    }
  }
  const fs::path moved = c.dir / "moved.json";
  std::ofstream(moved) << cameras.dump();
  ConvertInputs inputs = c.inputs;
  inputs.cameras = moved.string();
  inputs.report = (c.dir / "report.json").string();
  Result<ConvertRun> run = runConversion(inputs, ConvertOptions{});
  ASSERT_FALSE(run.isOk());
  EXPECT_EQ(run.status().code(), StatusCode::InvalidData);
  EXPECT_NE(run.status().message().find("0 of"), std::string::npos) << run.status().message();
  EXPECT_NE(run.status().message().find("camera centres"), std::string::npos) << run.status().message();
  EXPECT_TRUE(c.outUntouched());
  EXPECT_FALSE(fs::exists(inputs.report));

  ConvertOptions anyway;  // the threshold is the user's to lower
  anyway.min_seen_fraction = 0;
  const Result<ConvertRun> forced = runConversion(inputs, anyway);
  EXPECT_TRUE(forced.isOk()) << forced.status().toString();
}

// The issue's case: cameras moved sideways, so that mesh and cameras are no longer in one frame and
// fewer than half the vertices are still seen. It converts, but says so on the warning channel and
// in the report; the same capture in place (two thirds of the blob seen: the cameras ring its upper
// half) says nothing.
TEST(RunConversion, CamerasMovedOffTheMeshWarnAndSetTheReportFlag) {
  CaptureRun c(24, 64, /*blob=*/true);
  struct Outcome {
    CaptureSanity sanity;
    std::vector<std::string> warnings;
    nlohmann::json report;
  };
  auto convertMoved = [&c](double shift) {
    std::ifstream in(c.inputs.cameras);
    nlohmann::json cameras = nlohmann::json::parse(in);
    for (nlohmann::json& frame : cameras["frames"]) {
      frame["transform_matrix"][0][3] = double(frame["transform_matrix"][0][3]) + shift;
    }
    ConvertInputs inputs = c.inputs;
    inputs.cameras = (c.dir / "moved.json").string();
    std::ofstream(inputs.cameras) << cameras.dump();
    inputs.report = (c.dir / "report.json").string();
    Outcome outcome;
    ConvertOptions options;
    options.warning = [&outcome](const std::string& text) { outcome.warnings.push_back(text); };
    Result<ConvertRun> run = runConversion(inputs, options);
    EXPECT_TRUE(run.isOk()) << run.status().toString();
    if (!run.isOk()) return outcome;
    outcome.sanity = run.value().report.sanity;
    std::ifstream report_file(inputs.report);
    outcome.report = nlohmann::json::parse(report_file);
    return outcome;
  };
  const Outcome in_place = convertMoved(0);
  EXPECT_GE(in_place.sanity.seen_fraction, kWarnSeenFraction);
  EXPECT_FALSE(in_place.sanity.few_vertices_seen);
  EXPECT_TRUE(in_place.warnings.empty()) << in_place.warnings.front();
  EXPECT_EQ(in_place.report["sanity"]["few_vertices_seen"], false);

  const Outcome moved = convertMoved(1.5);  // the blob is 2.4 units across
  EXPECT_TRUE(moved.sanity.few_vertices_seen);
  EXPECT_LT(moved.sanity.seen_fraction, kWarnSeenFraction);
  EXPECT_GE(moved.sanity.seen_fraction, kDefaultMinSeenFraction);
  ASSERT_EQ(moved.warnings.size(), 1u);
  EXPECT_NE(moved.warnings[0].find("are seen by any view"), std::string::npos) << moved.warnings[0];
  EXPECT_NE(moved.warnings[0].find("one world frame"), std::string::npos) << moved.warnings[0];
  EXPECT_EQ(moved.report["sanity"]["few_vertices_seen"], true);
  EXPECT_EQ(moved.report["sanity"]["warnings"].size(), 1u);
}

TEST(RunConversion, ARunAboveTheMemoryLimitIsRefusedWithItsEstimate) {
  CaptureRun c;
  ConvertOptions options;
  options.view_resolution = 1024;
  options.compression.max_atlas_size = 2048;
  options.max_memory_bytes = uint64_t(1) << 30;
  Result<ConvertRun> run = runConversion(c.inputs, options);
  ASSERT_FALSE(run.isOk());
  EXPECT_EQ(run.status().code(), StatusCode::InvalidArgument);
  EXPECT_NE(run.status().message().find("GiB"), std::string::npos) << run.status().message();
  EXPECT_NE(run.status().message().find("--max-memory"), std::string::npos) << run.status().message();
  EXPECT_TRUE(c.outUntouched());

  options.max_memory_bytes = uint64_t(1) << 20;  // not even the process and its images fit
  options.view_resolution = 8;
  run = runConversion(c.inputs, options);
  ASSERT_FALSE(run.isOk());
  EXPECT_NE(run.status().message().find("before loading the images"), std::string::npos) << run.status().message();
}

TEST(RunConversion, TilesLargerThanAnAtlasAreRefusedBeforeAnythingIsRead) {
  ConvertInputs inputs;  // nothing exists: the options alone are refused
  inputs.mesh = "/nonexistent/mesh.glb";
  inputs.cameras = "/nonexistent/transforms.json";
  inputs.out = (testing_files::freshTempFolder() / "out.lfm").string();
  ConvertOptions options;
  options.view_resolution = 4096;
  Result<ConvertRun> run = runConversion(inputs, options);
  EXPECT_EQ(run.status().code(), StatusCode::InvalidArgument) << run.status().toString();
  EXPECT_NE(run.status().message().find("--max-atlas-size"), std::string::npos) << run.status().message();
  options.view_resolution = 32;
  options.surface_resolution = 4094;
  EXPECT_EQ(runConversion(inputs, options).status().code(), StatusCode::InvalidArgument);
}

TEST(RunConversion, ASuccessfulRunLeavesNoTempFilesAndRemovesThoseOfKilledRuns) {
  CaptureRun c;
  const fs::path orphan = c.dir / ("out.lfm.tmp.999999999.Ab12Cd");  // beyond pid_max: never alive
  std::ofstream(orphan) << "torn";
  std::vector<std::string> warnings;
  ConvertOptions options;
  options.max_terms = 1;
  options.warning = [&](const std::string& text) { warnings.push_back(text); };
  c.inputs.report = (c.dir / "report.json").string();
  const size_t before = c.filesInFolder();
  ASSERT_TRUE(runConversion(c.inputs, options).isOk());
  EXPECT_FALSE(fs::exists(orphan));
  EXPECT_EQ(c.filesInFolder(), before) << "out.lfm replaced, report.json added, the orphan removed";
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find(orphan.filename().string()), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace lfm
