#include "lfmformat/byte_cursor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using lfm::ByteReader;

TEST(ByteReader, ReadsLittleEndianFields) {
  const uint8_t bytes[] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C, 0x0D, 0x0E};
  ByteReader in(bytes, 0, "TEST");
  uint16_t a;
  uint32_t b;
  uint64_t c;
  ASSERT_TRUE(in.readU16("a", &a).isOk());
  ASSERT_TRUE(in.readU32("b", &b).isOk());
  ASSERT_TRUE(in.readU64("c", &c).isOk());
  EXPECT_EQ(a, 0x0201);
  EXPECT_EQ(b, 0x06050403u);
  EXPECT_EQ(c, 0x0E0D0C0B0A090807ull);
  EXPECT_EQ(in.remaining(), 0u);
}

TEST(ByteReader, ReadPastEndNamesChunkOffsetAndField) {
  const uint8_t bytes[6] = {};
  ByteReader in(bytes, 1000, "SEGM");
  uint32_t v;
  ASSERT_TRUE(in.readU32("first", &v).isOk());
  lfm::Status s = in.readU32("second", &v);
  ASSERT_FALSE(s.isOk());
  EXPECT_EQ(s.code(), lfm::StatusCode::InvalidData);
  EXPECT_NE(s.message().find("SEGM at offset 1004"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("second"), std::string::npos) << s.message();
  EXPECT_EQ(in.position(), 4u);  // a failed read consumes nothing
}

TEST(ByteReader, HugeSizesFailWithoutOverflow) {
  const uint8_t bytes[8] = {};
  ByteReader in(bytes, 0, "TEST");
  std::span<const uint8_t> view;
  EXPECT_FALSE(in.readBytes("x", std::numeric_limits<uint64_t>::max(), &view).isOk());
  EXPECT_FALSE(in.skip("x", 9).isOk());
  EXPECT_FALSE(in.seek("x", 9).isOk());
  EXPECT_TRUE(in.seek("x", 8).isOk());
}

TEST(ByteReader, RejectsNonFiniteFloats) {
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()}) {
    uint8_t bytes[4];
    std::memcpy(bytes, &bad, 4);
    ByteReader in(bytes, 0, "TERM");
    float out = 0;
    EXPECT_FALSE(in.readFiniteF32("scale", &out).isOk());
  }
  const float denormal = std::numeric_limits<float>::denorm_min();
  uint8_t bytes[4];
  std::memcpy(bytes, &denormal, 4);
  ByteReader in(bytes, 0, "TERM");
  float out = 0;
  EXPECT_TRUE(in.readFiniteF32("scale", &out).isOk());
  EXPECT_EQ(out, denormal);
}

TEST(ByteReader, ReservedMustBeZeroUnlessNewerMinor) {
  const uint8_t bytes[4] = {1, 0, 0, 0};
  ByteReader strict(bytes, 0, "TEST");
  EXPECT_FALSE(strict.readReservedU32("reserved", false).isOk());
  ByteReader lenient(bytes, 0, "TEST");
  EXPECT_TRUE(lenient.readReservedU32("reserved", true).isOk());
}

TEST(CheckedMath, DetectsOverflow) {
  uint64_t out = 0;
  EXPECT_TRUE(lfm::checkedMul(1ull << 31, 1ull << 32, &out));
  EXPECT_EQ(out, 1ull << 63);
  EXPECT_FALSE(lfm::checkedMul(1ull << 32, 1ull << 32, &out));
  EXPECT_FALSE(lfm::checkedAdd(~0ull, 1, &out));
  EXPECT_TRUE(lfm::checkedAdd(~0ull - 1, 1, &out));
}

}  // namespace
