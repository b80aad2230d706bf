#include "offline/fit/view_interpolation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace lfm {
namespace {

using Points = std::vector<Eigen::Vector2f>;

// Weights are stored as float: a normalised triple sums to 1 within a few ulp (~2e-7).
constexpr float kSumTolerance = 1e-6f;
// Σ w p from float weights and float points of magnitude ≤ 1: ~1e-7 of rounding; 1e-5 leaves
// room while still catching a wrong face or a wrong hull edge (errors of a grid step, 1/16+).
constexpr double kPositionTolerance = 1e-5;

Points randomDisk(int count, unsigned seed, float radius = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Points points;
  while (int(points.size()) < count) {
    const Eigen::Vector2f p(unit(rng), unit(rng));
    if (p.norm() <= 1.0f) points.push_back(radius * p);
  }
  return points;
}

Eigen::Vector2d node(int a, int b, int n) { return {-1.0 + 2.0 * a / (n - 1), -1.0 + 2.0 * b / (n - 1)}; }

ViewInterpolation run(const Points& points, int n = 32, ViewSetKind* kind = nullptr) {
  ViewInterpolationOptions options;
  options.grid_resolution = n;
  return interpolateViews(points, options, kind);
}

// Σ w_k p_k of one column: where on the XY map the interpolated direction lies.
Eigen::Vector2d position(const ViewWeights& column, const Points& points) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) p += double(column.weight[k]) * points[column.view[k]].cast<double>();
  return p;
}

void expectValid(const ViewInterpolation& result, int view_count, int n) {
  ASSERT_EQ(result.view_count, view_count);
  ASSERT_EQ(result.grid_resolution, n);
  ASSERT_EQ(result.columns.size(), size_t(n) * n);
  for (size_t i = 0; i < result.columns.size(); ++i) {
    const ViewWeights& c = result.columns[i];
    float sum = 0;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(c.weight[k])) << "column " << i;
      ASSERT_GE(c.weight[k], 0.0f) << "column " << i;
      ASSERT_GE(c.view[k], 0) << "column " << i;
      ASSERT_LT(c.view[k], view_count) << "column " << i;
      if (c.weight[k] == 0.0f) {
        ASSERT_EQ(c.view[k], 0) << "unused slot of column " << i;
      }
      sum += c.weight[k];
    }
    ASSERT_NEAR(sum, 1.0f, kSumTolerance) << "column " << i;
  }
}

// Counter-clockwise convex hull (Andrew's monotone chain), collinear points dropped.
std::vector<Eigen::Vector2d> convexHull(const Points& points) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& q : points) p.push_back(q.cast<double>());
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto turn = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

Eigen::Vector2d nearestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return a + t * (b - a);
}

// The point of the (closed, convex) hull nearest to p: p itself inside, else on a boundary edge.
Eigen::Vector2d nearestInHull(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  bool inside = true;
  Eigen::Vector2d best = hull[0];
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    if ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x() < 0) inside = false;
    const Eigen::Vector2d q = nearestOnSegment(p, a, b);
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return inside ? p : best;
}

// Every node's interpolated position is the nearest point of the hull (itself inside).
void expectNearestHullPoint(const ViewInterpolation& result, const Points& points) {
  const std::vector<Eigen::Vector2d> hull = convexHull(points);
  const int n = result.grid_resolution;
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < n; ++a) {
      const Eigen::Vector2d expected = nearestInHull(hull, node(a, b, n));
      const Eigen::Vector2d actual = position(result.columns[size_t(b) * n + a], points);
      ASSERT_NEAR((actual - expected).norm(), 0.0, kPositionTolerance) << "node " << a << ", " << b;
    }
  }
}

// Projection onto a convex set is 1-Lipschitz, so neighbouring nodes' positions are at most one
// grid step apart (plus float rounding): no jumps anywhere, inside or outside the hull.
void expectContinuous(const ViewInterpolation& result, const Points& points) {
  const int n = result.grid_resolution;
  const double step = 2.0 / (n - 1);
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < n; ++a) {
      const Eigen::Vector2d p = position(result.columns[size_t(b) * n + a], points);
      if (a + 1 < n) {
        ASSERT_LE((position(result.columns[size_t(b) * n + a + 1], points) - p).norm(), step + kPositionTolerance);
      }
      if (b + 1 < n) {
        ASSERT_LE((position(result.columns[size_t(b + 1) * n + a], points) - p).norm(), step + kPositionTolerance);
      }
    }
  }
}

