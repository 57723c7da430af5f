#include "argus/fusion/fuse.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <set>

namespace argus {

std::string to_string(FusionMethod method) {
  return method == FusionMethod::kInformation ? "information" : "optimal-region";
}

namespace {

void require_some(std::span<const Measurement> measurements, const char* method) {
  if (measurements.empty()) throw ArgusError(std::string(method) + " fusion: no measurement to fuse");
}

bool all_have_normals(std::span<const Measurement> measurements) {
  return std::all_of(measurements.begin(), measurements.end(), [](const Measurement& m) { return m.normal.has_value(); });
}

}  // namespace

Estimate information_fusion(std::span<const Measurement> measurements, int dimension,
                            const std::optional<PointPrediction>& prior) {
  require_some(measurements, "information");
  Covariance information = Covariance::Zero(dimension, dimension);
  VecN weighted = VecN::Zero(dimension);
  if (prior) {
    if (prior->covariance.rows() != dimension || prior->mean.size() != dimension)
      throw ArgusError("information fusion: the prior is not " + std::to_string(dimension) + "-dimensional");
    const Eigen::LLT<Covariance> llt(prior->covariance);
    if (llt.info() != Eigen::Success) throw ArgusError("information fusion: the prior's covariance is not positive definite");
    const Covariance prior_information = llt.solve(Covariance::Identity(dimension, dimension));
    information += prior_information;
    weighted += prior_information * prior->mean;
  }
  Vec3 normal_sum = Vec3::Zero();
  for (const Measurement& m : measurements) {
    const Covariance r_inv = m.covariance.inverse();
    information += r_inv;
    weighted += r_inv * m.position.head(dimension);
    if (m.normal) normal_sum += *m.normal / m.normal_variance;
  }
  Estimate e;
  e.method = FusionMethod::kInformation;
  e.position.head(dimension) = information.inverse() * weighted;
  if (all_have_normals(measurements) && normal_sum.norm() > 0.0) e.normal = normal_sum.normalized();
  return e;
}

Estimate optimal_region_fusion(std::span<const Measurement> measurements, int dimension, double interval_sigmas) {
  require_some(measurements, "optimal-region");
  if (!(interval_sigmas > 0.0) || !std::isfinite(interval_sigmas))
    throw ArgusError("optimal-region fusion: interval_sigmas must be a finite number > 0");
  const size_t tolerated = most_tolerated_faults(measurements.size());
  Estimate e;
  e.method = FusionMethod::kOptimalRegion;
  std::set<size_t> inconsistent;
  // Each sensor's box, one interval per axis fused: value +- interval_sigmas standard deviations.
  std::vector<Box> position_boxes(measurements.size()), normal_boxes(measurements.size());
  const auto fuse_axis = [&](std::vector<Box>& boxes, auto value, auto variance) {
    std::vector<Interval> intervals;
    for (size_t i = 0; i < measurements.size(); ++i) {
      const double delta = interval_sigmas * std::sqrt(variance(measurements[i]));
      intervals.push_back({value(measurements[i]) - delta, value(measurements[i]) + delta});
      boxes[i].push_back(intervals.back());
    }
    const OptimalRegion r = optimal_region(intervals, tolerated);
    e.guaranteed = e.guaranteed && r.guaranteed;
    for (size_t i : r.inconsistent) inconsistent.insert(measurements[i].sensor);
    return r.estimate;
  };
  // The axes' guarantees hold together only if n - n_f sensors' whole boxes meet: otherwise
  // more than n_f sensors miss the true point on some axis.
  const size_t needed = measurements.size() - tolerated;
  for (int a = 0; a < dimension; ++a)
    e.position(a) = fuse_axis(position_boxes, [a](const Measurement& m) { return m.position(a); },
                              [a](const Measurement& m) { return m.covariance(a, a); });
  e.guaranteed = e.guaranteed && most_boxes_sharing_a_point(position_boxes) >= needed;
  if (all_have_normals(measurements)) {
    Vec3 n;
    for (int a = 0; a < 3; ++a)
      n(a) = fuse_axis(normal_boxes, [a](const Measurement& m) { return (*m.normal)(a); },
                       [](const Measurement& m) { return m.normal_variance; });
    if (n.norm() > 0.0) e.normal = n.normalized();
    e.guaranteed = e.guaranteed && most_boxes_sharing_a_point(normal_boxes) >= needed;
  }
  e.inconsistent.assign(inconsistent.begin(), inconsistent.end());
  return e;
}

void keep_in_workspace(Estimate& estimate, const Vec3& lo, const Vec3& hi, int dimension) {
  for (int a = 0; a < dimension; ++a) estimate.position(a) = std::clamp(estimate.position(a), lo(a), hi(a));
}

EstimationError estimation_error(const Estimate& estimate, const Target& truth, int dimension) {
  EstimationError err;
  err.position = (truth.position.head(dimension) - estimate.position.head(dimension)).norm();
  if (estimate.normal)
    err.orientation = std::acos(std::clamp(truth.normal.normalized().dot(*estimate.normal), -1.0, 1.0));
  return err;
}

}  // namespace argus
