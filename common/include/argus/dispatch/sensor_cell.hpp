#pragma once
// The sensing cell a dispatcher works on: rail-mounted sensors, their motion limits in
// the system under test, and the obstacles of the workspace.

#include "argus/kinematics/rail.hpp"
#include "argus/models/sensor_model.hpp"
#include "argus/occlusion/obstacle.hpp"
#include "argus/vision/pinhole.hpp"

#include <string>
#include <vector>

namespace argus {

struct RailSensor {
  std::string id;
  Rail rail;
  AngleLimits pan;
  double tilt = 0.0;  // fixed elevation beta of the axis (3-D), rad
  SensorModelPtr model;
  // Where the sensing centre sits in the head frame, measured from the pan axis (bakhtari2008
  // Appendix C: a camera's frame and its rotation axis need not coincide). Visibility is
  // planned at the axis; readings are taken from the sensing centre.
  Vec3 rotation_offset = Vec3::Zero();
  // A camera's optics when it measures from images (scenario `measurement: image`).
  PinholeCamera pinhole;

  SensorPose pose(const RailState& state) const { return {rail.point(state.u), state.alpha, tilt}; }
  SensorPose sensing_pose(const RailState& state) const {
    SensorPose p = pose(state);
    p.position += head_frame(p.alpha, p.beta) * rotation_offset;
    return p;
  }
};

// A demand point as the sensors will meet it: where the object is (and which way its marker
// faces) and where the obstacles are at that demand instant.
//
// With the expected objective a demand also carries the predicted distribution of the point, its
// covariance and its unscented points: what the sensors' poses are chosen for is then the
// information expected over where the object may be, not that of the prediction's mean.
struct DemandSample {
  Target target;
  double weight = 0.0;
};

struct Demand {
  Target target;                     // the planned point: the prediction's mean
  std::vector<Obstacle> obstacles;
  std::vector<DemandSample> samples;  // the point's distribution; empty: the point alone
  Covariance spread;  // its covariance (the samples' second moment)
};

// What a dispatcher positions sensors for (`dispatch.objective`; docs/models.md, "Aiming at the
// object").
enum class DemandObjective {
  kPoint,  // the papers: the visibility of the predicted demand point
  kExpected,  // ours: the information expected over the prediction's distribution
};

struct SensorCell {
  int dimension = 2;
  std::vector<RailSensor> sensors;
  std::vector<Dynamics> dynamics;  // one per sensor, same order
  std::vector<MovingObstacle> obstacles;
  Vec3 target_normal = Vec3::UnitZ();  // the object's marker normal (a fixed direction)
  MatrixNorm norm = MatrixNorm::kSpectral;
  double workspace_diagonal = 1.0;  // normalizes ranges in naish2004's state encoding
  DemandObjective objective = DemandObjective::kPoint;

  size_t size() const { return sensors.size(); }
  // The demand at `point` at `time`: obstacles moved to where they will be then.
  Demand demand_at(const Vec3& point, double time) const;
  // The same with the point's distribution N(point, spread) as 2d + 1 unscented points
  // (Julier & Uhlmann, kappa = 3 - d, so that they match its fourth moments too): the
  // weights are 1/3 and 1/6 x 4 in 2-D; 0 and 1/6 x 6 in 3-D.
  Demand demand_over(const Vec3& point, const Covariance& spread, double time) const;
  // demand_over when the cell's objective is kExpected, else demand_at.
  Demand demand_for(const Vec3& point, const Covariance& spread, double time) const;
};

// A demand with a distribution is judged by the information the sensor can expect of it: in the
// plane E[R^-1] over N(mean, spread), integrated on a mesh graded towards the sensor's axis; in
// 3-D p E[R]^-1, E[R] over the unscented samples it sees and p their weight. Covariance,
// information and visibility below are that matrix's inverse, itself and 1 / ||its inverse||
// (docs/models.md, "Aiming at the object").

// v_s of the demand from `state`, 0 when occluded or out of view (naish2001a eq 1).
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
// `positions` at any pan (SensorModel::variance_floor over their range interval; for a demand
// with a distribution, over the ranges of every point the expected objective reads of it).
VecN variance_floor(const SensorCell& cell, size_t sensor, const Interval& positions, const Demand& demand);

// Sound upper bound of v_s over every pose with u in `positions` and any pan: what pruned
// searches compare with (occlusion is left out; it only lowers v_s). For a demand with a
// distribution, the information's trace bound over the dimension, which is looser.
double visibility_ceiling(const SensorCell& cell, size_t sensor, const Interval& positions, const Demand& demand);

}  // namespace argus