TEST(ViewInterpolation, WeightsAreValidOnRandomSets) {
  for (int count : {3, 4, 7, 20, 100, 300}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      for (int n : {2, 7, 32}) {
        ViewSetKind kind{};
        const Points points = randomDisk(count, seed * 1000 + count);
        const ViewInterpolation result = run(points, n, &kind);
        EXPECT_EQ(kind, ViewSetKind::Delaunay);
        expectValid(result, count, n);
      }
    }
  }
}

TEST(ViewInterpolation, ReproducesLinearFunctionsInsideTheHull) {
  // Barycentric weights are exact for linear functions; f(X, Y) spans about [-2, 3] here, so
  // float weights contribute ~5e-7 of error against the 1e-5 allowed.
  auto f = [](const Eigen::Vector2d& p) { return 0.3 + 1.7 * p.x() - 0.8 * p.y(); };
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Points points = randomDisk(50, seed);
    const std::vector<Eigen::Vector2d> hull = convexHull(points);
    const int n = 32;
    const ViewInterpolation result = run(points, n);
    int inside = 0;
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < n; ++a) {
        const Eigen::Vector2d x = node(a, b, n);
        if ((nearestInHull(hull, x) - x).norm() != 0.0) continue;
        ++inside;
        const ViewWeights& c = result.columns[size_t(b) * n + a];
        double value = 0;
        for (int k = 0; k < 3; ++k) value += c.weight[k] * f(points[c.view[k]].cast<double>());
        ASSERT_NEAR(value, f(x), 1e-5) << "node " << a << ", " << b;
      }
    }
    EXPECT_GT(inside, n * n / 3);  // the test is about the inside: make sure there is one
  }
}

TEST(ViewInterpolation, ViewOnAGridNodeTakesTheWholeWeight) {
  // N = 17: node coordinates are multiples of 1/8, exact in float, so the views sit on nodes.
  const int n = 17;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> index(0, n - 1);
  Points points;
  std::vector<std::pair<int, int>> nodes;
  while (points.size() < 25) {
    const int a = index(rng), b = index(rng);
    const Eigen::Vector2d x = node(a, b, n);
    if (x.norm() > 1.0 || std::find(nodes.begin(), nodes.end(), std::pair{a, b}) != nodes.end()) continue;
    nodes.push_back({a, b});
    points.push_back(x.cast<float>());
  }
  ViewSetKind kind{};
  const ViewInterpolation result = run(points, n, &kind);
  ASSERT_EQ(kind, ViewSetKind::Delaunay);  // 25 random nodes of a lattice: not all on one line
  expectValid(result, int(points.size()), n);
  for (size_t i = 0; i < nodes.size(); ++i) {
    const ViewWeights& c = result.columns[size_t(nodes[i].second) * n + nodes[i].first];
    EXPECT_EQ(c.view[0], int(i));
    EXPECT_FLOAT_EQ(c.weight[0], 1.0f);
    EXPECT_EQ(c.weight[1], 0.0f);
    EXPECT_EQ(c.weight[2], 0.0f);
  }
}

TEST(ViewInterpolation, OutsideTheHullTakesTheNearestBoundaryPoint) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    // A small cloud leaves most of the grid outside its hull.
    const Points points = randomDisk(30, 50 + seed, 0.6f);
    const ViewInterpolation result = run(points);
    expectValid(result, 30, 32);
    expectNearestHullPoint(result, points);
    expectContinuous(result, points);
  }
}

TEST(ViewInterpolation, NoPointsIsEmpty) {
  ViewSetKind kind{};
  const ViewInterpolation result = run({}, 8, &kind);
  EXPECT_EQ(kind, ViewSetKind::Empty);
  EXPECT_EQ(result.view_count, 0);
  EXPECT_EQ(result.grid_resolution, 8);
  ASSERT_EQ(result.columns.size(), 64u);
  for (const ViewWeights& c : result.columns) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(c.weight[k], 0.0f);
      EXPECT_EQ(c.view[k], 0);
    }
  }
}

TEST(ViewInterpolation, OnePointIsSingle) {
  ViewSetKind kind{};
  const ViewInterpolation result = run({{0.2f, -0.4f}}, 8, &kind);
  EXPECT_EQ(kind, ViewSetKind::Single);
  expectValid(result, 1, 8);
  for (const ViewWeights& c : result.columns) EXPECT_EQ(c.weight[0], 1.0f);
}

