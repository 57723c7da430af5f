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
  // Where the sensing centre sits in the head frame, measured from the pan axis (seed 002
  // Appendix C: a camera's frame and its rotation axis need not coincide). Visibility is
  // planned at the axis; readings are taken from the sensing centre.
  Vec3 rotation_offset = Vec3::Zero();

  SensorPose pose(const RailState& state) const { return {rail.point(state.u), state.alpha, tilt}; }
  SensorPose sensing_pose(const RailState& state) const {
    SensorPose p = pose(state);
    p.position += head_frame(p.alpha, p.beta) * rotation_offset;
    return p;
  }
};

// A demand point as the sensors will meet it: where the object is (and which way its marker
// faces) and where the obstacles are at that demand instant.
struct Demand {
  Target target;
  std::vector<Obstacle> obstacles;
};

struct SensorCell {
  int dimension = 2;
  std::vector<RailSensor> sensors;
  std::vector<Dynamics> dynamics;  // one per sensor, same order
  std::vector<MovingObstacle> obstacles;
  Vec3 target_normal = Vec3::UnitZ();  // the object's marker normal (a fixed direction)
  MatrixNorm norm = MatrixNorm::kSpectral;
  double workspace_diagonal = 1.0;  // normalizes ranges in seed 003's state encoding

  size_t size() const { return sensors.size(); }
  // The demand at `point` at `time`: obstacles moved to where they will be then.
  Demand demand_at(const Vec3& point, double time) const;
};

// v_s of the demand from `state`, 0 when occluded or out of view (seed 000 eq 1).
double sensor_visibility(const SensorCell& cell, size_t sensor, const RailState& state, const Demand& demand);

// Covariance of sensor `sensor` at `state` for the demand, nothing when occluded or out of view.
std::optional<Covariance> sensor_covariance(const SensorCell& cell, size_t sensor, const RailState& state,
                                            const Demand& demand);

// R^-1 of sensor `sensor` at `state` for the demand, nothing when occluded or out of view.
std::optional<Covariance> sensor_information(const SensorCell& cell, size_t sensor, const RailState& state,
                                             const Demand& demand);

// The distances from `target` to the sensor's pan axis at rail positions u in `positions`.
Interval range_interval(const RailSensor& sensor, const Interval& positions, const Vec3& target);

// Lower bounds of the principal variances of any reading of the demand from rail positions in
// `positions` at any pan (SensorModel::variance_floor over their range interval).
VecN variance_floor(const SensorCell& cell, size_t sensor, const Interval& positions, const Demand& demand);

// Sound upper bound of v_s over every pose with u in `positions` and any pan: what pruned
// searches compare with (occlusion is left out; it only lowers v_s).
double visibility_ceiling(const SensorCell& cell, size_t sensor, const Interval& positions, const Demand& demand);

}  // namespace argus
