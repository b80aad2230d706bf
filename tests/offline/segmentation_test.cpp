#include "offline/compress/segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <utility>

namespace lfm {
namespace {

// Time bounds only catch complexity bugs (quadratic work on 200k triangles takes minutes), so
// sanitizer builds (GCC and Clang define __SANITIZE_ADDRESS__), a few times slower, get a looser one.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kTimeLimitSeconds = 20;
#else
constexpr double kTimeLimitSeconds = 5;
#endif

// nx × ny unit quads in the z = 0 plane, each split into two counter-clockwise triangles.
Geometry gridPlane(uint32_t nx, uint32_t ny) {
  Geometry g;
  for (uint32_t y = 0; y <= ny; ++y)
    for (uint32_t x = 0; x <= nx; ++x) g.positions.insert(g.positions.end(), {float(x), float(y), 0.0f});
  for (uint32_t y = 0; y < ny; ++y)
    for (uint32_t x = 0; x < nx; ++x) {
      const uint32_t a = y * (nx + 1) + x, b = a + 1, c = a + nx + 1, d = c + 1;
      g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
    }
  return g;
}

// A closed torus (no border at all): every edge has exactly two triangles.
Geometry torus(uint32_t around, uint32_t across) {
  Geometry g;
  for (uint32_t i = 0; i < around; ++i)
    for (uint32_t j = 0; j < across; ++j) {
      const double u = 2 * std::numbers::pi * i / around, v = 2 * std::numbers::pi * j / across;
      const double r = 3 + std::cos(v);
      g.positions.insert(g.positions.end(), {float(r * std::cos(u)), float(r * std::sin(u)), float(std::sin(v))});
    }
  for (uint32_t i = 0; i < around; ++i)
    for (uint32_t j = 0; j < across; ++j) {
      const uint32_t a = i * across + j, b = ((i + 1) % around) * across + j;
      const uint32_t c = i * across + (j + 1) % across, d = ((i + 1) % around) * across + (j + 1) % across;
      g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
    }
  return g;
}

// count separate unit quads (two triangles, four vertices each) laid out in rows, 3 units apart.
Geometry scatteredQuads(uint32_t count, uint32_t per_row) {
  Geometry g;
  for (uint32_t q = 0; q < count; ++q) {
    const float x = 3.0f * float(q % per_row), y = 3.0f * float(q / per_row);
    g.positions.insert(g.positions.end(), {x, y, 0, x + 1, y, 0, x, y + 1, 0, x + 1, y + 1, 0});
    const uint32_t a = 4 * q;
    g.indices.insert(g.indices.end(), {a, a + 1, a + 3, a, a + 3, a + 2});
  }
  return g;
}

SegmentedMesh segmentOrDie(const Geometry& g, const SegmentationOptions& options) {
  Result<SegmentedMesh> result = segmentMesh(g, options);
  EXPECT_TRUE(result.isOk()) << result.status().toString();
  return result.isOk() ? std::move(result).value() : SegmentedMesh{};
}

// Everything the contract promises for any input: coverage, tiling, orientation, budgets, one copy
// of a vertex per segment using it (and none shared), source maps, tight bounds.
void expectValidSegmentation(const Geometry& in, const SegmentedMesh& out, const SegmentationOptions& options) {
  const uint32_t T = in.triangleCount();
  ASSERT_EQ(out.source_triangle.size(), T);
  ASSERT_EQ(out.geometry.indices.size(), in.indices.size());
  ASSERT_EQ(out.geometry.positions.size(), out.source_vertex.size() * 3);
  std::vector<uint32_t> sorted = out.source_triangle;
  std::sort(sorted.begin(), sorted.end());
  std::vector<uint32_t> identity(T);
  std::iota(identity.begin(), identity.end(), 0u);
  EXPECT_EQ(sorted, identity) << "every input triangle exactly once";

  uint32_t next = 0;
  std::vector<uint32_t> segment_of_vertex(out.source_vertex.size(), UINT32_MAX);
  std::set<std::pair<uint32_t, uint32_t>> input_vertex_in_segment;
  for (uint32_t s = 0; s < out.segments.size(); ++s) {
    const Segment& seg = out.segments[s];
    EXPECT_EQ(seg.first_triangle, next) << "segment " << s;
    EXPECT_GE(seg.triangle_count, 1u);
    EXPECT_LE(seg.triangle_count, options.max_triangles) << "segment " << s;
    EXPECT_EQ(seg.term_count, 0u);
    std::set<uint32_t> vertices, sources;
    for (uint32_t i = seg.first_triangle; i < seg.first_triangle + seg.triangle_count && i < T; ++i)
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = out.geometry.indices[3 * i + k];
        const uint32_t source = in.indices[3 * out.source_triangle[i] + k];
        ASSERT_LT(v, out.source_vertex.size());
        EXPECT_EQ(out.source_vertex[v], source) << "triangle " << i << " corner " << k;
        for (int j = 0; j < 3; ++j)
          EXPECT_EQ(out.geometry.positions[3 * v + j], in.positions[3 * source + j]) << "orientation/position";
        EXPECT_TRUE(segment_of_vertex[v] == UINT32_MAX || segment_of_vertex[v] == s) << "vertex " << v << " shared";
        segment_of_vertex[v] = s;
        vertices.insert(v);
        input_vertex_in_segment.insert({source, s});
      }
    EXPECT_LE(vertices.size(), options.max_vertices) << "segment " << s;
    for (uint32_t v : vertices) sources.insert(out.source_vertex[v]);
    EXPECT_EQ(sources.size(), vertices.size()) << "two copies of one vertex in segment " << s;
    Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v : vertices) {
      const float* p = &out.geometry.positions[3 * v];
      lo = {std::min(lo.x, p[0]), std::min(lo.y, p[1]), std::min(lo.z, p[2])};
      hi = {std::max(hi.x, p[0]), std::max(hi.y, p[1]), std::max(hi.z, p[2])};
    }
    EXPECT_EQ(seg.bounds_min, lo) << "bounds of segment " << s << " contain its vertices and are tight";
    EXPECT_EQ(seg.bounds_max, hi) << "bounds of segment " << s;
    next += seg.triangle_count;
  }
  EXPECT_EQ(next, T) << "segments tile [0, T)";
  EXPECT_EQ(std::count(segment_of_vertex.begin(), segment_of_vertex.end(), UINT32_MAX), 0) << "unused output vertex";
  // Output vertices = input vertices used + one extra copy per additional segment using a vertex.
  EXPECT_EQ(out.source_vertex.size(), input_vertex_in_segment.size());
}

