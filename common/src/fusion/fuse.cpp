#include "argus/fusion/fuse.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <utility>
#include <vector>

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

namespace {

// E over a bearing ~ N(mean, spread^2) of the model's bearing variance there: three points with
// weights 2/3, 1/6, 1/6 at the mean and sqrt(3) spreads either side. Infinite where a point is
// out of view; nothing where the mean is.
std::optional<PolarVariances> expected_polar_variances(const SensorModel& model, double range, double mean,
                                                       double spread) {
  const auto at_mean = model.polar_variances(range, mean);
  if (!at_mean || !std::isfinite(at_mean->bearing)) return std::nullopt;
  PolarVariances out{at_mean->range, 2.0 / 3.0 * at_mean->bearing};
  for (double side : {-1.0, 1.0}) {
    const auto v = model.polar_variances(range, wrap_angle(mean + side * std::sqrt(3.0) * spread));
    out.bearing += (v ? v->bearing : std::numeric_limits<double>::infinity()) / 6.0;
  }
  return out;
}

}  // namespace

std::optional<PointPrediction> sighting_as_position(const Measurement& m, const SensorModel& model,
                                                    const PointPrediction& predicted) {
  if (!m.sighting || predicted.mean.size() != 2 || predicted.covariance.rows() != 2) return std::nullopt;
  const Sighting& s = *m.sighting;
  const Eigen::Vector2d d = predicted.mean.head(2) - s.origin.head(2);
  const double range = d.norm();
  if (!(range > 0.0) || !std::isfinite(range)) return std::nullopt;
  const Eigen::Vector2d along = d / range;
  const Eigen::Vector2d across(-along.y(), along.x());
  const double bearing = wrap_angle(std::atan2(d.y(), d.x()) - s.axis);
  const double spread = std::sqrt(std::max(0.0, across.dot(predicted.covariance * across))) / range;
  const auto variances = expected_polar_variances(model, range, bearing, spread);
  if (!variances) return std::nullopt;
  const double bearing_variance = std::min(variances->bearing, kPi * kPi);
  PointPrediction out;
  out.time = m.time;
  out.mean = predicted.mean + along * (s.range - range) + across * (range * wrap_angle(s.bearing - bearing));
  out.covariance =
      variances->range * along * along.transpose() + range * range * bearing_variance * across * across.transpose();
  return out;
}

