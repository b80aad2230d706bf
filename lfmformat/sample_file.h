#pragma once
// A small, complete, deterministic .lfm model built in code: an octahedron with frames, two
// segments, two PCA terms, and one atlas of each usage (BC1, RGBA8 and RGBA16F texels). It is
// the built-in demo file until the converter exists, the fuzzer's seed, and the tests' reference.
// Its texels are synthetic patterns, not a fitted light field.

#include "lfmformat/model.h"

namespace lfm {

LfmFile makeSampleLfm();

}  // namespace lfm
