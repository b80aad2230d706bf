// Every input the fuzzer once failed on (tests/fuzz/regressions/) runs through the harness's
// own checks in the normal test suite, so a fixed bug stays fixed without a fuzzing build.

#include <gtest/gtest.h>

#include <filesystem>

#include "lfmformat/reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

TEST(FuzzRegressions, EveryStoredInputPassesTheHarness) {
  const std::filesystem::path folder = std::filesystem::path(LFM_TEST_DATA_DIR) / "fuzz" / "regressions";
  size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    lfm::Result<std::vector<uint8_t>> bytes = lfm::readFileBytes(entry.path().string());
    ASSERT_TRUE(bytes.isOk()) << bytes.status().toString();
    SCOPED_TRACE(entry.path().filename().string());
    EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.value().data(), bytes.value().size()), 0);  // aborts on failure
    ++count;
  }
  EXPECT_GE(count, 1u);
}

}  // namespace
