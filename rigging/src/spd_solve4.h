#pragma once
// The solution of a x = b for a symmetric positive definite 4x4 `a`, as Eigen's
// `a.llt().solve(b)` computes it, operation for operation and so bit for bit (the test compares
// them on millions of matrices, failing ones included): an unblocked Cholesky factorization of the
// lower triangle, then the two triangular solves with their sums in Eigen's order. Eigen's general
// code goes through run-time sized blocks for a fixed 4x4 and takes several times as long; the
// sphere-mesh collapse solves one of these for every candidate merge.

#include <cmath>

#include <Eigen/Core>

namespace posable::rigging {

inline Eigen::Vector4d spd_solve4(const Eigen::Matrix4d& a, const Eigen::Vector4d& b) {
  double l[4][4];  // l[i][j] for i >= j: the factor, where the factorization got to
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j <= i; ++j) l[i][j] = a(i, j);
  }
  for (int k = 0; k < 4; ++k) {
    double x = l[k][k];
    if (k > 0) {
      double squares = l[k][0] * l[k][0];
      for (int j = 1; j < k; ++j) squares = squares + l[k][j] * l[k][j];
      x -= squares;
    }
    // Eigen stops here and leaves the rest as it is; its solve then goes on regardless.
    if (x <= 0.0) break;
    x = std::sqrt(x);
    l[k][k] = x;
    for (int i = k + 1; i < 4; ++i) {
      if (k > 0) {
        double sum = 0.0;
        for (int j = 0; j < k; ++j) sum = sum + l[i][j] * l[k][j];
        l[i][k] = l[i][k] + -1.0 * sum;
      }
      l[i][k] /= x;
    }
  }
  // L y = b, each row's sum split in halves; then Lᵀ x = y, each row's sum of pairs first.
  double y[4] = {b(0), b(1), b(2), b(3)};
  y[0] /= l[0][0];
  y[1] -= l[1][0] * y[0];
  y[1] /= l[1][1];
  y[2] -= l[2][0] * y[0] + l[2][1] * y[1];
  y[2] /= l[2][2];
  y[3] -= l[3][0] * y[0] + (l[3][1] * y[1] + l[3][2] * y[2]);
  y[3] /= l[3][3];
  y[3] /= l[3][3];
  y[2] -= l[3][2] * y[3];
  y[2] /= l[2][2];
  y[1] -= l[2][1] * y[2] + l[3][1] * y[3];
  y[1] /= l[1][1];
  y[0] -= (l[1][0] * y[1] + l[2][0] * y[2]) + l[3][0] * y[3];
  y[0] /= l[0][0];
  return {y[0], y[1], y[2], y[3]};
}

}  // namespace posable::rigging