// Segments whose triangles are not one edge-connected piece (all triangles on an edge are
// neighbours). Output vertices are per segment, so edges of output indices stay inside one.
uint32_t disconnectedSegments(const SegmentedMesh& out) {
  uint32_t count = 0;
  for (const Segment& seg : out.segments) {
    std::vector<uint32_t> parent(seg.triangle_count);
    std::iota(parent.begin(), parent.end(), 0u);
    const auto find = [&](uint32_t t) {
      while (parent[t] != t) t = parent[t] = parent[parent[t]];
      return t;
    };
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> first_on_edge;
    for (uint32_t i = 0; i < seg.triangle_count; ++i)
      for (int k = 0; k < 3; ++k) {
        const uint32_t* tri = &out.geometry.indices[3 * (seg.first_triangle + i)];
        const uint32_t a = tri[k], b = tri[(k + 1) % 3];
        if (a == b) continue;
        const auto [it, inserted] = first_on_edge.insert({{std::min(a, b), std::max(a, b)}, i});
        if (!inserted) parent[find(i)] = find(it->second);
      }
    uint32_t roots = 0;
    for (uint32_t i = 0; i < seg.triangle_count; ++i) roots += find(i) == i;
    count += roots != 1;
  }
  return count;
}

TEST(SegmentMesh, RejectsInvalidInput) {
  const Geometry good = gridPlane(2, 2);
  const auto expectRejected = [](const Geometry& g, const SegmentationOptions& o, const std::string& needle) {
    const Result<SegmentedMesh> r = segmentMesh(g, o);
    ASSERT_FALSE(r.isOk()) << needle;
    EXPECT_EQ(r.status().code(), StatusCode::InvalidArgument);
    EXPECT_NE(r.status().message().find(needle), std::string::npos) << r.status().message();
  };
  Geometry empty = good;
  empty.indices.clear();
  expectRejected(empty, {}, "indices.size() is 0, expected a positive multiple of 3");
  Geometry ragged = good;
  ragged.indices.pop_back();
  expectRejected(ragged, {}, "indices.size() is 23");
  Geometry short_positions = good;
  short_positions.positions.pop_back();
  expectRejected(short_positions, {}, "positions.size() is 26, expected a multiple of 3");
  Geometry out_of_range = good;
  out_of_range.indices[4] = 9;
  expectRejected(out_of_range, {}, "indices[4] is 9, expected < vertex count 9");
  Geometry not_finite = good;
  not_finite.positions[5] = NAN;
  expectRejected(not_finite, {}, "positions[5] is not finite");
  expectRejected(good, {.max_triangles = 0}, "max_triangles is 0, expected >= 1");
  expectRejected(good, {.max_vertices = 2}, "max_vertices is 2, expected >= 3");
  EXPECT_TRUE(segmentMesh(good, {.max_triangles = 1, .max_vertices = 3}).isOk());
}

