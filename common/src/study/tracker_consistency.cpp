#include "argus/study/tracker_consistency.hpp"

#include "argus/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

namespace argus {

namespace {

VecN truth_velocity(const PathFunction& path, double t, int d) {
  constexpr double h = 1e-5;  // central difference: exact for the piecewise-linear paths away from corners
  return head((path(t + h) - path(t - h)) / (2.0 * h), d);
}

StateVector position_velocity(const MixtureTrack& track, const InteractingTracker& tracker, int d,
                              StateCovariance& covariance) {
  const TrackState s = tracker.combined(track);
  covariance = s.covariance.topLeftCorner(2 * d, 2 * d);
  return s.mean.head(2 * d);
}

// Per frame, sums over the runs.
struct FrameSums {
  std::vector<double> state, prediction;
};

bool in_band(double mean, const std::pair<double, double>& band) { return mean >= band.first && mean <= band.second; }

}  // namespace

std::pair<double, double> mean_chi_square_band(int dof, int runs, double probability) {
  // z of the two-sided probability by bisection on erfc (no inverse in <cmath>).
  const double tail = 0.5 * (1.0 - probability);
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > tail ? lo : hi) = mid;
  }
  const double z = 0.5 * (lo + hi);
  const double k = static_cast<double>(dof) * runs;
  auto quantile = [&](double zz) { return k * std::pow(1.0 - 2.0 / (9.0 * k) + zz * std::sqrt(2.0 / (9.0 * k)), 3); };
  return {quantile(-z) / runs, quantile(z) / runs};
}

ConsistencyResult tracker_consistency(const TrackerOptions& options, const PathFunction& path, double noise_sigma,
                                      const ConsistencyOptions& study) {
  const InteractingTracker tracker(options);
  const int d = options.dimension;
  const int frames = static_cast<int>(std::floor(study.duration * study.rate)) + 1;
  const int first_counted = static_cast<int>(std::ceil(study.settle * study.rate));
  FrameSums sums{std::vector<double>(frames, 0.0), std::vector<double>(frames, 0.0)};
  double error_sum = 0.0;
  GaussianNoise noise(study.seed);
  for (int run = 0; run < study.runs; ++run) {
    std::optional<MixtureTrack> track;
    for (int f = 0; f < frames; ++f) {
      const double t = f / study.rate;
      VecN z = head(path(t), d);
      for (int i = 0; i < d; ++i) z(i) += noise_sigma * noise.next();
      track = track ? tracker.update(tracker.predict(*track, t), z) : tracker.initialize(z, t);
      StateCovariance covariance;
      const StateVector mean = position_velocity(*track, tracker, d, covariance);
      StateVector truth(2 * d);
      truth << head(path(t), d), truth_velocity(path, t, d);
      sums.state[f] += nees(truth, mean, covariance);
      const PointPrediction ahead = tracker.predict_point(*track, t + study.lead);
      const VecN future = head(path(t + study.lead), d);
      sums.prediction[f] += nees(future, ahead.mean, ahead.covariance);
      if (f >= first_counted) error_sum += (future - ahead.mean).norm();
    }
  }
  ConsistencyResult r;
  r.state_dof = 2 * d;
  r.prediction_dof = d;
  r.state_band = mean_chi_square_band(r.state_dof, study.runs, 0.95);
  r.prediction_band = mean_chi_square_band(r.prediction_dof, study.runs, 0.95);
  int counted = 0, state_in = 0, prediction_in = 0;
  for (int f = first_counted; f < frames; ++f, ++counted) {
    const double state_mean = sums.state[f] / study.runs;
    const double prediction_mean = sums.prediction[f] / study.runs;
    r.state_nees += state_mean;
    r.prediction_nees += prediction_mean;
    r.worst_frame_state_nees = std::max(r.worst_frame_state_nees, state_mean);
    state_in += in_band(state_mean, r.state_band);
    prediction_in += in_band(prediction_mean, r.prediction_band);
  }
  if (counted > 0) {
    r.state_nees /= counted;
    r.prediction_nees /= counted;
    r.state_frames_in_band = static_cast<double>(state_in) / counted;
    r.prediction_frames_in_band = static_cast<double>(prediction_in) / counted;
    r.mean_prediction_error = error_sum / (static_cast<double>(counted) * study.runs);
  }
  return r;
}

PathFunction path_of(const Trajectory& trajectory) {
  return [trajectory](double t) { return trajectory.position(t); };
}

PathFunction circle_path(const Vec3& centre, double radius, double speed) {
  return [=](double t) {
    const double angle = speed * t / radius;
    return Vec3(centre + radius * Vec3(std::cos(angle), std::sin(angle), 0.0));
  };
}

PathFunction stop_and_go_path(const Trajectory& trajectory, double go, double stop) {
  return [=](double t) {
    const double cycle = go + stop;
    const double whole = std::floor(t / cycle);
    const double within = t - whole * cycle;
    return trajectory.position(whole * go + std::min(within, go));
  };
}

}  // namespace argus
