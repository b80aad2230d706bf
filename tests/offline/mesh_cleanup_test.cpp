#include "offline/capture/mesh_cleanup.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace lfm {
namespace {

// Loose enough for float normals computed in double and rounded once, tight enough to tell
// area-and-angle weighting from area-only or angle-only weighting (they differ by > 0.1).
constexpr float kNormalTolerance = 1e-6f;

TriangleMesh singleTriangle() {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.indices = {0, 1, 2};
  return m;
}

// A closed cylinder side of `segments` columns and `rings` rows whose seam column is duplicated,
// as lathe/revolve tools write it. Normals are radial; with texcoords the seam copies get u = 1.
TriangleMesh lathe(int segments, int rings, bool with_texcoords, float seam_normal_noise = 0.0f) {
  TriangleMesh m;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const double angle = 2 * std::numbers::pi * (s % segments) / segments;
      const float c = float(std::cos(angle)), d = float(std::sin(angle));
      m.positions.insert(m.positions.end(), {c, float(r), d});
      const float noise = s == segments ? seam_normal_noise : 0.0f;
      m.normals.insert(m.normals.end(), {c, noise, d});
      if (with_texcoords) m.texcoords.insert(m.texcoords.end(), {float(s) / float(segments), float(r)});
    }
  const uint32_t row = uint32_t(segments + 1);
  for (uint32_t r = 0; r + 1 < uint32_t(rings); ++r)
    for (uint32_t s = 0; s < uint32_t(segments); ++s) {
      const uint32_t a = r * row + s, b = a + 1, c = a + row, d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  return m;
}

// Unit cube with 4 vertices per face and face normals, as every exporter writes a hard-edged cube.
TriangleMesh hardCube() {
  TriangleMesh m;
  const float faces[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& n : faces) {
    const int axis = n[0] != 0 ? 0 : n[1] != 0 ? 1 : 2;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const uint32_t first = m.vertexCount();
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      float p[3];
      p[axis] = n[axis];
      p[u] = c[0] * n[axis];  // mirror the winding on the negative faces so it stays outward
      p[v] = c[1];
      m.positions.insert(m.positions.end(), p, p + 3);
      m.normals.insert(m.normals.end(), n, n + 3);
    }
    m.indices.insert(m.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
  }
  return m;
}

TEST(MeshCleanup, SingleTriangleSurvivesWithComputedNormal) {
  TriangleMesh m = singleTriangle();
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("tri.obj", &m, &report).isOk());
  EXPECT_EQ(m.triangleCount(), 1u);
  EXPECT_TRUE(report.normals_computed);
  ASSERT_EQ(m.normals.size(), 9u);
  for (int v = 0; v < 3; ++v) EXPECT_EQ(m.normals[size_t(v) * 3 + 2], 1.0f);
}

TEST(MeshCleanup, DropsTrianglesWithRepeatedCorners) {
  TriangleMesh m = singleTriangle();
  m.indices.insert(m.indices.end(), {0, 0, 1, 2, 1, 2});
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("m", &m, &report).isOk());
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(report.degenerate_triangles_dropped, 2u);
}

TEST(MeshCleanup, DropsTrianglesThatCollapseWhenWelded) {
  TriangleMesh m = singleTriangle();
  m.positions.insert(m.positions.end(), {1, 0, 0});  // vertex 3 duplicates vertex 1
  m.indices.insert(m.indices.end(), {1, 3, 2});
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("m", &m, &report).isOk());
  EXPECT_EQ(report.vertices_welded, 1u);
  EXPECT_EQ(report.degenerate_triangles_dropped, 1u);
  EXPECT_EQ(m.vertexCount(), 3u);
}

TEST(MeshCleanup, DropsZeroAreaSliversButKeepsThinTriangles) {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 2,    0,         0,   // collinear: exactly zero area
                 0, 1, 0, 1, 1, 0, 0.5f, 1 + 1e-8f, 0,   // height 1e-8 of a mesh ~2.4 across
                 0, 2, 0, 1, 2, 0, 0.5f, 2.001f,    0};  // height 1e-3: thin but real
  m.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("m", &m, &report).isOk());
  EXPECT_EQ(report.degenerate_triangles_dropped, 2u);
  ASSERT_EQ(m.triangleCount(), 1u);
  EXPECT_EQ(m.positions[1], 2.0f);  // the survivor is the thin one
}

