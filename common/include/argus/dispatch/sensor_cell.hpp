#pragma once
// The sensing cell a dispatcher works on: rail-mounted sensors, their motion limits in
// the system under test, and the obstacles of the workspace.

#include "argus/kinematics/rail.hpp"
#include "argus/models/sensor_model.hpp"
#include "argus/occlusion/obstacle.hpp"

#include <string>
#include <vector>

namespace argus {

struct RailSensor {
  std::string id;
  Rail rail;
  AngleLimits pan;
  double tilt = 0.0;  // fixed elevation beta of the axis (3-D), rad
  SensorModelPtr model;

  SensorPose pose(const RailState& state) const { return {rail.point(state.u), state.alpha, tilt}; }
};

struct SensorCell {
  int dimension = 2;
  std::vector<RailSensor> sensors;
  std::vector<Dynamics> dynamics;  // one per sensor, same order
  std::vector<Obstacle> obstacles;
  MatrixNorm norm = MatrixNorm::kSpectral;

  size_t size() const { return sensors.size(); }
};

// v_s of `target` from `state`, 0 when occluded or out of view (seed 000 eq 1).
double sensor_visibility(const SensorCell& cell, size_t sensor, const RailState& state, const Vec3& target);

// Covariance of sensor `sensor` at `state` for `target`, nothing when occluded or out of view.
std::optional<Covariance> sensor_covariance(const SensorCell& cell, size_t sensor, const RailState& state,
                                            const Vec3& target);

// R^-1 of sensor `sensor` at `state` for `target`, nothing when occluded or out of view.
std::optional<Covariance> sensor_information(const SensorCell& cell, size_t sensor, const RailState& state,
                                             const Vec3& target);

}  // namespace argus
