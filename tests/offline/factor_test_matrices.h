#pragma once
// Matrices for the factorisation tests: random sparse view interpolations and exact fields.

#include <Eigen/Core>
#include <random>

#include "offline/fit/light_field.h"

namespace lfm::factor_testing {

using Eigen::MatrixXd;
using Eigen::MatrixXf;

// Each grid column mixes three random views (distinct where V ≥ 3) with random convex weights,
// like the Delaunay interpolation does; the float weights sum to 1 only within a few ulp.
inline ViewInterpolation randomViews(int views, int grid_resolution, std::mt19937& rng) {
  ViewInterpolation w;
  w.grid_resolution = grid_resolution;
  w.view_count = views;
  w.columns.resize(size_t(grid_resolution) * grid_resolution);
  std::uniform_int_distribution<int> pick(0, views - 1);
  std::uniform_real_distribution<float> unit(0.05f, 1.0f);
  for (ViewWeights& c : w.columns) {
    for (int k = 0; k < 3; ++k) {
      int view = pick(rng);
      while (views >= 3 && ((k > 0 && view == c.view[0]) || (k > 1 && view == c.view[1]))) view = pick(rng);
      c.view[k] = view;
      c.weight[k] = unit(rng);
    }
    const float sum = c.weight[0] + c.weight[1] + c.weight[2];
    for (float& weight : c.weight) weight /= sum;
  }
  return w;
}

// F = I·W in double from the float inputs: the exact matrix the factorisation sees.
inline MatrixXd exactField(const MatrixXf& samples, const ViewInterpolation& w) {
  MatrixXd f = MatrixXd::Zero(samples.rows(), Eigen::Index(w.columns.size()));
  for (size_t n = 0; n < w.columns.size(); ++n) {
    for (int k = 0; k < 3; ++k) {
      f.col(Eigen::Index(n)) += double(w.columns[n].weight[k]) * samples.col(w.columns[n].view[k]).cast<double>();
    }
  }
  return f;
}

// Σ_{i > k} σ_i² of F minus its mean column: the best any k terms on top of the mean can do.
inline MatrixXf randomMatrix(int rows, int cols, std::mt19937& rng, float lo = 0.0f, float hi = 1.0f) {
  std::uniform_real_distribution<float> unit(lo, hi);
  MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = unit(rng);
  return m;
}

}  // namespace lfm::factor_testing
