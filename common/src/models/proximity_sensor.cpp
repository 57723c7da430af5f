#include "argus/models/proximity_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace argus {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

std::string ProximityParams::violation() const {
  std::ostringstream out;
  auto check = [&](bool ok, const char* field, const char* rule, double value) {
    if (!ok && out.tellp() == 0) out << field << ": " << rule << " (got " << value << ")";
  };
  check(positive(a), "a", "must be a finite number > 0", a);
  check(non_negative(b1), "b1", "must be a finite number >= 0", b1);
  check(non_negative(b2), "b2", "must be a finite number >= 0", b2);
  check(non_negative(r_star), "r_star", "must be a finite number >= 0", r_star);
  check(positive(c), "c", "must be a finite number > 0", c);
  check(non_negative(d), "d", "must be a finite number >= 0", d);
  check(positive(theta_max) && theta_max <= kPi, "theta_max", "must be in (0, pi]", theta_max);
  check(positive(e), "e", "must be a finite number > 0", e);
  check(non_negative(f), "f", "must be a finite number >= 0", f);
  check(positive(phi_max) && phi_max <= kPi / 2, "phi_max", "must be in (0, pi/2]", phi_max);
  return out.str();
}

ProximityModel::ProximityModel(const ProximityParams& params, int dimension)
    : params_(params), dimension_(dimension) {
  if (const auto why = params.violation(); !why.empty()) throw ArgusError("proximity model: " + why);
  if (dimension != 2 && dimension != 3) throw ArgusError("proximity model: dimension must be 2 or 3");
}

double ProximityModel::range_variance(double range) const {
  const double offset = range - params_.r_star;
  const double growth = range < params_.r_star ? params_.b1 : params_.b2;
  return params_.a + growth * offset * offset;
}

double ProximityModel::bearing_variance(double bearing) const {
  if (std::abs(bearing) >= params_.theta_max) return kInfinity;
  return params_.c + params_.d * bearing * bearing;
}

double ProximityModel::elevation_variance(double elevation) const {
  if (std::abs(elevation) >= params_.phi_max) return kInfinity;
  return params_.e + params_.f * elevation * elevation;
}

bool ProximityModel::in_field_of_view(const PolarGeometry& g) const {
  if (std::abs(g.bearing) >= params_.theta_max) return false;
  return dimension_ == 2 || std::abs(g.elevation) < params_.phi_max;
}

VecN ProximityModel::principal_variances(const PolarGeometry& g) const {
  const double r2 = g.range * g.range;
  VecN v(dimension_);
  v(0) = range_variance(g.range);
  if (dimension_ == 2) {
    v(1) = r2 * bearing_variance(g.bearing);
  } else {
    const double cos_el = std::cos(g.abs_elevation);
    v(1) = r2 * cos_el * cos_el * bearing_variance(g.bearing);
    v(2) = r2 * elevation_variance(g.elevation);
  }
  return v;
}

Covariance ProximityModel::jacobian(const PolarGeometry& g) const {
  const double r = g.range;
  const double cp = std::cos(g.azimuth), sp = std::sin(g.azimuth);
  Covariance j(dimension_, dimension_);
  if (dimension_ == 2) {
    j << cp, -r * sp,
         sp,  r * cp;
    return j;
  }
  const double ce = std::cos(g.abs_elevation), se = std::sin(g.abs_elevation);
  j << ce * cp, -r * ce * sp, -r * se * cp,
       ce * sp,  r * ce * cp, -r * se * sp,
       se,       0.0,          r * ce;
  return j;
}

Vec3 ProximityModel::to_cartesian(const SensorPose& pose, double range, double bearing,
                                  double elevation) const {
  const double azimuth = pose.alpha + bearing;
  const double el = dimension_ == 2 ? 0.0 : pose.beta + elevation;
  const Vec3 direction(std::cos(el) * std::cos(azimuth), std::cos(el) * std::sin(azimuth), std::sin(el));
  return pose.position + range * direction;
}

std::optional<Covariance> ProximityModel::covariance(const SensorPose& pose, const Target& target) const {
  const PolarGeometry g = polar_geometry(pose, target.position);
  if (!in_field_of_view(g)) return std::nullopt;
  VecN polar_variances(dimension_);
  polar_variances(0) = range_variance(g.range);
  polar_variances(1) = bearing_variance(g.bearing);
  if (dimension_ == 3) polar_variances(2) = elevation_variance(g.elevation);
  const Covariance j = jacobian(g);
  return Covariance(j * polar_variances.asDiagonal() * j.transpose());
}

Covariance ProximityModel::accuracy(const SensorPose& pose, const Target& target) const {
  const PolarGeometry g = polar_geometry(pose, target.position);
  VecN polar_variances(dimension_);
  polar_variances(0) = range_variance(g.range);
  polar_variances(1) = params_.c + params_.d * g.bearing * g.bearing;
  if (dimension_ == 3) polar_variances(2) = params_.e + params_.f * g.elevation * g.elevation;
  const Covariance j = jacobian(g);
  return Covariance(j * polar_variances.asDiagonal() * j.transpose());
}

std::optional<Covariance> ProximityModel::information(const SensorPose& pose, const Target& target) const {
  const PolarGeometry g = polar_geometry(pose, target.position);
  if (!in_field_of_view(g)) return std::nullopt;
  const VecN lambda = principal_variances(g);
  const double cp = std::cos(g.azimuth), sp = std::sin(g.azimuth);
  if (dimension_ == 2) {
    const Eigen::Vector2d e_range(cp, sp), e_bearing(-sp, cp);
    return Covariance(e_range * e_range.transpose() / lambda(0) + e_bearing * e_bearing.transpose() / lambda(1));
  }
  const double ce = std::cos(g.abs_elevation), se = std::sin(g.abs_elevation);
  const Eigen::Vector3d e_range(ce * cp, ce * sp, se), e_bearing(-sp, cp, 0.0), e_elevation(-se * cp, -se * sp, ce);
  return Covariance(e_range * e_range.transpose() / lambda(0) + e_bearing * e_bearing.transpose() / lambda(1) +
                    e_elevation * e_elevation.transpose() / lambda(2));
}

double ProximityModel::visibility(const SensorPose& pose, const Target& target, MatrixNorm norm) const {
  const PolarGeometry g = polar_geometry(pose, target.position);
  if (!in_field_of_view(g)) return 0.0;
  return 1.0 / principal_norm(principal_variances(g), norm);
}

VecN ProximityModel::variance_floor(double min_range, double max_range) const {
  const double r = std::max(min_range, 0.0);
  VecN floor(dimension_);
  floor(0) = range_variance(std::clamp(params_.r_star, r, std::max(r, max_range)));
  floor(1) = dimension_ == 2 ? r * r * params_.c : 0.0;
  if (dimension_ == 3) floor(2) = r * r * params_.e;
  return floor;
}

}  // namespace argus
