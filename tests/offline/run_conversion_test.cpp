// runConversion: lfmconvert's whole job from files on disk to the .lfm and the report.

#include "offline/convert/run_conversion.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "capture_test_files.h"
#include "lfmformat/reader.h"
#include "offline/synth/synth_dataset.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

// A tiny torus capture (16 × 8 facets, 12 views at 32², 1 sample per pixel) in a fresh folder.
fs::path writeTinyCapture() {
  const fs::path dir = testing_files::freshTempFolder();
  SceneDetail detail;
  detail.segments = 16;
  detail.rings = 8;
  SynthDatasetOptions options;
  options.train_views = 12;
  options.test_views = 0;
  options.width = options.height = 32;
  options.samples_per_pixel = 1;
  options.quiet = true;
  Result<SynthDatasetReport> written = writeSynthDatasetForScene(dir.string(), makeTorusScene(detail), options);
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

}  // namespace
}  // namespace lfm
