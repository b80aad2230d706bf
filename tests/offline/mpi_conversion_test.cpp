// `mpirun -np 2 lfmconvert` against one process (issue 15 item 4): the same .lfm, byte for byte,
// on two built-in scenes, and a bad input ends the job with the tool's exit code instead of
// leaving it waiting. Runs the real tools in their own processes. (NMF's alternatives across the
// gather are covered in-process by Convert.FitSharesGatheredEqualTheWholeFit: an NMF conversion
// of a whole capture takes minutes.)

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "hostile/tool_run.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using hostile::RunSettings;
using hostile::runTool;
using hostile::ToolRun;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Root may run mpirun only when told so; two ranks on a 2-core CI machine may need more slots
// than it counts; unbound, rank 0 keeps every core for its own stages (docs/lfmconvert.md
// "Distributed conversion").
std::vector<std::string> mpirunArgs(int ranks, std::vector<std::string> tool_args) {
  std::vector<std::string> args = {"--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np",
                                   std::to_string(ranks), LFMCONVERT_PATH};
  args.insert(args.end(), tool_args.begin(), tool_args.end());
  return args;
}

class MpiConversion : public testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    folder_ = fs::path(testing::TempDir()) / ("mpi_" + std::string(GetParam()) + "_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  RunSettings here() const {
    RunSettings s;
    s.folder = folder_;
    return s;
  }
  void synthesise(const std::string& scene) {
    const ToolRun synth = runTool(LFMSYNTH_PATH,
                                  {"--scene", scene, "--out", "cap", "--views", "12", "--test-views", "0", "--size",
                                   "32x32", "--spp", "1", "--quiet"},
                                  here());
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
  }
  static std::vector<std::string> convertArgs(const std::string& out) {
    return {"--mesh", "cap/mesh.glb", "--cameras", "cap/transforms_train.json", "--out", out, "--quiet"};
  }
  void expectSameBytes() {
    const ToolRun one = runTool(LFMCONVERT_PATH, convertArgs("one.lfm"), here());
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const ToolRun two = runTool(MPIRUN_PATH, mpirunArgs(2, convertArgs("two.lfm")), here());
    ASSERT_TRUE(two.exited && two.exit_code == 0) << two.err;
    const std::string a = readBytes(folder_ / "one.lfm"), b = readBytes(folder_ / "two.lfm");
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "mpirun -np 2 wrote " << b.size() << " bytes, one process " << a.size();
  }
  fs::path folder_;
};

TEST_P(MpiConversion, TwoRanksWriteTheSameFileAsOneProcess) {
  synthesise(GetParam());
  expectSameBytes();
}

INSTANTIATE_TEST_SUITE_P(BuiltInScenes, MpiConversion, testing::Values("torus", "chess"));

// Every rank refuses the same bad input; the job ends with the tool's own exit code, not a hang.
TEST(MpiConversionErrors, BadInputEndsTheJobWithItsExitCode) {
  const fs::path folder = fs::path(testing::TempDir()) / ("mpi_bad_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::ofstream(folder / "transforms.json") << "{\"frames\": []}";
  std::ofstream(folder / "mesh.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  RunSettings settings;
  settings.folder = folder;
  settings.seconds = 120;
  const ToolRun run = runTool(
      MPIRUN_PATH, mpirunArgs(2, {"--mesh", "mesh.obj", "--cameras", "transforms.json", "--out", "x.lfm", "--quiet"}),
      settings);
  EXPECT_FALSE(run.timed_out);
  EXPECT_TRUE(run.exited && run.exit_code != 0) << run.err;
  EXPECT_NE(run.err.find("expected a non-empty array of frames"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(folder / "x.lfm"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace lfm
