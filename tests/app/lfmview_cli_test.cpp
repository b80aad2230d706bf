// lfmview's command line as a process: the command is the first argument only, so later
// arguments that look like commands are values or the command's own options; outputs are checked
// against the inputs before any work and never replace one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/app_test_capture.h"
#include "offline/capture/image.h"

namespace lfm::app {
namespace {

namespace fs = std::filesystem;
using app_testing::runCommand;
using app_testing::smallTestCapture;

const std::string kLfmview = LFMVIEW_PATH;
// The smallest benchmark there is: one format, one mode, one timed frame of 16 x 12.
const std::string kTinyBenchmark = " --width 16 --height 12 --frames 1 --warmup 0 --modes multipass --formats rgba8";

// A fresh folder per test.
fs::path scratch(const std::string& name) {
  const fs::path folder = fs::path(::testing::TempDir()) / ("lfmview_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string readFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

void writeFile(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// A copy of the test capture (scene.lfm, transforms_test.json and its images) that a test may
// see destroyed without harming the others.
fs::path copyOfTestCapture(const std::string& name) {
  const fs::path folder = scratch(name);
  fs::copy(smallTestCapture().folder, folder, fs::copy_options::recursive);
  return folder;
}

// Runs `arguments` and expects `exit_code` with `message` in the output, and every file in
// `untouched` as it was before.
void expectRefused(const std::string& arguments, int exit_code, const std::string& message,
                   const std::vector<fs::path>& untouched) {
  std::vector<std::string> before;
  for (const fs::path& path : untouched) before.push_back(readFile(path));
  std::string log;
  EXPECT_EQ(runCommand(kLfmview + arguments, &log), exit_code) << arguments << "\n" << log;
  EXPECT_NE(log.find(message), std::string::npos) << arguments << "\n" << log;
  for (size_t i = 0; i < untouched.size(); ++i)
    EXPECT_TRUE(readFile(untouched[i]) == before[i]) << untouched[i] << " was changed by" << arguments;
}

TEST(LfmviewCli, OutputFilesMayBeNamedLikeCommands) {
  const fs::path folder = scratch("named_like_commands");
  const std::string in_folder = "cd " + folder.string() + " && ";
  std::string log;
  ASSERT_EQ(runCommand(in_folder + kLfmview + " --screenshot --benchmark " + smallTestCapture().lfm +
                           " --width 32 --height 24 --quiet",
                       &log),
            0)
      << log;
  EXPECT_EQ(readFile(folder / "--benchmark").substr(1, 3), "PNG");
  log.clear();
  ASSERT_EQ(runCommand(in_folder + kLfmview + " --benchmark " + smallTestCapture().lfm + kTinyBenchmark +
                           " --quiet --json --screenshot --csv=--list-devices",
                       &log),
            0)
      << log;
  EXPECT_EQ(readFile(folder / "--screenshot").front(), '{');
  EXPECT_NE(readFile(folder / "--list-devices").find("terms,mode"), std::string::npos);
}

TEST(LfmviewCli, HelpAfterTheCommandIsThatCommandsHelp) {
  std::string log;
  ASSERT_EQ(runCommand(kLfmview + " --benchmark --help", &log), 0) << log;
  EXPECT_NE(log.find("--frames"), std::string::npos) << log;
  EXPECT_NE(log.find("--device"), std::string::npos) << log;
  EXPECT_NE(log.find("Exit codes"), std::string::npos) << log;
  EXPECT_EQ(log.find("--screenshot-dir"), std::string::npos) << "the viewer's options are not the benchmark's\n" << log;
  log.clear();
  ASSERT_EQ(runCommand(kLfmview + " --screenshot out.png scene.lfm -h", &log), 0) << log;
  EXPECT_NE(log.find("--camera"), std::string::npos) << log;
  EXPECT_EQ(log.find("--warmup"), std::string::npos) << log;
  log.clear();
  ASSERT_EQ(runCommand(kLfmview + " scene.lfm --help", &log), 0) << log;
  EXPECT_NE(log.find("--screenshot-dir"), std::string::npos) << log;
  EXPECT_EQ(log.find("--warmup"), std::string::npos) << log;
  for (const char* command : {" --version", " --benchmark scene.lfm --version", " --list-devices --version"}) {
    log.clear();
    ASSERT_EQ(runCommand(kLfmview + command, &log), 0) << command << "\n" << log;
    EXPECT_EQ(log.rfind("lfmview ", 0), 0u) << command << "\n" << log;
  }
}

// Every orbit command takes --up and refuses a value that is no axis as a usage error (exit 2),
// the viewer before it looks for a display.
TEST(LfmviewCli, UpThatIsNoAxisIsAUsageError) {
  for (const std::string& command :
       {std::string(" --benchmark s.lfm"), std::string(" --screenshot o.png s.lfm"), std::string(" s.lfm")}) {
    std::string log;
    EXPECT_EQ(runCommand(std::string(LFMVIEW_PATH) + command + " --up sideways", &log), 2) << command << "\n" << log;
    EXPECT_NE(log.find("--up"), std::string::npos) << log;
  }
}

TEST(LfmviewCli, ACommandAfterTheFirstArgumentIsNotOne) {
  std::string log;
  EXPECT_EQ(runCommand(kLfmview + " scene.lfm --benchmark", &log), 2) << log;
  EXPECT_NE(log.find("unknown option '--benchmark'"), std::string::npos) << log;
  log.clear();
  EXPECT_EQ(runCommand(kLfmview + " --list-devices --benchmark", &log), 2) << log;
  EXPECT_NE(log.find("--list-devices takes only --validation"), std::string::npos) << log;
}

TEST(LfmviewCli, ScreenshotNeverReplacesAnInput) {
  const fs::path capture = copyOfTestCapture("screenshot_inputs");
  const std::string scene = (capture / "scene.lfm").string();
  const std::string cameras = (capture / "transforms_test.json").string();
  const std::vector<fs::path> inputs{scene, cameras};
  expectRefused(" --screenshot " + scene + " " + scene, 2, "is the same file as the scene", inputs);
  // Another spelling of the same file is the same file.
  expectRefused(" --screenshot " + (capture / "test" / ".." / "scene.lfm").string() + " " + scene, 2,
                "is the same file as the scene", inputs);
  expectRefused(" --screenshot " + cameras + " " + scene + " --camera " + cameras, 2, "is the same file as --camera",
                inputs);
}

TEST(LfmviewCli, BenchmarkNeverReplacesAnInput) {
  const fs::path capture = copyOfTestCapture("benchmark_inputs");
  const std::string scene = (capture / "scene.lfm").string();
  const std::string reference = (capture / "transforms_test.json").string();
  const std::string image = (capture / "test" / "r_1.png").string();
  const std::vector<fs::path> inputs{scene, reference, image};
  const std::string run = " --benchmark " + scene + " --reference " + reference + kTinyBenchmark;
  expectRefused(run + " --json " + scene, 2, "--json '" + scene + "' is the same file as the scene", inputs);
  expectRefused(run + " --csv " + reference, 2, "--csv '" + reference + "' is the same file as --reference", inputs);
  // The reference images are known once --reference is read, still before any rendering.
  expectRefused(run + " --plot " + image, 2, "is the same file as --reference frame 1's image", inputs);
  const std::string json = (capture / "b.json").string();
  writeFile(json, "old");
  expectRefused(run + " --json " + json + " --csv " + json, 2, "--csv '" + json + "' is the same file as --json",
                {scene, reference, image, json});
}

// A bad output folder is found before the device is: with a device that does not exist, the exit
// code is still the output's (4), not "no device" (10).
TEST(LfmviewCli, OutputPathProblemsAreIoErrorsFoundBeforeAnyWork) {
  const fs::path folder = scratch("output_paths");
  const std::string scene = smallTestCapture().lfm;
  const std::string no_device = " --device no-such-device-anywhere";
  expectRefused(" --screenshot " + folder.string() + " " + scene + no_device, 4, "is a folder, not a file", {});
  expectRefused(" --screenshot " + (folder / "absent" / "s.png").string() + " " + scene + no_device, 4,
                "its folder '" + (folder / "absent").string() + "' does not exist", {});
  expectRefused(" --benchmark " + scene + " --plot " + (folder / "absent" / "p.png").string() + no_device, 4,
                "does not exist", {});
  expectRefused(" --benchmark " + scene + " --csv " + folder.string() + "/" + no_device, 4, "does not name a file", {});
}

// The benchmark's outputs are one OutputBatch: killed at the first rename (step 8: json and csv
// each take create, one write, fsync and close first; atomic_file.h), every old output is intact.
// The next run removes the temps the killed one left and says so.
TEST(LfmviewCli, BenchmarkOutputsCommitTogether) {
  const fs::path folder = scratch("commit_together");
  const fs::path json = folder / "b.json", csv = folder / "b.csv";
  writeFile(json, "old json");
  writeFile(csv, "old csv");
  const std::string run = kLfmview + " --benchmark " + smallTestCapture().lfm + kTinyBenchmark + " --quiet --json " +
                          json.string() + " --csv " + csv.string();
  std::string log;
  EXPECT_NE(runCommand("LFM_TEST_KILL_AT_WRITE_STEP=8 " + run, &log), 0) << log;
  EXPECT_EQ(readFile(json), "old json");
  EXPECT_EQ(readFile(csv), "old csv");
  size_t temps = 0;
  for (const auto& entry : fs::directory_iterator(folder))
    temps += entry.path().filename().string().find(".tmp.") != std::string::npos;
  EXPECT_EQ(temps, 2u) << "a killed run leaves its temps";
  log.clear();
  EXPECT_EQ(runCommand(run + " --device no-such-device-anywhere", &log), 10) << log;
  EXPECT_NE(log.find("lfmview: removed '" + json.string() + ".tmp."), std::string::npos) << log;
  EXPECT_NE(log.find("lfmview: removed '" + csv.string() + ".tmp."), std::string::npos) << log;
  size_t left = 0;
  for (const auto& entry : fs::directory_iterator(folder))
    left += entry.path().filename().string().find(".tmp.") != std::string::npos;
  EXPECT_EQ(left, 0u);
}

// A 16384 x 16384 frame needs 7 GiB of targets: lavapipe (2 GiB heap) used to run into the GPU
// timeout after about a minute; such a frame is refused up front (exit 2) with the size and the
// limit. A device with the memory for it renders it.
TEST(LfmviewCli, FramesTooLargeForTheDeviceAreRefusedUpFront) {
  const fs::path folder = scratch("frame_sizes");
  const std::string scene = smallTestCapture().lfm;
  std::string log;
  const int code = runCommand(
      kLfmview + " --screenshot " + (folder / "big.png").string() + " " + scene + " --width 16384 --height 16384",
      &log);
  ASSERT_TRUE(code == 2 || code == 0) << log;
  if (code == 2) {
    EXPECT_NE(log.find("frame size 16384x16384 needs 7.00 GiB"), std::string::npos) << log;
    EXPECT_NE(log.find("device-local heap"), std::string::npos) << log;
    expectRefused(" --benchmark " + scene + " --width 16384 --height 16384", 2,
                  "--width/--height: frame size 16384x16384 needs", {});
  }
  // A camera may be wider than any device's largest image (32768 at most today; the loader takes
  // 65536); its photograph must have the same size.
  const fs::path image = folder / "wide.png";
  Image wide{40000, 1, std::vector<float>(40000 * 4, 0.5f)};
  ASSERT_TRUE(writePngSrgb(image.string(), wide).isOk());
  nlohmann::json cameras = nlohmann::json::parse(readFile(smallTestCapture().transforms_test));
  cameras["frames"][0]["w"] = 40000;
  cameras["frames"][0]["h"] = 1;
  cameras["frames"][0]["cx"] = 20000;
  cameras["frames"][0]["cy"] = 0.5;
  cameras["frames"][0]["file_path"] = image.string();
  cameras["frames"] = nlohmann::json::array({cameras["frames"][0]});
  const fs::path camera_file = folder / "wide.json";
  writeFile(camera_file, cameras.dump());
  expectRefused(" --screenshot " + (folder / "shot.png").string() + " " + scene + " --camera " + camera_file.string(),
                2, "frame size 40000x1 is outside 1x1", {});
}

}  // namespace
}  // namespace lfm::app
