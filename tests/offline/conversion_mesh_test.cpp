#include "offline/fit/conversion_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "convert_test_scenes.h"
#include "lfmformat/frame_codec.h"
#include "lfmformat/geometry_codec.h"

namespace lfm {
namespace {

float dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The FRAM chunk's rule (1e-3) is what the reader enforces; the construction is exact up to a few
// float ulps, so the test holds it to 1e-5.
void expectOrthonormalRightHanded(const VertexFrame& f) {
  EXPECT_NEAR(dot(f.tangent, f.tangent), 1.0f, 1e-5f);
  EXPECT_NEAR(dot(f.bitangent, f.bitangent), 1.0f, 1e-5f);
  EXPECT_NEAR(dot(f.tangent, f.bitangent), 0.0f, 1e-5f);
  EXPECT_NEAR(dot(f.tangent, f.normal), 0.0f, 1e-5f);
  EXPECT_NEAR(dot(f.bitangent, f.normal), 0.0f, 1e-5f);
  const Vec3 z = cross(f.tangent, f.bitangent);
  EXPECT_NEAR(dot(z, f.normal), 1.0f, 1e-5f);
}

TEST(ConversionMesh, FramesAreOrthonormalAndRightHandedForEveryNormal) {
  std::mt19937 rng(7);
  std::normal_distribution<float> gauss;
  std::vector<Vec3> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0.0f, -0.9999999f}};
  // Near the z = -1 branch cut, where a naive basis loses precision.
  normals.push_back({1e-4f, 0, -std::sqrt(1 - 1e-8f)});
  for (int i = 0; i < 1000; ++i) normals.push_back({gauss(rng), gauss(rng), gauss(rng)});
  for (Vec3 n : normals) {
    const float length = std::sqrt(dot(n, n));
    n = {n.x / length, n.y / length, n.z / length};
    SCOPED_TRACE(testing::Message() << n.x << " " << n.y << " " << n.z);
    expectOrthonormalRightHanded(frameFromNormal(n));
  }
}

TEST(ConversionMesh, WeldsByPositionIgnoringNormalsAndUvs) {
  // Two triangles of a flat square with split vertices along the diagonal (a UV seam).
  TriangleMesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, /* second copy: */ 0, 0, 0, 1, 1, 0, 0, 1, 0};
  mesh.indices = {0, 1, 2, 3, 4, 5};
  const ConversionMesh c = prepareConversionMesh(mesh);
  EXPECT_EQ(c.vertexCount(), 4u);
  EXPECT_EQ(c.vertices_welded, 2u);
  EXPECT_EQ(c.triangleCount(), 2u);
  // The diagonal's two vertices now have a ring of both triangles.
  const uint32_t diagonal_vertex = c.geometry.indices[0];  // vertex 0, shared
  EXPECT_EQ(c.ring_offsets[diagonal_vertex + 1] - c.ring_offsets[diagonal_vertex], 2u);
  for (const VertexFrame& f : c.frames) EXPECT_NEAR(f.normal.z, 1.0f, 1e-6f);
}

TEST(ConversionMesh, DropsTrianglesThatWeldingCollapses) {
  TriangleMesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0};  // vertex 3 duplicates vertex 1
  mesh.indices = {0, 1, 2, 0, 1, 3};                      // the second collapses to an edge
  const ConversionMesh c = prepareConversionMesh(mesh);
  EXPECT_EQ(c.triangleCount(), 1u);
  EXPECT_EQ(c.triangles_dropped, 1u);
  EXPECT_EQ(c.vertexCount(), 3u);
}

TEST(ConversionMesh, ZeroAreaTriangleKeepsFiniteFramesAndZeroFaceNormal) {
  TriangleMesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 2, 0, 0};  // collinear corners
  mesh.indices = {0, 1, 2};
  const ConversionMesh c = prepareConversionMesh(mesh);
  ASSERT_EQ(c.triangleCount(), 1u);
  EXPECT_EQ(c.face_normals[0], 0.0f);
  EXPECT_EQ(c.face_normals[2], 0.0f);
  for (const VertexFrame& f : c.frames) expectOrthonormalRightHanded(f);
}

TEST(ConversionMesh, RingsListEveryCornerOnce) {
  const ConversionMesh c = prepareConversionMesh(convert_testing::planeGrid(4));
  ASSERT_EQ(c.ring_offsets.back(), c.geometry.indices.size());
  std::vector<int> seen(c.geometry.indices.size(), 0);
  for (uint32_t v = 0; v < c.vertexCount(); ++v) {
    for (uint32_t r = c.ring_offsets[v]; r < c.ring_offsets[v + 1]; ++r) {
      const RingCorner& corner = c.ring[r];
      EXPECT_EQ(c.geometry.indices[corner.triangle * 3 + corner.corner], v);
      ++seen[corner.triangle * 3 + corner.corner];
    }
  }
  for (int count : seen) EXPECT_EQ(count, 1);
}

// The converter fits to the positions and frames the .lfm file will hand back: its positions are
// on Draco's grid at kConversionPositionBits and a fixed point of it (Draco decodes them bit for
// bit, also after the triangles are reordered and border vertices duplicated, as segmentation
// does), and its frames are stored frames.
TEST(ConversionMesh, PositionsAndFramesAreWhatTheFileStores) {
  TriangleMesh mesh = convert_testing::planeGrid(12);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> jitter(-0.013f, 0.017f);
  for (float& p : mesh.positions) p = p * 1.37f + jitter(rng) + 0.3f;  // irregular, off the origin
  const ConversionMesh m = prepareConversionMesh(mesh);
  ASSERT_EQ(m.geometry.position_quantization_bits, kConversionPositionBits);
  Result<Geometry> stored = storedGeometry(m.geometry);
  ASSERT_TRUE(stored.isOk()) << stored.status().toString();
  EXPECT_TRUE(stored.value() == m.geometry);
  // Moved by at most half a grid step along each axis (plus float rounding).
  const float step = positionExtent(m.geometry) / float((1u << kConversionPositionBits) - 1);
  float worst = 0;
  for (size_t i = 0; i < m.geometry.positions.size(); ++i)
    worst = std::max(worst, std::fabs(m.geometry.positions[i] - mesh.positions[i]));
  EXPECT_LE(worst, 0.5f * step * 1.01f);
  // Reversed triangles and a duplicated vertex: the grid and so every position stay.
  Geometry shuffled = m.geometry;
  std::reverse(shuffled.indices.begin(), shuffled.indices.end());
  shuffled.positions.insert(shuffled.positions.end(), m.geometry.positions.begin(), m.geometry.positions.begin() + 3);
  shuffled.indices[0] = shuffled.vertexCount() - 1;
  Result<Geometry> again = storedGeometry(shuffled);
  ASSERT_TRUE(again.isOk()) << again.status().toString();
  EXPECT_TRUE(again.value().positions == shuffled.positions);
  for (const VertexFrame& f : m.frames) EXPECT_TRUE(storedFrame(f) == f);
}

TEST(ConversionMesh, LosslessPositionsOnRequest) {
  const TriangleMesh mesh = convert_testing::planeGrid(3);
  const ConversionMesh m = prepareConversionMesh(mesh, 0);
  EXPECT_EQ(m.geometry.position_quantization_bits, 0u);
  EXPECT_TRUE(m.geometry.positions == mesh.positions);
}

}  // namespace
}  // namespace lfm
