#pragma once
// SplitMix64 (Steele, Lea and Flood 2014): the project's seeded generator wherever results must
// be the same bits on every platform and standard library (std:: distributions are not).

#include <cstdint>

namespace lfm {

// Advances state and returns the next 64 random bits.
inline uint64_t splitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The same mix as a stateless hash of x (the first output of a generator seeded with x).
inline uint64_t splitMix64Hash(uint64_t x) { return splitMix64(x); }

}  // namespace lfm
