#include "argus/dispatch/pose_search.hpp"

namespace argus {

RailState aimed_state(const RailSensor& sensor, double u, const Interval& angles, const Demand& demand) {
  const Vec3 position = sensor.rail.point(u);
  const Vec3& target = demand.target.position;
  const double azimuth = std::atan2(target.y() - position.y(), target.x() - position.x());
  return {u, 0.0, std::clamp(sensor.pan.nearest(azimuth), angles.lo, angles.hi)};
}

PoseChoice best_pose_within(const SensorCell& cell, size_t sensor, const Interval& positions,
                            const Interval& angles, const Demand& demand, const PoseSearchOptions& options) {
  return best_pose_for(
      cell.sensors[sensor], positions, angles, demand, options,
      [&](const RailState& s) { return sensor_visibility(cell, sensor, s, demand); },
      [&](const RailState& s) { return information_tie_break(cell, sensor, s, demand); });
}

double information_tie_break(const SensorCell& cell, size_t sensor, const RailState& state, const Demand& demand) {
  const auto information = sensor_information(cell, sensor, state, demand);
  return information ? information->trace() : 0.0;
}

FeasibleRegion feasible_region(const SensorCell& cell, size_t sensor, const RailState& state, double dt) {
  const RailSensor& s = cell.sensors[sensor];
  const Dynamics& limits = cell.dynamics[sensor];
  return {reachable_positions(state, limits, dt, s.rail.length()), reachable_angles(state.alpha, limits, dt, s.pan)};
}

FeasibleRegion whole_range(const SensorCell& cell, size_t sensor) {
  const RailSensor& s = cell.sensors[sensor];
  return {{0.0, s.rail.length()}, {s.pan.lo, s.pan.hi}};
}

PoseChoice best_achievable_pose(const SensorCell& cell, size_t sensor, const RailState& state, double dt,
                                const Demand& demand, const PoseSearchOptions& options) {
  const FeasibleRegion region = feasible_region(cell, sensor, state, dt);
  return best_pose_within(cell, sensor, region.positions, region.angles, demand, options);
}

PoseChoice best_possible_pose(const SensorCell& cell, size_t sensor, const Demand& demand,
                              const PoseSearchOptions& options) {
  const FeasibleRegion region = whole_range(cell, sensor);
  return best_pose_within(cell, sensor, region.positions, region.angles, demand, options);
}

}  // namespace argus
