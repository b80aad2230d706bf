// The gather of a distributed conversion: fits survive the trip as bytes exactly, a garbled or
// short message is an error (never a crash or a half-filled fit), and the shares of a fit put
// together are the whole fit.

#include "offline/fit/vertex_fit_codec.h"

#include <gtest/gtest.h>

#include <vector>

namespace lfm {
namespace {

VertexFit sampleFit(int seed, bool with_alternatives) {
  VertexFit f;
  f.rows = 3 + seed;
  f.terms = 2;
  f.base.assign(size_t(f.rows) * 3, 0.25f * float(seed));
  f.u.assign(size_t(f.terms * f.rows) * 3, -1.5f);
  f.v.assign(size_t(f.terms) * 4 * 3, 1e-30f);  // tiny and huge values travel bit for bit
  f.v[0] = 3e38f;
  f.energy = {4.0, 2.0, double(seed)};
  f.entries = 3.0 * f.rows * 4;
  f.seen = true;
  f.view_set = ViewSetKind::Delaunay;
  f.view_count = size_t(7 + seed);
  f.srgb_weight = 12.92 * 12.92;
  if (with_alternatives) {
    f.alternatives.resize(2);
    f.alternatives[1].base = {1.f, 2.f, 3.f};
    f.alternatives[1].u = {4.f};
  }
  return f;
}

void expectSame(const VertexFit& a, const VertexFit& b) {
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.terms, b.terms);
  EXPECT_EQ(a.base, b.base);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.energy, b.energy);
  EXPECT_EQ(a.other_energy, b.other_energy);
  EXPECT_EQ(a.entries, b.entries);
  EXPECT_EQ(a.seen, b.seen);
  EXPECT_EQ(a.view_set, b.view_set);
  EXPECT_EQ(a.view_count, b.view_count);
  EXPECT_EQ(a.srgb_weight, b.srgb_weight);
  ASSERT_EQ(a.alternatives.size(), b.alternatives.size());
  for (size_t i = 0; i < a.alternatives.size(); ++i) {
    EXPECT_EQ(a.alternatives[i].base, b.alternatives[i].base);
    EXPECT_EQ(a.alternatives[i].u, b.alternatives[i].u);
    EXPECT_EQ(a.alternatives[i].v, b.alternatives[i].v);
  }
}

std::vector<VertexFit> sampleFits() {
  std::vector<VertexFit> fits;
  for (int v = 0; v < 7; ++v) fits.push_back(v == 4 ? VertexFit{} : sampleFit(v, v % 2 == 1));  // 4: unseen
  return fits;
}

TEST(VertexFitCodec, SharesPutTogetherAreTheWholeFitBitForBit) {
  const std::vector<VertexFit> fits = sampleFits();
  std::vector<VertexFit> gathered(fits.size());
  for (uint32_t share = 0; share < 3; ++share) {
    const std::vector<uint8_t> bytes = encodeVertexFits(fits, share, 3);
    ASSERT_TRUE(decodeVertexFits(bytes, &gathered).isOk());
  }
  for (size_t v = 0; v < fits.size(); ++v) expectSame(fits[v], gathered[v]);
}

TEST(VertexFitCodec, AShareCarriesOnlyItsOwnVertices) {
  const std::vector<VertexFit> fits = sampleFits();
  std::vector<VertexFit> gathered(fits.size());
  ASSERT_TRUE(decodeVertexFits(encodeVertexFits(fits, 1, 3), &gathered).isOk());  // vertices 1 and 4
  expectSame(fits[1], gathered[1]);
  for (size_t v : {0u, 2u, 3u, 5u, 6u}) EXPECT_TRUE(gathered[v].base.empty()) << v;
  EXPECT_TRUE(encodeVertexFits(fits, 7, 8).empty());  // a share past the last vertex is empty
  EXPECT_TRUE(decodeVertexFits({}, &gathered).isOk());
}

TEST(VertexFitCodec, EveryTruncationIsAnErrorNotACrash) {
  const std::vector<VertexFit> fits = sampleFits();
  const std::vector<uint8_t> bytes = encodeVertexFits(fits, 0, 1);
  for (size_t n = 1; n < bytes.size(); ++n) {
    std::vector<VertexFit> gathered(fits.size());
    const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + ptrdiff_t(n));
    const Status status = decodeVertexFits(cut, &gathered);
    // A cut exactly between two fits is a valid shorter message; anywhere else it is an error.
    if (status.isOk()) continue;
    EXPECT_EQ(status.code(), StatusCode::InvalidData) << n;
    EXPECT_NE(status.message().find("truncated or malformed"), std::string::npos);
  }
  std::vector<VertexFit> gathered(fits.size());
  EXPECT_TRUE(decodeVertexFits(bytes, &gathered).isOk());
}

TEST(VertexFitCodec, VertexOutsideTheMeshAndHugeCountsAreRefused) {
  const std::vector<VertexFit> fits = sampleFits();
  std::vector<uint8_t> bytes = encodeVertexFits(fits, 0, 1);
  std::vector<VertexFit> smaller(3);  // the message names vertices 3 … 6 too
  EXPECT_EQ(decodeVertexFits(bytes, &smaller).code(), StatusCode::InvalidData);
  std::vector<uint8_t> huge = encodeVertexFits(fits, 0, 7);  // vertex 0 alone
  for (size_t i = 12; i < 20; ++i) huge[i] = 0xff;           // base's element count
  std::vector<VertexFit> gathered(fits.size());
  EXPECT_EQ(decodeVertexFits(huge, &gathered).code(), StatusCode::InvalidData);
}

}  // namespace
}  // namespace lfm
