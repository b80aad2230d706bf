#pragma once
// Helpers the mesh tests share: a fresh temp folder per test and writing small input files.

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <string_view>

#include "capture_test_files.h"

namespace lfm::mesh_test {

// capture_test_files.h's fresh per-test folder, as a string ending in '/' (the mesh tests
// build paths by concatenation).
inline std::string freshTempFolder() { return testing_files::freshTempFolder().string() + "/"; }

// Writes bytes to path and returns path.
inline std::string writeFile(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  EXPECT_TRUE(out.good()) << path;
  return path;
}

}  // namespace lfm::mesh_test
