#include "argus/dispatch/sensor_cell.hpp"

#include <algorithm>

namespace argus {

Demand SensorCell::demand_at(const Vec3& point, double time) const {
  return {{point, target_normal}, obstacles_at(obstacles, time)};
}

namespace {

bool blocked(const SensorCell& cell, const SensorPose& pose, const Demand& demand) {
  return any_occludes(demand.obstacles, pose.position, demand.target.position, cell.dimension);
}

}  // namespace

double sensor_visibility(const SensorCell& cell, size_t sensor, const RailState& state, const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (blocked(cell, pose, demand)) return 0.0;
  return s.model->visibility(pose, demand.target, cell.norm);
}

std::optional<Covariance> sensor_covariance(const SensorCell& cell, size_t sensor, const RailState& state,
                                            const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (blocked(cell, pose, demand)) return std::nullopt;
  return s.model->covariance(pose, demand.target);
}

std::optional<Covariance> sensor_information(const SensorCell& cell, size_t sensor, const RailState& state,
                                             const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (blocked(cell, pose, demand)) return std::nullopt;
  return s.model->information(pose, demand.target);
}

Interval range_interval(const RailSensor& sensor, const Interval& positions, const Vec3& target) {
  const Vec3 a = sensor.rail.point(positions.lo), b = sensor.rail.point(positions.hi);
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((target - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  const double nearest = (a + t * ab - target).norm();
  return {nearest, std::max((a - target).norm(), (b - target).norm())};
}

VecN variance_floor(const SensorCell& cell, size_t sensor, const Interval& positions, const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const Interval ranges = range_interval(s, positions, demand.target.position);
  return s.model->variance_floor(ranges.lo, ranges.hi);
}

double visibility_ceiling(const SensorCell& cell, size_t sensor, const Interval& positions, const Demand& demand) {
  return visibility_ceiling(variance_floor(cell, sensor, positions, demand), cell.norm);
}

}  // namespace argus