std::optional<PointPrediction> measured_fix(std::span<const Measurement> measurements, int dimension, double time) {
  Covariance information = Covariance::Zero(dimension, dimension);
  VecN weighted = VecN::Zero(dimension);
  bool any = false;
  for (const Measurement& m : measurements) {
    if (m.nothing_in_view) continue;
    const Eigen::LLT<Covariance> llt(m.covariance);
    if (llt.info() != Eigen::Success) continue;  // the fusion agent refuses these; never trusted here
    const Covariance r_inv = llt.solve(Covariance::Identity(dimension, dimension));
    information += r_inv;
    weighted += r_inv * m.position.head(dimension);
    any = true;
  }
  if (!any) return std::nullopt;
  const Eigen::LLT<Covariance> llt(information);
  if (llt.info() != Eigen::Success) return std::nullopt;
  PointPrediction fix;
  fix.covariance = llt.solve(Covariance::Identity(dimension, dimension));
  fix.mean = fix.covariance * weighted;
  fix.time = time;
  if (!fix.mean.allFinite() || !fix.covariance.allFinite()) return std::nullopt;
  return fix;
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

namespace {

// -log of the posterior density of the object at `x` (constants dropped), +inf where a sensor
// could not have seen it.
double negative_log_posterior(const Vec3& x, std::span<const Measurement> measurements,
                              std::span<const SensorModel* const> models, const std::optional<PointPrediction>& prior) {
  double cost = 0.0;
  if (prior) {
    const Eigen::Vector2d d = x.head(2) - prior->mean.head(2);
    cost += 0.5 * d.dot(prior->covariance.llt().solve(d));
  }
  for (size_t i = 0; i < measurements.size(); ++i) {
    const Measurement& m = measurements[i];
    const Sighting* s = m.sighting ? &*m.sighting : nullptr;
    const Eigen::Vector2d d = s ? Eigen::Vector2d(x.head(2) - s->origin.head(2)) : Eigen::Vector2d::Zero();
    const double range = d.norm();
    const double bearing = s ? wrap_angle(std::atan2(d.y(), d.x()) - s->axis) : 0.0;
    const auto variances = s && models[i] ? models[i]->polar_variances(range, bearing) : std::nullopt;
    if (!variances) {
      const Eigen::Vector2d e = x.head(2) - m.position.head(2);
      cost += 0.5 * e.dot(m.covariance.topLeftCorner(2, 2).llt().solve(e));
      continue;
    }
    const double range_variance = variances->range;
    const double bearing_variance = variances->bearing;
    if (!std::isfinite(bearing_variance)) return std::numeric_limits<double>::infinity();
    const double range_error = s->range - range, bearing_error = wrap_angle(s->bearing - bearing);
    cost += 0.5 * (range_error * range_error / range_variance + std::log(range_variance));
    cost += 0.5 * (bearing_error * bearing_error / bearing_variance + std::log(bearing_variance));
  }
  return cost;
}

// Nelder-Mead in the plane from `start`, the first simplex `step` wide: the posterior is smooth
// where finite, cheap, and has one or two minima, so a derivative-free search is the simple
// and robust choice here.
Vec3 minimise_in_plane(const std::function<double(const Vec3&)>& cost, const Vec3& start, double step) {
  constexpr int kMostIterations = 500;
  constexpr double kTolerance = 1e-9;  // m: the simplex's size at which it stops
  std::array<Vec3, 3> p{start, start + Vec3(step, 0, 0), start + Vec3(0, step, 0)};
  std::array<double, 3> f{cost(p[0]), cost(p[1]), cost(p[2])};
  for (int it = 0; it < kMostIterations; ++it) {
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });
    const int best = order[0], mid = order[1], worst = order[2];
    if ((p[worst] - p[best]).norm() < kTolerance && (p[mid] - p[best]).norm() < kTolerance) break;
    const Vec3 centre = 0.5 * (p[best] + p[mid]);
    const Vec3 reflected = centre + (centre - p[worst]);
    const double fr = cost(reflected);
    if (fr < f[best]) {
      const Vec3 expanded = centre + 2.0 * (centre - p[worst]);
      const double fe = cost(expanded);
      if (fe < fr) p[worst] = expanded, f[worst] = fe;
      else p[worst] = reflected, f[worst] = fr;
    } else if (fr < f[mid]) {
      p[worst] = reflected, f[worst] = fr;
    } else {
      const Vec3 contracted = centre + 0.5 * (p[worst] - centre);
      const double fc = cost(contracted);
      if (fc < f[worst]) {
        p[worst] = contracted, f[worst] = fc;
      } else {  // shrink towards the best
        for (int j : {mid, worst}) p[j] = p[best] + 0.5 * (p[j] - p[best]), f[j] = cost(p[j]);
      }
    }
  }
  return p[static_cast<size_t>(std::min_element(f.begin(), f.end()) - f.begin())];
}

// The mean and covariance of the density exp(-cost) on a grid over `centre` +- `reach` standard
// deviations of `spread` in its principal axes, `cells` per axis, each cell weighed by the
// density at its middle. Nothing when no cell has a finite cost.
struct Moments {
  Eigen::Vector2d mean;
  Eigen::Matrix2d covariance;
};

