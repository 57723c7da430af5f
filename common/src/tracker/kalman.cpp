#include "argus/tracker/kalman.hpp"

#include "argus/tracker/chi_square.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <sstream>

namespace argus {

std::string TrackerOptions::violation() const {
  std::ostringstream out;
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (dimension != 2 && dimension != 3) out << "dimension: must be 2 or 3 (got " << dimension << ")";
  else if (!(std::isfinite(process_noise) && process_noise >= 0.0)) out << "process_noise: must be a finite number >= 0 (got " << process_noise << ")";
  else if (!positive(measurement_sigma)) out << "noise_sigma: must be a finite number > 0 (got " << measurement_sigma << ")";
  else if (!positive(initial_velocity_sigma)) out << "initial_velocity_sigma: must be a finite number > 0 (got " << initial_velocity_sigma << ")";
  else if (!positive(initial_accel_sigma)) out << "initial_accel_sigma: must be a finite number > 0 (got " << initial_accel_sigma << ")";
  else if (!(std::isfinite(manoeuvre_noise) && manoeuvre_noise >= 0.0)) out << "manoeuvre_noise: must be a finite number >= 0 (got " << manoeuvre_noise << ")";
  else if (manoeuvre_noise > 0.0 && !(manoeuvre_noise > process_noise)) out << "manoeuvre_noise: must exceed process_noise (" << process_noise << "), got " << manoeuvre_noise;
  else if (!positive(mode_sojourn)) out << "mode_sojourn: must be a finite number > 0 (got " << mode_sojourn << ")";
  return out.str();
}

KalmanTracker::KalmanTracker(const TrackerOptions& options)
    : options_(options), blocks_(options.model == MotionModel::kConstantVelocity ? 2 : 3) {
  if (const auto why = options.violation(); !why.empty()) throw ArgusError("tracker: " + why);
}

TrackState KalmanTracker::initialize(const VecN& observed_position, double time) const {
  const int d = options_.dimension;
  TrackState s;
  s.time = time;
  s.mean = StateVector::Zero(state_size());
  s.mean.head(d) = observed_position;
  s.covariance = StateCovariance::Zero(state_size(), state_size());
  const double r = options_.measurement_sigma * options_.measurement_sigma;
  const double v = options_.initial_velocity_sigma * options_.initial_velocity_sigma;
  const double acc = options_.initial_accel_sigma * options_.initial_accel_sigma;
  for (int i = 0; i < d; ++i) {
    s.covariance(i, i) = r;
    s.covariance(d + i, d + i) = v;
    if (blocks_ == 3) s.covariance(2 * d + i, 2 * d + i) = acc;
  }
  return s;
}

StateCovariance KalmanTracker::transition(double dt) const {
  const int d = options_.dimension;
  StateCovariance f = StateCovariance::Identity(state_size(), state_size());
  for (int i = 0; i < d; ++i) {
    f(i, d + i) = dt;
    if (blocks_ == 3) {
      f(i, 2 * d + i) = 0.5 * dt * dt;
      f(d + i, 2 * d + i) = dt;
    }
  }
  return f;
}

StateCovariance KalmanTracker::process_covariance(double dt) const {
  // Continuous white noise on the highest derivative, discretised exactly (Bar-Shalom & Li):
  // CV: q [dt^3/3 dt^2/2; dt^2/2 dt]; CA: q [dt^5/20 dt^4/8 dt^3/6; ... ; dt^3/6 dt^2/2 dt].
  const int d = options_.dimension;
  const double q = options_.process_noise;
  Eigen::Matrix3d block;
  const double t1 = dt, t2 = dt * dt, t3 = t2 * dt, t4 = t3 * dt, t5 = t4 * dt;
  if (blocks_ == 2) {
    block.topLeftCorner<2, 2>() << t3 / 3, t2 / 2, t2 / 2, t1;
  } else {
    block << t5 / 20, t4 / 8, t3 / 6,
             t4 / 8,  t3 / 3, t2 / 2,
             t3 / 6,  t2 / 2, t1;
  }
  StateCovariance qm = StateCovariance::Zero(state_size(), state_size());
  for (int i = 0; i < d; ++i)
    for (int r = 0; r < blocks_; ++r)
      for (int c = 0; c < blocks_; ++c) qm(r * d + i, c * d + i) = q * block(r, c);
  return qm;
}

TrackState KalmanTracker::predict(const TrackState& state, double time) const {
  const double dt = time - state.time;
  const StateCovariance f = transition(dt);
  TrackState next;
  next.time = time;
  next.mean = f * state.mean;
  // A prediction backwards in time (dt < 0) carries no added process noise.
  next.covariance = f * state.covariance * f.transpose() + process_covariance(std::abs(dt));
  return next;
}

namespace {

using Gain = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 9, 3>;

// The Kalman update of the position block: `noise` is the measurement's covariance R as it
// enters the innovation covariance (P_pos + R), and `noise_term(K)` is K R K^T. Both are given
// rather than R alone so that the overhead camera's update, R = r I, keeps its scalar products
// and filters bit for bit as it always has (the product with the matrix r I rounds differently).
template <typename NoiseTerm>
TrackState updated(const TrackState& state, const VecN& observed_position, int d, int n,
                   const Covariance& innovation_cov, const NoiseTerm& noise_term) {
  // H selects the position block, so H P H^T and P H^T are blocks of P.
  const Gain gain = state.covariance.leftCols(d) * innovation_cov.inverse();
  const VecN innovation = observed_position - state.mean.head(d);
  TrackState next;
  next.time = state.time;
  next.mean = state.mean + gain * innovation;
  // Joseph form keeps the covariance symmetric positive definite.
  StateCovariance i_kh = StateCovariance::Identity(n, n);
  i_kh.leftCols(d) -= gain;
  next.covariance = i_kh * state.covariance * i_kh.transpose() + noise_term(gain);
  return next;
}

}  // namespace

TrackState KalmanTracker::update(const TrackState& state, const VecN& observed_position) const {
  const int d = options_.dimension;
  const double r = options_.measurement_sigma * options_.measurement_sigma;
  const Covariance innovation_cov = state.covariance.topLeftCorner(d, d) + r * Covariance::Identity(d, d);
  return updated(state, observed_position, d, state_size(), innovation_cov,
                 [r](const Gain& k) -> StateCovariance { return r * k * k.transpose(); });
}

TrackState KalmanTracker::update(const TrackState& state, const VecN& observed_position, const Covariance& r) const {
  const int d = options_.dimension;
  const Covariance innovation_cov = state.covariance.topLeftCorner(d, d) + r;
  return updated(state, observed_position, d, state_size(), innovation_cov,
                 [&r](const Gain& k) -> StateCovariance { return k * r * k.transpose(); });
}

PointPrediction KalmanTracker::predict_point(const TrackState& state, double time) const {
  const int d = options_.dimension;
  const TrackState ahead = predict(state, time);
  return {ahead.mean.head(d), ahead.covariance.topLeftCorner(d, d), time};
}

double nees(const VecN& truth, const VecN& mean, const Covariance& covariance) {
  const VecN e = truth - mean;
  return e.dot(covariance.ldlt().solve(e));
}

double nees(const StateVector& truth, const StateVector& mean, const StateCovariance& covariance) {
  const StateVector e = truth - mean;
  return e.dot(covariance.ldlt().solve(e));
}

bool outside_confidence_region(const PointPrediction& prediction, const VecN& observed, double confidence) {
  const int dof = static_cast<int>(prediction.mean.size());
  return nees(observed, prediction.mean, prediction.covariance) > chi_square_quantile(confidence, dof);
}

}  // namespace argus