// Regression (found while fuzzing): the thinness scale came from every vertex, so one stray vertex
// at 1e30 that no triangle uses made every real triangle "degenerate" and the mesh failed to load.
TEST(MeshCleanup, AStrayUnusedVertexFarAwayDoesNotMakeRealTrianglesThin) {
  TriangleMesh m = singleTriangle();
  m.positions.insert(m.positions.end(), {1e30f, 1e30f, 1e30f});
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("m", &m, &report).isOk());
  EXPECT_EQ(m.triangleCount(), 1u);
  EXPECT_EQ(report.degenerate_triangles_dropped, 0u);
  EXPECT_EQ(report.unreferenced_vertices_dropped, 1u);
}

TEST(MeshCleanup, DropsUnreferencedVerticesKeepingOrder) {
  TriangleMesh m;
  m.positions = {9, 9, 9, 0, 0, 0, 8, 8, 8, 1, 0, 0, 0, 1, 0, 7, 7, 7};
  m.texcoords = {0.9f, 0.9f, 0, 0, 0.8f, 0.8f, 1, 0, 0, 1, 0.7f, 0.7f};
  m.indices = {1, 3, 4};
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("m", &m, &report).isOk());
  EXPECT_EQ(report.unreferenced_vertices_dropped, 3u);
  EXPECT_EQ(m.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(m.texcoords, (std::vector<float>{0, 0, 1, 0, 0, 1}));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(MeshCleanup, WeldsLatheSeamWithContinuousNormals) {
  // 1e-5 rad of exporter noise on the seam normals is well below the 1e-3 rad threshold.
  TriangleMesh m = lathe(16, 3, false, 1e-5f);
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("lathe.obj", &m, &report).isOk());
  EXPECT_EQ(report.vertices_welded, 3u);  // one seam copy per ring
  EXPECT_EQ(m.vertexCount(), 16u * 3u);
  EXPECT_EQ(m.triangleCount(), 16u * 2u * 2u);
}

TEST(MeshCleanup, KeepsTextureSeamSplit) {
  TriangleMesh m = lathe(16, 3, true);
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("lathe.obj", &m, &report).isOk());
  EXPECT_EQ(report.vertices_welded, 0u);  // same position and normal, but u = 0 vs u = 1
  EXPECT_EQ(m.vertexCount(), 17u * 3u);
}

TEST(MeshCleanup, KeepsCubeCreasesSplit) {
  TriangleMesh m = hardCube();
  const TriangleMesh original = m;
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("cube.obj", &m, &report).isOk());
  EXPECT_EQ(report.vertices_welded, 0u);
  EXPECT_EQ(m, original);
}

TEST(MeshCleanup, CubeWithoutNormalsIsWeldedAndSmooth) {
  TriangleMesh m = hardCube();
  m.normals.clear();
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("cube.obj", &m, &report).isOk());
  EXPECT_EQ(report.vertices_welded, 16u);
  EXPECT_EQ(m.vertexCount(), 8u);
  EXPECT_TRUE(report.normals_computed);
  // Every corner's smooth normal points along its diagonal (the cube is symmetric).
  for (uint32_t v = 0; v < 8; ++v)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(m.normals[v * 3 + k], m.positions[v * 3 + k] / std::sqrt(3.0f), kNormalTolerance);
}

TEST(MeshCleanup, ComputesAreaAndAngleWeightedNormals) {
  TriangleMesh m;
  // Vertex 0 is shared by a right-angled triangle in z = 0 (twice-area 1, angle 90°, normal +z)
  // and a 45° triangle in x = 0 (twice-area 4, normal -x): 1·π/2·(+z) + 4·π/4·(-x) ∝ (-2, 0, 1).
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 2, 0, 2, 2};
  m.indices = {0, 1, 2, 0, 3, 4};
  ASSERT_TRUE(cleanupMesh("m", &m).isOk());
  const float s = 1 / std::sqrt(5.0f);
  EXPECT_NEAR(m.normals[0], -2 * s, kNormalTolerance);
  EXPECT_NEAR(m.normals[1], 0.0f, kNormalTolerance);
  EXPECT_NEAR(m.normals[2], s, kNormalTolerance);
}

TEST(MeshCleanup, NormalisesNormalsAndRepairsZeroOnes) {
  TriangleMesh m = singleTriangle();
  m.normals = {0, 0, 3, 0, 0, 0, 0, NAN, 1};
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("m", &m, &report).isOk());
  EXPECT_EQ(m.normals, (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}));
  EXPECT_EQ(report.normals_repaired, 2u);
  EXPECT_FALSE(report.normals_computed);
}

