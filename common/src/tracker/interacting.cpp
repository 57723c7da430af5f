#include "argus/tracker/interacting.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace argus {

namespace {

// The options of one mode's Kalman filter.
TrackerOptions single_mode(TrackerOptions options, double q) {
  options.process_noise = q;
  options.manoeuvre_noise = 0.0;
  return options;
}

// log N(nu; 0, S) of the position innovation of `state` (H selects the position block) up
// to the constant every mode shares.
double innovation_log_likelihood(const TrackState& state, const VecN& observed_position, const Covariance& r) {
  const int d = static_cast<int>(observed_position.size());
  const Covariance s = state.covariance.topLeftCorner(d, d) + r;
  const Eigen::LLT<Covariance> llt(s);
  const VecN innovation = observed_position - state.mean.head(d);
  const VecN whitened = llt.matrixL().solve(innovation);
  const double log_det = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return -0.5 * (whitened.squaredNorm() + log_det);
}

// Moment matching of the Gaussians `states` with `weights` (summing to 1).
TrackState moment_matched(const std::vector<TrackState>& states, const std::vector<double>& weights, double time) {
  TrackState out;
  out.time = time;
  out.mean = StateVector::Zero(states.front().mean.size());
  for (size_t i = 0; i < states.size(); ++i) out.mean += weights[i] * states[i].mean;
  out.covariance = StateCovariance::Zero(out.mean.size(), out.mean.size());
  for (size_t i = 0; i < states.size(); ++i) {
    const StateVector spread = states[i].mean - out.mean;
    out.covariance += weights[i] * (states[i].covariance + spread * spread.transpose());
  }
  return out;
}

}  // namespace

InteractingTracker::InteractingTracker(const TrackerOptions& options) : options_(options) {
  if (const auto why = options.violation(); !why.empty()) throw ArgusError("tracker: " + why);
  filters_.emplace_back(single_mode(options, options.process_noise));
  if (options.manoeuvre_noise > 0.0) filters_.emplace_back(single_mode(options, options.manoeuvre_noise));
}

double InteractingTracker::switch_probability(double dt) const {
  return 0.5 * (1.0 - std::exp(-2.0 * std::abs(dt) / options_.mode_sojourn));
}

MixtureTrack InteractingTracker::initialize(const VecN& observed_position, double time) const {
  MixtureTrack track;
  track.time = time;
  for (const KalmanTracker& f : filters_) track.modes.push_back(f.initialize(observed_position, time));
  track.probability.assign(filters_.size(), 1.0 / static_cast<double>(filters_.size()));
  return track;
}

// Each mode's starting Gaussian for the interval: the modes weighted by the probability that
// the object was in them given that it is in this one at the interval's end.
MixtureTrack InteractingTracker::mixed(const MixtureTrack& track, double dt) const {
  if (filters_.size() == 1) return track;
  const double p = switch_probability(dt);
  const size_t n = filters_.size();
  MixtureTrack out;
  out.time = track.time;
  for (size_t j = 0; j < n; ++j) {
    std::vector<double> weights(n);
    double total = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double transition = i == j ? 1.0 - p : p / static_cast<double>(n - 1);
      weights[i] = transition * track.probability[i];
      total += weights[i];
    }
    for (double& w : weights) w /= total;
    out.modes.push_back(moment_matched(track.modes, weights, track.time));
    out.probability.push_back(total);
  }
  return out;
}

MixtureTrack InteractingTracker::predict(const MixtureTrack& track, double time) const {
  MixtureTrack out = mixed(track, time - track.time);
  for (size_t j = 0; j < filters_.size(); ++j) out.modes[j] = filters_[j].predict(out.modes[j], time);
  out.time = time;
  return out;
}

MixtureTrack InteractingTracker::update(const MixtureTrack& track, const VecN& observed_position) const {
  const int d = static_cast<int>(observed_position.size());
  const double r = options_.measurement_sigma * options_.measurement_sigma;
  // Each mode's own overhead-camera update, so that frames filter exactly as they always have.
  return reweighed(track, observed_position, r * Covariance::Identity(d, d),
                   [&](const KalmanTracker& f, const TrackState& s) { return f.update(s, observed_position); });
}

MixtureTrack InteractingTracker::update(const MixtureTrack& track, const VecN& observed_position,
                                        const Covariance& r) const {
  return reweighed(track, observed_position, r,
                   [&](const KalmanTracker& f, const TrackState& s) { return f.update(s, observed_position, r); });
}

MixtureTrack InteractingTracker::reweighed(const MixtureTrack& track, const VecN& observed_position,
                                           const Covariance& r, const ModeUpdate& update_mode) const {
  MixtureTrack out = track;
  std::vector<double> log_weight(filters_.size());
  for (size_t j = 0; j < filters_.size(); ++j) {
    log_weight[j] = std::log(track.probability[j]) + innovation_log_likelihood(track.modes[j], observed_position, r);
    out.modes[j] = update_mode(filters_[j], track.modes[j]);
  }
  if (filters_.size() == 1) return out;
  // Normalised in the log domain: an innovation of many sigmas underflows exp() otherwise.
  const double most = *std::max_element(log_weight.begin(), log_weight.end());
  double total = 0.0;
  for (size_t j = 0; j < filters_.size(); ++j) total += out.probability[j] = std::exp(log_weight[j] - most);
  // A mode is never ruled out for good: the object may switch back at any time.
  constexpr double kLeast = 1e-9;
  for (double& p : out.probability) p = std::max(p / total, kLeast);
  total = 0.0;
  for (double p : out.probability) total += p;
  for (double& p : out.probability) p /= total;
  return out;
}

TrackState InteractingTracker::combined(const MixtureTrack& track) const {
  if (filters_.size() == 1) return track.modes.front();
  return moment_matched(track.modes, track.probability, track.time);
}

PointPrediction InteractingTracker::predict_point(const MixtureTrack& track, double time) const {
  const int d = options_.dimension;
  const TrackState ahead = combined(predict(track, time));
  return {ahead.mean.head(d), ahead.covariance.topLeftCorner(d, d), time};
}

}  // namespace argus
