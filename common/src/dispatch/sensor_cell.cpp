#include "argus/dispatch/sensor_cell.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace argus {

Demand SensorCell::demand_at(const Vec3& point, double time) const {
  return {{point, target_normal}, obstacles_at(obstacles, time), {}};
}

Demand SensorCell::demand_over(const Vec3& point, const Covariance& spread, double time) const {
  Demand demand = demand_at(point, time);
  const int d = dimension;
  if (spread.rows() != d || spread.cols() != d || !spread.allFinite())
    throw ArgusError("demand_over: the spread must be a finite " + std::to_string(d) + "x" + std::to_string(d) + " covariance");
  const double kappa = 3.0 - d;
  // A symmetric square root that a covariance rounded to a slightly negative eigenvalue keeps.
  const Eigen::SelfAdjointEigenSolver<Covariance> eigen(spread);
  const VecN root_values = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Covariance root = eigen.eigenvectors() * root_values.asDiagonal() * eigen.eigenvectors().transpose();
  const double scale = std::sqrt(d + kappa);
  demand.samples.push_back({demand.target, kappa / (d + kappa)});
  for (int i = 0; i < d; ++i) {
    Vec3 offset = Vec3::Zero();
    offset.head(d) = scale * root.col(i);
    for (const double sign : {1.0, -1.0}) demand.samples.push_back({{point + sign * offset, target_normal}, 0.5 / (d + kappa)});
  }
  return demand;
}

Demand SensorCell::demand_for(const Vec3& point, const Covariance& spread, double time) const {
  return objective == DemandObjective::kExpected ? demand_over(point, spread, time) : demand_at(point, time);
}

namespace {

bool blocked(const SensorCell& cell, const SensorPose& pose, const std::vector<Obstacle>& obstacles, const Vec3& point) {
  return any_occludes(obstacles, pose.position, point, cell.dimension);
}

bool blocked(const SensorCell& cell, const SensorPose& pose, const Demand& demand) {
  return blocked(cell, pose, demand.obstacles, demand.target.position);
}

// The covariance a sensor can expect of a demand's distribution: E[R], averaged over the
// samples it sees, divided by p, the probability that it sees the object at all (their
// weight), so that its information is p E[R]^-1 and its visibility p / ||E[R]||.
//
// Why the covariance is averaged and not the visibility: 1/||R|| is so peaked about the
// axis (a 1 mm miss at 0.3 m multiplies a proximity sensor's bearing variance by 8) that
// the average of 2d + 1 samples of it is an average of misses, whereas the variances
// grow smoothly (quadratically) with the miss, which the unscented points average exactly.
std::optional<Covariance> expected_covariance(const SensorCell& cell, const RailSensor& s, const SensorPose& pose,
                                              const Demand& demand) {
  std::optional<Covariance> sum;
  double seen = 0.0;
  for (const DemandSample& sample : demand.samples) {
    if (blocked(cell, pose, demand.obstacles, sample.target.position)) continue;
    const auto r = s.model->covariance(pose, sample.target);
    if (!r) continue;
    sum = sum ? Covariance(*sum + sample.weight * *r) : Covariance(sample.weight * *r);
    seen += sample.weight;
  }
  if (!sum) return std::nullopt;
  return Covariance(*sum / (seen * seen));
}

}  // namespace

double sensor_visibility(const SensorCell& cell, size_t sensor, const RailState& state, const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (demand.samples.empty()) {
    if (blocked(cell, pose, demand)) return 0.0;
    return s.model->visibility(pose, demand.target, cell.norm);
  }
  const auto expected = expected_covariance(cell, s, pose, demand);
  return expected ? 1.0 / covariance_norm(*expected, cell.norm) : 0.0;
}

std::optional<Covariance> sensor_covariance(const SensorCell& cell, size_t sensor, const RailState& state,
                                            const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (!demand.samples.empty()) return expected_covariance(cell, s, pose, demand);
  if (blocked(cell, pose, demand)) return std::nullopt;
  return s.model->covariance(pose, demand.target);
}

std::optional<Covariance> sensor_information(const SensorCell& cell, size_t sensor, const RailState& state,
                                             const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (!demand.samples.empty()) {
    const auto expected = expected_covariance(cell, s, pose, demand);
    if (!expected) return std::nullopt;
    return Covariance(expected->inverse());
  }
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
