// The hostile-CLI suite (issue 18): careless and hostile invocations of the tools, as a table.
// Every case runs a tool as its own process in a fresh copy of a tiny capture that already holds
// a good out.lfm, then checks from outside what a user would see:
// - it exits with the expected code, within the time limit, never by a signal, and without a
//   sanitizer report (the suite runs under ASan/UBSan in CI too);
// - no file other than the case's declared outputs changed, and a failed run left those outputs
//   byte-identical (hashes before and after);
// - no temp file is left.
// Cases that need an unwritable or a full folder use a tmpfs mount (read-only, or 64 KiB) and
// fall back to running the tool as user nobody in a 0555 folder; with neither, they are skipped
// with a message.

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "lfmformat/reader.h"
#include "lfmformat/writer.h"
#include "offline/capture/splitmix64.h"
#include "tool_run.h"

namespace lfm::hostile {
namespace {

namespace fs = std::filesystem;

enum class Folder { Normal, ReadOnly, Full };

struct HostileCase {
  const char* kind;  // the issue's class
  const char* name;
  const char* tool;  // lfmconvert, lfminfo, lfmview
  std::vector<std::string> args;
  std::vector<int> exits;                                // accepted exit codes
  std::string message;                                   // a part of stderr, or empty
  std::function<void(const fs::path& folder)> setup;     // writes the hostile inputs
  std::vector<std::string> outputs = {"out.lfm", "report.json"};  // declared: these may change on success
  Folder special = Folder::Normal;                       // "ro/" or "full/" made unwritable or full
};

const std::vector<std::string> kCapture = {"--mesh", "cap/mesh.glb", "--cameras", "cap/transforms_train.json"};

std::vector<std::string> convert(std::vector<std::string> extra, std::vector<std::string> inputs = kCapture) {
  std::vector<std::string> args = std::move(inputs);
  for (const char* option : {"--out", "out.lfm", "--report", "report.json", "--quiet"}) args.push_back(option);
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::vector<std::string> withOut(const std::string& out, const std::string& report = "report.json") {
  std::vector<std::string> args = kCapture;
  for (const std::string& option : {std::string("--out"), out, std::string("--report"), report, std::string("--quiet")})
    args.push_back(option);
  return args;
}

void writeText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

RunSettings inFolder(const fs::path& folder, std::vector<std::string> environment = {}, bool as_nobody = false) {
  RunSettings settings;
  settings.folder = folder;
  settings.environment = std::move(environment);
  settings.as_nobody = as_nobody;
  return settings;
}

std::string nested(size_t depth) { return std::string(depth, '['); }

// The capture's cameras with one field of every frame replaced by `value` (JSON text, unparsed).
std::function<void(const fs::path&)> camerasWith(const std::string& field, const std::string& value) {
  return [=](const fs::path& folder) {
    std::string text = readText(folder / "cap/transforms_train.json");
    const std::string key = "\"" + field + "\":";
    if (text.find(key) == std::string::npos) text.insert(text.find('{') + 1, key + " 0, ");  // a field it lacks
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
      const size_t begin = at + key.size();
      size_t end = begin;
      int depth = 0;
      while (end < text.size() && !(depth == 0 && (text[end] == ',' || text[end] == '}'))) {
        if (text[end] == '[') ++depth;
        if (text[end] == ']') --depth;
        ++end;
      }
      text.replace(begin, end - begin, value);
    }
    writeText(folder / "cap/hostile.json", text);
  };
}

std::vector<std::string> hostileCameras() {
  return convert({}, {"--mesh", "cap/mesh.glb", "--cameras", "cap/hostile.json"});
}
std::vector<std::string> hostileMesh(const std::string& name) {
  return convert({}, {"--mesh", name, "--cameras", "cap/transforms_train.json"});
}

std::function<void(const fs::path&)> file(const std::string& name, std::string text) {
  return [=](const fs::path& folder) { writeText(folder / name, text); };
}

std::vector<HostileCase> cases() {
  const std::string deep = nested(100000);
  std::vector<HostileCase> c = {
      // Malformed and deep JSON.
      {"json", "file_path_nested_100000", "lfmconvert", hostileCameras(), {3}, "", camerasWith("file_path", deep)},
      {"json", "camera_model_nested_100000", "lfmconvert", hostileCameras(), {3}, "", camerasWith("camera_model", deep)},
      {"json", "fl_x_nested_100000", "lfmconvert", hostileCameras(), {3}, "", camerasWith("fl_x", deep)},
      {"json", "test_cameras_nested", "lfmconvert", convert({"--test-cameras", "cap/hostile.json"}), {3}, "",
       camerasWith("fl_x", deep)},
      {"json", "truncated", "lfmconvert", hostileCameras(), {3}, "",
       [](const fs::path& f) {
         const std::string text = readText(f / "cap/transforms_train.json");
         writeText(f / "cap/hostile.json", text.substr(0, text.size() / 2));
       }},
      {"json", "empty_file", "lfmconvert", hostileCameras(), {3}, "", file("cap/hostile.json", "")},
      {"json", "frames_not_a_list", "lfmconvert", hostileCameras(), {3}, "",
       file("cap/hostile.json", R"({"camera_angle_x": 0.7, "frames": "all"})")},
      {"json", "fl_x_1e300", "lfmconvert", hostileCameras(), {3}, "", camerasWith("fl_x", "1e300")},
      {"json", "cameras_at_1e308", "lfmconvert", hostileCameras(), {3}, "",
       camerasWith("transform_matrix", "[[1,0,0,1e308],[0,1,0,1e308],[0,0,1,1e308],[0,0,0,1]]")},
      {"json", "k1_1e10", "lfmconvert", hostileCameras(), {3}, "",
       [](const fs::path& f) {
         std::string text = readText(f / "cap/transforms_train.json");
         text.replace(text.find('{'), 1, R"({"k1": 1e10, )");
         writeText(f / "cap/hostile.json", text);
       }},
      {"json", "number_1e999", "lfmconvert", hostileCameras(), {3}, "", camerasWith("fl_x", "1e999")},
      {"json", "cameras_is_a_folder", "lfmconvert", convert({}, {"--mesh", "cap/mesh.glb", "--cameras", "cap"}), {4},
       "is a folder", nullptr},
      {"json", "lfminfo_meta_nested_200000", "lfminfo", {"--validate", "deep.lfm"}, {3}, "",
       nullptr},  // deep.lfm: written by the fixture (needs the container writer)

      // Hostile meshes.
      {"mesh", "obj_1e39_coordinate", "lfmconvert", hostileMesh("m.obj"), {3}, "out of range", file("m.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n")},
      {"mesh", "obj_nan_coordinate", "lfmconvert", hostileMesh("m.obj"), {3}, "", file("m.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")},
      {"mesh", "obj_index_out_of_range", "lfmconvert", hostileMesh("m.obj"), {3}, "", file("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4000000000\n")},
      {"mesh", "obj_no_faces", "lfmconvert", hostileMesh("m.obj"), {3}, "", file("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")},
      {"mesh", "obj_only_degenerate_triangles", "lfmconvert", hostileMesh("m.obj"), {3}, "",
       file("m.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n")},
      {"mesh", "glb_of_random_bytes", "lfmconvert", hostileMesh("m.glb"), {3}, "",
       [](const fs::path& f) {
         std::string bytes = "glTF";
         uint64_t state = 18;
         for (int i = 0; i < 4096; ++i) bytes.push_back(char(splitMix64(state) & 0xFF));
         writeText(f / "m.glb", bytes);
       }},
      {"mesh", "ply_claims_2e9_vertices", "lfmconvert", hostileMesh("m.ply"), {3}, "",
       file("m.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float "
                     "y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n1234")},
      {"mesh", "mesh_is_a_folder", "lfmconvert", hostileMesh("dir.glb"), {4}, "is a folder",
       [](const fs::path& f) { fs::create_directory(f / "dir.glb"); }},
      {"mesh", "mesh_missing", "lfmconvert", hostileMesh("none.glb"), {4}, "none.glb", nullptr},

      // Option extremes inside the documented ranges.
      {"options", "view_resolution_4096", "lfmconvert", convert({"--view-resolution", "4096"}), {2}, "--max-atlas-size", nullptr},
      {"options", "surface_resolution_4094_no_compression", "lfmconvert",
       convert({"--surface-resolution", "4094", "--compression", "none"}), {2}, "", nullptr},
      {"options", "view_resolution_2046_big_atlas", "lfmconvert",
       convert({"--view-resolution", "2046", "--max-atlas-size", "16384"}), {2}, "GiB", nullptr},
      {"options", "max_memory_1M", "lfmconvert", convert({"--max-memory", "1M"}), {2}, "--max-memory", nullptr},
      {"options", "surface_resolution_40", "lfmconvert", convert({"--surface-resolution", "40"}), {0}, "", nullptr},
      {"options", "terms_64_every_vertex", "lfmconvert",
       convert({"--terms", "64", "--max-error", "0", "--min-term-gain", "0", "--view-resolution", "8"}), {0}, "", nullptr},
      {"options", "threads_1024", "lfmconvert", convert({"--threads", "1024"}), {0}, "", nullptr},
      {"options", "one_codeword", "lfmconvert", convert({"--vq-max-codewords", "1"}), {0}, "", nullptr},
      {"options", "seed_max", "lfmconvert", convert({"--seed", "18446744073709551615"}), {0}, "", nullptr},
      {"options", "every_vertex_must_be_seen", "lfmconvert", convert({"--min-seen-fraction", "1"}), {3}, "seen", nullptr},

      // Outputs that are inputs or each other.
      {"aliasing", "out_is_the_mesh", "lfmconvert", withOut("cap/mesh.glb"), {2}, "--mesh", nullptr},
      {"aliasing", "out_is_the_cameras", "lfmconvert", withOut("cap/transforms_train.json"), {2}, "--cameras", nullptr},
      {"aliasing", "out_is_an_image", "lfmconvert", withOut("cap/train/r_0.png"), {2}, "image", nullptr},
      {"aliasing", "report_is_out", "lfmconvert", withOut("out.lfm", "out.lfm"), {2}, "--report", nullptr},
      {"aliasing", "report_is_out_spelt_otherwise", "lfmconvert", withOut("out.lfm", "cap/../out.lfm"), {2}, "--report", nullptr},
      {"aliasing", "out_is_a_hard_link_to_the_mesh", "lfmconvert", withOut("hard.glb"), {2}, "--mesh",
       [](const fs::path& f) { fs::create_hard_link(f / "cap/mesh.glb", f / "hard.glb"); }},
      {"aliasing", "out_is_a_symlink_to_the_cameras", "lfmconvert", withOut("soft.json"), {2}, "--cameras",
       [](const fs::path& f) { fs::create_symlink("cap/transforms_train.json", f / "soft.json"); }},
      {"aliasing", "test_image_is_the_report", "lfmconvert",
       [] {
         std::vector<std::string> a = withOut("out.lfm", "cap/test/r_0.png");
         a.insert(a.end(), {"--test-cameras", "cap/transforms_test.json"});
         return a;
       }(),
       {2}, "image", nullptr},

      {"aliasing", "synth_over_its_own_mesh", "lfmsynth",
       {"--scene", "cap/mesh.glb", "--out", "cap", "--views", "2", "--test-views", "0", "--size", "8x8", "--quiet"}, {2},
       "--scene", nullptr},

      {"aliasing", "screenshot_over_the_scene", "lfmview", {"--screenshot", "out.lfm", "out.lfm"}, {2}, "", nullptr, {"out.lfm"}},
      {"aliasing", "screenshot_over_the_camera_file", "lfmview",
       {"--screenshot", "cap/transforms_test.json", "out.lfm", "--camera", "cap/transforms_test.json"}, {2}, "", nullptr,
       {"cap/transforms_test.json"}},
      {"aliasing", "benchmark_json_over_the_scene", "lfmview", {"--benchmark", "out.lfm", "--json", "out.lfm"}, {2}, "",
       nullptr, {"out.lfm"}},
      {"aliasing", "benchmark_plot_over_a_reference_image", "lfmview",
       {"--benchmark", "out.lfm", "--reference", "cap/transforms_test.json", "--plot", "cap/test/r_0.png"}, {2}, "",
       nullptr, {"cap/test/r_0.png"}},

      // Unwritable, full and wrong output folders.
      {"folders", "out_in_read_only_folder", "lfmconvert", withOut("ro/out.lfm"), {4}, "ro", nullptr, {"ro/out.lfm", "report.json"}, Folder::ReadOnly},
      {"folders", "report_in_read_only_folder", "lfmconvert", withOut("out.lfm", "ro/report.json"), {4}, "ro", nullptr,
       {"out.lfm", "ro/report.json"}, Folder::ReadOnly},
      {"folders", "out_in_full_folder", "lfmconvert", withOut("full/out.lfm"), {4}, "", nullptr, {"full/out.lfm", "report.json"}, Folder::Full},
      {"folders", "report_is_dev_null", "lfmconvert", withOut("out.lfm", "/dev/null"), {4}, "/dev/null", nullptr},
      {"folders", "out_in_missing_folder", "lfmconvert", withOut("missing/out.lfm"), {4}, "missing", nullptr},
      {"folders", "out_names_a_folder", "lfmconvert", withOut("cap"), {4}, "folder", nullptr},
      {"folders", "sample_over_a_folder", "lfmsample", {"cap"}, {4}, "folder", nullptr, {}},
      {"folders", "lfminfo_of_a_folder", "lfminfo", {"--validate", "cap"}, {4}, "", nullptr, {}},
      {"folders", "report_names_a_folder", "lfmconvert", withOut("out.lfm", "cap/train"), {4}, "folder", nullptr},
  };
  return c;
}

// One tiny capture and a good .lfm of it, made once for the whole suite.
class HostileCli : public testing::TestWithParam<HostileCase> {
 public:
  static void SetUpTestSuite() {
    base_ = fs::path(testing::TempDir()) / ("hostile_cli_" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(base_);
    const ToolRun synth = runTool(LFMSYNTH_PATH,
                                  {"--scene", "torus", "--out", "cap", "--views", "10", "--test-views", "2", "--size",
                                   "24x24", "--spp", "1", "--segments", "10", "--quiet"},
                                  inFolder(base_));
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
    const ToolRun good = runTool(LFMCONVERT_PATH, withOut("out.lfm", "report.json"), inFolder(base_));
    ASSERT_EQ(good.exit_code, 0) << good.err;
    fs::remove(base_ / "report.json");  // a report is an output a case may create
    writeDeepMetaLfm(base_ / "deep.lfm");
  }
  static void TearDownTestSuite() { fs::remove_all(base_); }

 protected:
  static void writeDeepMetaLfm(const fs::path& path) {
    Result<LfmFile> good = readLfmFile((base_ / "out.lfm").string());
    ASSERT_TRUE(good.isOk()) << good.status().toString();
    LfmFile deep = good.value();
    deep.metadata_json = "{\"a\":" + nested(200000);
    ASSERT_TRUE(writeLfmFile(path.string(), deep).isOk());
  }
  static fs::path base_;
};
fs::path HostileCli::base_;

std::string tool(const std::string& name) {
  if (name == "lfmconvert") return LFMCONVERT_PATH;
  if (name == "lfminfo") return LFMINFO_PATH;
  if (name == "lfmsynth") return LFMSYNTH_PATH;
  if (name == "lfmsample") return LFMSAMPLE_PATH;
  return LFMVIEW_PATH;
}

// Makes `folder`/ro read-only or `folder`/full a 4 KiB file system (one page: smaller than any
// .lfm 1.1 of the suite's capture, which its compact tables made fit 64 KiB); false when this
// machine can't.
bool prepareSpecialFolder(const fs::path& folder, Folder special, bool* as_nobody) {
  *as_nobody = false;
  if (special == Folder::Normal) return true;
  const fs::path target = folder / (special == Folder::ReadOnly ? "ro" : "full");
  fs::create_directories(target);
  const char* options = "size=4k,mode=0755";
  // LFM_HOSTILE_NO_MOUNT=1 tries the fallback on a machine that could mount (to test the suite itself).
  const bool may_mount = std::getenv("LFM_HOSTILE_NO_MOUNT") == nullptr;
  if (may_mount && ::mount("tmpfs", target.c_str(), "tmpfs", 0, options) == 0) {
    if (special == Folder::ReadOnly && ::mount(nullptr, target.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) != 0) {
      ::umount(target.c_str());
      return false;
    }
    return true;
  }
  if (special == Folder::Full || ::geteuid() != 0) return special == Folder::ReadOnly && ::chmod(target.c_str(), 0555) == 0;
  // Root without mounts: run as nobody, for whom a 0555 folder is unwritable; it must reach the rest
  // (the folders above are the test's temp folders, 0755 or /tmp's 1777).
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder)) {
    if (e.path().filename() != "ro") ::chmod(e.path().c_str(), e.is_directory() ? 0777 : 0666);
  }
  ::chmod(folder.c_str(), 0777);
  ::chmod(target.c_str(), 0555);
  *as_nobody = true;
  return true;
}

void releaseSpecialFolder(const fs::path& folder) {
  for (const char* name : {"ro", "full"}) ::umount((folder / name).c_str());
}

void expectNoCrash(const ToolRun& run, const std::string& what) {
  EXPECT_FALSE(run.timed_out) << what << ": a hang";
  EXPECT_TRUE(run.exited) << what << ": killed by signal " << run.signal << "\n" << run.err;
  EXPECT_EQ(run.err.find("Sanitizer"), std::string::npos) << what << "\n" << run.err;
  EXPECT_EQ(run.err.find("runtime error:"), std::string::npos) << what << "\n" << run.err;
  EXPECT_EQ(run.err.find("terminate called"), std::string::npos) << what << "\n" << run.err;
}

TEST_P(HostileCli, ExitsCleanlyAndChangesOnlyItsOutputs) {
  const HostileCase& c = GetParam();
  const fs::path folder = base_ / c.name;
  fs::create_directories(folder);
  fs::copy(base_ / "cap", folder / "cap", fs::copy_options::recursive);
  fs::copy_file(base_ / "out.lfm", folder / "out.lfm");
  if (std::string(c.name).find("lfminfo") != std::string::npos) fs::copy_file(base_ / "deep.lfm", folder / "deep.lfm");
  if (c.setup) c.setup(folder);
  bool as_nobody = false;
  if (!prepareSpecialFolder(folder, c.special, &as_nobody)) {
    releaseSpecialFolder(folder);
    GTEST_SKIP() << c.name << ": needs a tmpfs mount (or, for a read-only folder, user nobody), which this machine refuses";
  }
  const Snapshot before = snapshotFolder(folder);
  const ToolRun run = runTool(tool(c.tool), c.args, inFolder(folder, {}, as_nobody));
  const Snapshot after = snapshotFolder(folder);
  releaseSpecialFolder(folder);
  if (as_nobody && (run.exit_code == kExitCannotDropPrivileges || run.exit_code == kExitCannotExec))
    GTEST_SKIP() << c.name << ": user nobody cannot run the tool here (exit " << run.exit_code << ")";

  expectNoCrash(run, c.name);
  EXPECT_NE(std::find(c.exits.begin(), c.exits.end(), run.exit_code), c.exits.end())
      << c.name << ": exit " << run.exit_code << "\n" << run.err;
  if (!c.message.empty()) {
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.name << ": " << run.err;
  }
  for (const auto& [name, digest] : after) {
    const bool declared = std::find(c.outputs.begin(), c.outputs.end(), name) != c.outputs.end();
    if (declared && run.exit_code == 0) continue;
    const auto old = before.find(name);
    EXPECT_TRUE(old != before.end() && old->second == digest)
        << c.name << ": '" << name << "' " << (old == before.end() ? "appeared" : "changed") << " (exit " << run.exit_code
        << ")";
  }
  for (const auto& [name, digest] : before) EXPECT_TRUE(after.count(name)) << c.name << ": '" << name << "' vanished";
  EXPECT_TRUE(tempFilesUnder(folder).empty()) << c.name << ": left " << tempFilesUnder(folder).front();
  if (!HasFailure()) fs::remove_all(folder);
}

void PrintTo(const HostileCase& c, std::ostream* out) { *out << c.kind << "/" << c.name; }

std::string caseName(const testing::TestParamInfo<HostileCase>& info) {
  return std::string(info.param.kind) + "_" + info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Table, HostileCli, testing::ValuesIn(cases()), caseName);

// kill -9 at seeded points of the write, then one normal run: never a torn file, no temp left.
TEST_F(HostileCli, KillDuringTheWriteThenOneNormalRunLeavesNoTornFileAndNoTemp) {
  const fs::path folder = base_ / "kill";
  fs::create_directories(folder);
  fs::copy(base_ / "cap", folder / "cap", fs::copy_options::recursive);
  fs::copy_file(base_ / "out.lfm", folder / "out.lfm");
  const std::string old_lfm = readText(folder / "out.lfm");
  // Steps of the two-file batch (atomic_file.h): about 4 + 4 before the renames, 2 renames, 4 after.
  uint64_t seed = 18;
  std::vector<int> steps = {0, 1};
  while (steps.size() < 8) steps.push_back(int(splitMix64(seed) % 14));
  for (int step : steps) {
    SCOPED_TRACE("kill at write step " + std::to_string(step));
    const ToolRun killed = runTool(LFMCONVERT_PATH, withOut("out.lfm", "report.json"),
                                   inFolder(folder, {"LFM_TEST_KILL_AT_WRITE_STEP=" + std::to_string(step)}));
    EXPECT_TRUE(killed.signal == SIGKILL) << "exit " << killed.exit_code << "\n" << killed.err;
    const std::string now = readText(folder / "out.lfm");
    if (now != old_lfm) {
      EXPECT_TRUE(readLfmFile((folder / "out.lfm").string()).isOk()) << "a torn .lfm";
    }
    const ToolRun normal = runTool(LFMCONVERT_PATH, withOut("out.lfm", "report.json"), inFolder(folder));
    expectNoCrash(normal, "the normal run after the kill");
    EXPECT_EQ(normal.exit_code, 0) << normal.err;
    EXPECT_TRUE(tempFilesUnder(folder).empty()) << "left " << tempFilesUnder(folder).front();
    EXPECT_TRUE(readLfmFile((folder / "out.lfm").string()).isOk());
  }
  if (!HasFailure()) fs::remove_all(folder);
}

}  // namespace
}  // namespace lfm::hostile
