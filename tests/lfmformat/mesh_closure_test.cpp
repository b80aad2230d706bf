// analyseClosure on the hard cases: closed cubes (shared and split vertices), holes, flipped and
// inside-out triangles, non-manifold and degenerate triangles, several pieces.

#include <gtest/gtest.h>

#include "lfmformat/mesh_closure.h"
#include "lfmformat/sample_file.h"

namespace {

// Appends an axis-aligned cube [origin, origin + size]³ with triangles counter-clockwise seen
// from outside. split: a vertex per face corner (24, as the converter keeps at creases) instead
// of 8 shared ones.
void addCube(lfm::Geometry* g, float ox, float oy, float oz, float size, bool split) {
  const float origin[3] = {ox, oy, oz};
  const uint32_t base = g->vertexCount();
  auto corner = [&](int x, int y, int z) {
    if (!split) return base + uint32_t(x | y << 1 | z << 2);
    const float p[3] = {origin[0] + x * size, origin[1] + y * size, origin[2] + z * size};
    g->positions.insert(g->positions.end(), p, p + 3);
    return g->vertexCount() - 1;
  };
  if (!split)
    for (int i = 0; i < 8; ++i)
      for (int a = 0; a < 3; ++a) g->positions.push_back(origin[a] + ((i >> a) & 1) * size);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      // Corners in the (u, v) plane of the face, u = axis + 1, v = axis + 2: counter-clockwise
      // about +axis; reversed on the low side, whose outward normal is −axis.
      const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      uint32_t ids[4];
      for (int i = 0; i < 4; ++i) {
        int c[3];
        c[axis] = side;
        c[(axis + 1) % 3] = uv[i][0];
        c[(axis + 2) % 3] = uv[i][1];
        ids[i] = corner(c[0], c[1], c[2]);
      }
      if (side == 0) std::swap(ids[1], ids[3]);
      g->indices.insert(g->indices.end(), {ids[0], ids[1], ids[2], ids[0], ids[2], ids[3]});
    }
  }
}

lfm::Geometry cube(bool split = false) {
  lfm::Geometry g;
  addCube(&g, 0, 0, 0, 1, split);
  return g;
}

void flipTriangle(lfm::Geometry* g, uint32_t t) {
  std::swap(g->indices[size_t(t) * 3 + 1], g->indices[size_t(t) * 3 + 2]);
}

TEST(MeshClosure, ClosedCubeIsClosedWithItsVolume) {
  for (bool split : {false, true}) {
    const lfm::MeshClosure c = lfm::analyseClosure(cube(split));
    EXPECT_TRUE(c.closed_oriented) << "split " << split << ": " << c.reason;
    EXPECT_TRUE(c.reason.empty());
    EXPECT_EQ(c.components, 1u);
    // The unit cube's volume, exact in double up to rounding of a dozen small sums.
    EXPECT_NEAR(c.signed_volume, 1.0, 1e-12);
  }
}

TEST(MeshClosure, SampleOctahedronIsClosed) {
  EXPECT_TRUE(lfm::analyseClosure(lfm::makeSampleLfm().geometry).closed_oriented);
}

TEST(MeshClosure, CubeWithOneFaceRemovedIsOpen) {
  for (bool split : {false, true}) {
    lfm::Geometry g = cube(split);
    g.indices.resize(g.indices.size() - 6);  // the last face's two triangles
    const lfm::MeshClosure c = lfm::analyseClosure(g);
    EXPECT_FALSE(c.closed_oriented);
    EXPECT_EQ(c.boundary_edges, 4u);  // the square hole's rim
    EXPECT_EQ(c.non_manifold_edges + c.misoriented_edges, 0u);
    EXPECT_NE(c.reason.find("boundary"), std::string::npos) << c.reason;
  }
}

TEST(MeshClosure, OneFlippedTriangleIsNotOriented) {
  lfm::Geometry g = cube();
  flipTriangle(&g, 5);
  const lfm::MeshClosure c = lfm::analyseClosure(g);
  EXPECT_FALSE(c.closed_oriented);
  EXPECT_EQ(c.misoriented_edges, 3u);  // each of its edges now runs the way its neighbour's does
  EXPECT_EQ(c.boundary_edges + c.non_manifold_edges, 0u);
  EXPECT_NE(c.reason.find("flipped"), std::string::npos) << c.reason;
}

