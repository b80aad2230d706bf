#include "offline/fit/view_interpolation.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "lfmformat/check.h"

namespace lfm {
namespace {

// Exact predicates decide collinearity and the Delaunay flips, so near-degenerate inputs cannot
// produce an inconsistent triangulation; constructions stay inexact because we only read points.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;  // info: distinct index
using TriangulationData = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, TriangulationData>;

using Vec2 = Eigen::Vector2d;

// A face whose doubled area is below this fraction of its longest edge² (an angle of about
// 1e-8 rad) gives barycentrics with cancellation errors above 1e-8; such faces are not
// rasterised, and the few nodes inside them are resolved by nearest point (blendUnclaimed).
constexpr double kSliverRatio = 1e-8;
// Barycentric slack for claiming a node during rasterisation: the same node computed from the
// two faces of a shared edge can round to a tiny negative in both; the clamp then moves it by
// under 1e-9 of the triangle size, far below float precision of the stored weights.
constexpr double kInsideSlack = 1e-9;
// Weights below this are dropped (then renormalised): they change nothing visible and keep
// nodes that lie on an edge or a view at 2 or 1 slots, so F = I · W skips their multiply-adds.
constexpr double kNegligibleWeight = 1e-9;

// Up to three (distinct-direction index, weight) pairs, in double until the column is stored.
struct Blend {
  int count = 0;
  std::array<int, 3> index{0, 0, 0};
  std::array<double, 3> weight{0, 0, 0};
};

// One representative per duplicate cluster.
struct DistinctViews {
  std::vector<Vec2> point;
  std::vector<int> view;  // index into the caller's points of each representative
};

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double nodeCoordinate(int i, int n) { return n > 1 ? -1.0 + 2.0 * i / (n - 1) : 0.0; }

Vec2 gridNode(int a, int b, int n) { return {nodeCoordinate(a, n), nodeCoordinate(b, n)}; }

// Greedy in index order: a point joins the lowest-index representative within `distance`, else
// it becomes one. Representatives are then pairwise farther apart than `distance`, and the lowest
// index of each cluster represents it. Splitting a direction's weight over all its duplicates
// would need more than the three slots a column has (a triangle of duplicated corners needs 6),
// so the others' samples are simply not referenced; they image the same direction anyway.
// Candidates come from a window of the points sorted by x, so the cost is O(V log V), not V².
DistinctViews mergeDuplicates(std::span<const Eigen::Vector2f> points, double distance) {
  const int count = int(points.size());
  std::vector<Vec2> p(count);
  for (int i = 0; i < count; ++i) {
    p[i] = points[i].cast<double>();
    LFM_CHECK_MSG(std::isfinite(p[i].x()) && std::isfinite(p[i].y()), "caller guarantees finite points");
  }
  std::vector<int> by_x(count), rank(count);
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(),
            [&](int i, int j) { return p[i].x() < p[j].x() || (p[i].x() == p[j].x() && i < j); });
  for (int r = 0; r < count; ++r) rank[by_x[r]] = r;

  const double distance2 = distance * distance;
  std::vector<char> is_representative(count, 0);
  DistinctViews distinct;
  for (int i = 0; i < count; ++i) {
    int representative = i;
    auto consider = [&](int j) {
      if (j < representative && is_representative[j] && (p[j] - p[i]).squaredNorm() <= distance2) representative = j;
    };
    for (int r = rank[i] - 1; r >= 0 && p[by_x[r]].x() >= p[i].x() - distance; --r) consider(by_x[r]);
    for (int r = rank[i] + 1; r < count && p[by_x[r]].x() <= p[i].x() + distance; ++r) consider(by_x[r]);
    if (representative == i) {
      is_representative[i] = 1;
      distinct.point.push_back(p[i]);
      distinct.view.push_back(i);
    }
  }
  return distinct;
}

// The nearest point of segment [a, b] to p as a blend of its ends; returns the squared distance.
double blendOnSegment(const Vec2& p, const Vec2& a, const Vec2& b, int ia, int ib, Blend* blend) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  *blend = Blend{2, {ia, ib, 0}, {1.0 - t, t, 0.0}};
  return (a + t * ab - p).squaredNorm();
}

// Triangle (a, b, c) counter-clockwise, with the numbers rasterisation needs once per face.
struct Face {
  std::array<int, 3> index;
  std::array<Vec2, 3> corner;
  double area2 = 0;  // twice the signed area
  bool well_shaped = false;
};

Face makeFace(const DistinctViews& distinct, int i0, int i1, int i2) {
  Face face{{i0, i1, i2}, {distinct.point[i0], distinct.point[i1], distinct.point[i2]}};
  const auto& c = face.corner;
  face.area2 = cross(c[1] - c[0], c[2] - c[0]);
  const double longest2 =
      std::max({(c[1] - c[0]).squaredNorm(), (c[2] - c[1]).squaredNorm(), (c[0] - c[2]).squaredNorm()});
  face.well_shaped = face.area2 > kSliverRatio * longest2;
  return face;
}

