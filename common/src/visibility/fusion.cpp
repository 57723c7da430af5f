#include "argus/visibility/fusion.hpp"

#include <Eigen/LU>

namespace argus {

std::optional<Covariance> fuse_covariances(std::span<const std::optional<Covariance>> covariances) {
  std::optional<Covariance> information;
  for (const auto& r : covariances) {
    if (!r) continue;
    const Covariance r_inverse = r->inverse();
    if (information) {
      *information += r_inverse;
    } else {
      information = r_inverse;
    }
  }
  if (!information) return std::nullopt;
  return Covariance(information->inverse());
}

double fused_visibility(std::span<const std::optional<Covariance>> covariances, MatrixNorm norm) {
  const auto p = fuse_covariances(covariances);
  if (!p) return 0.0;
  return 1.0 / covariance_norm(*p, norm);
}

double fused_visibility_of_information(std::span<const std::optional<Covariance>> informations, MatrixNorm norm) {
  std::optional<Covariance> total;
  for (const auto& info : informations) {
    if (!info) continue;
    if (total) *total += *info;
    else total = *info;
  }
  return total ? visibility_from_information(*total, norm) : 0.0;
}

}  // namespace argus