TEST(MeshClosure, InsideOutCubeIsRejectedByItsVolume) {
  lfm::Geometry g = cube();
  for (uint32_t t = 0; t < g.triangleCount(); ++t) flipTriangle(&g, t);
  const lfm::MeshClosure c = lfm::analyseClosure(g);
  EXPECT_FALSE(c.closed_oriented);
  EXPECT_EQ(c.boundary_edges + c.non_manifold_edges + c.misoriented_edges, 0u);  // consistent, but inward
  EXPECT_EQ(c.non_positive_components, 1u);
  EXPECT_NEAR(c.signed_volume, -1.0, 1e-12);
  EXPECT_NE(c.reason.find("inside out"), std::string::npos) << c.reason;
}

TEST(MeshClosure, EdgeSharedByThreeTrianglesIsNonManifold) {
  lfm::Geometry g = cube();
  // A fin on the edge from corner 0 to corner 1 (both on the cube), out to a new vertex.
  g.positions.insert(g.positions.end(), {0.5f, -1.0f, -1.0f});
  g.indices.insert(g.indices.end(), {0, 1, g.vertexCount() - 1});
  const lfm::MeshClosure c = lfm::analyseClosure(g);
  EXPECT_FALSE(c.closed_oriented);
  EXPECT_EQ(c.non_manifold_edges, 1u);
  EXPECT_EQ(c.boundary_edges, 2u);  // the fin's two free edges
}

// A triangle with two corners at one position covers no pixel, but its "edges" would pair with
// real ones; rather than guess, the mesh is not called closed (false only costs speed).
TEST(MeshClosure, DegenerateTriangleSpoilsClosure) {
  lfm::Geometry repeated = cube();
  repeated.indices.insert(repeated.indices.end(), {0, 0, 1});
  lfm::Geometry coincident = cube();
  coincident.positions.insert(coincident.positions.end(), {0.0f, 0.0f, 0.0f});  // a second vertex at corner 0
  coincident.indices.insert(coincident.indices.end(), {0, coincident.vertexCount() - 1, 1});
  for (const lfm::Geometry& g : {repeated, coincident}) {
    const lfm::MeshClosure c = lfm::analyseClosure(g);
    EXPECT_FALSE(c.closed_oriented);
    EXPECT_EQ(c.degenerate_triangles, 1u);
    EXPECT_NE(c.reason.find("two corners at one position"), std::string::npos) << c.reason;
  }
}

TEST(MeshClosure, TwoDisjointClosedCubesAreClosed) {
  lfm::Geometry g;
  addCube(&g, 0, 0, 0, 1, false);
  addCube(&g, 3, 0, 0, 2, true);
  const lfm::MeshClosure c = lfm::analyseClosure(g);
  EXPECT_TRUE(c.closed_oriented) << c.reason;
  EXPECT_EQ(c.components, 2u);
  EXPECT_NEAR(c.signed_volume, 9.0, 1e-11);
}

// The total volume is positive, but the small cube shows its back faces to an eye outside it.
TEST(MeshClosure, InsideOutPieceBesideALargerOneIsRejected) {
  lfm::Geometry g;
  addCube(&g, 0, 0, 0, 1, false);
  for (uint32_t t = 0; t < g.triangleCount(); ++t) flipTriangle(&g, t);
  addCube(&g, 3, 0, 0, 2, false);
  const lfm::MeshClosure c = lfm::analyseClosure(g);
  EXPECT_FALSE(c.closed_oriented);
  EXPECT_GT(c.signed_volume, 0.0);
  EXPECT_EQ(c.components, 2u);
  EXPECT_EQ(c.non_positive_components, 1u);
}

// Far from the origin, float positions still give the volume's sign (it is taken about the box
// centre, not the origin).
TEST(MeshClosure, CubeFarFromTheOriginIsClosed) {
  lfm::Geometry g;
  addCube(&g, 1e5f, -2e5f, 3e5f, 0.5f, true);
  const lfm::MeshClosure c = lfm::analyseClosure(g);
  EXPECT_TRUE(c.closed_oriented) << c.reason;
  EXPECT_NEAR(c.signed_volume, 0.125, 1e-9);
}

// Unreferenced vertices are not pieces.
TEST(MeshClosure, UnreferencedVertexChangesNothing) {
  lfm::Geometry g = cube();
  g.positions.insert(g.positions.end(), {5.0f, 5.0f, 5.0f});
  const lfm::MeshClosure c = lfm::analyseClosure(g);
  EXPECT_TRUE(c.closed_oriented) << c.reason;
  EXPECT_EQ(c.components, 1u);
}

}  // namespace
