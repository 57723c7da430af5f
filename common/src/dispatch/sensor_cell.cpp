#include "argus/dispatch/sensor_cell.hpp"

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

}  // namespace argus
