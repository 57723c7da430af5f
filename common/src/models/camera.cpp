#include "argus/models/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace argus {

std::string CameraParams::violation() const {
  std::ostringstream out;
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(position_variance)) out << "position_variance: must be a finite number > 0";
  else if (!positive(reference_distance)) out << "reference_distance: must be a finite number > 0";
  else if (!non_negative(distance_exponent)) out << "distance_exponent: must be a finite number >= 0";
  else if (!(std::isfinite(depth_ratio) && depth_ratio >= 1.0)) out << "depth_ratio: must be a finite number >= 1";
  else if (!(non_negative(best_bearing) && best_bearing < kPi / 2)) out << "best_bearing: must be in [0, pi/2)";
  else if (!non_negative(bearing_gain)) out << "bearing_gain: must be a finite number >= 0";
  else if (!(positive(max_bearing) && max_bearing <= kPi / 2 && max_bearing > best_bearing))
    out << "max_bearing: must be in (best_bearing, pi/2]";
  else if (!positive(normal_variance)) out << "normal_variance: must be a finite number > 0";
  else if (!(positive(fov) && fov < kPi / 2)) out << "fov: must be in (0, pi/2)";
  else if (!non_negative(axis_gain)) out << "axis_gain: must be a finite number >= 0";
  return out.str();
}

CameraModel::CameraModel(const CameraParams& params, int dimension) : params_(params), dimension_(dimension) {
  if (const auto why = params.violation(); !why.empty()) throw ArgusError("camera model: " + why);
  if (dimension != 2 && dimension != 3) throw ArgusError("camera model: dimension must be 2 or 3");
}

CameraGeometry CameraModel::geometry(const SensorPose& pose, const Target& target) const {
  CameraGeometry g;
  Vec3 d = target.position - pose.position;
  if (dimension_ == 2) d.z() = 0.0;
  g.distance = d.norm();
  g.line_of_sight = g.distance > 0.0 ? Vec3(d / g.distance) : Vec3::UnitX();
  Vec3 normal = target.normal;
  if (dimension_ == 2) normal.z() = 0.0;
  const double n = normal.norm();
  // Eq 3 with the direction from the target back to the camera: 0 when facing the marker.
  g.bearing = n > 0.0 ? std::acos(std::clamp(-g.line_of_sight.dot(normal / n), -1.0, 1.0)) : 0.0;
  const double beta = dimension_ == 2 ? 0.0 : pose.beta;
  const Vec3 axis(std::cos(beta) * std::cos(pose.alpha), std::cos(beta) * std::sin(pose.alpha), std::sin(beta));
  g.off_axis = std::acos(std::clamp(axis.dot(g.line_of_sight), -1.0, 1.0));
  return g;
}

bool CameraModel::sees(const CameraGeometry& g) const {
  return g.distance > 0.0 && g.bearing < params_.max_bearing && g.off_axis < params_.fov;
}

double CameraModel::variance_factor(const CameraGeometry& g) const {
  const double bearing_error = g.bearing - params_.best_bearing;
  return std::pow(g.distance / params_.reference_distance, params_.distance_exponent) *
         (1.0 + params_.bearing_gain * bearing_error * bearing_error) *
         (1.0 + params_.axis_gain * g.off_axis * g.off_axis);
}

double CameraModel::normal_variance(const SensorPose& pose, const Target& target) const {
  const CameraGeometry g = geometry(pose, target);
  if (!sees(g)) return std::numeric_limits<double>::infinity();
  return params_.normal_variance * variance_factor(g);
}

namespace {

// Information (or covariance, with inverted variances) with `along` variance on the line of
// sight and `across` on every direction perpendicular to it: across I + (along - across) e e^T.
Covariance line_of_sight_matrix(const Vec3& e, double along, double across, int dimension) {
  const VecN u = e.head(dimension);
  return Covariance(across * Covariance::Identity(dimension, dimension) + (along - across) * u * u.transpose());
}

}  // namespace

std::optional<Covariance> CameraModel::covariance(const SensorPose& pose, const Target& target) const {
  const CameraGeometry g = geometry(pose, target);
  if (!sees(g)) return std::nullopt;
  const double lateral = params_.position_variance * variance_factor(g);
  return line_of_sight_matrix(g.line_of_sight, params_.depth_ratio * lateral, lateral, dimension_);
}

Covariance CameraModel::accuracy(const SensorPose& pose, const Target& target) const {
  const CameraGeometry g = geometry(pose, target);
  const double lateral = params_.position_variance * variance_factor(g);
  return line_of_sight_matrix(g.line_of_sight, params_.depth_ratio * lateral, lateral, dimension_);
}

std::optional<Covariance> CameraModel::information(const SensorPose& pose, const Target& target) const {
  const CameraGeometry g = geometry(pose, target);
  if (!sees(g)) return std::nullopt;
  const double lateral = params_.position_variance * variance_factor(g);
  return line_of_sight_matrix(g.line_of_sight, 1.0 / (params_.depth_ratio * lateral), 1.0 / lateral, dimension_);
}

double CameraModel::visibility(const SensorPose& pose, const Target& target, MatrixNorm norm) const {
  const CameraGeometry g = geometry(pose, target);
  if (!sees(g)) return 0.0;
  const double lateral = params_.position_variance * variance_factor(g);
  VecN principal = VecN::Constant(dimension_, lateral);
  principal(0) = params_.depth_ratio * lateral;
  return 1.0 / principal_norm(principal, norm);
}

VecN CameraModel::variance_floor(double min_range, double) const {
  const double lateral =
      params_.position_variance * std::pow(std::max(min_range, 0.0) / params_.reference_distance, params_.distance_exponent);
  VecN floor = VecN::Constant(dimension_, lateral);
  floor(0) = params_.depth_ratio * lateral;
  return floor;
}

}  // namespace argus
