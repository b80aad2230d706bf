// lfmconvert as scripts use it: options, exit codes, outputs.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "capture_test_files.h"
#include "colmap_test_models.h"
#include "lfmformat/reader.h"
#include "lfmformat/validate.h"
#include "lfmformat/writer.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/convert/quality_auto.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;
};

CliRun run(const std::string& arguments) {
  const fs::path folder = testing_files::freshTempFolder();
  const std::string command = std::string(LFMCONVERT_PATH) + " " + arguments + " > " + (folder / "out").string() +
                              " 2> " + (folder / "err").string();
  CliRun r;
  const int status = std::system(command.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // Read each file whole: streaming an empty rdbuf() would set failbit and drop the rest.
  for (const char* name : {"out", "err"}) {
    std::ifstream in(folder / name);
    r.out += std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return r;
}

TEST(LfmconvertCli, HelpListsEveryOptionWithItsDefault) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--mesh",
                             "--cameras",
                             "--colmap",
                             "--images",
                             "--masks",
                             "--pose-keys",
                             "--max-image-size",
                             "--out",
                             "--terms",
                             "--method",
                             "--max-error",
                             "--min-term-gain",
                             "--surface-resolution",
                             "--view-resolution",
                             "--report",
                             "--baseline-svd",
                             "--compare-methods",
                             "--threads",
                             "--seed",
                             "--quiet",
                             "--help",
                             "--compression",
                             "--vq-distortion",
                             "--vq-ratio",
                             "--vq-max-codewords",
                             "--bc1-quality",
                             "--max-atlas-size",
                             "--compare-compression",
                             "--test-cameras",
                             "--quality",
                             "--max-bytes",
                             "Exit codes"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
}

TEST(LfmconvertCli, BadArgumentsExitTwo) {
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("--mesh m.glb --out x.lfm").exit_code, 2);  // no cameras
  EXPECT_EQ(run("--mesh m.glb --cameras t.json --out x.lfm --terms 65").exit_code, 2);
  EXPECT_EQ(run("--mesh m.glb --cameras t.json --out x.lfm --method svd").exit_code, 2);
  EXPECT_EQ(run("--mesh m.glb --cameras t.json --out x.lfm --max-error -1").exit_code, 2);
  EXPECT_EQ(run("--mesh m.glb --colmap sparse --out x.lfm").exit_code, 4);  // no --images: none beside it either
  EXPECT_EQ(run("--mesh m.glb --cameras t.json --masks m --out x.lfm").exit_code, 2);  // masks: COLMAP only
  EXPECT_EQ(run("--mesh m.glb --cameras t.json --pose-keys apply --out x.lfm").exit_code, 2);
  EXPECT_EQ(run("--mesh m.glb --cameras t.json --out x.lfm --bogus 1").exit_code, 2);
}

// --max-image-size: 0 or 16 ... 65536, said in one line.
TEST(LfmconvertCli, MaxImageSizeOutOfRangeExitsTwo) {
  for (const char* size : {"8", "15", "65537", "-1", "half"}) {
    const CliRun r = run(std::string("--mesh m.glb --cameras t.json --out x.lfm --max-image-size ") + size);
    EXPECT_EQ(r.exit_code, 2) << size;
    EXPECT_EQ(r.out, std::string("lfmconvert: --max-image-size: '") + size +
                         "' is not 0 or a whole number in 16 ... 65536\nsee lfmconvert --help\n");
  }
  // In range, the run goes on to the (missing) mesh.
  for (const char* size : {"0", "16", "65536"})
    EXPECT_EQ(
        run(std::string("--mesh /nonexistent/m.glb --cameras t.json --out x.lfm --max-image-size ") + size).exit_code,
        4)
        << size;
}

// An argument error is one line naming the option, the value and what was expected, and a pointer
// to --help; not the whole usage text.
TEST(LfmconvertCli, ArgumentErrorIsOneLineAndAPointerToHelp) {
  for (const char* terms : {"--terms 99", "--terms=99"}) {
    const CliRun r = run(std::string("--mesh m.glb --cameras t.json --out x.lfm ") + terms);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "lfmconvert: --terms: '99' is not a whole number in 0 ... 64\nsee lfmconvert --help\n");
  }
}