TEST(ViewInterpolation, TwoPointsInterpolateAlongTheirSegment) {
  const Points points = {{-0.3f, 0.1f}, {0.5f, 0.4f}};
  ViewSetKind kind{};
  const ViewInterpolation result = run(points, 32, &kind);
  EXPECT_EQ(kind, ViewSetKind::Collinear);
  expectValid(result, 2, 32);
  // The nearest point of the segment is the clamped projection onto the line.
  const Eigen::Vector2d a = points[0].cast<double>(), b = points[1].cast<double>();
  for (int j = 0; j < 32; ++j) {
    for (int i = 0; i < 32; ++i) {
      const Eigen::Vector2d actual = position(result.columns[size_t(j) * 32 + i], points);
      ASSERT_NEAR((actual - nearestOnSegment(node(i, j, 32), a, b)).norm(), 0.0, kPositionTolerance);
    }
  }
  expectContinuous(result, points);
}

// Collinear sets: each node lands on its clamped projection, blended from the two neighbours
// along the line only (a blend of non-neighbours could hit the same point with other weights).
void expectCollinear(const Points& points) {
  SCOPED_TRACE(testing::Message() << "first point " << points[0].transpose() << ", " << points.size() << " points");
  ViewSetKind kind{};
  const int n = 32;
  const ViewInterpolation result = run(points, n, &kind);
  ASSERT_EQ(kind, ViewSetKind::Collinear);
  expectValid(result, int(points.size()), n);
  // Order along the line by the coordinate with the larger spread.
  Eigen::Vector2f lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int axis = hi.x() - lo.x() >= hi.y() - lo.y() ? 0 : 1;
  std::vector<int> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return points[i][axis] < points[j][axis]; });
  const Eigen::Vector2d first = points[order.front()].cast<double>(), last = points[order.back()].cast<double>();
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < n; ++a) {
      const ViewWeights& c = result.columns[size_t(b) * n + a];
      const Eigen::Vector2d expected = nearestOnSegment(node(a, b, n), first, last);
      ASSERT_NEAR((position(c, points) - expected).norm(), 0.0, kPositionTolerance) << "node " << a << ", " << b;
      ASSERT_EQ(c.weight[2], 0.0f);
      if (c.weight[1] > 0) {
        const int rank0 = int(std::find(order.begin(), order.end(), c.view[0]) - order.begin());
        const int rank1 = int(std::find(order.begin(), order.end(), c.view[1]) - order.begin());
        ASSERT_EQ(std::abs(rank0 - rank1), 1) << "node " << a << ", " << b;
      }
    }
  }
  expectContinuous(result, points);
}

TEST(ViewInterpolation, CollinearPointsInterpolateAlongTheLine) {
  expectCollinear({{-0.5f, 0.25f}, {0.75f, 0.25f}, {0.0f, 0.25f}, {0.5f, 0.25f}});      // horizontal, unsorted
  expectCollinear({{0.3f, 0.9f}, {0.3f, -0.2f}, {0.3f, 0.1f}, {0.3f, -0.6f}});          // vertical
  expectCollinear({{-0.5f, -0.5f}, {0.0f, 0.0f}, {0.25f, 0.25f}, {0.625f, 0.625f}});    // through the origin
  expectCollinear({{-1.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}});                         // rim to rim
  expectCollinear({{0.0f, -0.25f}, {-0.5f, 0.75f}, {0.25f, -0.75f}, {-0.125f, 0.0f}});  // first view inside
}

TEST(ViewInterpolation, DuplicatesAreRepresentedByTheirLowestIndex) {
  const Points triangle = {{-0.5f, -0.4f}, {0.6f, -0.3f}, {0.1f, 0.7f}};
  // Views 3–6 duplicate the corners, exactly or within the default 1e-5.
  const Points points = {triangle[0],
                         triangle[1],
                         triangle[2],
                         triangle[1],
                         triangle[0] + Eigen::Vector2f(4e-6f, -3e-6f),
                         triangle[2] + Eigen::Vector2f(0.0f, 9e-6f),
                         triangle[0]};
  ViewSetKind kind{};
  const ViewInterpolation result = run(points, 32, &kind);
  EXPECT_EQ(kind, ViewSetKind::Delaunay);
  expectValid(result, int(points.size()), 32);
  const ViewInterpolation reference = run(triangle, 32);
  for (size_t i = 0; i < result.columns.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(result.columns[i].view[k] < 3) << "column " << i << " references a duplicate";
    }
    ASSERT_EQ(std::memcmp(&result.columns[i], &reference.columns[i], sizeof(ViewWeights)), 0) << "column " << i;
  }
}

