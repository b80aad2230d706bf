#pragma once
// IEEE 754 binary16 ("half") conversions: the project's one definition. RGBA16F atlases store
// halves (little-endian), the renderer reads back an RGBA16F accumulation, and the converter
// rounds maps to what those atlases can hold.

#include <cstdint>

namespace lfm {

// Exact: every half is a float. Subnormals, ±0, ±infinity and NaN (payload kept) included.
float halfToFloat(uint16_t bits);

// Round to nearest, ties to even, as the F16C instructions and Eigen::half do. Values beyond
// the largest half (65504, after rounding) become ±infinity; NaN stays NaN (quiet).
uint16_t floatToHalf(float value);

}  // namespace lfm