std::array<double, 3> barycentrics(const Face& face, const Vec2& p) {
  const auto& c = face.corner;
  const double l0 = cross(c[1] - p, c[2] - p) / face.area2;
  const double l1 = cross(c[2] - p, c[0] - p) / face.area2;
  return {l0, l1, 1.0 - l0 - l1};
}

// The nearest point of the closed triangle to p; returns the squared distance.
double blendOnFace(const Face& face, const Vec2& p, Blend* blend) {
  if (face.well_shaped) {
    const std::array<double, 3> l = barycentrics(face, p);
    if (std::min({l[0], l[1], l[2]}) >= 0) {
      *blend = Blend{3, face.index, l};
      return 0;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    Blend edge;
    const int k1 = (k + 1) % 3;
    const double d2 = blendOnSegment(p, face.corner[k], face.corner[k1], face.index[k], face.index[k1], &edge);
    if (d2 < best) {
      best = d2;
      *blend = edge;
    }
  }
  return best;
}

// Clamps, drops negligible weights, renormalises and stores with the caller's view indices,
// slots sorted by view so equal inputs give equal bytes.
ViewWeights finishColumn(const Blend& blend, const DistinctViews& distinct) {
  std::array<std::pair<int, double>, 3> slots{};
  int used = 0;
  double sum = 0;
  for (int k = 0; k < blend.count; ++k) {
    const double w = blend.weight[k];
    if (!(w >= kNegligibleWeight)) continue;  // also drops NaN, should a caller pass one
    slots[used++] = {distinct.view[blend.index[k]], w};
    sum += w;
  }
  if (used == 0) {  // unreachable for a valid blend (weights ≥ 0 summing to 1); stay valid anyway
    slots[used++] = {distinct.view[blend.index[0]], 1.0};
    sum = 1.0;
  }
  // Three elements: an insertion sort (std::sort here trips a false -Warray-bounds in GCC 12).
  for (int k = 1; k < used; ++k) {
    for (int j = k; j > 0 && slots[j].first < slots[j - 1].first; --j) std::swap(slots[j], slots[j - 1]);
  }
  ViewWeights column;
  for (int k = 0; k < used; ++k) {
    column.view[k] = slots[k].first;
    column.weight[k] = float(slots[k].second / sum);
  }
  return column;
}

void fillSingle(const DistinctViews& distinct, ViewInterpolation* out) {
  const Blend blend{1, {0, 0, 0}, {1.0, 0.0, 0.0}};
  std::fill(out->columns.begin(), out->columns.end(), finishColumn(blend, distinct));
}

// All distinct directions on one line: order them along it and interpolate between the two
// neighbours of each node's projection, holding the end values beyond the ends.
void fillCollinear(const DistinctViews& distinct, ViewInterpolation* out) {
  const int count = int(distinct.point.size());
  const Vec2 origin = distinct.point[0];
  int far = 1;
  for (int i = 2; i < count; ++i) {
    if ((distinct.point[i] - origin).squaredNorm() > (distinct.point[far] - origin).squaredNorm()) far = i;
  }
  const Vec2 direction = (distinct.point[far] - origin).normalized();
  std::vector<double> t(count);
  for (int i = 0; i < count; ++i) t[i] = (distinct.point[i] - origin).dot(direction);
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return t[i] < t[j]; });
  std::vector<double> sorted_t(count);
  for (int i = 0; i < count; ++i) sorted_t[i] = t[order[i]];

  const int n = out->grid_resolution;
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < n; ++a) {
      const double s = (gridNode(a, b, n) - origin).dot(direction);
      Blend blend;
      if (s <= sorted_t.front()) {
        blend = Blend{1, {order.front(), 0, 0}, {1.0, 0, 0}};
      } else if (s >= sorted_t.back()) {
        blend = Blend{1, {order.back(), 0, 0}, {1.0, 0, 0}};
      } else {
        const int hi = int(std::upper_bound(sorted_t.begin(), sorted_t.end(), s) - sorted_t.begin());
        const int lo = hi - 1;
        const double span = sorted_t[hi] - sorted_t[lo];
        const double w = span > 0 ? (s - sorted_t[lo]) / span : 0.0;
        blend = Blend{2, {order[lo], order[hi], 0}, {1.0 - w, w, 0}};
      }
      out->columns[size_t(b) * n + a] = finishColumn(blend, distinct);
    }
  }
}

// Hull edges counter-clockwise (interior on the left), as pairs of distinct indices.
std::vector<std::array<int, 2>> hullEdges(const Delaunay& dt) {
  std::vector<std::array<int, 2>> edges;
  const Delaunay::Vertex_handle infinite = dt.infinite_vertex();
  Delaunay::Face_circulator f = dt.incident_faces(infinite), end = f;
  do {
    const int i = f->index(infinite);
    edges.push_back({f->vertex(Delaunay::cw(i))->info(), f->vertex(Delaunay::ccw(i))->info()});
  } while (++f != end);
  return edges;
}

