#pragma once
// Helpers the mesh tests share: a fresh temp folder per test and writing small input files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace lfm::mesh_test {

// An empty folder only this test uses (its name holds the test's name, the process and a counter),
// ending in '/'.
inline std::string freshTempFolder() {
  static int counter = 0;
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string folder = ::testing::TempDir() + "lfm_" + info->test_suite_name() + "_" + info->name() + "_" +
                             std::to_string(getpid()) + "_" + std::to_string(counter++);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder + "/";
}

// Writes bytes to path and returns path.
inline std::string writeFile(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  EXPECT_TRUE(out.good()) << path;
  return path;
}

}  // namespace lfm::mesh_test