std::optional<Moments> grid_moments(const std::function<double(const Vec3&)>& cost, const Eigen::Vector2d& centre,
                                    const Eigen::Matrix2d& spread, double reach, const std::array<int, 2>& cells) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> principal(spread);
  const Eigen::Matrix2d axes =
      principal.eigenvectors() * principal.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  std::vector<std::pair<Eigen::Vector2d, double>> finite;
  finite.reserve(static_cast<size_t>(cells[0]) * static_cast<size_t>(cells[1]));
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i < cells[0]; ++i)
    for (int j = 0; j < cells[1]; ++j) {
      const Eigen::Vector2d z(reach * (2.0 * (i + 0.5) / cells[0] - 1.0), reach * (2.0 * (j + 0.5) / cells[1] - 1.0));
      const Eigen::Vector2d x = centre + axes * z;
      const double c = cost(Vec3(x.x(), x.y(), 0.0));
      if (!std::isfinite(c)) continue;
      finite.emplace_back(x, c);
      least = std::min(least, c);
    }
  if (finite.empty()) return std::nullopt;
  double total = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (const auto& [x, c] : finite) {
    const double w = std::exp(least - c);  // relative to the densest cell, so that none underflows all
    const Eigen::Vector2d offset = x - centre;  // small numbers: the covariance does not cancel away
    total += w;
    first += w * offset;
    second += w * offset * offset.transpose();
  }
  Moments m;
  const Eigen::Vector2d mean_offset = first / total;
  m.mean = centre + mean_offset;
  m.covariance = second / total - mean_offset * mean_offset.transpose();
  return m;
}

// How far across its line of sight at `point` the peak of a sighted reading's likelihood
// reaches on either side of the axis: the offset at which the model's bearing variance doubles
// from its value on the axis (naish2001a's c + d theta^2: theta = sqrt(c / d), 0.38 mm at
// 0.3 m). Infinite when it never doubles within the field of view (no peak).
double peak_width(const Sighting& sighting, const SensorModel& model, const Eigen::Vector2d& point) {
  const double range = (point - sighting.origin.head(2)).norm();
  const auto on_axis = model.polar_variances(range, 0.0);
  if (!on_axis || !(on_axis->bearing > 0.0) || !std::isfinite(on_axis->bearing))
    return std::numeric_limits<double>::infinity();
  const auto doubled = [&](double bearing) {
    const auto v = model.polar_variances(range, bearing);
    return !v || !(v->bearing < 2.0 * on_axis->bearing);
  };
  double low = 0.0, high = 1e-6;
  while (!doubled(high)) {
    if (high > kPi) return std::numeric_limits<double>::infinity();
    low = high, high *= 2.0;
  }
  for (int k = 0; k < 40; ++k) {
    const double middle = 0.5 * (low + high);
    (doubled(middle) ? high : low) = middle;
  }
  return range * high;
}