TEST(ViewInterpolation, DuplicateDistanceIsRespected) {
  // 2e-5 apart: distinct at the default 1e-5, so three points make a (thin) triangle.
  const Points points = {{0.1f, 0.1f}, {0.1f + 2e-5f, 0.1f}, {0.1f, 0.1f + 2e-5f}};
  ViewSetKind kind{};
  expectValid(run(points, 16, &kind), 3, 16);
  EXPECT_EQ(kind, ViewSetKind::Delaunay);
  ViewInterpolationOptions options;
  options.grid_resolution = 16;
  options.duplicate_distance = 1e-4f;
  const ViewInterpolation merged = interpolateViews(points, options, &kind);
  EXPECT_EQ(kind, ViewSetKind::Single);
  for (const ViewWeights& c : merged.columns) EXPECT_EQ(c.view[0], 0);
}

TEST(ViewInterpolation, AllDuplicatesOfOnePointAreSingle) {
  const Points points = {{0.4f, 0.4f}, {0.4f, 0.4f}, {0.4f + 3e-6f, 0.4f}, {0.4f, 0.4f - 5e-6f}};
  ViewSetKind kind{};
  const ViewInterpolation result = run(points, 8, &kind);
  EXPECT_EQ(kind, ViewSetKind::Single);
  expectValid(result, 4, 8);
  for (const ViewWeights& c : result.columns) {
    EXPECT_EQ(c.view[0], 0);
    EXPECT_EQ(c.weight[0], 1.0f);
  }
}

// Cocircular sets: whichever diagonal is chosen, the weights are valid, linear functions are
// reproduced, and the result does not depend on the input order (CGAL's perturbation).
void expectCocircularHandled(const Points& points) {
  SCOPED_TRACE(testing::Message() << points.size() << " cocircular points");
  ViewSetKind kind{};
  const ViewInterpolation result = run(points, 32, &kind);
  ASSERT_EQ(kind, ViewSetKind::Delaunay);
  expectValid(result, int(points.size()), 32);
  expectNearestHullPoint(result, points);
  const ViewInterpolation again = run(points, 32);
  ASSERT_EQ(std::memcmp(result.columns.data(), again.columns.data(), result.columns.size() * sizeof(ViewWeights)), 0);
  Points reversed(points.rbegin(), points.rend());
  const ViewInterpolation other = run(reversed, 32);
  for (size_t i = 0; i < result.columns.size(); ++i) {
    ASSERT_NEAR((position(result.columns[i], points) - position(other.columns[i], reversed)).norm(), 0.0,
                kPositionTolerance);
  }
}

TEST(ViewInterpolation, CocircularSetsAreValidAndDeterministic) {
  Points octagon;
  for (int i = 0; i < 8; ++i) {
    const double angle = 2 * std::numbers::pi * i / 8;
    octagon.push_back(Eigen::Vector2f(float(0.7 * std::cos(angle)), float(0.7 * std::sin(angle))));
  }
  expectCocircularHandled(octagon);
  expectCocircularHandled({{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}});
  Points lattice;  // a square grid of cameras: every cell is cocircular
  for (int j = -2; j <= 2; ++j) {
    for (int i = -2; i <= 2; ++i) lattice.push_back(Eigen::Vector2f(0.25f * i, 0.25f * j));
  }
  expectCocircularHandled(lattice);
}

TEST(ViewInterpolation, NearCollinearSetsStayFinite) {
  // Exactly representable 1e-9 off the line y = 0: the exact predicate sees a sliver triangle.
  const Points horizontal = {{-0.5f, 0.0f}, {0.0f, 0.0f}, {0.5f, 0.0f}, {0.1f, 1e-9f}};
  // One float ulp off the diagonal y = x.
  const Points diagonal = {{-0.6f, -0.6f}, {0.7f, 0.7f}, {0.2f, std::nextafter(0.2f, 1.0f)}};
  // On y = −0.3 − 2x in decimal, but 0.3f, 0.9f … round off it: collinear only on paper.
  const Points rounded = {{0.0f, -0.3f}, {-0.4f, 0.5f}, {0.3f, -0.9f}, {-0.1f, -0.1f}};
  for (const Points& points : {horizontal, diagonal, rounded}) {
    ViewSetKind kind{};
    const ViewInterpolation result = run(points, 32, &kind);
    EXPECT_EQ(kind, ViewSetKind::Delaunay);
    expectValid(result, int(points.size()), 32);
    expectNearestHullPoint(result, points);
    expectContinuous(result, points);
  }
}

