#include "offline/fit/light_field.h"

namespace lfm {

Eigen::MatrixXf denseMatrix(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation) {
  const int grid = int(interpolation.columns.size());
  Eigen::MatrixXf dense = Eigen::MatrixXf::Zero(samples.rows(), grid);
  for (int n = 0; n < grid; ++n) {
    const ViewWeights& column = interpolation.columns[n];
    for (int k = 0; k < 3; ++k) {
      if (column.weight[k] != 0.0f) dense.col(n) += column.weight[k] * samples.col(column.view[k]);
    }
  }
  return dense;
}

}  // namespace lfm
