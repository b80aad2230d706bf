#pragma once
// View interpolation (§8.1.2): the XY-map points of a vertex's visible views → weights of each
// N × N grid direction over those views (the sparse W of Eq. 8.3).

#include <span>

#include <Eigen/Core>

#include "offline/light_field.h"

namespace lfm {

// How the weights were built, for reports and tests.
enum class ViewSetKind {
  Empty,      // no view: every weight is 0
  Single,     // one distinct direction: every grid point takes it with weight 1
  Collinear,  // all distinct directions on one line: 1D interpolation along it
  Delaunay,   // Delaunay triangulation of the distinct directions
};

struct ViewInterpolationOptions {
  int grid_resolution = 32;           // N
  float duplicate_distance = 1e-5f;   // points closer than this are one direction (weights split equally)
};

// points: (d·x, d·y) of each visible view in the vertex frame, inside the unit disk (up to
// rounding). Grid points inside the hull get barycentric weights of their Delaunay triangle;
// grid points outside get the weights of the nearest point of the hull boundary (so the field
// is continuous and never extrapolates beyond the data). Every column's weights are ≥ 0 and sum
// to 1 (except Empty). Deterministic.
ViewInterpolation interpolateViews(std::span<const Eigen::Vector2f> points,
                                   const ViewInterpolationOptions& options, ViewSetKind* kind = nullptr);

// XY-map coordinates of a unit direction d in a frame (Eq. 5.2 without the texture scale).
inline Eigen::Vector2f xyMap(const Eigen::Vector3f& d, const Eigen::Vector3f& x, const Eigen::Vector3f& y) {
  return {d.dot(x), d.dot(y)};
}

}  // namespace lfm