TEST(MeshCleanup, IsIdempotent) {
  TriangleMesh m = lathe(12, 4, false, 2e-4f);
  m.indices.insert(m.indices.end(), {0, 0, 1});
  ASSERT_TRUE(cleanupMesh("m", &m).isOk());
  TriangleMesh again = m;
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("m", &again, &report).isOk());
  EXPECT_EQ(again, m);
  EXPECT_EQ(report.vertices_welded + report.degenerate_triangles_dropped + report.unreferenced_vertices_dropped, 0u);
}

// Found by the fuzzer (tests/fuzz/regressions/mesh_loader/): a quad in z = 0 whose second
// triangle has its own copies of the shared corners, without normals. Their computed normals
// equal the given ones, so the first cleanup must weld them, not leave that to a second one.
TEST(MeshCleanup, WeldsVerticesWhoseComputedNormalMatchesAGivenOne) {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0};
  m.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  m.indices = {0, 1, 2, 3, 4, 5};
  MeshLoadReport report;
  ASSERT_TRUE(cleanupMesh("m", &m, &report).isOk());
  EXPECT_EQ(m.vertexCount(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(report.vertices_welded, 2u);
  EXPECT_EQ(report.normals_repaired, 3u);
  TriangleMesh again = m;
  ASSERT_TRUE(cleanupMesh("m", &again).isOk());
  EXPECT_EQ(again, m);
}

TEST(MeshCleanup, AllDegenerateMeshIsAnErrorNamingTheFile) {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 1, 1, 2, 2, 2};
  m.indices = {0, 1, 2, 0, 0, 1};
  const Status status = cleanupMesh("flat.ply", &m);
  ASSERT_FALSE(status.isOk());
  EXPECT_NE(status.message().find("flat.ply"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("no triangles left"), std::string::npos) << status.message();
}

TEST(MeshCleanup, NonFinitePositionIsAnErrorNamingTheVertex) {
  TriangleMesh m = singleTriangle();
  m.positions[7] = INFINITY;
  const Status status = cleanupMesh("bad.obj", &m);
  ASSERT_FALSE(status.isOk());
  EXPECT_EQ(status.code(), StatusCode::InvalidData);
  EXPECT_NE(status.message().find("bad.obj: vertex 2 position is not finite"), std::string::npos) << status.message();
}

TEST(MeshCleanup, OutOfRangeIndexIsAnErrorNamingTheTriangle) {
  TriangleMesh m = singleTriangle();
  m.indices = {0, 1, 2, 0, 2, 7};
  const Status status = cleanupMesh("bad.obj", &m);
  ASSERT_FALSE(status.isOk());
  EXPECT_NE(status.message().find("bad.obj: triangle 1 corner 2 index 7 out of range (mesh has 3 vertices)"),
            std::string::npos)
      << status.message();
}

TEST(MeshCleanup, MismatchedAttributeSizesAreAnError) {
  TriangleMesh m = singleTriangle();
  m.texcoords = {0, 0};
  const Status status = cleanupMesh("m.gltf", &m);
  ASSERT_FALSE(status.isOk());
  EXPECT_NE(status.message().find("m.gltf: texcoords"), std::string::npos) << status.message();
}

double signedAreaZ(const std::vector<float>& p, const std::vector<uint32_t>& tris) {
  double area = 0;
  for (size_t t = 0; t < tris.size(); t += 3) {
    const float* a = &p[tris[t] * 3];
    const float* b = &p[tris[t + 1] * 3];
    const float* c = &p[tris[t + 2] * 3];
    area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  return area;
}

TEST(MeshCleanup, EarClipsConcavePolygonInsideItsOutline) {
  // An L of area 3 that starts at the corner next to the notch, so a fan would cover the notch.
  const std::vector<float> p = {2, 1, 0, 1, 1, 0, 1, 2, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0};
  const std::vector<uint32_t> polygon = {0, 1, 2, 3, 4, 5};
  std::vector<uint32_t> tris;
  triangulatePolygon(p, polygon, &tris);
  ASSERT_EQ(tris.size(), 12u);
  EXPECT_DOUBLE_EQ(signedAreaZ(p, tris), 3.0);
  for (size_t t = 0; t < tris.size(); t += 3)
    EXPECT_GT(signedAreaZ(p, {tris[t], tris[t + 1], tris[t + 2]}), 0.0) << "triangle " << t / 3 << " is flipped";
}

TEST(MeshCleanup, FansConvexPolygonKeepingWinding) {
  const std::vector<float> p = {0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0, 0};  // clockwise quad
  std::vector<uint32_t> tris;
  triangulatePolygon(p, std::vector<uint32_t>{0, 1, 2, 3}, &tris);
  EXPECT_EQ(tris, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_DOUBLE_EQ(signedAreaZ(p, tris), -1.0);
}

}  // namespace
}  // namespace lfm