TEST(LfmconvertCli, OptionValuesMayFollowAnEqualsSign) {
  // Every value accepted, so the run gets as far as reading the (missing) mesh: an I/O error.
  const CliRun r =
      run("--mesh=/nonexistent/mesh.glb --cameras=t.json --out=x.lfm --terms=2 --method=nmf "
          "--surface-resolution=auto --compression=vq --seed=18446744073709551615 --quiet");
  EXPECT_EQ(r.exit_code, 4) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/mesh.glb"), std::string::npos) << r.out;
}

TEST(LfmconvertCli, VersionNamesToolProjectAndFormat) {
  const CliRun r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "lfmconvert " LFM_PROJECT_VERSION " (writes .lfm 1.2)\n");
}

TEST(LfmconvertCli, MissingInputIsAnIoErrorNamingTheFile) {
  const CliRun r = run("--mesh /nonexistent/mesh.glb --cameras t.json --out x.lfm");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.out.find("/nonexistent/mesh.glb"), std::string::npos) << r.out;
}

TEST(LfmconvertCli, ConvertsAGeneratedCaptureAndWritesTheReport) {
  const fs::path folder = testing_files::freshTempFolder();
  const std::string synth = std::string(LFMSYNTH_PATH) + " --scene torus --segments 16 --views 24 --test-views 0" +
                            " --size 48x48 --spp 1 --quiet --out " + (folder / "cap").string();
  ASSERT_EQ(std::system(synth.c_str()), 0);
  const fs::path lfm = folder / "torus.lfm", report = folder / "report.json";
  const CliRun r = run("--mesh " + (folder / "cap/mesh.glb").string() + " --cameras " +
                       (folder / "cap/transforms_train.json").string() + " --out " + lfm.string() + " --report " +
                       report.string() + " --terms 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("PSNR"), std::string::npos);
  Result<LfmFile> file = readLfmFile(lfm.string());
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  EXPECT_TRUE(validateModel(file.value()).isOk());
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["errors"]["every_vertex_k_terms"].size(), 3u);
  EXPECT_GT(j["sizes"]["lfm_file_bytes"].get<uint64_t>(), 0u);
  EXPECT_GT(j["sizes"]["resampled_bytes"].get<uint64_t>(), j["sizes"]["map_bytes"].get<uint64_t>());
  // load images, mesh preparation, visibility, resample and factorise, maps, compression, write.
  EXPECT_EQ(j["stages"].size(), 7u);
  // The default is the rate–distortion allocation, --quality auto.
  EXPECT_EQ(j["compression"]["written"], "rate-distortion");
  EXPECT_TRUE(j["rate_distortion"]["quality_auto"].get<bool>());
  EXPECT_EQ(j["compression"]["configurations"].size(), 1u);
  ASSERT_TRUE(j.contains("rate_distortion"));
  EXPECT_FALSE(j["rate_distortion"]["curve"].empty());
  EXPECT_FALSE(j["rate_distortion"]["groups"].empty());
  const nlohmann::json meta = nlohmann::json::parse(file.value().metadata_json);
  EXPECT_EQ(meta["settings"]["terms"], 2);
  EXPECT_FALSE(meta["stats"].contains("stages"));  // timings stay out of the file
}

// A tiny capture shared by the --quality tests.
fs::path tinyCapture() {
  static const fs::path folder = [] {
    const fs::path f = testing_files::freshTempFolder();
    const std::string synth = std::string(LFMSYNTH_PATH) + " --scene torus --segments 12 --views 16 --test-views 0" +
                              " --size 40x40 --spp 1 --quiet --out " + (f / "cap").string();
    EXPECT_EQ(std::system(synth.c_str()), 0);
    return f / "cap";
  }();
  return folder;
}

nlohmann::json convertReport(const std::string& options, CliRun* run_out, fs::path* lfm_out = nullptr) {
  const fs::path folder = testing_files::freshTempFolder(), cap = tinyCapture();
  const fs::path lfm = folder / "t.lfm", report = folder / "r.json";
  *run_out = run("--mesh " + (cap / "mesh.glb").string() + " --cameras " + (cap / "transforms_train.json").string() +
                 " --out " + lfm.string() + " --report " + report.string() + " --quiet " + options);
  if (lfm_out) *lfm_out = lfm;
  if (run_out->exit_code != 0) return {};
  std::ifstream in(report);
  return nlohmann::json::parse(in);
}

