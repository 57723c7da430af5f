#include "argus/models/sensor_model.hpp"

#include <Eigen/LU>

#include <cmath>

namespace argus {

PolarGeometry polar_geometry(const SensorPose& pose, const Vec3& target) {
  const Vec3 d = target - pose.position;
  PolarGeometry g;
  g.range = d.norm();
  g.azimuth = std::atan2(d.y(), d.x());
  g.abs_elevation = d.z() == 0.0 ? 0.0 : std::atan2(d.z(), std::hypot(d.x(), d.y()));
  g.bearing = wrap_angle(g.azimuth - pose.alpha);
  g.elevation = wrap_angle(g.abs_elevation - pose.beta);
  return g;
}

std::optional<Covariance> SensorModel::information(const SensorPose& pose, const Target& target) const {
  const auto r = covariance(pose, target);
  if (!r) return std::nullopt;
  return Covariance(r->inverse());
}

double SensorModel::visibility(const SensorPose& pose, const Target& target, MatrixNorm norm) const {
  const auto r = covariance(pose, target);
  if (!r) return 0.0;
  return 1.0 / covariance_norm(*r, norm);
}

VecN SensorModel::variance_floor(double, double) const { return VecN::Zero(dimension()); }

std::optional<PolarVariances> SensorModel::polar_variances(double, double) const { return std::nullopt; }

Eigen::Matrix3d head_frame(double alpha, double beta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  Eigen::Matrix3d r;
  r.col(0) = Vec3(cb * ca, cb * sa, sb);
  r.col(1) = Vec3(-sa, ca, 0.0);
  r.col(2) = Vec3(-sb * ca, -sb * sa, cb);
  return r;
}

}  // namespace argus
