#include "argus/visibility/matrix_norm.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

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

// Eigenvalues of a symmetric 2x2 or 3x3 matrix, ascending.
VecN eigenvalues(const Covariance& m) {
  VecN values(m.rows());
  if (m.rows() == 2) {
    // Closed form for a symmetric 2x2: mean -/+ sqrt(half-difference^2 + off-diagonal^2).
    const double mean = 0.5 * (m(0, 0) + m(1, 1));
    const double spread = std::hypot(0.5 * (m(0, 0) - m(1, 1)), m(0, 1));
    values << mean - spread, mean + spread;
    return values;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(Eigen::Matrix3d(m), Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

double largest_eigenvalue(const Covariance& m) { return eigenvalues(m).maxCoeff(); }

}  // namespace

double covariance_norm(const Covariance& covariance, MatrixNorm norm) {
  if (norm == MatrixNorm::kFrobenius) return covariance.norm();
  return largest_eigenvalue(covariance);
}

double visibility_from_information(const Covariance& information, MatrixNorm norm) {
  const VecN lambda = eigenvalues(information);
  if (norm == MatrixNorm::kSpectral) return std::max(lambda.minCoeff(), 0.0);
  if (lambda.minCoeff() <= 0.0) return 0.0;
  return 1.0 / lambda.cwiseInverse().norm();
}

double principal_norm(const VecN& principal_variances, MatrixNorm norm) {
  if (norm == MatrixNorm::kFrobenius) return principal_variances.norm();
  return principal_variances.maxCoeff();
}

double visibility_ceiling(const VecN& floor, MatrixNorm norm) {
  const double n = principal_norm(floor.cwiseMax(0.0), norm);
  return n > 0.0 ? 1.0 / n : std::numeric_limits<double>::infinity();
}

double information_trace_ceiling(const VecN& floor) {
  double trace = 0.0;
  for (int i = 0; i < floor.size(); ++i) {
    if (!(floor(i) > 0.0)) return std::numeric_limits<double>::infinity();
    trace += 1.0 / floor(i);
  }
  return trace;
}

}  // namespace argus
