// FRMC's frame codes (lfmformat/frame_codec.h): stored frames are fixed points, canonical,
// orthonormal within the spec's 1e-3, close to the frame they stand for, and what a file hands
// back bit for bit.

#include "lfmformat/frame_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lfm_test_files.h"
#include "lfmformat/layout.h"
#include "lfmformat/reader.h"
#include "lfmformat/sample_file.h"

namespace {

using lfm::Vec3;
using lfm::VertexFrame;

float dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 normalize(Vec3 v) {
  const float n = std::sqrt(dot(v, v));
  return {v.x / n, v.y / n, v.z / n};
}

// A random right-handed orthonormal frame; some exactly on axes and octahedron folds.
VertexFrame randomFrame(std::mt19937& rng) {
  std::normal_distribution<float> g;
  Vec3 n = normalize({g(rng), g(rng), g(rng)});
  switch (rng() % 8) {
    case 0: n = {0, 0, (rng() & 1) ? 1.0f : -1.0f}; break;
    case 1: n = normalize({g(rng), g(rng), 0}); break;  // on the fold (z = 0)
    case 2: n = normalize({0, g(rng), (rng() & 1) ? -1e-7f : 1e-7f}); break;
    default: break;
  }
  Vec3 t = normalize(cross(normalize({g(rng), g(rng), g(rng)}), n));
  return {t, cross(n, t), n};
}

double angle(const Vec3& a, const Vec3& b) {
  return std::atan2(std::sqrt(double(dot(cross(a, b), cross(a, b)))), double(dot(a, b)));
}

bool orthonormal(const VertexFrame& f) {
  const float tol = lfm::layout::kFrameTolerance;
  const Vec3* axes[3] = {&f.tangent, &f.bitangent, &f.normal};
  for (const Vec3* a : axes)
    if (std::fabs(dot(*a, *a) - 1.0f) > tol) return false;
  return std::fabs(dot(f.tangent, f.bitangent)) <= tol && std::fabs(dot(f.tangent, f.normal)) <= tol &&
         std::fabs(dot(f.bitangent, f.normal)) <= tol && dot(cross(f.tangent, f.bitangent), f.normal) > 0;
}

TEST(FrameCodec, StoredFramesAreCanonicalFixedPointsNearTheOriginal) {
  std::mt19937 rng(7);
  double worst_normal = 0, worst_tangent = 0, worst_orthogonality = 0;
  for (int i = 0; i < 200000; ++i) {
    const VertexFrame f = randomFrame(rng);
    const lfm::FrameCode code = lfm::storedFrameCode(f);
    ASSERT_TRUE(lfm::isCanonicalFrameCode(code)) << i;
    const VertexFrame s = lfm::storedFrame(f);
    ASSERT_TRUE(s == lfm::decodeFrameCode(code));
    ASSERT_TRUE(lfm::storedFrame(s) == s) << i;  // idempotent, bit for bit
    ASSERT_TRUE(orthonormal(s)) << i;
    worst_normal = std::max(worst_normal, angle(f.normal, s.normal));
    worst_tangent = std::max(worst_tangent, angle(f.tangent, s.tangent));
    worst_orthogonality = std::max(worst_orthogonality, double(std::fabs(dot(s.tangent, s.normal))));
  }
  // Octahedral steps of 1/32767 (measured worst 6.3e-5 rad, where the octahedron's faces are
  // most stretched); the tangent's diamond steps of 1/16384 add ≲ 1e-4 rad to that.
  EXPECT_LT(worst_normal, 7e-5);
  EXPECT_LT(worst_tangent, 2e-4);
  EXPECT_LT(worst_orthogonality, 1e-5);
  RecordProperty("worst_normal_rad", std::to_string(worst_normal));
  RecordProperty("worst_tangent_rad", std::to_string(worst_tangent));
}

TEST(FrameCodec, CodeZeroTangentIsTheReferenceFrame) {
  const Vec3 n = normalize({0.3f, -0.2f, 0.9f});
  const VertexFrame ref = lfm::referenceFrame(lfm::storedFrame(lfm::referenceFrame(n)).normal);
  const VertexFrame s = lfm::storedFrame(ref);
  EXPECT_EQ(lfm::storedFrameCode(ref).tangent, 0);
  EXPECT_TRUE(s == ref);
}

TEST(FrameCodec, NonCanonicalAndOutOfRangeCodesAreRefused) {
  EXPECT_FALSE(lfm::isCanonicalFrameCode({65535, 32767, 0}));
  EXPECT_FALSE(lfm::isCanonicalFrameCode({32767, 65535, 0}));
  // The octahedron's folded corners coincide: codes (0, 0) and (65534, 65534) both decode to
  // the normal (0, 0, −1). Only one of them can be canonical.
  const bool a = lfm::isCanonicalFrameCode({0, 0, 0}), b = lfm::isCanonicalFrameCode({65534, 65534, 0});
  EXPECT_TRUE(lfm::decodeFrameCode({0, 0, 0}).normal == lfm::decodeFrameCode({65534, 65534, 0}).normal);
  EXPECT_NE(a, b);
}

// What a file stores is exactly storedFrame: write → read is bit-identical, and so is a second
// write of what was read (the bytes too).
TEST(FrameCodec, FileHandsBackStoredFramesBitForBit) {
  std::mt19937 rng(11);
  lfm::LfmFile model = lfm::makeSampleLfm();
  for (VertexFrame& f : model.frames) f = lfm::storedFrame(randomFrame(rng));
  const std::vector<uint8_t> bytes = lfm::test::bytesOf(model);
  ASSERT_EQ(lfm::test::rawChunks(bytes)[2].type, lfm::layout::kTagFramesCompact);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  EXPECT_TRUE(back.value().frames == model.frames);
  EXPECT_TRUE(back.value() == model);
  EXPECT_EQ(lfm::test::bytesOf(back.value()), bytes);
}

// A frame FRMC cannot hold exactly is written as f32 FRAM: writing never changes a model.
TEST(FrameCodec, FramesNotStoredExactlyAreWrittenLossless) {
  std::mt19937 rng(13);
  lfm::LfmFile model = lfm::makeSampleLfm();
  model.frames[3] = randomFrame(rng);
  ASSERT_FALSE(lfm::storedFrame(model.frames[3]) == model.frames[3]);
  const std::vector<uint8_t> bytes = lfm::test::bytesOf(model);
  bool has_fram = false;
  for (const lfm::test::RawChunk& c : lfm::test::rawChunks(bytes)) has_fram |= c.type == lfm::layout::kTagFrames;
  EXPECT_TRUE(has_fram);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  EXPECT_TRUE(back.value() == model);
}

}  // namespace
