// lfmconvert as scripts use it: options, exit codes, outputs.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "capture_test_files.h"
#include "lfmformat/reader.h"
#include "lfmformat/validate.h"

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
  EXPECT_EQ(run("--mesh m.glb --colmap sparse --out x.lfm").exit_code, 2);  // no --images
  EXPECT_EQ(run("--mesh m.glb --cameras t.json --out x.lfm --bogus 1").exit_code, 2);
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
  EXPECT_EQ(r.out, "lfmconvert " LFM_PROJECT_VERSION " (writes .lfm 1.0)\n");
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
  EXPECT_EQ(j["compression"]["written"], "VQ+BC1");
  EXPECT_EQ(j["compression"]["configurations"].size(), 1u);
  const nlohmann::json meta = nlohmann::json::parse(file.value().metadata_json);
  EXPECT_EQ(meta["settings"]["terms"], 2);
  EXPECT_FALSE(meta["stats"].contains("stages"));  // timings stay out of the file
}

}  // namespace
}  // namespace lfm