// Nodes the rasteriser did not claim: outside the hull (or within rounding of its boundary) they
// take the nearest boundary point, which is unique and continuous because the hull is convex;
// inside they sit in a sliver face and take the nearest point of the nearest face.
Blend blendUnclaimed(const Vec2& p, const DistinctViews& distinct, const std::vector<std::array<int, 2>>& hull,
                     const std::vector<Face>& faces) {
  Blend best_blend;
  double best = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (const auto& [i0, i1] : hull) {
    const Vec2& a = distinct.point[i0];
    const Vec2& b = distinct.point[i1];
    // The nearest boundary point of a convex polygon lies on an edge that p is outside of.
    if (cross(b - a, p - a) >= 0) continue;
    inside = false;
    Blend blend;
    const double d2 = blendOnSegment(p, a, b, i0, i1, &blend);
    if (d2 < best) {
      best = d2;
      best_blend = blend;
    }
  }
  if (!inside) return best_blend;
  for (const Face& face : faces) {
    Blend blend;
    const double d2 = blendOnFace(face, p, &blend);
    if (d2 < best) {
      best = d2;
      best_blend = blend;
    }
  }
  return best_blend;
}

// Rasterises each well-shaped face over the grid (cheaper than a point location per node:
// each face visits only its bounding box), then resolves the nodes no face claimed.
void fillDelaunay(const Delaunay& dt, const DistinctViews& distinct, ViewInterpolation* out) {
  std::vector<Face> faces;
  faces.reserve(dt.number_of_faces());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    faces.push_back(makeFace(distinct, f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()));
  }
  const std::vector<std::array<int, 2>> hull = hullEdges(dt);

  const int n = out->grid_resolution;
  const double to_grid = 0.5 * (n - 1);
  auto nodeRange = [&](double lo, double hi) {
    const int first = std::max(0, int(std::floor((lo + 1.0) * to_grid)));
    const int last = std::min(n - 1, int(std::ceil((hi + 1.0) * to_grid)));
    return std::pair{first, last};
  };
  std::vector<char> claimed(size_t(n) * n, 0);
  for (const Face& face : faces) {
    if (!face.well_shaped) continue;
    const auto& c = face.corner;
    const auto [a0, a1] = nodeRange(std::min({c[0].x(), c[1].x(), c[2].x()}), std::max({c[0].x(), c[1].x(), c[2].x()}));
    const auto [b0, b1] = nodeRange(std::min({c[0].y(), c[1].y(), c[2].y()}), std::max({c[0].y(), c[1].y(), c[2].y()}));
    for (int b = b0; b <= b1; ++b) {
      for (int a = a0; a <= a1; ++a) {
        const size_t node = size_t(b) * n + a;
        if (claimed[node]) continue;
        const std::array<double, 3> l = barycentrics(face, gridNode(a, b, n));
        if (std::min({l[0], l[1], l[2]}) < -kInsideSlack) continue;
        claimed[node] = 1;
        out->columns[node] = finishColumn(Blend{3, face.index, l}, distinct);
      }
    }
  }
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < n; ++a) {
      const size_t node = size_t(b) * n + a;
      if (!claimed[node])
        out->columns[node] = finishColumn(blendUnclaimed(gridNode(a, b, n), distinct, hull, faces), distinct);
    }
  }
}

}  // namespace

ViewInterpolation interpolateViews(std::span<const Eigen::Vector2f> points, const ViewInterpolationOptions& options,
                                   ViewSetKind* kind) {
  LFM_CHECK(options.grid_resolution >= 2);
  ViewInterpolation out;
  out.view_count = int(points.size());
  out.grid_resolution = std::max(0, options.grid_resolution);
  out.columns.assign(size_t(out.grid_resolution) * out.grid_resolution, ViewWeights{});

  const DistinctViews distinct = mergeDuplicates(points, std::max(0.0, double(options.duplicate_distance)));
  ViewSetKind result = ViewSetKind::Empty;
  if (distinct.point.size() == 1) {
    result = ViewSetKind::Single;
    fillSingle(distinct, &out);
  } else if (distinct.point.size() > 1) {
    // The range insert spatially sorts first (its shuffle has a fixed seed, so it is
    // reproducible), which keeps each point location short. CGAL's symbolic perturbation makes
    // cocircular configurations triangulate the same way whatever the insertion order.
    std::vector<std::pair<Delaunay::Point, int>> sites;
    sites.reserve(distinct.point.size());
    for (int i = 0; i < int(distinct.point.size()); ++i)
      sites.emplace_back(Delaunay::Point(distinct.point[i].x(), distinct.point[i].y()), i);
    Delaunay dt;
    dt.insert(sites.begin(), sites.end());
    if (dt.dimension() == 0) {  // unreachable: distinct points are distinct to CGAL too
      result = ViewSetKind::Single;
      fillSingle(distinct, &out);
    } else if (dt.dimension() == 1) {
      result = ViewSetKind::Collinear;
      fillCollinear(distinct, &out);
    } else {
      result = ViewSetKind::Delaunay;
      fillDelaunay(dt, distinct, &out);
    }
  }
  if (kind) *kind = result;
  return out;
}

}  // namespace lfm
