#pragma once
// A small generated capture and its default conversion, shared by lfmview's process tests: made
// once per test process (lfmsynth + lfmconvert, about 5 s) in the test temp folder.

#include <string>

namespace lfm::app_testing {

struct TestCapture {
  std::string folder;           // lfmsynth output: mesh.glb, train/, test/, transforms_*.json
  std::string transforms_test;  // folder + "/transforms_test.json" (3 views, 96×96)
  std::string lfm;              // the default lfmconvert output (VQ+BC1, up to 3 terms)
};

// Fails the current test (and returns an empty capture) when a tool fails.
const TestCapture& smallTestCapture();

// Runs `command` through the shell; returns its exit status (−1 when it could not run) and puts
// stdout and stderr together into *output when given.
int runCommand(const std::string& command, std::string* output = nullptr);

}  // namespace lfm::app_testing
