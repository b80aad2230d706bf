// lfmview's command line as a process: the command is the first argument only, so later
// arguments that look like commands are values or the command's own options.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/app_test_capture.h"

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

TEST(LfmviewCli, ACommandAfterTheFirstArgumentIsNotOne) {
  std::string log;
  EXPECT_EQ(runCommand(kLfmview + " scene.lfm --benchmark", &log), 2) << log;
  EXPECT_NE(log.find("unknown option '--benchmark'"), std::string::npos) << log;
  log.clear();
  EXPECT_EQ(runCommand(kLfmview + " --list-devices --benchmark", &log), 2) << log;
  EXPECT_NE(log.find("--list-devices takes only --validation"), std::string::npos) << log;
}

}  // namespace
}  // namespace lfm::app
