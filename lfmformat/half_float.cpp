#include "lfmformat/half_float.h"

#include <cstring>

namespace lfm {

float halfToFloat(uint16_t bits) {
  const uint32_t sign = uint32_t(bits >> 15) << 31, exponent = (bits >> 10) & 0x1F, mantissa = bits & 0x3FF;
  uint32_t out = sign;
  if (exponent == 31) {
    out |= 0x7F800000u | (mantissa << 13);  // infinity, NaN
  } else if (exponent != 0) {
    out |= ((exponent + 112u) << 23) | (mantissa << 13);
  } else if (mantissa != 0) {  // subnormal: normalise mantissa · 2^-24 into a float
    int shift = 0;
    uint32_t m = mantissa;
    while (!(m & 0x400)) {
      m <<= 1;
      ++shift;
    }
    out |= (uint32_t(113 - shift) << 23) | ((m & 0x3FF) << 13);
  }
  float value;
  std::memcpy(&value, &out, sizeof(value));
  return value;
}

uint16_t floatToHalf(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  const uint16_t sign = uint16_t((bits >> 16) & 0x8000);
  const uint32_t exponent = (bits >> 23) & 0xFF, mantissa = bits & 0x7FFFFF;
  if (exponent == 0xFF) return uint16_t(sign | 0x7C00 | (mantissa ? 0x200 | (mantissa >> 13) : 0));
  const int half_exponent = int(exponent) - 112;  // rebias 127 → 15
  if (half_exponent >= 31) return uint16_t(sign | 0x7C00);
  if (half_exponent <= 0) {
    // Subnormal half (or zero): the value in units of 2^-24, rounded to nearest even. Below
    // 2^-25 everything rounds to zero; the shift stays < 32 for exponents that get here.
    if (half_exponent < -10) return sign;
    const uint32_t full = mantissa | 0x800000;
    const int shift = 14 - half_exponent;
    uint32_t result = full >> shift;
    const uint32_t rest = full & ((1u << shift) - 1), halfway = 1u << (shift - 1);
    if (rest > halfway || (rest == halfway && (result & 1))) ++result;
    return uint16_t(sign | result);  // a carry into the exponent field is the right answer
  }
  uint32_t result = (uint32_t(half_exponent) << 10) | (mantissa >> 13);
  const uint32_t rest = mantissa & 0x1FFF;
  if (rest > 0x1000 || (rest == 0x1000 && (result & 1))) ++result;  // a carry may reach infinity: correct
  return uint16_t(sign | result);
}

}  // namespace lfm