TEST(ViewInterpolation, NeedleFacesInsideTheHullAreResolved) {
  // With merging off, two views 1e-8 apart make an interior needle too thin for barycentrics
  // (doubled area / longest edge² ≈ 8e-9); the grid row y = 0 (N = 33) runs along its axis.
  const Points points = {{-0.75f, 0.0f}, {0.5f, -5e-9f}, {0.5f, 5e-9f}, {0.0f, 0.9f}, {0.0f, -0.9f}, {0.9f, 0.0f}};
  ViewInterpolationOptions options;
  options.grid_resolution = 33;
  options.duplicate_distance = 0.0f;
  ViewSetKind kind{};
  const ViewInterpolation result = interpolateViews(points, options, &kind);
  EXPECT_EQ(kind, ViewSetKind::Delaunay);
  expectValid(result, int(points.size()), 33);
  expectNearestHullPoint(result, points);
  expectContinuous(result, points);
}

TEST(ViewInterpolation, RimPointsAreHandled) {
  Points points;
  for (int i = 0; i < 12; ++i) {
    const double angle = 0.37 + 2 * std::numbers::pi * i / 12 + 0.05 * (i % 3);
    const double radius = i % 4 == 0 ? 1.0 + 1e-3 : 1.0;  // rounding may leave the disk slightly
    points.push_back(Eigen::Vector2f(float(radius * std::cos(angle)), float(radius * std::sin(angle))));
  }
  points.push_back({0.1f, -0.2f});
  const ViewInterpolation result = run(points);
  expectValid(result, int(points.size()), 32);
  expectNearestHullPoint(result, points);
  expectContinuous(result, points);
}

TEST(ViewInterpolation, GrazingViewsInASmallArc) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> radius(0.99, 1.0), angle(1.0, 1.2);
  Points points;
  for (int i = 0; i < 10; ++i) {
    const double r = radius(rng), t = angle(rng);
    points.push_back(Eigen::Vector2f(float(r * std::cos(t)), float(r * std::sin(t))));
  }
  ViewSetKind kind{};
  const ViewInterpolation result = run(points, 32, &kind);
  EXPECT_EQ(kind, ViewSetKind::Delaunay);
  expectValid(result, 10, 32);
  expectNearestHullPoint(result, points);
  expectContinuous(result, points);
}

TEST(ViewInterpolation, SameInputGivesIdenticalBytes) {
  const Points points = randomDisk(120, 99);
  const ViewInterpolation first = run(points);
  const ViewInterpolation second = run(points);
  ASSERT_EQ(first.columns.size(), second.columns.size());
  EXPECT_EQ(std::memcmp(first.columns.data(), second.columns.data(), first.columns.size() * sizeof(ViewWeights)), 0);
}

TEST(ViewInterpolation, ShuffledInputGivesTheSamePositions) {
  // Random points are in general position, so the Delaunay triangulation is unique and the
  // interpolated geometry cannot depend on the order; only the view indices move.
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Points points = randomDisk(80, 200 + seed);
    Points shuffled = points;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(seed));
    const ViewInterpolation a = run(points), b = run(shuffled);
    for (size_t i = 0; i < a.columns.size(); ++i) {
      ASSERT_NEAR((position(a.columns[i], points) - position(b.columns[i], shuffled)).norm(), 0.0, kPositionTolerance)
          << "column " << i;
    }
  }
}

TEST(ViewInterpolation, TimingSanity) {
  // Not an assertion: the best of 20 batches, so other jobs on a shared machine distort less.
  for (int count : {20, 100, 300}) {
    const Points points = randomDisk(count, 5);
    const int batches = 20, calls = 10;
    double best = std::numeric_limits<double>::infinity();
    size_t checksum = 0;
    for (int batch = 0; batch < batches; ++batch) {
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < calls; ++i) checksum += run(points).columns.size();
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / calls);
    }
    std::printf("[ timing   ] V = %3d, N = 32: %.1f us per call\n", count, 1e6 * best);
    EXPECT_EQ(checksum, size_t(batches) * calls * 32 * 32);
  }
}

}  // namespace
}  // namespace lfm