// --colmap at a folder without a model names what it looked for (it used to say only
// "cameras.txt: cannot open file").
TEST(LfmconvertCli, ColmapFolderWithoutAModelSaysWhatItLookedFor) {
  const fs::path empty = testing_files::freshTempFolder() / "sparse";
  fs::create_directories(empty);
  const CliRun r = run("--mesh " + (tinyCapture() / "mesh.glb").string() + " --colmap " + empty.string() +
                       " --images " + tinyCapture().string() + " --out " + (empty / "x.lfm").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 4) << r.out;
  EXPECT_NE(r.out.find(empty.string() + ": no COLMAP model (cameras.txt+images.txt or cameras.bin+images.bin)"),
            std::string::npos)
      << r.out;
}

// COLMAP's project layout: images/ beside sparse/, the model in sparse/0. Without --images the
// converter looks two levels up, as the viewer does; with neither there, it says where it looked.
TEST(LfmconvertCli, ColmapImagesAreFoundBesideTheModelsFolder) {
  const fs::path project = testing_files::freshTempFolder() / "project", cap = tinyCapture();
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms((cap / "transforms_train.json").string());
  ASSERT_TRUE(frames.isOk()) << frames.status().toString();
  std::vector<std::string> names;
  for (const CaptureFrame& frame : frames.value()) names.push_back(fs::path(frame.image_path).filename().string());
  const fs::path model = project / "sparse" / "0";
  testing_colmap::writeColmapText(model, frames.value(), names);
  const std::string convert = "--mesh " + (cap / "mesh.glb").string() + " --colmap " + model.string() + " --out " +
                              (project / "x.lfm").string() + " --quiet --terms 1 --quality off";
  CliRun r = run(convert);
  EXPECT_EQ(r.exit_code, 4) << r.out;
  EXPECT_NE(r.out.find("no folder of the COLMAP model's images"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find((project / "images").string()), std::string::npos) << r.out;

  fs::create_directories(project / "images");
  for (const CaptureFrame& frame : frames.value())
    fs::copy_file(frame.image_path, project / "images" / fs::path(frame.image_path).filename());
  r = run(convert);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(fs::exists(project / "x.lfm"));
}

TEST(LfmconvertCli, QualityAndThresholdsExcludeEachOther) {
  const std::string base = "--mesh m.glb --cameras t.json --out x.lfm ";
  for (const char* bad : {"--quality 35 --max-error 0.002", "--quality 35 --compression bc1",
                          "--quality 30 --vq-distortion 0.004", "--max-bytes 100K --compression vq",
                          "--quality 5", "--quality 81", "--quality lots", "--max-bytes 10"}) {
    const CliRun r = run(base + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.out;
  }
  // Accepted, so the run reaches the missing mesh.
  for (const char* good : {"--quality off --max-error 0.002", "--compression bc1", "--quality 40 --max-bytes 2M"}) {
    const CliRun r = run(base + good);
    EXPECT_EQ(r.exit_code, 4) << good << ": " << r.out;
  }
}

// The report's PSNR (stored against resampled, sRGB units) reaches the asked quality.
TEST(LfmconvertCli, QualityIsMetAndRecorded) {
  CliRun r;
  fs::path lfm;
  const nlohmann::json j = convertReport("--quality 30", &r, &lfm);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_GE(j["rate_distortion"]["psnr_db"].get<double>(), 30.0 - 0.1);
  EXPECT_TRUE(j["rate_distortion"]["quality_met"].get<bool>());
  Result<LfmFile> file = readLfmFile(lfm.string());
  ASSERT_TRUE(file.isOk());
  const nlohmann::json meta = nlohmann::json::parse(file.value().metadata_json);
  EXPECT_EQ(meta["settings"]["quality"], 30.0);
  // Exactly one point of the curve is the written one.
  int chosen = 0;
  for (const nlohmann::json& p : j["rate_distortion"]["curve"]) chosen += p["chosen"].get<bool>();
  EXPECT_EQ(chosen, 1);
}

// The dark-object failure of absolute targets: at 1/10 of the albedo the codebooks collapsed to
// one code vector. In sRGB units the dark capture asks for as much as the bright one.
TEST(LfmconvertCli, DarkCapturesKeepTheirCodebooks) {
  const fs::path folder = testing_files::freshTempFolder();
  const std::string synth = std::string(LFMSYNTH_PATH) + " --scene torus --segments 12 --views 16 --test-views 0" +
                            " --size 40x40 --spp 1 --albedo-scale 0.1 --quiet --out " + (folder / "dark").string();
  ASSERT_EQ(std::system(synth.c_str()), 0);
  const fs::path report = folder / "r.json";
  const CliRun r = run("--mesh " + (folder / "dark/mesh.glb").string() + " --cameras " +
                       (folder / "dark/transforms_train.json").string() + " --out " + (folder / "d.lfm").string() +
                       " --report " + report.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GE(j["rate_distortion"]["psnr_db"].get<double>(), j["rate_distortion"]["quality_db"].get<double>() - 0.1);
  // The diffuse maps of a lit torus differ from triangle to triangle by far more than the error
  // the quality allows: their codebook must not collapse (the thresholds gave it one code vector
  // on a dark object). Whether the terms' groups need more than one code vector depends on the
  // capture, so only the diffuse group is asserted.
  bool diffuse_seen = false;
  for (const nlohmann::json& g : j["rate_distortion"]["groups"]) {
    if (g["name"] != "diffuse") continue;
    diffuse_seen = true;
    EXPECT_GT(g["codewords"].get<uint32_t>(), 1u);
  }
  EXPECT_TRUE(diffuse_seen);
}

// --quality auto: each allocation tried says what one more dB costs there; the written one is the
// most quality among those whose next dB costs at most the target (within the search's 1.25
// tolerance), or, when the search found none, the nearest to it.
TEST(LfmconvertCli, QualityAutoStopsWhereADbGetsDear) {
  CliRun r;
  fs::path lfm;
  const nlohmann::json j = convertReport("--quality auto", &r, &lfm);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json& rd = j["rate_distortion"];
  EXPECT_TRUE(rd["quality_auto"].get<bool>());
  const double dear = kAutoCostPerDb * 1.25;
  double best_cheap_psnr = -1, chosen_psnr = -1, chosen_cost = -1, nearest = INFINITY;
  int chosen = 0;
  for (const nlohmann::json& p : rd["curve"]) {
    const double cost = p["cost_per_db"].get<double>(), psnr = p["psnr_db"].get<double>();
    EXPECT_GT(cost, 0);
    if (cost <= dear) best_cheap_psnr = std::max(best_cheap_psnr, psnr);
    nearest = std::min(nearest, cost);  // when every point is dearer than the target, the least dear
    if (p["chosen"].get<bool>()) chosen_psnr = psnr, chosen_cost = cost, ++chosen;
  }
  ASSERT_EQ(chosen, 1);
  if (best_cheap_psnr >= 0)
    EXPECT_EQ(chosen_psnr, best_cheap_psnr);
  else
    EXPECT_DOUBLE_EQ(chosen_cost, nearest);
  EXPECT_DOUBLE_EQ(rd["auto_cost_per_db"].get<double>(), chosen_cost);
  EXPECT_DOUBLE_EQ(rd["psnr_db"].get<double>(), chosen_psnr);
  Result<LfmFile> file = readLfmFile(lfm.string());
  ASSERT_TRUE(file.isOk());
  EXPECT_EQ(nlohmann::json::parse(file.value().metadata_json)["settings"]["quality"], "auto");
  // With a budget below what auto chose, the budget wins and is held.
  uint64_t chosen_bytes = 0;
  for (const nlohmann::json& p : rd["curve"])
    if (p["chosen"].get<bool>()) chosen_bytes = p["file_bytes_without_meta"].get<uint64_t>();
  const uint64_t limit = chosen_bytes * 3 / 4;
  CliRun limited;
  convertReport("--max-bytes " + std::to_string(limit), &limited, &lfm);
  if (limited.exit_code == 2) {
    EXPECT_NE(limited.out.find("smallest file"), std::string::npos) << limited.out;
    return;
  }
  ASSERT_EQ(limited.exit_code, 0) << limited.out;
  LfmFile without_meta = readLfmFile(lfm.string()).value();
  without_meta.metadata_json.clear();
  EXPECT_LE(serializeLfm(without_meta).value().size(), limit);
}

TEST(LfmconvertCli, MaxBytesIsNeverExceeded) {
  CliRun full_run;
  const nlohmann::json full = convertReport("--quality 45", &full_run);
  ASSERT_EQ(full_run.exit_code, 0) << full_run.out;
  uint64_t full_bytes = 0;
  for (const nlohmann::json& p : full["rate_distortion"]["curve"])
    if (p["chosen"].get<bool>()) full_bytes = p["file_bytes_without_meta"].get<uint64_t>();
  ASSERT_GT(full_bytes, 0u);
  const uint64_t limit = full_bytes / 2;
  CliRun r;
  fs::path lfm;
  const nlohmann::json j = convertReport("--quality 45 --max-bytes " + std::to_string(limit), &r, &lfm);
  if (r.exit_code == 2) {
    // Allowed only with the reason: the limit is below the smallest file the capture makes.
    EXPECT_NE(r.out.find("smallest file"), std::string::npos) << r.out;
    return;
  }
  ASSERT_EQ(r.exit_code, 0) << r.out;
  Result<LfmFile> file = readLfmFile(lfm.string());
  ASSERT_TRUE(file.isOk());
  LfmFile without_meta = file.value();
  without_meta.metadata_json.clear();
  EXPECT_LE(serializeLfm(without_meta).value().size(), limit);
  EXPECT_LE(j["rate_distortion"]["psnr_db"].get<double>(), full["rate_distortion"]["psnr_db"].get<double>());
}

// --max-image-size at half the images' size converts a quarter of the pixels and says so; at their
// size it changes nothing, down to the bytes of the .lfm.
TEST(LfmconvertCli, MaxImageSizeLoadsSmallerImagesAndReportsBothSizes) {
  CliRun plain_run, same_run, half_run;
  fs::path plain_lfm, same_lfm, half_lfm;
  const nlohmann::json plain = convertReport("", &plain_run, &plain_lfm);
  ASSERT_EQ(plain_run.exit_code, 0) << plain_run.out;
  const nlohmann::json same = convertReport("--max-image-size 40", &same_run, &same_lfm);
  ASSERT_EQ(same_run.exit_code, 0) << same_run.out;
  const nlohmann::json half = convertReport("--max-image-size 20", &half_run, &half_lfm);
  ASSERT_EQ(half_run.exit_code, 0) << half_run.out;

  // tinyCapture: 16 views of 40 × 40.
  EXPECT_EQ(plain["images"]["count"], 16);
  EXPECT_EQ(plain["images"]["resized"], 0);
  EXPECT_FALSE(plain["images"].contains("max_image_size"));
  EXPECT_NE(plain_run.out.find("images: 16 at 40x40\n"), std::string::npos) << plain_run.out;
  auto bytes = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes(same_lfm), bytes(plain_lfm));
  EXPECT_EQ(same["images"], plain["images"]);

  const nlohmann::json& images = half["images"];
  EXPECT_EQ(images["count"], 16);
  EXPECT_EQ(images["resized"], 16);
  EXPECT_EQ(images["max_image_size"], 20);
  ASSERT_EQ(images["sizes"].size(), 1u);
  EXPECT_EQ(
      images["sizes"][0],
      nlohmann::json({{"images", 16}, {"width", 40}, {"height", 40}, {"loaded_width", 20}, {"loaded_height", 20}}));
  EXPECT_NE(half_run.out.find("images: 16 at 40x40 loaded at 20x20 (--max-image-size 20)\n"), std::string::npos)
      << half_run.out;
  EXPECT_EQ(half["sizes"]["input_image_bytes"].get<uint64_t>() * 4,
            plain["sizes"]["input_image_bytes"].get<uint64_t>());
  Result<LfmFile> file = readLfmFile(half_lfm.string());
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  EXPECT_TRUE(validateModel(file.value()).isOk());
  EXPECT_EQ(nlohmann::json::parse(file.value().metadata_json)["stats"]["images"], images);
}

}  // namespace
}  // namespace lfm