TEST(SegmentMesh, TwoTrianglesOnePerSegmentKnownAnswer) {
  Geometry g;
  g.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  g.indices = {0, 1, 2, 2, 1, 3};
  const SegmentationOptions options{.max_triangles = 1};
  const SegmentedMesh out = segmentOrDie(g, options);
  expectValidSegmentation(g, out, options);
  EXPECT_EQ(out.geometry.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(out.source_vertex, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));  // shared edge copied
  EXPECT_EQ(out.source_triangle, (std::vector<uint32_t>{0, 1}));            // lower x seeds first
  ASSERT_EQ(out.segments.size(), 2u);
  EXPECT_EQ(out.segments[1].bounds_min, (Vec3{0, 0, 0}));
  EXPECT_EQ(out.segments[1].bounds_max, (Vec3{1, 1, 0}));
}

TEST(SegmentMesh, IsolatedTriangleIsOneSegment) {
  Geometry g;
  g.positions = {1, 2, 3, -4, 5, 6, 7, -8, 9};
  g.indices = {2, 0, 1};
  const SegmentedMesh out = segmentOrDie(g, {});
  expectValidSegmentation(g, out, {});
  ASSERT_EQ(out.segments.size(), 1u);
  EXPECT_EQ(out.geometry.indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(out.source_vertex, (std::vector<uint32_t>{2, 0, 1}));
  EXPECT_EQ(out.segments[0].bounds_min, (Vec3{-4, -8, 3}));
  EXPECT_EQ(out.segments[0].bounds_max, (Vec3{7, 5, 9}));
}

TEST(SegmentMesh, ConnectedMeshWithinBudgetIsOneSegment) {
  for (const Geometry& g : {gridPlane(20, 10), torus(24, 12)}) {
    const SegmentedMesh out = segmentOrDie(g, {});
    expectValidSegmentation(g, out, {});
    EXPECT_EQ(out.segments.size(), 1u);
    EXPECT_EQ(out.source_vertex.size(), g.vertexCount()) << "no border, no copies";
  }
}

TEST(SegmentMesh, BudgetsHoldAndSegmentsStayConnected) {
  const SegmentationOptions budgets[] = {
      {.max_triangles = 50, .max_vertices = 4096}, {.max_triangles = 4096, .max_vertices = 40},
      {.max_triangles = 37, .max_vertices = 25},   {.max_triangles = 1, .max_vertices = 4096},
      {.max_triangles = 4096, .max_vertices = 3},  {.max_triangles = 2, .max_vertices = 4},
  };
  for (const Geometry& g : {gridPlane(30, 17), torus(40, 16)})
    for (const SegmentationOptions& options : budgets) {
      SCOPED_TRACE(testing::Message() << "max_triangles " << options.max_triangles << " max_vertices "
                                      << options.max_vertices << " T " << g.triangleCount());
      const SegmentedMesh out = segmentOrDie(g, options);
      expectValidSegmentation(g, out, options);
      EXPECT_EQ(disconnectedSegments(out), 0u) << "a connected mesh never gets a disconnected segment";
      const uint32_t least = (g.triangleCount() + options.max_triangles - 1) / options.max_triangles;
      EXPECT_GE(out.segments.size(), least);
      if (options.max_triangles == 1 || options.max_vertices == 3) {
        EXPECT_EQ(out.segments.size(), g.triangleCount()) << "no two distinct triangles share three vertices";
        EXPECT_EQ(out.source_vertex.size(), 3 * size_t(g.triangleCount()));
      }
    }
}

TEST(SegmentMesh, BorderVerticesGetOneCopyPerSegment) {
  // 8 × 1 quads, 4 triangles per segment: 4 segments side by side, three borders of 2 vertices.
  const Geometry g = gridPlane(8, 1);
  const SegmentationOptions options{.max_triangles = 4};
  const SegmentedMesh out = segmentOrDie(g, options);
  expectValidSegmentation(g, out, options);
  ASSERT_EQ(out.segments.size(), 4u);
  EXPECT_EQ(out.source_vertex.size(), g.vertexCount() + 3 * 2);
  for (uint32_t s = 0; s < 4; ++s) {
    EXPECT_EQ(out.segments[s].bounds_min, (Vec3{2.0f * s, 0, 0})) << s;
    EXPECT_EQ(out.segments[s].bounds_max, (Vec3{2.0f * s + 2, 1, 0})) << s;
  }
}

TEST(SegmentMesh, DisconnectedPiecesAreMergedUpToTheBudget) {
  // Without continuation 1000 quads would be 1000 segments; with it, each segment fills up to 64
  // triangles from the nearest pieces.
  const Geometry g = scatteredQuads(1000, 40);
  const SegmentationOptions options{.max_triangles = 64};
  const SegmentedMesh out = segmentOrDie(g, options);
  expectValidSegmentation(g, out, options);
  EXPECT_EQ(out.segments.size(), 32u);  // ceil(2000 / 64)
  for (size_t s = 0; s + 1 < out.segments.size(); ++s) {
    EXPECT_EQ(out.segments[s].triangle_count, 64u);
    // Nearest-piece continuation keeps the 32 quads clustered: their box is at most 3× the 8 × 4
    // block of 3-unit cells that would hold them (measured: 2.25×; continuing in index order
    // instead gives up to 10×). The last segment holds the leftovers and is not checked.
    const Vec3 lo = out.segments[s].bounds_min, hi = out.segments[s].bounds_max;
    EXPECT_LE((hi.x - lo.x + 2) * (hi.y - lo.y + 2), 3.0f * 32 * 9) << "segment " << s;
  }
  // When the vertex budget binds, a jump stops at the first piece that would overflow it: two
  // quads use 8 vertices, a third would need 11 > 10.
  const SegmentationOptions tight{.max_triangles = 64, .max_vertices = 10};
  const SegmentedMesh out_tight = segmentOrDie(g, tight);
  expectValidSegmentation(g, out_tight, tight);
  EXPECT_EQ(out_tight.segments.size(), 500u);
}

TEST(SegmentMesh, AllTrianglesOnANonManifoldEdgeAreNeighbours) {
  // Three fins on the spine (0,1), plus a loose triangle nearer to fins 0 and 1 than fin 2 is.
  // Growth from fin 0 must reach fin 2 through the spine before it jumps to the loose triangle.
  Geometry g;
  g.positions = {0, 0, 0, 0, 1, 0, -1, 0.5f, 0, 1, 0.5f, 0, 0, 0.5f, 6, 1.2f, 0.4f, 0, 1.8f, 0.4f, 0, 1.5f, 0.7f, 0};
  g.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4, 5, 6, 7};
  const SegmentedMesh out = segmentOrDie(g, {});
  expectValidSegmentation(g, out, {});
  ASSERT_EQ(out.segments.size(), 1u);
  EXPECT_EQ(out.source_triangle[0], 0u);
  EXPECT_EQ(out.source_triangle[3], 3u) << "fin 2 was not reached through the spine";
  EXPECT_EQ(out.source_vertex.size(), 8u);
  // With room for two triangles, the fins cannot all share a segment: fin 0 takes a neighbour.
  const SegmentationOptions two{.max_triangles = 2};
  const SegmentedMesh out_two = segmentOrDie(g, two);
  expectValidSegmentation(g, out_two, two);
  EXPECT_EQ(out_two.source_triangle[0], 0u);
  EXPECT_LT(out_two.source_triangle[1], 3u);
}

