// `lfmview --benchmark` as a process on the small test capture, validation layer on (any
// message fails the command): the JSON's schema and values, and PSNR equal to the one computed
// here from `lfmview --screenshot` images of the same views.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/app_test_capture.h"
#include "app/app_test_colmap.h"
#include "app/benchmark.h"
#include "app/capture_cameras.h"
#include "app/png_io.h"
#include "lfmformat/reader.h"
#include "lfmformat/sample_file.h"
#include "lfmformat/writer.h"
#include "offline/capture/image_error.h"

// Declared only: png_io.cpp holds stb_image_write's implementation.
#include <stb/stb_image_write.h>

namespace lfm::app {
namespace {

namespace fs = std::filesystem;
using app_testing::runCommand;
using app_testing::smallTestCapture;

fs::path scratch() {
  const fs::path folder = fs::path(::testing::TempDir()) / ("lfmview_bench_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder;
}

struct BenchmarkRun {
  int exit_code = -1;
  std::string output;
  nlohmann::json json;
  std::string csv;
  bool plot_written = false;
};

// One small benchmark per test process, shared by the tests below (about 5 s on lavapipe).
const BenchmarkRun& smallBenchmark() {
  static BenchmarkRun run;
  static bool done = false;
  if (done) return run;
  done = true;
  const auto& capture = smallTestCapture();
  const fs::path out = scratch();
  const std::string command = std::string(LFMVIEW_PATH) + " --benchmark " + capture.lfm + " --reference " +
                              capture.transforms_test + " --width 128 --height 96 --frames 3 --warmup 1 --validation" +
                              " --json " + (out / "b.json").string() + " --csv " + (out / "b.csv").string() +
                              " --plot " + (out / "b.png").string();
  run.exit_code = runCommand(command, &run.output);
  std::ifstream json_file(out / "b.json");
  std::stringstream text;
  text << json_file.rdbuf();
  run.json = nlohmann::json::parse(text.str(), nullptr, false);
  std::ifstream csv_file(out / "b.csv");
  std::stringstream csv;
  csv << csv_file.rdbuf();
  run.csv = csv.str();
  Result<Rgba8Image> plot = readImageRgba8((out / "b.png").string());
  run.plot_written = plot.isOk() && plot.value().width > 0;
  return run;
}

bool mentions(const nlohmann::json& notes, const std::string& text) {
  for (const auto& note : notes) {
    if (note.get<std::string>().find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(Benchmark, JsonSchemaAndSaneValues) {
  const BenchmarkRun& run = smallBenchmark();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_TRUE(run.json.is_object()) << "no JSON written\n" << run.output;
  const nlohmann::json& j = run.json;
  EXPECT_FALSE(j["device"]["name"].get<std::string>().empty());
  EXPECT_TRUE(j["device"]["driver"].is_string());
  EXPECT_TRUE(j["device"]["type"].is_string());
  EXPECT_EQ(j["resolution"]["width"], 128);
  EXPECT_EQ(j["resolution"]["height"], 96);
  EXPECT_EQ(j["file_bytes"].get<uint64_t>(), fs::file_size(smallTestCapture().lfm));
  EXPECT_GT(j["baseline_ms"].get<double>(), 0);
  EXPECT_TRUE(run.plot_written);

  Result<LfmFile> file = readLfmFile(smallTestCapture().lfm);
  ASSERT_TRUE(file.isOk());
  const uint32_t k = uint32_t(file.value().terms.size());
  ASSERT_GT(k, 0u) << "the test capture should have terms";
  // Every mode/format either has a row per term count 0 … K or a note saying why it was skipped.
  size_t expected_rows = 0;
  for (const std::string format : {"bc1", "rgba8"}) {
    for (const std::string mode : {"multipass", "fused"}) {
      size_t rows = 0;
      for (const auto& row : j["rows"]) rows += row["format"] == format && row["mode"] == mode;
      if (rows == 0) {
        EXPECT_TRUE(mentions(j["notes"], format + " " + mode + " skipped") || mentions(j["notes"], format + " skipped"))
            << format << " " << mode << " has neither rows nor a note";
        EXPECT_NE(format + mode, "rgba8multipass") << "the decoded multi-pass path works on every device";
        continue;
      }
      EXPECT_EQ(rows, k + 1) << format << " " << mode;
      for (uint32_t t = 0; t <= k; ++t) {
        bool found = false;
        for (const auto& row : j["rows"])
          found = found || (row["format"] == format && row["mode"] == mode && row["terms"] == t);
        EXPECT_TRUE(found) << format << " " << mode << " " << t << " terms";
      }
      expected_rows += rows;
    }
  }
  EXPECT_EQ(j["rows"].size(), expected_rows);
  for (const auto& row : j["rows"]) {
    SCOPED_TRACE(row.dump());
    EXPECT_GT(row["fps"].get<double>(), 0);
    EXPECT_LE(row["frame_ms_p10"].get<double>(), row["frame_ms_median"].get<double>());
    EXPECT_LE(row["frame_ms_median"].get<double>(), row["frame_ms_p90"].get<double>());
    EXPECT_NEAR(row["fps"].get<double>() * row["frame_ms_median"].get<double>(), 1000, 1e-6);
    EXPECT_GT(row["covered_pixels"].get<double>(), 0);
    EXPECT_LE(row["covered_pixels"].get<double>(), 128 * 96);
    EXPECT_GT(row["gpu_bytes"].get<uint64_t>(), 0u);
    ASSERT_TRUE(row["psnr_db"].is_number()) << "PSNR must be finite on a lossy conversion";
    EXPECT_GT(row["psnr_db"].get<double>(), 10);  // far below means a wrong camera, not a lossy map
    EXPECT_GE(row["ape"].get<double>(), 0);
    EXPECT_LE(row["ape"].get<double>(), 255);
    if (row["terms"] == 0) {
      EXPECT_TRUE(row["per_fetch_ratio"].is_null());
    }
  }
  // The CSV holds the same rows.
  EXPECT_EQ(size_t(std::count(run.csv.begin(), run.csv.end(), '\n')), j["rows"].size() + 1);
}

// PSNR the benchmark reports for (mode, format, terms) must equal the PSNR of screenshots of the
// same views with the same settings: the same pixels, so only the printed digits (%.17g in JSON)
// may differ — 1e-6 dB.
TEST(Benchmark, PsnrEqualsPsnrOfScreenshots) {
  const BenchmarkRun& run = smallBenchmark();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& capture = smallTestCapture();
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras(capture.transforms_test);
  ASSERT_TRUE(views.isOk()) << views.status().toString();
  // Every format the benchmark measured, with screenshots uploaded the same way (--format).
  std::vector<std::string> formats;
  for (const auto& row : run.json["rows"])
    if (std::find(formats.begin(), formats.end(), row["format"]) == formats.end()) formats.push_back(row["format"]);
  ASSERT_FALSE(formats.empty());
  const fs::path out = scratch();
  for (const std::string& format : formats) {
    for (uint32_t terms : {0u, 1u}) {
      ImageErrorSums pooled;
      for (size_t i = 0; i < views.value().size(); ++i) {
        const std::string png = (out / ("shot_" + std::to_string(terms) + "_" + std::to_string(i) + ".png")).string();
        std::string log;
        const std::string command =
            std::string(LFMVIEW_PATH) + " --screenshot " + png + " " + capture.lfm + " --camera " +
            capture.transforms_test + " --frame " + std::to_string(i) + " --terms " + std::to_string(terms) +
            (format == "bc1" || format == "rgba8" ? " --format " + format : std::string()) + " --quiet --validation";
        ASSERT_EQ(runCommand(command, &log), 0) << command << "\n" << log;
        Result<Rgba8Image> shot = readImageRgba8(png);
        Result<Rgba8Image> reference = readImageRgba8(views.value()[i].image_path);
        ASSERT_TRUE(shot.isOk() && reference.isOk());
        Result<ImageErrorSums> sums = foregroundError(shot.value(), reference.value());
        ASSERT_TRUE(sums.isOk()) << sums.status().toString();
        pooled += sums.value();
      }
      const double expected = psnrDb(pooled);
      bool compared = false;
      for (const auto& row : run.json["rows"]) {
        if (row["format"] != format || row["mode"] != "multipass" || row["terms"] != terms) continue;
        EXPECT_NEAR(row["psnr_db"].get<double>(), expected, 1e-6) << terms << " terms";
        EXPECT_NEAR(row["ape"].get<double>(), averagePixelError(pooled), 1e-9) << terms << " terms";
        compared = true;
      }
      EXPECT_TRUE(compared) << "no " << format << " multipass row with " << terms << " terms";
    }
  }
}

nlohmann::json readJson(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return nlohmann::json::parse(text.str(), nullptr, false);
}

std::vector<std::string> readLines(const fs::path& path) {
  std::ifstream file(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  return lines;
}

// The one-format, one-mode benchmark of the small capture against `transforms` (a few seconds).
std::string quickBenchmark(const std::string& transforms, const fs::path& out) {
  return std::string(LFMVIEW_PATH) + " --benchmark " + smallTestCapture().lfm + " --reference " + transforms +
         " --width 64 --height 48 --frames 1 --warmup 0 --modes multipass --formats rgba8 --validation --json " +
         (out / "b.json").string() + " --csv " + (out / "b.csv").string() + " --plot " + (out / "b.png").string();
}

// A GPU timeout after two rows (simulated by the test hook, as a real one ends the run) still
// writes those rows to every output, marked incomplete, and exits with the timeout's code (14).
TEST(Benchmark, FailureAfterTheFirstRowsWritesThemMarkedIncomplete) {
  EXPECT_EQ(smallBenchmark().json["complete"], true);
  EXPECT_TRUE(smallBenchmark().json["error"].is_null());
  const fs::path out = scratch() / "partial";
  fs::create_directories(out);
  std::string log;
  const std::string command =
      std::string(kFailAfterRowsVariable) + "=2 " + quickBenchmark(smallTestCapture().transforms_test, out);
  ASSERT_EQ(runCommand(command, &log), 14) << command << "\n" << log;
  EXPECT_NE(log.find("INCOMPLETE"), std::string::npos) << log;
  const nlohmann::json json = readJson(out / "b.json");
  ASSERT_TRUE(json.is_object()) << log;
  EXPECT_EQ(json["complete"], false);
  EXPECT_NE(json["error"].get<std::string>().find("Timeout"), std::string::npos) << json["error"];
  ASSERT_EQ(json["rows"].size(), 2u);
  for (uint32_t terms = 0; terms < 2; ++terms) {
    const auto& row = json["rows"][terms];
    EXPECT_EQ(row["terms"], terms);
    EXPECT_GT(row["fps"].get<double>(), 0);
    EXPECT_GT(row["frame_ms_median"].get<double>(), 0);
    EXPECT_TRUE(row["psnr_db"].is_number());
  }
  const std::vector<std::string> csv = readLines(out / "b.csv");
  ASSERT_EQ(csv.size(), 4u);  // header, two rows, the comment
  EXPECT_EQ(csv.back().rfind("# incomplete: Timeout", 0), 0u) << csv.back();
  Result<Rgba8Image> plot = readImageRgba8((out / "b.png").string());
  EXPECT_TRUE(plot.isOk());

  // A failure before any row leaves nothing to write: the outputs are not created.
  const fs::path none = scratch() / "none";
  fs::create_directories(none);
  log.clear();
  ASSERT_EQ(
      runCommand(std::string(kFailAfterRowsVariable) + "=0 " + quickBenchmark(smallTestCapture().transforms_test, none),
                 &log),
      14)
      << log;
  EXPECT_FALSE(fs::exists(none / "b.json"));
  EXPECT_FALSE(fs::exists(none / "b.csv"));
}

// Writes the RGB of `image` as a 3-channel PNG (no alpha channel), as a camera's photograph is.
void writeRgbPng(const fs::path& path, const Rgba8Image& image) {
  std::vector<uint8_t> rgb;
  for (size_t p = 0; p < image.pixels.size(); p += 4) rgb.insert(rgb.end(), &image.pixels[p], &image.pixels[p + 3]);
  ASSERT_NE(stbi_write_png(path.c_str(), int(image.width), int(image.height), 3, rgb.data(), int(image.width) * 3), 0)
      << path;
}

// The small capture's test views as RGB photographs, optionally with their alpha as mask_path
// images: a capture folder of its own, with its transforms_test.json.
fs::path rgbCapture(const std::string& name, bool with_masks) {
  const fs::path folder = scratch() / name;
  fs::create_directories(folder / "test");
  nlohmann::json transforms = readJson(smallTestCapture().transforms_test);
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras(smallTestCapture().transforms_test);
  EXPECT_TRUE(views.isOk());
  for (size_t i = 0; views.isOk() && i < views.value().size(); ++i) {
    Result<Rgba8Image> image = readImageRgba8(views.value()[i].image_path);
    EXPECT_TRUE(image.isOk());
    if (!image.isOk()) break;
    const std::string stem = "test/view_" + std::to_string(i);
    writeRgbPng(folder / (stem + ".png"), image.value());
    transforms["frames"][i]["file_path"] = stem + ".png";
    if (with_masks) {
      Rgba8Image mask = image.value();
      for (size_t p = 0; p < mask.pixels.size(); p += 4)
        mask.pixels[p] = mask.pixels[p + 1] = mask.pixels[p + 2] = mask.pixels[p + 3];
      writeRgbPng(folder / (stem + "_mask.png"), mask);
      transforms["frames"][i]["mask_path"] = stem + "_mask.png";
    }
  }
  std::ofstream(folder / "transforms_test.json") << transforms.dump(2);
  return folder;
}

// References without alpha: the benchmark says so (a note, psnr_pixels "all") and its PSNR is
// over every pixel; with mask_path images made from the same alpha it is the RGBA references'
// foreground PSNR again.
TEST(Benchmark, ReferencesWithoutAlphaAreLabelledAndMasksHonoured) {
  std::string log;
  const fs::path rgba_out = scratch() / "rgba_run";
  fs::create_directories(rgba_out);
  ASSERT_EQ(runCommand(quickBenchmark(smallTestCapture().transforms_test, rgba_out), &log), 0) << log;
  const nlohmann::json rgba = readJson(rgba_out / "b.json");
  ASSERT_TRUE(rgba.is_object());
  EXPECT_EQ(rgba["psnr_pixels"], "foreground");
  EXPECT_EQ(rgba["reference"]["views_without_alpha"], 0);
  EXPECT_LT(rgba["reference"]["foreground_pixels"].get<uint64_t>(), rgba["reference"]["pixels"].get<uint64_t>());

  const fs::path rgb = rgbCapture("rgb_capture", false);
  log.clear();
  ASSERT_EQ(runCommand(quickBenchmark((rgb / "transforms_test.json").string(), rgb), &log), 0) << log;
  const nlohmann::json all = readJson(rgb / "b.json");
  ASSERT_TRUE(all.is_object());
  EXPECT_EQ(all["psnr_pixels"], "all");
  EXPECT_EQ(all["reference"]["views_without_alpha"], 3);
  EXPECT_EQ(all["reference"]["foreground_pixels"], all["reference"]["pixels"]);
  EXPECT_TRUE(mentions(all["notes"], "no alpha channel")) << all["notes"];
  EXPECT_NE(log.find("background included"), std::string::npos) << log;
  // Over all pixels, from a screenshot of view 0 and the RGB references: the same pixels, so only
  // the printed digits may differ (1e-6 dB), as in PsnrEqualsPsnrOfScreenshots.
  ImageErrorSums pooled;
  for (size_t i = 0; i < 3; ++i) {
    const std::string png = (rgb / ("shot_" + std::to_string(i) + ".png")).string();
    const std::string shot = std::string(LFMVIEW_PATH) + " --screenshot " + png + " " + smallTestCapture().lfm +
                             " --camera " + (rgb / "transforms_test.json").string() + " --frame " + std::to_string(i) +
                             " --terms 0 --format rgba8 --quiet";
    ASSERT_EQ(runCommand(shot, &log), 0) << log;
    Result<Rgba8Image> render = readImageRgba8(png);
    Result<Rgba8Image> reference = readImageRgba8((rgb / ("test/view_" + std::to_string(i) + ".png")).string());
    ASSERT_TRUE(render.isOk() && reference.isOk());
    Result<ImageErrorSums> sums = foregroundError(render.value(), reference.value());
    ASSERT_TRUE(sums.isOk());
    pooled += sums.value();
  }
  EXPECT_EQ(pooled.foreground_pixels, all["reference"]["pixels"].get<uint64_t>());
  EXPECT_NEAR(all["rows"][0]["psnr_db"].get<double>(), psnrDb(pooled), 1e-6);

  const fs::path masked = rgbCapture("masked_capture", true);
  log.clear();
  ASSERT_EQ(runCommand(quickBenchmark((masked / "transforms_test.json").string(), masked), &log), 0) << log;
  const nlohmann::json foreground = readJson(masked / "b.json");
  ASSERT_TRUE(foreground.is_object());
  EXPECT_EQ(foreground["psnr_pixels"], "foreground");
  EXPECT_EQ(foreground["reference"]["views_without_alpha"], 0);
  EXPECT_EQ(foreground["reference"]["foreground_pixels"], rgba["reference"]["foreground_pixels"]);
  ASSERT_EQ(foreground["rows"].size(), rgba["rows"].size());
  for (size_t r = 0; r < rgba["rows"].size(); ++r)  // the same pixels compared: only the digits may differ
    EXPECT_NEAR(foreground["rows"][r]["psnr_db"].get<double>(), rgba["rows"][r]["psnr_db"].get<double>(), 1e-6);
}

// The same RGB references as a COLMAP model, with their masks given by folder (--masks, COLMAP's
// NAME.png rule): the RGBA references' foreground PSNR again, to the printed digits.
TEST(Benchmark, ColmapReferenceWithAMaskFolderMeasuresTheForeground) {
  const fs::path rgb = rgbCapture("colmap_masked_capture", true);
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms((rgb / "transforms_test.json").string());
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  std::vector<std::string> names;
  for (CaptureFrame& frame : frames.value()) {
    const std::string name = fs::relative(frame.image_path, rgb).string();
    names.push_back(name);
    fs::create_directories((rgb / "masks" / name).parent_path());
    fs::copy_file(frame.mask_path, rgb / "masks" / (name + ".png"));
    frame.mask_path.clear();
  }
  const fs::path model = rgb / "sparse" / "0";
  testing_colmap::writeColmapText(model, testing_colmap::colmapRecordsOf(frames.value(), names));

  std::string log;
  const fs::path rgba_out = scratch() / "colmap_rgba_run";
  fs::create_directories(rgba_out);
  ASSERT_EQ(runCommand(quickBenchmark(smallTestCapture().transforms_test, rgba_out), &log), 0) << log;
  const nlohmann::json rgba = readJson(rgba_out / "b.json");

  const std::string masked = quickBenchmark(model.string(), rgb) + " --images " + rgb.string() + " --masks " +
                             (rgb / "masks").string();
  log.clear();
  ASSERT_EQ(runCommand(masked, &log), 0) << masked << "\n" << log;
  const nlohmann::json foreground = readJson(rgb / "b.json");
  ASSERT_TRUE(foreground.is_object() && rgba.is_object());
  EXPECT_EQ(foreground["psnr_pixels"], "foreground");
  EXPECT_EQ(foreground["reference"]["foreground_pixels"], rgba["reference"]["foreground_pixels"]);
  ASSERT_EQ(foreground["rows"].size(), rgba["rows"].size());
  for (size_t r = 0; r < rgba["rows"].size(); ++r)
    EXPECT_NEAR(foreground["rows"][r]["psnr_db"].get<double>(), rgba["rows"][r]["psnr_db"].get<double>(), 1e-6);

  log.clear();  // a mask folder that lacks an image's mask is an error naming it, before any frame
  fs::remove(rgb / "masks" / (names[1] + ".png"));
  EXPECT_EQ(runCommand(masked, &log), 4) << log;
  EXPECT_NE(log.find("no mask"), std::string::npos) << log;
}

TEST(Benchmark, BadInputsGiveTheirExitCodes) {
  const fs::path out = scratch();
  std::string log;
  EXPECT_EQ(runCommand(std::string(LFMVIEW_PATH) + " --benchmark " + (out / "absent.lfm").string(), &log), 4) << log;
  EXPECT_NE(log.find("absent.lfm"), std::string::npos) << log;
  const std::string garbage = (out / "garbage.lfm").string();
  std::ofstream(garbage) << "not an lfm file at all, just some text that is long enough to have a header";
  log.clear();
  EXPECT_EQ(runCommand(std::string(LFMVIEW_PATH) + " --benchmark " + garbage, &log), 3) << log;
  log.clear();
  EXPECT_EQ(runCommand(std::string(LFMVIEW_PATH) + " --benchmark x.lfm --frames 0", &log), 2) << log;
  EXPECT_NE(log.find("--frames"), std::string::npos) << log;
  log.clear();
  EXPECT_EQ(runCommand(std::string(LFMVIEW_PATH) + " --benchmark " + smallTestCapture().lfm + " --reference " +
                           (out / "absent.json").string(),
                       &log),
            4)
      << log;
  EXPECT_NE(log.find("absent.json"), std::string::npos) << log;
}

// The JSON of a benchmark with the small run's settings and `reference` options.
nlohmann::json benchmarkJson(const std::string& reference, int* exit_code, std::string* log) {
  const fs::path json = scratch() / "colmap.json";
  fs::remove(json);
  const std::string command = std::string(LFMVIEW_PATH) + " --benchmark " + smallTestCapture().lfm +
                              " --width 128 --height 96 --frames 3 --warmup 1 --validation --json " + json.string() +
                              " --reference " + reference;
  *exit_code = runCommand(command, log);
  std::ifstream in(json);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str(), nullptr, false);
}

// A COLMAP reference (the test views as a binary model, images given with --images) gives the
// transforms.json reference's error in every row: same cameras (below a float's precision),
// same images. A distorted reference is refused unless accepted, and then noted.
TEST(Benchmark, ColmapReferenceAndDistortion) {
  const BenchmarkRun& base = smallBenchmark();
  ASSERT_EQ(base.exit_code, 0) << base.output;
  const std::string images = " --images " + smallTestCapture().folder;
  const std::string model = app_testing::writeTestViewsAsColmap("reference", true);
  int exit_code = -1;
  std::string log;
  const nlohmann::json j = benchmarkJson(model + images, &exit_code, &log);
  ASSERT_EQ(exit_code, 0) << log;
  ASSERT_EQ(j["rows"].size(), base.json["rows"].size());
  for (size_t i = 0; i < j["rows"].size(); ++i)
    EXPECT_EQ(j["rows"][i]["psnr_db"], base.json["rows"][i]["psnr_db"]) << i;
  EXPECT_EQ(j["reference"]["views"], 3);

  // Without --images the model's project (sparse/<name>/) has no images/ folder: both places named.
  log.clear();
  benchmarkJson(model, &exit_code, &log);
  EXPECT_EQ(exit_code, 4) << log;
  EXPECT_NE(log.find("no folder of the COLMAP model's images"), std::string::npos) << log;

  const std::string distorted = app_testing::writeTestViewsAsColmap("distorted", true, 0.05);
  log.clear();
  benchmarkJson(distorted + images, &exit_code, &log);
  EXPECT_EQ(exit_code, 3) << log;
  EXPECT_NE(log.find("lens distortion (k1 = 0.05; 3 of 3 reference views have some)"), std::string::npos) << log;
  EXPECT_NE(log.find("give --accept-distortion"), std::string::npos) << log;
  log.clear();
  const nlohmann::json accepted = benchmarkJson(distorted + images + " --accept-distortion", &exit_code, &log);
  ASSERT_EQ(exit_code, 0) << log;
  EXPECT_TRUE(mentions(accepted["notes"], "--accept-distortion: 3 of 3 reference views have lens distortion"))
      << accepted["notes"];
  // Drawn as the pinhole part: the same error as the undistorted model.
  for (size_t i = 0; i < accepted["rows"].size(); ++i)
    EXPECT_EQ(accepted["rows"][i]["psnr_db"], base.json["rows"][i]["psnr_db"]) << i;
  log.clear();
  EXPECT_EQ(runCommand(std::string(LFMVIEW_PATH) + " --benchmark x.lfm --accept-distortion", &log), 2) << log;
  EXPECT_NE(log.find("--accept-distortion goes with --reference"), std::string::npos) << log;
}

// --culling on,off on the half-out orbit: a row pair per term count, fewer segments drawn with
// culling than without, per-pass GPU times named diffuse, term1 … termK, resolve where the device
// has timestamps. Validation on. The capture is converted with small atlases here, which makes
// many small segments (the default file has one), so that half the object outside the frame
// leaves whole segments outside it.
TEST(Benchmark, CullingRowPairsOnTheHalfOutOrbit) {
  const auto& capture = smallTestCapture();
  const fs::path out = scratch() / "culling";
  fs::create_directories(out);
  const std::string lfm = (out / "small_atlases.lfm").string();
  std::string log;
  ASSERT_EQ(runCommand(std::string(LFMCONVERT_PATH) + " --quiet --quality off --max-atlas-size 256 --mesh " +
                           capture.folder + "/mesh.glb --cameras " + capture.folder + "/transforms_train.json --out " +
                           lfm,
                       &log),
            0)
      << log;
  const std::string command = std::string(LFMVIEW_PATH) + " --benchmark " + lfm +
                              " --width 128 --height 96 --frames 2 --warmup 1 --modes multipass --formats rgba8"
                              " --culling on,off --orbit half-out --validation --json " +
                              (out / "c.json").string();
  ASSERT_EQ(runCommand(command, &log), 0) << log;
  std::ifstream json_file(out / "c.json");
  const nlohmann::json j = nlohmann::json::parse(json_file, nullptr, false);
  ASSERT_TRUE(j.is_object()) << log;
  EXPECT_EQ(j["camera_path"]["orbit"], "half-out");
  Result<LfmFile> file = readLfmFile(lfm);
  ASSERT_TRUE(file.isOk());
  const uint32_t k = uint32_t(file.value().terms.size());
  const size_t segments = file.value().segments.size();
  ASSERT_GT(segments, 1u) << "the test capture should have several segments";
  ASSERT_EQ(j["rows"].size(), 2 * (k + 1));
  for (uint32_t t = 0; t <= k; ++t) {
    const nlohmann::json& on = j["rows"][t];
    const nlohmann::json& off = j["rows"][k + 1 + t];
    ASSERT_EQ(on["culling"], true);
    ASSERT_EQ(off["culling"], false);
    EXPECT_EQ(on["terms"], t);
    EXPECT_EQ(off["terms"], t);
    EXPECT_DOUBLE_EQ(off["segments_drawn"].get<double>(), double(segments));
    EXPECT_EQ(off["chunks_culled"].get<double>(), 0.0);
    EXPECT_GE(off["draws"].get<double>(), double(segments) + 1) << "a draw per segment at least, and the resolve";
    EXPECT_GT(on["cpu_ms_median"].get<double>(), 0.0);
    EXPECT_LT(on["segments_drawn"].get<double>(), double(segments));
    EXPECT_GT(on["segments_drawn"].get<double>(), 0.0);
    if (on["gpu_ms_median"].is_null()) continue;  // no timestamps: no per-pass times either
    ASSERT_EQ(on["gpu_ms_per_pass"].size(), t + 2);
    EXPECT_EQ(on["gpu_ms_per_pass"][0]["pass"], "diffuse");
    EXPECT_EQ(on["gpu_ms_per_pass"][t + 1]["pass"], "resolve");
    for (const auto& pass : on["gpu_ms_per_pass"]) EXPECT_GE(pass["ms"].get<double>(), 0.0) << pass.dump();
  }
}

// --term-lod off,on on the far orbit: a row pair per term count, the LOD rows with the error
// against the full render. The per-pixel limit is lifted (--term-lod-max-steps 255) so that the
// small, distant object (a 128 × 96 frame) drops every term with K terms asked, whatever the
// capture's terms hold: then it draws fewer than the LOD-off row, and psnr_vs_full_db is
// measured (finite, or null with psnr_vs_full_infinite where no pixel moved). Validation on.
TEST(Benchmark, TermLodRowPairsOnTheFarOrbit) {
  const auto& capture = smallTestCapture();
  const fs::path out = scratch() / "term_lod";
  fs::create_directories(out);
  std::string log;
  const std::string command = std::string(LFMVIEW_PATH) + " --benchmark " + capture.lfm +
                              " --width 128 --height 96 --frames 2 --warmup 1 --modes multipass --formats rgba8"
                              " --term-lod off,on --term-lod-max-steps 255 --orbit far --validation --json " +
                              (out / "t.json").string() + " --csv " + (out / "t.csv").string();
  ASSERT_EQ(runCommand(command, &log), 0) << log;
  std::ifstream json_file(out / "t.json");
  const nlohmann::json j = nlohmann::json::parse(json_file, nullptr, false);
  ASSERT_TRUE(j.is_object()) << log;
  EXPECT_EQ(j["camera_path"]["orbit"], "far");
  Result<LfmFile> file = readLfmFile(capture.lfm);
  ASSERT_TRUE(file.isOk());
  const uint32_t k = uint32_t(file.value().terms.size());
  ASSERT_GT(k, 0u);
  ASSERT_EQ(j["rows"].size(), 2 * (k + 1));
  for (uint32_t t = 0; t <= k; ++t) {
    const nlohmann::json& off = j["rows"][t];
    const nlohmann::json& on = j["rows"][k + 1 + t];
    ASSERT_EQ(off["term_lod"], false);
    ASSERT_EQ(on["term_lod"], true);
    EXPECT_EQ(on["terms"], t);
    EXPECT_TRUE(off["psnr_vs_full_db"].is_null());
    EXPECT_TRUE(on["psnr_vs_full_db"].is_number() || on.contains("psnr_vs_full_infinite")) << on.dump();
    EXPECT_LE(on["mean_terms_drawn"].get<double>(), off["mean_terms_drawn"].get<double>());
    EXPECT_LE(off["mean_terms_drawn"].get<double>(), double(t));
  }
  EXPECT_GT(j["rows"][k]["mean_terms_drawn"].get<double>(), 0.0);
  EXPECT_LT(j["rows"][2 * k + 1]["mean_terms_drawn"].get<double>(), j["rows"][k]["mean_terms_drawn"].get<double>());
  EXPECT_GT(j["rows"][2 * k + 1]["segments_reduced"].get<double>(), 0.0);
  std::ifstream csv_file(out / "t.csv");
  std::string header;
  std::getline(csv_file, header);
  EXPECT_NE(header.find(",term_lod,mean_terms_drawn,segments_reduced,psnr_vs_full_db"), std::string::npos) << header;
}

// --backface on,off: a row pair per term count in one run; the sample's octahedron flagged
// closed culls back faces in every timed frame of the "on" rows (the orbit stays outside it),
// unflagged in none. Validation on.
TEST(Benchmark, BackfaceRowPairs) {
  const fs::path out = scratch() / "backface";
  fs::create_directories(out);
  for (bool flagged : {true, false}) {
    SCOPED_TRACE(flagged ? "flagged" : "unflagged");
    LfmFile sample = makeSampleLfm();
    sample.geometry.closed_oriented = flagged;
    const std::string lfm = (out / (flagged ? "closed.lfm" : "open.lfm")).string();
    ASSERT_TRUE(writeLfmFile(lfm, sample).isOk());
    const std::string json_path = (out / (flagged ? "closed.json" : "open.json")).string();
    std::string log;
    ASSERT_EQ(runCommand(std::string(LFMVIEW_PATH) + " --benchmark " + lfm +
                             " --width 96 --height 64 --frames 2 --warmup 1 --modes multipass --formats rgba8"
                             " --backface on,off --validation --json " +
                             json_path,
                         &log),
              0)
        << log;
    std::ifstream json_file(json_path);
    const nlohmann::json j = nlohmann::json::parse(json_file, nullptr, false);
    ASSERT_TRUE(j.is_object()) << log;
    const uint32_t k = uint32_t(sample.terms.size());
    ASSERT_EQ(j["rows"].size(), 2 * (k + 1));
    for (uint32_t t = 0; t <= k; ++t) {
      const nlohmann::json& on = j["rows"][t];
      const nlohmann::json& off = j["rows"][k + 1 + t];
      EXPECT_EQ(on["terms"], t);
      EXPECT_EQ(off["terms"], t);
      EXPECT_EQ(on["backface"], true);
      EXPECT_EQ(off["backface"], false);
      EXPECT_EQ(on["back_faces_culled"].get<double>(), flagged ? 1.0 : 0.0);
      EXPECT_EQ(off["back_faces_culled"].get<double>(), 0.0);
    }
  }
}

TEST(Benchmark, HelpDescribesEveryCommand) {
  std::string log;
  ASSERT_EQ(runCommand(std::string(LFMVIEW_PATH) + " --help", &log), 0) << log;
  for (const char* option : {"--benchmark", "--screenshot", "--reference", "--frames", "--warmup", "--modes",
                             "--formats", "--json", "--csv", "--plot", "--camera", "--terms", "--device",
                             "--validation", "--list-devices", "--quiet", "--gpu-timeout-ms", "--up", "--culling",
                             "--orbit", "--term-lod", "--term-lod-pixel-steps", "--term-lod-max-steps"}) {
    EXPECT_NE(log.find(option), std::string::npos) << option;
  }
}

}  // namespace
}  // namespace lfm::app
