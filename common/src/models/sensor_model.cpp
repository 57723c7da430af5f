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

}  // namespace argus