TEST(SegmentMesh, HostileFanOnOneEdgeStaysFast) {
  // 200000 fins on one edge. Growth that rescanned the edge's triangles for each segment reaching
  // it would cost about 10^10 steps: rejecting every other fin when one fin fills the vertices
  // (max_vertices 3), or stepping over the fins earlier segments used (max_triangles 2).
  Geometry g;
  g.positions = {0, 0, 0, 0, 0, 1};
  const uint32_t fins = 200000;
  for (uint32_t i = 0; i < fins; ++i) {
    const double angle = 2 * std::numbers::pi * i / fins;
    g.positions.insert(g.positions.end(), {float(std::cos(angle)), float(std::sin(angle)), 0.5f});
    g.indices.insert(g.indices.end(), {0, 1, i + 2});
  }
  // Every fin brings one vertex: 4094 fins fill the 4096 vertices of a segment.
  const std::pair<SegmentationOptions, size_t> cases[] = {
      {{.max_vertices = 3}, fins}, {{.max_triangles = 2}, fins / 2}, {{}, (fins + 4093) / 4094}};
  for (const auto& [options, expected_segments] : cases) {
    const auto start = std::chrono::steady_clock::now();
    const SegmentedMesh out = segmentOrDie(g, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("fan of %u, max_triangles %u, max_vertices %u: %zu segments in %.3f s\n", fins, options.max_triangles,
                options.max_vertices, out.segments.size(), seconds);
    EXPECT_LT(seconds, kTimeLimitSeconds);
    expectValidSegmentation(g, out, options);
    EXPECT_EQ(out.segments.size(), expected_segments);
  }
}

TEST(SegmentMesh, DegenerateTrianglesAreAssignedOnce) {
  Geometry g = gridPlane(4, 4);
  // Repeated index, a point (no edges at all: its own piece), collinear corners along y = 0, a
  // triangle with the same index first and last, and a back-facing twin of triangle 0.
  g.indices.insert(g.indices.end(), {0, 0, 5, 7, 7, 7, 0, 1, 2, 6, 11, 6, 0, 6, 1});
  for (const SegmentationOptions& options : {SegmentationOptions{}, SegmentationOptions{.max_triangles = 5},
                                             SegmentationOptions{.max_triangles = 64, .max_vertices = 3}}) {
    SCOPED_TRACE(testing::Message() << "max_triangles " << options.max_triangles);
    const SegmentedMesh out = segmentOrDie(g, options);
    expectValidSegmentation(g, out, options);
    if (options.max_triangles == 4096) {
      EXPECT_EQ(out.segments.size(), 1u) << "the point triangle joins by continuation";
      EXPECT_EQ(out.source_vertex.size(), g.vertexCount());
    }
    if (options.max_vertices == 3) {
      // One triangle per segment, except that the twins share one, and each repeated-index
      // triangle joins the one neighbour holding both its vertices; the point may join a triangle
      // on its vertex by continuation, if one is still free when it is reached.
      EXPECT_LE(out.segments.size(), g.triangleCount() - 3);
      EXPECT_GE(out.segments.size(), g.triangleCount() - 4);
    }
  }
}

TEST(SegmentMesh, UnusedVerticesAreDropped) {
  const Geometry grid = gridPlane(5, 5);
  Geometry g;
  g.positions = {1e6f, 1e6f, 1e6f, -1e6f, 0, 0};  // vertices 0 and 1: used by nothing
  g.positions.insert(g.positions.end(), grid.positions.begin(), grid.positions.end());
  g.positions.insert(g.positions.end(), {5e5f, 5e5f, 5e5f});
  for (uint32_t v : grid.indices) g.indices.push_back(v + 2);
  const SegmentationOptions options{.max_triangles = 12};
  const SegmentedMesh out = segmentOrDie(g, options);
  expectValidSegmentation(g, out, options);  // bounds stay tight: the far vertices are not in them
  for (uint32_t source : out.source_vertex) {
    EXPECT_GE(source, 2u);
    EXPECT_LT(source, g.vertexCount() - 1);
  }
}

TEST(SegmentMesh, PlaneSegmentsAreBlobsNotStrips) {
  // 100 × 100 quads into segments of 2500 triangles (1250 quads: a 35 × 35 square). Bounds, with
  // share = the segment's area in quads:
  // - box area ≤ 3 × share, for every segment (a diagonal band or a ragged one fails this);
  // - longest box side ≤ 2 √share, for all but the last segment, which takes whatever is left
  //   (a full-width strip 100 × 12.5 has 2.83 √share; a square 1).
  // Measured: area ≤ 1.8× and side ≤ 1.6 √share, leftovers 2.6× and 2.8 √share; plus one
  // single-triangle pocket walled in by three segments.
  const Geometry g = gridPlane(100, 100);
  const SegmentationOptions options{.max_triangles = 2500, .max_vertices = 1 << 20};
  const SegmentedMesh out = segmentOrDie(g, options);
  expectValidSegmentation(g, out, options);
  EXPECT_GE(out.segments.size(), 8u);
  EXPECT_LE(out.segments.size(), 10u) << "few pocket segments";
  double worst_area = 0, worst_side = 0;
  for (size_t s = 0; s < out.segments.size(); ++s) {
    const Segment& seg = out.segments[s];
    const double width = seg.bounds_max.x - seg.bounds_min.x, height = seg.bounds_max.y - seg.bounds_min.y;
    const double share = seg.triangle_count / 2.0;
    EXPECT_LE(width * height, 3.0 * share) << "segment " << s << " of " << seg.triangle_count;
    worst_area = std::max(worst_area, width * height / share);
    if (s + 1 == out.segments.size()) continue;
    EXPECT_LE(std::max(width, height), 2.0 * std::sqrt(share)) << "segment " << s << " is a strip";
    worst_side = std::max(worst_side, std::max(width, height) / std::sqrt(share));
  }
  std::printf("plane 100x100 into %zu segments: worst box / area %.2f, worst side / sqrt(area) %.2f\n",
              out.segments.size(), worst_area, worst_side);
}

TEST(SegmentMesh, IsDeterministic) {
  for (const Geometry& g : {torus(60, 20), scatteredQuads(300, 17)}) {
    const SegmentationOptions options{.max_triangles = 90, .max_vertices = 70};
    const SegmentedMesh a = segmentOrDie(g, options), b = segmentOrDie(g, options);
    EXPECT_EQ(a.geometry, b.geometry);
    EXPECT_EQ(a.source_vertex, b.source_vertex);
    EXPECT_EQ(a.source_triangle, b.source_triangle);
    EXPECT_EQ(a.segments, b.segments);
  }
}

TEST(SegmentMesh, LargeMeshesTakeNearLinearTime) {
  // ~200k triangles, connected and in 100k pieces (every segment then jumps between pieces).
  // Expected: well under a second.
  for (const Geometry& g : {torus(400, 256), scatteredQuads(100000, 316)}) {
    const auto start = std::chrono::steady_clock::now();
    const SegmentedMesh out = segmentOrDie(g, {});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%u triangles -> %zu segments in %.3f s\n", g.triangleCount(), out.segments.size(), seconds);
    EXPECT_LT(seconds, kTimeLimitSeconds);
    EXPECT_EQ(out.source_triangle.size(), g.triangleCount());
  }
}

}  // namespace
}  // namespace lfm
