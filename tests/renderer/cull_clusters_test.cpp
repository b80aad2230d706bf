#include "renderer/cull_clusters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lfm::renderer {
namespace {

struct Mesh {
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  uint32_t triangleCount() const { return uint32_t(indices.size() / 3); }
};

// A tube around the z axis, `around` × `along` quads, triangles ordered ring by ring: the order in
// which the converter's traversal leaves a solid of revolution (chess), so consecutive triangles
// form rings that span the whole object.
Mesh tube(int around, int along) {
  Mesh m;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const double a = 2 * M_PI * i / around;
      m.positions.insert(m.positions.end(), {float(std::cos(a)), float(std::sin(a)), float(2.0 * j / along)});
    }
  auto vertex = [&](int i, int j) { return uint32_t(j * around + i % around); };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      m.indices.insert(m.indices.end(), {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  return m;
}

// A flat grid over [-1, 1]² at z = 0, `columns` × `rows` quads, triangles ordered row by row.
Mesh grid(int columns, int rows) {
  Mesh m;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i)
      m.positions.insert(m.positions.end(), {float(-1.0 + 2.0 * i / columns), float(-1.0 + 2.0 * j / rows), 0.0f});
  auto vertex = [&](int i, int j) { return uint32_t(j * (columns + 1) + i); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      m.indices.insert(m.indices.end(), {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  return m;
}

std::vector<uint32_t> allTriangles(const Mesh& m) {
  std::vector<uint32_t> ids(m.triangleCount());
  std::iota(ids.begin(), ids.end(), 0u);
  return ids;
}

// The sum over clusters of their boxes' edge sums (dx + dy + dz): the mean width of a box, up to
// a constant, which is what decides how often a plane at a random place and angle cuts through it
// (so that a frustum cull can drop neither side). Volume would not do: strips and square patches
// of a flat grid have the same summed area.
double summedBoxWidth(const Mesh& m, const std::vector<uint32_t>& ids, const std::vector<uint32_t>& starts) {
  double sum = 0;
  for (size_t c = 0; c < starts.size(); ++c) {
    const size_t end = c + 1 < starts.size() ? starts[c + 1] : ids.size();
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = starts[c]; i < end; ++i)
      for (int corner = 0; corner < 3; ++corner)
        for (int a = 0; a < 3; ++a) {
          const double v = m.positions[m.indices[ids[i] * 3 + corner] * 3 + a];
          lo[a] = std::min(lo[a], v), hi[a] = std::max(hi[a], v);
        }
    sum += (hi[0] - lo[0]) + (hi[1] - lo[1]) + (hi[2] - lo[2]);
  }
  return sum;
}

// The contract's shape: starts ascending from 0, ceil(n / max) clusters of at most max triangles
// and at least max / 2 (the cuts follow each half's share), ids ascending within each, and
// every input id exactly once.
void expectClusters(const std::vector<uint32_t>& input, const std::vector<uint32_t>& output,
                    const std::vector<uint32_t>& starts, uint32_t max_cluster) {
  ASSERT_EQ(output.size(), input.size());
  ASSERT_EQ(starts.size(), (input.size() + max_cluster - 1) / max_cluster);
  ASSERT_FALSE(starts.empty());
  EXPECT_EQ(starts.front(), 0u);
  for (size_t c = 0; c < starts.size(); ++c) {
    const size_t end = c + 1 < starts.size() ? starts[c + 1] : output.size();
    ASSERT_LT(starts[c], end) << "cluster " << c << " is empty";
    EXPECT_LE(end - starts[c], max_cluster) << c;
    if (starts.size() > 1) {
      EXPECT_GE(end - starts[c], max_cluster / 2) << c;
    }
    EXPECT_TRUE(std::is_sorted(output.begin() + starts[c], output.begin() + end)) << c;
  }
  std::vector<uint32_t> a = input, b = output;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
}

TEST(ClusterTriangles, KeepsEveryTriangleOnceInClustersOfAtMostTheLimit) {
  const Mesh m = tube(64, 20);  // 2560 triangles
  for (uint32_t max_cluster : {1u, 7u, 64u, 256u, 5000u}) {
    SCOPED_TRACE(max_cluster);
    std::vector<uint32_t> ids = allTriangles(m);
    ids.erase(ids.begin() + 100, ids.begin() + 300);  // a draw list holds a subset
    const std::vector<uint32_t> input = ids;
    const std::vector<uint32_t> starts = clusterTriangles(ids, m.indices, m.positions, max_cluster);
    expectClusters(input, ids, starts, max_cluster);
  }
}

// Same set of ids in another order, same result: the order depends on positions and ids only.
TEST(ClusterTriangles, IsDeterministicWhateverTheInputOrder) {
  const Mesh m = tube(32, 16);
  std::vector<uint32_t> forward = allTriangles(m), backward(forward.rbegin(), forward.rend()), shuffled = forward;
  for (size_t i = 0; i < shuffled.size(); ++i) std::swap(shuffled[i], shuffled[(i * 7919) % shuffled.size()]);
  const auto a = clusterTriangles(forward, m.indices, m.positions, 64);
  const auto b = clusterTriangles(backward, m.indices, m.positions, 64);
  const auto c = clusterTriangles(shuffled, m.indices, m.positions, 64);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  EXPECT_EQ(forward, backward);
  EXPECT_EQ(forward, shuffled);
  EXPECT_NE(forward, allTriangles(m)) << "the rings should have been reordered";
}

// Runs of 256 consecutive triangles in row or ring order are strips across the whole mesh (on the
// tube, rings holding its whole cross-section); clusters are patches. Measured: the clusters'
// summed box width is 0.36 of the rows' on the grid, 0.37 of the rings' on the tube; the bound,
// 0.5, sits between those and 1, so that the test fails when clusters stop being compact, not
// with the split's details.
TEST(ClusterTriangles, ClustersAreFarMoreCompactThanRowsOrRings) {
  for (const auto& [mesh, bound] : {std::pair{grid(128, 32), 0.5}, std::pair{tube(128, 32), 0.5}}) {
    // 8192 triangles: a row or ring of 128 quads is 256 triangles
    std::vector<uint32_t> in_order = allTriangles(mesh), rows;
    for (uint32_t i = 0; i < in_order.size(); i += 256) rows.push_back(i);
    std::vector<uint32_t> clustered = in_order;
    const std::vector<uint32_t> starts = clusterTriangles(clustered, mesh.indices, mesh.positions, 256);
    ASSERT_EQ(starts.size(), rows.size());
    const double row_width = summedBoxWidth(mesh, in_order, rows);
    const double cluster_width = summedBoxWidth(mesh, clustered, starts);
    EXPECT_LT(cluster_width, bound * row_width) << cluster_width << " against " << row_width;
  }
}

TEST(ClusterTriangles, DegenerateInputs) {
  const Mesh m = tube(8, 4);  // 64 triangles
  std::vector<uint32_t> none;
  EXPECT_TRUE(clusterTriangles(none, m.indices, m.positions, 16).empty());

  std::vector<uint32_t> one{5};
  EXPECT_EQ(clusterTriangles(one, m.indices, m.positions, 16), std::vector<uint32_t>{0});
  EXPECT_EQ(one, std::vector<uint32_t>{5});

  // Shorter than a cluster: one cluster, in ascending order (the converter's).
  std::vector<uint32_t> few{40, 3, 17, 9};
  EXPECT_EQ(clusterTriangles(few, m.indices, m.positions, 16), std::vector<uint32_t>{0});
  EXPECT_EQ(few, (std::vector<uint32_t>{3, 9, 17, 40}));

  // Every triangle at one point: no axis separates them, ties broken by id, still the contract.
  Mesh point;
  point.positions = {0.5f, -1.0f, 2.0f};
  point.indices.assign(3 * 1000, 0u);
  std::vector<uint32_t> ids = allTriangles(point);
  const std::vector<uint32_t> input = ids;
  const std::vector<uint32_t> starts = clusterTriangles(ids, point.indices, point.positions, 256);
  expectClusters(input, ids, starts, 256);
  EXPECT_EQ(ids, input) << "ties by id keep ascending order";

  // A limit of 0 is taken as 1 rather than dividing by it.
  std::vector<uint32_t> pair{1, 2};
  EXPECT_EQ(clusterTriangles(pair, m.indices, m.positions, 0).size(), 2u);
}

}  // namespace
}  // namespace lfm::renderer
