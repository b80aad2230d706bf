#pragma once
// View interpolation (§8.1.2): the XY-map points of a vertex's visible views → weights of each
// N × N grid direction over those views (the sparse W of Eq. 8.3).

#include <span>

#include <Eigen/Core>

#include "offline/fit/light_field.h"

namespace lfm {

// How the weights were built, for reports and tests.
enum class ViewSetKind {
  Empty,      // no view: every weight is 0
  Single,     // one distinct direction: every grid point takes it with weight 1
  Collinear,  // all distinct directions on one line: 1D interpolation along it
  Delaunay,   // Delaunay triangulation of the distinct directions
};

struct ViewInterpolationOptions {
  int grid_resolution = 32;  // N ≥ 2
  // Points at most this far apart (XY-map units) are one direction. Each cluster is represented
  // by its lowest view index, which takes the whole weight: a column has three slots, too few to
  // split a triangle's weights over duplicated corners. 0 still merges exact duplicates.
  float duplicate_distance = 1e-5f;
};

// points: (d·x, d·y) of each visible view in the vertex frame, inside the unit disk up to
// rounding (|p| slightly above 1 is fine); the caller guarantees they are finite (asserted in
// debug builds). Returns view_count = points.size(), grid_resolution = N and N × N columns.
//   0 points: Empty, every weight 0.
//   1 distinct direction: Single, weight 1 on it everywhere.
//   distinct directions on one line (exact predicate): Collinear, each node projected onto the
//     line and interpolated between its two neighbours there, the end view beyond either end.
//   otherwise: Delaunay. Nodes inside the hull get the barycentric weights of their Delaunay
//     triangle; nodes outside get the weights of the nearest point of the hull boundary (so the
//     field is continuous and never extrapolates beyond the data).
// Every column's weights are ≥ 0 and sum to 1 (except Empty); used slots come first, sorted by
// view index, unused slots are view 0 / weight 0. Cocircular sets take CGAL's symbolically
// perturbed triangulation, which does not depend on the input order. Deterministic: equal
// inputs give equal bytes.
ViewInterpolation interpolateViews(std::span<const Eigen::Vector2f> points, const ViewInterpolationOptions& options,
                                   ViewSetKind* kind = nullptr);

// XY-map coordinates of a unit direction d in a frame (Eq. 5.2 without the texture scale).
inline Eigen::Vector2f xyMap(const Eigen::Vector3f& d, const Eigen::Vector3f& x, const Eigen::Vector3f& y) {
  return {d.dot(x), d.dot(y)};
}

}  // namespace lfm
