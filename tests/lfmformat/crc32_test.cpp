#include "lfmformat/crc32.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <random>
#include <string_view>
#include <vector>

namespace {

std::span<const uint8_t> asBytes(std::string_view s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

TEST(Crc32, KnownAnswers) {
  EXPECT_EQ(lfm::crc32(asBytes("")), 0u);
  EXPECT_EQ(lfm::crc32(asBytes("123456789")), 0xCBF43926u);  // the CRC-32/ISO-HDLC check value
  EXPECT_EQ(lfm::crc32(asBytes("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

// Every length 0…300 exercises the 8-byte fast path, the tail loop and their seams; zlib is the
// independent reference.
TEST(Crc32, MatchesZlibAtEveryLengthAndSplit) {
  std::mt19937 rng(7);
  std::vector<uint8_t> data(300);
  for (uint8_t& b : data) b = uint8_t(rng());
  for (size_t n = 0; n <= data.size(); ++n) {
    uint32_t expected = uint32_t(::crc32(0L, data.data(), uInt(n)));
    ASSERT_EQ(lfm::crc32({data.data(), n}), expected) << "length " << n;
    size_t split = n / 3;
    ASSERT_EQ(lfm::crc32({data.data() + split, n - split}, lfm::crc32({data.data(), split})), expected);
  }
}

}  // namespace
