#include "lfmformat/geometry_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lfmformat/layout.h"
#include "lfmformat/reader.h"

namespace {

using lfm::ByteReader;
using lfm::ByteWriter;
using lfm::Geometry;

Geometry decode(const std::vector<uint8_t>& body, lfm::Status* status) {
  Geometry g;
  ByteReader in(body, 0, "GEOM");
  *status = lfm::decodeGeometry(in, {}, &g);
  return g;
}

std::vector<uint8_t> encode(const Geometry& g) {
  ByteWriter w;
  EXPECT_TRUE(lfm::encodeGeometry(g, w).isOk());
  return w.buffer();
}

// A shuffled grid with duplicated positions (as segment borders make), degenerate triangles and
// an unreferenced vertex: Draco must hand back exactly this order, not a deduplicated one.
Geometry awkwardMesh() {
  Geometry g;
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    float x = float(i % 7), y = float(i / 7);
    g.positions.insert(g.positions.end(), {x * 0.25f, y * 0.5f, float(rng() % 5) * 0.125f});
  }
  for (int i = 0; i < 10; ++i)  // exact duplicates of earlier vertices
    g.positions.insert(g.positions.end(), {g.positions[i * 3], g.positions[i * 3 + 1], g.positions[i * 3 + 2]});
  for (int t = 0; t < 80; ++t)
    g.indices.insert(g.indices.end(), {uint32_t(rng() % 59), uint32_t(rng() % 59), uint32_t(rng() % 59)});
  g.indices.insert(g.indices.end(), {4, 4, 4});   // fully degenerate
  g.indices.insert(g.indices.end(), {1, 51, 2});  // 51 duplicates 1's position
  return g;                                       // vertex 59 is never referenced
}

TEST(GeometryCodec, LosslessRoundTripKeepsVertexAndTriangleOrder) {
  Geometry g = awkwardMesh();
  lfm::Status status;
  Geometry back = decode(encode(g), &status);
  ASSERT_TRUE(status.isOk()) << status.toString();
  EXPECT_EQ(back, g);
}

TEST(GeometryCodec, QuantisedPositionsStayWithinOneStep) {
  Geometry g = awkwardMesh();
  g.position_quantization_bits = 11;
  lfm::Status status;
  Geometry back = decode(encode(g), &status);
  ASSERT_TRUE(status.isOk()) << status.toString();
  EXPECT_EQ(back.indices, g.indices);
  ASSERT_EQ(back.positions.size(), g.positions.size());
  // Draco quantises over the largest bounding-box side (here 1.5) into 2^11 - 1 steps. Rounding
  // alone would give half a step; Draco 1.5.5 is measured to be off by up to one whole step
  // (0.000733 here), so one step is the bound, and validate.cpp's segment-bounds slack
  // (1.5 steps) rests on it.
  const float step = 1.5f / float((1 << 11) - 1);
  for (size_t i = 0; i < g.positions.size(); ++i)
    EXPECT_NEAR(back.positions[i], g.positions[i], step * 1.001f) << "coordinate " << i;
}

TEST(GeometryCodec, HeaderCountsMustMatchDraco) {
  Geometry g = awkwardMesh();
  for (uint32_t offset : {0u, 4u}) {
    std::vector<uint8_t> body = encode(g);
    lfm::storeU32(&body[offset], lfm::loadU32(&body[offset]) - 1);
    lfm::Status status;
    decode(body, &status);
    EXPECT_FALSE(status.isOk());
    EXPECT_NE(status.message().find("header says"), std::string::npos) << status.message();
  }
}

TEST(GeometryCodec, RejectsGarbageStreamAndBadHeaderFields) {
  std::vector<uint8_t> body = encode(awkwardMesh());
  struct Case {
    uint32_t offset, value;
  } cases[] = {{0, 0}, {4, 0}, {8, 2}, {12, 21}, {24, 1}};
  for (const Case& c : cases) {
    std::vector<uint8_t> bad = body;
    lfm::storeU32(&bad[c.offset], c.value);
    lfm::Status status;
    decode(bad, &status);
    EXPECT_FALSE(status.isOk()) << "offset " << c.offset;
  }
  std::vector<uint8_t> garbage = body;
  for (size_t i = lfm::layout::kGeometryHeaderSize; i < garbage.size(); ++i) garbage[i] = uint8_t(i * 131);
  lfm::Status status;
  decode(garbage, &status);
  EXPECT_FALSE(status.isOk());
}

}  // namespace

namespace {

// The header's bit depth is a claim about the stream; a stream that disagrees is rejected, so
// that a re-written file keeps the precision the original had.
TEST(GeometryCodec, HeaderQuantisationMustMatchTheStream) {
  Geometry lossless = awkwardMesh();
  Geometry quantised = awkwardMesh();
  quantised.position_quantization_bits = 12;
  struct Case {
    Geometry* g;
    uint32_t claimed;
  } cases[] = {{&lossless, 8}, {&quantised, 0}, {&quantised, 11}};
  for (const Case& c : cases) {
    std::vector<uint8_t> body = encode(*c.g);
    lfm::storeU32(&body[12], c.claimed);
    lfm::Status status;
    decode(body, &status);
    ASSERT_FALSE(status.isOk()) << "claimed " << c.claimed;
    EXPECT_NE(status.message().find("but the Draco stream has"), std::string::npos) << status.message();
  }
}

}  // namespace

namespace {

// Found by the fuzzer (tests/fuzz/regressions/lfm_reader/quantised_tiny_range.bin): a quantised stream with
// positions near 1e-37, which Draco re-encodes 10^4 times off. The reader may accept the file;
// the writer must notice that it cannot store those positions and refuse.
TEST(GeometryCodec, WriterRefusesQuantisationDracoCannotHonour) {
  lfm::Result<std::vector<uint8_t>> input =
      lfm::readFileBytes(std::string(LFM_TEST_DATA_DIR) + "/fuzz/regressions/lfm_reader/quantised_tiny_range.bin");
  ASSERT_TRUE(input.isOk()) << input.status().toString();
  lfm::ReadOptions options;
  options.verify_checksums = (input.value()[0] & 1) == 0;  // the harness's mode byte
  lfm::Result<lfm::LfmFile> model = lfm::readLfm(std::span<const uint8_t>(input.value()).subspan(1), options);
  ASSERT_TRUE(model.isOk()) << model.status().toString();
  Geometry g = model.value().geometry;
  ASSERT_GT(g.position_quantization_bits, 0u);
  ByteWriter w;
  lfm::Status status = lfm::encodeGeometry(g, w);
  ASSERT_FALSE(status.isOk());
  EXPECT_EQ(status.code(), lfm::StatusCode::Unsupported);
  EXPECT_NE(status.message().find("lossless"), std::string::npos) << status.message();
  g.position_quantization_bits = 0;  // lossless keeps even these exactly
  lfm::Status lossless;
  EXPECT_EQ(decode(encode(g), &lossless), g);
  EXPECT_TRUE(lossless.isOk());
}

}  // namespace
