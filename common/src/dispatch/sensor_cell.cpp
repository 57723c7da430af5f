#include "argus/dispatch/sensor_cell.hpp"

namespace argus {

double sensor_visibility(const SensorCell& cell, size_t sensor, const RailState& state, const Vec3& target) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (any_occludes(cell.obstacles, pose.position, target, cell.dimension)) return 0.0;
  return s.model->visibility(pose, target, cell.norm);
}

std::optional<Covariance> sensor_covariance(const SensorCell& cell, size_t sensor, const RailState& state,
                                            const Vec3& target) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (any_occludes(cell.obstacles, pose.position, target, cell.dimension)) return std::nullopt;
  return s.model->covariance(pose, target);
}

std::optional<Covariance> sensor_information(const SensorCell& cell, size_t sensor, const RailState& state,
                                             const Vec3& target) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (any_occludes(cell.obstacles, pose.position, target, cell.dimension)) return std::nullopt;
  return s.model->information(pose, target);
}

}  // namespace argus
