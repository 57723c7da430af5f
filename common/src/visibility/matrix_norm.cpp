#include "argus/visibility/matrix_norm.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace argus {

MatrixNorm parse_matrix_norm(std::string_view name) {
  if (name == "spectral") return MatrixNorm::kSpectral;
  if (name == "frobenius") return MatrixNorm::kFrobenius;
  throw ArgusError("unknown matrix norm '" + std::string(name) + "' (expected spectral or frobenius)");
}

std::string to_string(MatrixNorm norm) {
  return norm == MatrixNorm::kSpectral ? "spectral" : "frobenius";
}

namespace {

double largest_eigenvalue(const Covariance& m) {
  if (m.rows() == 2) {
    // Closed form for a symmetric 2x2: mean + sqrt(half-difference^2 + off-diagonal^2).
    const double mean = 0.5 * (m(0, 0) + m(1, 1));
    const double half_diff = 0.5 * (m(0, 0) - m(1, 1));
    return mean + std::hypot(half_diff, m(0, 1));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(Eigen::Matrix3d(m), Eigen::EigenvaluesOnly);
  return solver.eigenvalues().maxCoeff();
}

}  // namespace

double covariance_norm(const Covariance& covariance, MatrixNorm norm) {
  if (norm == MatrixNorm::kFrobenius) return covariance.norm();
  return largest_eigenvalue(covariance);
}

double principal_norm(const VecN& principal_variances, MatrixNorm norm) {
  if (norm == MatrixNorm::kFrobenius) return principal_variances.norm();
  return principal_variances.maxCoeff();
}

}  // namespace argus
