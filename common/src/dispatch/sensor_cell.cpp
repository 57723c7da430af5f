#include "argus/dispatch/sensor_cell.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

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
  demand.spread = spread;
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

// Three-dimensional demands: the covariance a sensor can expect of a demand's distribution,
// E[R] averaged over the unscented samples it sees, divided by p, the probability that it sees
// the object at all (their weight); the information returned is p E[R]^-1.
//
// Why the covariance and not the information: 1/||R|| is so peaked about the axis that an
// average of 2d + 1 samples of it is an average of misses, whereas the variances grow smoothly
// (quadratically) with the miss, which the unscented points average exactly. It undervalues a
// good aim (docs/models.md, "Aiming at the object"); in the plane expected_information does not.
std::optional<Covariance> information_of_expected_covariance(const SensorCell& cell, const RailSensor& s,
                                                             const SensorPose& pose, const Demand& demand) {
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
  return Covariance(seen * seen * sum->inverse());
}

// How far from the mean the expected objective reads a distribution: its integration reaches
// 6 standard deviations across the line of sight (the unscented points less along it).
constexpr double kSpreadReach = 6.0;

// Where the offsets across the line of sight are integrated: [-6 sigma, 6 sigma], cut at the
// point where the sensor's axis crosses it and at distances h, 2h, 4h, ... on either side
// (h = 1e-4 sigma), so that every interval is small beside its distance to the information's
// peak on the axis, however narrow the peak.
std::vector<double> lateral_cuts(double sigma, double axis) {
  const double half = kSpreadReach * sigma;
  std::vector<double> cuts{-half, std::clamp(axis, -half, half), half};
  for (double h = 1e-4 * sigma; h < 2.0 * half; h *= 2.0)
    for (const double c : {axis - h, axis + h})
      if (c > -half && c < half) cuts.push_back(c);
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

// Planar demands: E[R^-1], the information a sensor can expect of a reading over the demand's
// distribution N(mean, spread) (a point it cannot see, or sees through an obstacle, gives none).
// A reading's information is sharply peaked about the sensor's axis (a proximity sensor's
// lateral variance is r^2 c + d l^2 at a miss l: 0.38 mm of miss at 0.3 m halves it), far
// narrower than the spread of a prediction, so the offset l across the line of sight is
// integrated on a mesh graded towards the axis (3-point Gauss-Legendre per interval), and the
// offset along it, given l, over three unscented points: the information varies smoothly along
// the line of sight. About 300 readings of the model per pose.
std::optional<Covariance> expected_information(const SensorCell& cell, const RailSensor& s, const SensorPose& pose,
                                               const Demand& demand) {
  const Vec3& mean = demand.target.position;
  const Eigen::Vector2d sight = (mean - pose.position).head<2>();
  const double range = sight.norm();
  if (range <= 0.0) return std::nullopt;
  const Eigen::Vector2d along = sight / range, across(-along.y(), along.x());
  const Covariance& p = demand.spread;
  const double across_variance = std::max(across.dot(p * across), 1e-18);
  const double across_sigma = std::sqrt(across_variance);
  const double slope = along.dot(p * across) / across_variance;  // E[along offset | l] = slope l
  const double along_sigma = std::sqrt(std::max(along.dot(p * along) - slope * slope * across_variance, 0.0));
  const double off_axis = std::remainder(pose.alpha - std::atan2(along.y(), along.x()), 2.0 * kPi);
  const double axis = std::abs(off_axis) < kPi / 2 ? range * std::tan(off_axis) : kSpreadReach * across_sigma;
  const std::vector<double> cuts = lateral_cuts(across_sigma, axis);

  static const std::array<std::pair<double, double>, 3> kLegendre{
      {{-std::sqrt(0.6), 5.0 / 9.0}, {0.0, 8.0 / 9.0}, {std::sqrt(0.6), 5.0 / 9.0}}};
  static const std::array<std::pair<double, double>, 3> kUnscented{
      {{-std::sqrt(3.0), 1.0 / 6.0}, {0.0, 2.0 / 3.0}, {std::sqrt(3.0), 1.0 / 6.0}}};
  const Vec3 along3(along.x(), along.y(), 0.0), across3(across.x(), across.y(), 0.0);
  Covariance sum = Covariance::Zero(cell.dimension, cell.dimension);
  double total = 0.0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double middle = 0.5 * (cuts[k] + cuts[k + 1]), half_width = 0.5 * (cuts[k + 1] - cuts[k]);
    for (const auto& [x, wx] : kLegendre) {
      const double l = middle + half_width * x;
      const double density = std::exp(-0.5 * l * l / across_variance);
      for (const auto& [z, wz] : kUnscented) {
        const double weight = wx * half_width * density * wz;
        total += weight;
        Target t = demand.target;
        t.position = mean + (slope * l + z * along_sigma) * along3 + l * across3;
        if (blocked(cell, pose, demand.obstacles, t.position)) continue;
        if (const auto info = s.model->information(pose, t)) sum += weight * *info;
      }
    }
  }
  return Covariance(sum / total);
}

