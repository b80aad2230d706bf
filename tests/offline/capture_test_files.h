#pragma once
// Helpers for the capture-input tests (cameras, images): a fresh folder per test and small
// input files written into it.

#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "offline/capture/image.h"

namespace lfm::testing_files {

// A new, empty folder under testing::TempDir(), unique per process and call, named after the test.
inline std::filesystem::path freshTempFolder() {
  static std::atomic<int> counter{0};
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info ? info->test_suite_name() : "suite") + "_" + (info ? info->name() : "test") +
                     "_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
  std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline void writeTextFile(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream file(path, std::ios::binary);
  file << text;
  ASSERT_TRUE(file.good()) << path;
}

// A width × height mid-grey opaque PNG at path (folders created as needed).
inline void writeGreyPng(const std::filesystem::path& path, uint32_t width, uint32_t height) {
  std::filesystem::create_directories(path.parent_path());
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(size_t(width) * height * 4, 0.5f);
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 1;
  Status status = writePngSrgb(path.string(), image);
  ASSERT_TRUE(status.isOk()) << status.toString();
}

}  // namespace lfm::testing_files
