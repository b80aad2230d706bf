// Every cross-chunk rule of docs/lfm-format.md rejects a model that breaks it, with a message
// that says which rule.

#include "lfmformat/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "lfmformat/sample_file.h"

namespace {

using lfm::LfmFile;

void expectRejected(const std::function<void(LfmFile&)>& breakIt, const std::string& expected_text) {
  LfmFile f = lfm::makeSampleLfm();
  breakIt(f);
  lfm::Status s = lfm::validateModel(f);
  ASSERT_FALSE(s.isOk()) << "expected: " << expected_text;
  EXPECT_EQ(s.code(), lfm::StatusCode::InvalidData);
  EXPECT_NE(s.message().find(expected_text), std::string::npos) << s.message();
}

TEST(Validate, SampleIsValid) { EXPECT_TRUE(lfm::validateModel(lfm::makeSampleLfm()).isOk()); }

TEST(Validate, Geometry) {
  expectRejected([](LfmFile& f) { f.geometry.indices[7] = 6; }, "is not below vertex_count 6");
  expectRejected([](LfmFile& f) { f.geometry.positions[4] = NAN; }, "vertex 1 is not finite");
  expectRejected([](LfmFile& f) { f.geometry.indices.clear(); }, "triangle_count 0");
}

TEST(Validate, Frames) {
  expectRejected([](LfmFile& f) { f.frames.pop_back(); }, "expected GEOM's 6");
  expectRejected([](LfmFile& f) { f.frames[2].tangent.x *= 1.01f; }, "vertex 2: frame is not");
  expectRejected([](LfmFile& f) { std::swap(f.frames[3].tangent, f.frames[3].bitangent); }, "right-handed");
  expectRejected([](LfmFile& f) { f.frames.clear(); }, "FRAM: missing");
}

TEST(Validate, Segments) {
  expectRejected([](LfmFile& f) { f.segments[1].first_triangle = 3; }, "first_triangle 3, expected 4");
  expectRejected([](LfmFile& f) { f.segments[1].triangle_count = 3; }, "cover 7 of 8");
  expectRejected([](LfmFile& f) { f.segments[1].triangle_count = 5; }, "run past triangle_count");
  expectRejected([](LfmFile& f) { f.segments[0].bounds_max.z = 0.5f; }, "bounds do not contain vertex 4");
  expectRejected([](LfmFile& f) { f.segments[0].bounds_min.x = 2; }, "min <= max");
  expectRejected([](LfmFile& f) { f.segments[0].term_count = 3; }, "exceeds the file's 2 terms");
  // The lower segment is matte (one term); giving one of its triangles a second-term map breaks it.
  expectRejected([](LfmFile& f) { f.surface_refs[(8 + 5) * 3] = {1, 0}; }, "beyond the segment's term_count 1");
}

TEST(Validate, TermsAndAtlases) {
  expectRejected([](LfmFile& f) { f.terms[1].view_resolution = 0; }, "term 2: view_resolution");
  expectRejected([](LfmFile& f) { f.terms[0].surface.bias[1] = INFINITY; }, "scale/bias must be finite");
  expectRejected([](LfmFile& f) { f.atlases[1].width = 30; }, "multiples of 4");
  expectRejected([](LfmFile& f) { f.atlases[0].tile_count = 17; }, "tile_count 17, expected 1 … 16");
  expectRejected([](LfmFile& f) { f.atlases[0].gutter = 2; }, "gutter 2");
  expectRejected([](LfmFile& f) { f.atlases[0].texels.pop_back(); }, "texel bytes, expected 1024");
  expectRejected([](LfmFile& f) { f.atlases[1].tile_scale_bias.pop_back(); }, "0 or tile_count");
  expectRejected([](LfmFile& f) { f.atlases[2].texels[10] = 0x00, f.atlases[2].texels[11] = 0x7C; }, "NaN or infinite");
}

TEST(Validate, TileReferences) {
  expectRejected([](LfmFile& f) { f.diffuse[3] = {7, 0}; }, "atlas 7 is not below the atlas count 3");
  expectRejected([](LfmFile& f) { f.diffuse[3] = {1, 0}; }, "wrong kind of map");
  expectRejected([](LfmFile& f) { f.view_refs[2] = {2, 4}; }, "tile 4 is not below atlas 2's tile_count 4");
  expectRejected([](LfmFile& f) { f.view_refs[2].tile = lfm::TileRef::kNone; }, "tile 4294967295");
  expectRejected([](LfmFile& f) { f.surface_refs.pop_back(); }, "references, expected 48");
  expectRejected([](LfmFile& f) { f.diffuse.pop_back(); }, "references, expected 8");
}

}  // namespace
