// lfminfo --export-gltf / --export-atlases as a user runs them: real processes, exit codes, and
// what is (and is not) left on disk after success and after each kind of failure.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tiny_gltf.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "capture_test_files.h"
#include "export_test_files.h"
#include "lfmformat/writer.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

struct ProcessResult {
  int exit_code;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class LfminfoExport : public testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing_files::freshTempFolder();
    sample_ = folder_ / "sample.lfm";
    ASSERT_TRUE(writeLfmFile(sample_.string(), export_testing::sampleWithBc1Diffuse()).isOk());
  }
  // exit_code -9: killed by SIGKILL.
  ProcessResult run(const std::string& args, const std::string& environment = "") {
    const fs::path out = folder_ / "stdout.txt", err = folder_ / "stderr.txt";
    const int status = std::system(
        (environment + " " + LFMINFO_PATH + " " + args + " >" + out.string() + " 2>" + err.string()).c_str());
    ProcessResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
    // Killed: reported by the shell (128 + signal) or, where it exec'd the tool, by wait().
    if ((WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGKILL) ||
        (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL))
      r.exit_code = -SIGKILL;
    fs::remove(out);
    fs::remove(err);
    return r;
  }
  // Names in the folder besides the inputs, so that a test can see nothing else was left.
  std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(folder_)) names.insert(e.path().filename().string());
    return names;
  }
  fs::path folder_, sample_;
};

TEST_F(LfminfoExport, WritesTheGlbAndTheAtlasFolderInOneRun) {
  const fs::path glb = folder_ / "out.glb", dir = folder_ / "atlases";
  ProcessResult r = run("--export-gltf " + glb.string() + " --export-atlases " + dir.string() + " " + sample_.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + glb.string()), std::string::npos) << r.out;
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, glb.string())) << error;
  EXPECT_EQ(model.materials.at(0).extensions.count("KHR_materials_unlit"), 1u);
  const nlohmann::json index = nlohmann::json::parse(slurp(dir / "atlases.json"));
  EXPECT_EQ(index["source"], "sample.lfm");
  ASSERT_EQ(index["atlases"].size(), 5u);
  for (const nlohmann::json& atlas : index["atlases"])
    EXPECT_TRUE(fs::is_regular_file(dir / atlas["file"].get<std::string>()));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 6);  // no temp left
}

TEST_F(LfminfoExport, FileWithoutDiffuseLayerFailsAndLeavesTheOldOutput) {
  LfmFile file = export_testing::sampleWithBc1Diffuse();
  file.diffuse.clear();
  const fs::path input = folder_ / "matte.lfm", glb = folder_ / "out.glb";
  ASSERT_TRUE(writeLfmFile(input.string(), file).isOk());
  testing_files::writeTextFile(glb, "an older export");
  const std::set<std::string> before = entries();
  ProcessResult r = run("--export-gltf " + glb.string() + " " + input.string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(input.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no diffuse layer"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(glb), "an older export");
  EXPECT_EQ(entries(), before);
}

TEST_F(LfminfoExport, ANewFolderIsNotLeftBehindWhenTheExportFails) {
  LfmFile file;
  file.geometry = export_testing::sampleWithBc1Diffuse().geometry;  // a mesh, no atlases
  const fs::path input = folder_ / "bare.lfm", dir = folder_ / "new";
  ASSERT_TRUE(writeLfmFile(input.string(), file).isOk());
  ProcessResult r = run("--export-atlases " + dir.string() + " " + input.string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no atlases"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(LfminfoExport, BadOutputPathsAreRefusedBeforeReading) {
  const std::string before = slurp(sample_);
  ProcessResult r = run("--export-atlases " + (folder_ / "missing" / "dir").string() + " " + sample_.string());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  testing_files::writeTextFile(folder_ / "plain", "a file");
  r = run("--export-atlases " + (folder_ / "plain").string() + " " + sample_.string());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("needs a folder"), std::string::npos) << r.err;
  r = run("--export-gltf " + sample_.string() + " " + sample_.string());  // would replace the input
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(slurp(sample_), before);
  r = run("--json --export-gltf " + (folder_ / "x.glb").string() + " " + sample_.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(folder_ / "x.glb"));
}

// kill -9 at steps of the write (LFM_TEST_KILL_AT_WRITE_STEP, atomic_file.h numbers them) while
// replacing an earlier export: every output is its old or its new bytes, never a mix, and the
// next normal run removes the killed runs' temps.
TEST_F(LfminfoExport, KillDuringTheWriteLeavesEveryOutputOldOrNew) {
  const fs::path glb = folder_ / "out.glb", dir = folder_ / "atlases";
  const std::string args =
      "--export-gltf " + glb.string() + " --export-atlases " + dir.string() + " " + sample_.string();
  ASSERT_EQ(run(args).exit_code, 0);
  std::map<fs::path, std::string> fresh;  // what a run writes (exports are deterministic)
  fresh[glb] = slurp(glb);
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) fresh[e.path()] = slurp(e.path());
  ASSERT_EQ(run(args).exit_code, 0);
  for (const auto& [path, bytes] : fresh) ASSERT_EQ(slurp(path), bytes) << path << ": not deterministic";
  for (const auto& [path, bytes] : fresh) testing_files::writeTextFile(path, "old " + path.filename().string());
  // 7 files: 4 steps each before the renames (create, write, fsync, close), then 3 each.
  for (int step : {0, 3, 4, 11, 27, 28, 29, 35, 48}) {
    SCOPED_TRACE("kill at write step " + std::to_string(step));
    const ProcessResult killed = run(args, "LFM_TEST_KILL_AT_WRITE_STEP=" + std::to_string(step));
    EXPECT_EQ(killed.exit_code, -SIGKILL) << killed.err;
    for (const auto& [path, bytes] : fresh) {
      const std::string now = slurp(path);
      EXPECT_TRUE(now == bytes || now == "old " + path.filename().string()) << path << " is torn";
    }
  }
  const ProcessResult normal = run(args);
  ASSERT_EQ(normal.exit_code, 0) << normal.err;
  for (const auto& [path, bytes] : fresh) EXPECT_EQ(slurp(path), bytes) << path;
  for (const fs::path& where : {folder_, dir})
    for (const fs::directory_entry& e : fs::directory_iterator(where))
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "left " << e.path();
}

}  // namespace
}  // namespace lfm
