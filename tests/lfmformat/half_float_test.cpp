// The half conversions against Eigen::half (a second, independent implementation that uses
// F16C where the CPU has it): exhaustively for half → float, and for float → half on every
// rounding boundary between neighbouring halves plus random bit patterns. Exact equality: a
// conversion is either right or wrong.

#include "lfmformat/half_float.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <random>

namespace lfm {
namespace {

uint16_t eigenHalf(float v) { return Eigen::numext::bit_cast<uint16_t>(Eigen::half(v)); }
float eigenFloat(uint16_t h) { return float(Eigen::numext::bit_cast<Eigen::half>(h)); }

uint32_t bitsOf(float v) {
  uint32_t b;
  std::memcpy(&b, &v, 4);
  return b;
}

TEST(HalfFloat, EveryHalfConvertsExactly) {
  for (uint32_t h = 0; h < 0x10000; ++h) {
    const float ours = halfToFloat(uint16_t(h)), eigen = eigenFloat(uint16_t(h));
    if (std::isnan(eigen)) {
      EXPECT_TRUE(std::isnan(ours)) << std::hex << h;
    } else {
      EXPECT_EQ(bitsOf(ours), bitsOf(eigen)) << std::hex << h;
    }
  }
}

TEST(HalfFloat, RoundTripsEveryHalf) {
  for (uint32_t h = 0; h < 0x10000; ++h) {
    const float f = halfToFloat(uint16_t(h));
    if (std::isnan(f)) {
      EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(f))));
    } else {
      EXPECT_EQ(floatToHalf(f), h) << std::hex << h;
    }
  }
}

TEST(HalfFloat, RoundsLikeEigenAtEveryTieAndAroundIt) {
  // The midpoint between neighbouring halves, one float below and above it: ties go to even.
  for (uint32_t h = 0; h < 0x7BFF; ++h) {
    for (float sign : {1.0f, -1.0f}) {
      const double mid = 0.5 * (double(halfToFloat(uint16_t(h))) + double(halfToFloat(uint16_t(h + 1))));
      const float tie = sign * float(mid);
      for (float v : {tie, std::nextafter(tie, 0.0f), std::nextafter(tie, sign * INFINITY)}) {
        EXPECT_EQ(floatToHalf(v), eigenHalf(v)) << v;
      }
    }
  }
}

TEST(HalfFloat, RandomBitPatternsOverflowUnderflowAndNan) {
  std::mt19937 random(7);
  for (int i = 0; i < 2'000'000; ++i) {
    const uint32_t bits = uint32_t(random());
    float v;
    std::memcpy(&v, &bits, 4);
    if (std::isnan(v)) {
      EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(v))));
    } else {
      ASSERT_EQ(floatToHalf(v), eigenHalf(v)) << v;
    }
  }
  EXPECT_EQ(floatToHalf(65504.0f), 0x7BFF);
  EXPECT_EQ(floatToHalf(65520.0f), 0x7C00);  // the first value that rounds past the largest half
  EXPECT_EQ(floatToHalf(-1e30f), 0xFC00);
  EXPECT_EQ(floatToHalf(std::ldexp(1.0f, -25)), 0);  // a tie between 0 and the least subnormal
  EXPECT_EQ(floatToHalf(std::ldexp(1.5f, -25)), 1);
  EXPECT_EQ(floatToHalf(-0.0f), 0x8000);
}

}  // namespace
}  // namespace lfm
