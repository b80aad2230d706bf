#include "app/app_test_capture.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>

namespace lfm::app_testing {

int runCommand(const std::string& command, std::string* output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    if (output) output->append(buffer.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const TestCapture& smallTestCapture() {
  static TestCapture capture;
  static bool made = false;
  if (made) return capture;
  const std::filesystem::path folder =
      std::filesystem::path(::testing::TempDir()) / ("lfmview_capture_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::string log;
  const std::string synth = std::string(LFMSYNTH_PATH) +
                            " --scene chess --segments 16 --views 32 --test-views 3 --size 96x96 --spp 4"
                            " --test-spp 4 --quiet"  // the references this suite was written against
                            " --out " +
                            folder.string();
  if (runCommand(synth, &log) != 0) {
    ADD_FAILURE() << synth << "\n" << log;
    return capture;
  }
  const std::string convert = std::string(LFMCONVERT_PATH) + " --quiet --mesh " + (folder / "mesh.glb").string() +
                              " --cameras " + (folder / "transforms_train.json").string() + " --out " +
                              (folder / "scene.lfm").string() +
                              " --quality off";  // the thresholds' file, which this suite was written against
  if (runCommand(convert, &log) != 0) {
    ADD_FAILURE() << convert << "\n" << log;
    return capture;
  }
  capture.folder = folder.string();
  capture.transforms_test = (folder / "transforms_test.json").string();
  capture.lfm = (folder / "scene.lfm").string();
  made = true;
  return capture;
}

}  // namespace lfm::app_testing