// The posterior's mean. Grids of 41 x 41 cells close in on it: the first over the prior's
// +-4 sigma (about the posterior's `mode` instead when the prior puts that beyond 3 sigma), each
// next over +-5 sigma of what the last found (widened by a cell; moved, as wide, when what it
// found lies at its edge), until the posterior spans at least three of their cells on every
// axis (a laser's reading can leave it a millimetre wide in a prior of centimetres). A last grid
// over the same region then has cells no wider than the narrowest peak of the readings'
// likelihoods (2 peak_width): a sensor that read a small bearing spikes the posterior along its
// axis, where naish2001a's bearing variance is smallest. With cells half as wide the mean errors
// on the naish2001 and laser cells (seeds 1-3) came out the same to 0.01 mm.
std::optional<Eigen::Vector2d> posterior_mean(const std::function<double(const Vec3&)>& cost,
                                              std::span<const Measurement> measurements,
                                              std::span<const SensorModel* const> models, const PointPrediction& prior,
                                              const Eigen::Vector2d& mode) {
  constexpr int kCells = 41, kMostCells = 501, kMostPasses = 12;
  constexpr double kFirstReach = 4.0, kReach = 5.0, kCellsPerSigma = 3.0;
  Eigen::Vector2d centre = prior.mean.head(2);
  Eigen::Matrix2d spread = prior.covariance.topLeftCorner(2, 2);
  // A mode the prior puts beyond 3 sigma (a prediction that missed, as in a manoeuvre): the
  // mass is about it, not about the prior's mean.
  const Eigen::Vector2d from_prior = mode - centre;
  if (from_prior.dot(spread.llt().solve(from_prior)) > 9.0) centre = mode;
  double reach = kFirstReach;
  for (int pass = 0; pass < kMostPasses; ++pass) {
    const auto found = grid_moments(cost, centre, spread, reach, {kCells, kCells});
    if (!found) return pass == 0 ? std::nullopt : std::optional<Eigen::Vector2d>(centre);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(spread);
    const Eigen::Vector2d found_at = axes.eigenvectors().transpose() * (found->mean - centre);
    bool resolved = true, at_the_edge = false;
    double widest_cell = 0.0;
    for (int a = 0; a < 2; ++a) {
      const Eigen::Vector2d axis = axes.eigenvectors().col(a);
      const double sigma = std::sqrt(std::max(axes.eigenvalues()(a), 0.0)), cell = 2.0 * reach * sigma / kCells;
      widest_cell = std::max(widest_cell, cell);
      // Resolved when, along each of the grid's axes, the posterior spans kCellsPerSigma cells.
      resolved = resolved && std::sqrt(std::max(axis.dot(found->covariance * axis), 0.0)) >= kCellsPerSigma * cell;
      at_the_edge = at_the_edge || std::abs(found_at(a)) > reach * sigma - 2.0 * cell;
    }
    centre = found->mean;
    if (at_the_edge) continue;  // the mass lies beyond this grid: move over it, as wide as before
    spread = found->covariance + widest_cell * widest_cell * Eigen::Matrix2d::Identity();
    reach = kReach;
    if (resolved) break;
  }
  double peak = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < measurements.size(); ++i)
    if (measurements[i].sighting && models[i])
      peak = std::min(peak, peak_width(*measurements[i].sighting, *models[i], centre));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> principal(spread);
  std::array<int, 2> cells{kCells, kCells};
  for (int a = 0; a < 2; ++a) {
    const double extent = 2.0 * reach * std::sqrt(std::max(principal.eigenvalues()(a), 0.0));
    if (std::isfinite(peak) && peak > 0.0)
      cells[static_cast<size_t>(a)] =
          static_cast<int>(std::clamp(std::ceil(extent / (2.0 * peak)), double{kCells}, double{kMostCells}));
  }
  const auto last = grid_moments(cost, centre, spread, reach, cells);
  return last ? last->mean : centre;
}

}  // namespace

Estimate range_bearing_fusion(std::span<const Measurement> measurements, std::span<const SensorModel* const> models,
                              const std::optional<PointPrediction>& prior) {
  require_some(measurements, "range-bearing");
  if (models.size() != measurements.size())
    throw ArgusError("range-bearing fusion: " + std::to_string(models.size()) + " models for " +
                     std::to_string(measurements.size()) + " measurements");
  Estimate e = information_fusion(measurements, 2, prior);  // the method, the normal, and a start without a prior
  Vec3 start = e.position;
  double step = 0.01;
  if (prior) {
    start.head(2) = prior->mean.head(2);
    step = std::max(1e-4, std::sqrt(prior->covariance.trace() / 2.0));
  }
  const auto cost = [&](const Vec3& x) { return negative_log_posterior(x, measurements, models, prior); };
  // Where a sensor could not have seen the start, the Cartesian estimate is tried instead.
  if (!std::isfinite(cost(start))) start = e.position;
  if (!std::isfinite(cost(start))) return e;  // no point both sees: keep the Cartesian estimate
  e.position = minimise_in_plane(cost, start, step);
  e.position.z() = 0.0;
  // With a prior the posterior is a density to average: its mean, not its mode, which sits on
  // the spike of whichever sensor read a small bearing, often centimetres off the posterior's mass.
  if (prior)
    if (const auto mean = posterior_mean(cost, measurements, models, *prior, e.position.head(2)))
      e.position.head(2) = *mean;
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
