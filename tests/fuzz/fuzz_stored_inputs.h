#pragma once
// Runs a harness over the inputs kept in the tree for its target: tests/fuzz/regressions/<target>/
// (every input the fuzzer once failed on) and tests/fuzz/corpus/<target>/ (the committed seeds),
// so that the normal test suite keeps fixed bugs fixed without a fuzzing build. Harnesses abort
// on a violated invariant, which fails the test run.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "lfmformat/reader.h"

namespace lfm::fuzz {

using Harness = int (*)(const uint8_t* data, size_t size);

inline void expectEveryStoredInputPasses(const std::string& target, Harness harness) {
  const std::filesystem::path fuzz_folder = std::filesystem::path(LFM_TEST_DATA_DIR) / "fuzz";
  size_t count = 0;
  for (const char* kind : {"regressions", "corpus"}) {
    const std::filesystem::path folder = fuzz_folder / kind / target;
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      Result<std::vector<uint8_t>> bytes = readFileBytes(entry.path().string());
      ASSERT_TRUE(bytes.isOk()) << bytes.status().toString();
      SCOPED_TRACE(entry.path().string());
      EXPECT_EQ(harness(bytes.value().data(), bytes.value().size()), 0);
      ++count;
    }
  }
  EXPECT_GE(count, 1u) << "no stored inputs for " << target;
}

}  // namespace lfm::fuzz