// The information a sensor can expect of a demand with a distribution (objective: expected), or
// nothing when it can expect none in some direction.
std::optional<Covariance> expected_reading(const SensorCell& cell, const RailSensor& s, const SensorPose& pose,
                                           const Demand& demand) {
  auto info = cell.dimension == 2 ? expected_information(cell, s, pose, demand)
                                  : information_of_expected_covariance(cell, s, pose, demand);
  if (!info) return std::nullopt;
  const double largest = info->cwiseAbs().maxCoeff();
  if (!(largest > 0.0) || Eigen::SelfAdjointEigenSolver<Covariance>(*info).eigenvalues().minCoeff() <= 1e-12 * largest)
    return std::nullopt;
  return info;
}

}  // namespace

double sensor_visibility(const SensorCell& cell, size_t sensor, const RailState& state, const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (demand.samples.empty()) {
    if (blocked(cell, pose, demand)) return 0.0;
    return s.model->visibility(pose, demand.target, cell.norm);
  }
  const auto info = expected_reading(cell, s, pose, demand);
  return info ? 1.0 / covariance_norm(Covariance(info->inverse()), cell.norm) : 0.0;
}

std::optional<Covariance> sensor_covariance(const SensorCell& cell, size_t sensor, const RailState& state,
                                            const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (!demand.samples.empty()) {
    const auto info = expected_reading(cell, s, pose, demand);
    if (!info) return std::nullopt;
    return Covariance(info->inverse());
  }
  if (blocked(cell, pose, demand)) return std::nullopt;
  return s.model->covariance(pose, demand.target);
}

std::optional<Covariance> sensor_information(const SensorCell& cell, size_t sensor, const RailState& state,
                                             const Demand& demand) {
  const RailSensor& s = cell.sensors[sensor];
  const SensorPose pose = s.pose(state);
  if (!demand.samples.empty()) return expected_reading(cell, s, pose, demand);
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
  Interval ranges = range_interval(s, positions, demand.target.position);
  if (!demand.samples.empty()) {
    // The expected objective reads points kSpreadReach sigma across the line of sight and sqrt(3)
    // sigma along it: sqrt(kSpreadReach^2 + 3) standard deviations of the widest axis at most.
    const double widest = Eigen::SelfAdjointEigenSolver<Covariance>(demand.spread).eigenvalues().maxCoeff();
    const double reach = std::sqrt(kSpreadReach * kSpreadReach + 3.0) * std::sqrt(std::max(widest, 0.0));
    ranges = {std::max(0.0, ranges.lo - reach), ranges.hi + reach};
  }
  return s.model->variance_floor(ranges.lo, ranges.hi);
}

double visibility_ceiling(const SensorCell& cell, size_t sensor, const Interval& positions, const Demand& demand) {
  const VecN floor = variance_floor(cell, sensor, positions, demand);
  if (demand.samples.empty()) return visibility_ceiling(floor, cell.norm);
  // An expected reading averages readings whose lines of sight differ, so its weakest direction
  // can take some of each reading's stronger one: 1 / ||diag(floor)|| no longer bounds it. What
  // does, with 1 / ||M^-1|| <= lambda_min(M) for either norm: in the plane M = E[R^-1] and
  // lambda_min(M) <= tr(M) / d <= sum_i (1 / floor_i) / d; in 3-D M = p E[R]^-1 with p <= 1 and
  // lambda_min(M) <= 1 / lambda_max(E[R]) <= d / tr(E[R]) <= d / sum_i floor_i, finite where
  // the plane's bound is not (a 3-D proximity sensor's bearing floor is 0).
  if (cell.dimension == 3) {
    const double sum = floor.cwiseMax(0.0).sum();
    return sum > 0.0 ? cell.dimension / sum : std::numeric_limits<double>::infinity();
  }
  return information_trace_ceiling(floor) / cell.dimension;
}

}  // namespace argus
