#pragma once
// Randomised truncated SVD (Halko, Martinsson and Tropp 2011) of a dense matrix: the speed
// baseline the PCA factorisation is measured against, and a cross-check of its error.

#include <cstdint>

#include <Eigen/Core>

namespace lfm {

struct TruncatedSvd {
  Eigen::MatrixXf u;         // M × k, orthonormal columns
  Eigen::VectorXf singular;  // k, non-increasing
  Eigen::MatrixXf v;         // N × k, orthonormal columns
};

TruncatedSvd randomizedSvd(const Eigen::MatrixXf& matrix, int rank, int oversample = 5, int power_iterations = 2,
                           uint64_t seed = 1);

}  // namespace lfm
