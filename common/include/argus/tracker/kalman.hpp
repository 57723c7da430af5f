#pragma once
// The tracking/prediction subsystem: a linear Kalman filter over noisy overhead-camera
// positions, with a constant-velocity (white-noise acceleration) or constant-acceleration
// (white-noise jerk) motion model per axis. Functional: predict and update return new
// states and never change the filter.

#include "argus/core/types.hpp"

#include <string>

namespace argus {

using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 9, 1>;
using StateCovariance = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 9, 9>;

enum class MotionModel { kConstantVelocity, kConstantAcceleration };

struct TrackerOptions {
  MotionModel model = MotionModel::kConstantVelocity;
  int dimension = 2;
  // Spectral density q of the white acceleration (CV, m^2/s^3) or jerk (CA, m^2/s^5). On
  // a constant-speed path any q > 0 is cautious, and a path's turns and stops need a q that
  // is far too cautious elsewhere: give those to the manoeuvring mode (docs/models.md).
  double process_noise = 0.05;
  double measurement_sigma = 0.02;        // overhead-camera noise per axis, m
  double initial_velocity_sigma = 0.5;    // prior on the unknown initial velocity, m/s
  double initial_accel_sigma = 0.5;       // prior on the initial acceleration (CA), m/s^2
  // A second, manoeuvring mode with this process noise (same units as process_noise, larger)
  // makes the tracker an IMM of two modes (interacting.hpp); 0: one mode.
  double manoeuvre_noise = 0.0;
  double mode_sojourn = 2.0;              // mean time the object stays in one mode, s

  std::string violation() const;
};

// [position, velocity(, acceleration)] blocks of `dimension` each, at `time`.
struct TrackState {
  StateVector mean;
  StateCovariance covariance;
  double time = 0.0;
};

// A predicted demand point: where the object will be at `time`, and how sure we are.
struct PointPrediction {
  VecN mean;
  Covariance covariance;
  double time = 0.0;
};

class KalmanTracker {
 public:
  explicit KalmanTracker(const TrackerOptions& options);

  const TrackerOptions& options() const { return options_; }
  int state_size() const { return blocks_ * options_.dimension; }

  // First observation: position from it, velocity (and acceleration) zero with the priors.
  TrackState initialize(const VecN& observed_position, double time) const;
  TrackState predict(const TrackState& state, double time) const;
  TrackState update(const TrackState& state, const VecN& observed_position) const;
  // The same with the position's own covariance `r` in place of the overhead camera's
  // (a fused fix of the sensors: tracker.feedback).
  TrackState update(const TrackState& state, const VecN& observed_position, const Covariance& r) const;

  // The position part of predict(state, time).
  PointPrediction predict_point(const TrackState& state, double time) const;

 private:
  StateCovariance transition(double dt) const;
  StateCovariance process_covariance(double dt) const;

  TrackerOptions options_;
  int blocks_;
};

// Normalized estimation error squared (x - m)^T C^-1 (x - m); chi^2 with dim(x) dof when
// the estimate is consistent.
double nees(const VecN& truth, const VecN& mean, const Covariance& covariance);
double nees(const StateVector& truth, const StateVector& mean, const StateCovariance& covariance);

// True when `observed` lies outside the `confidence` region (e.g. 0.95) of `prediction`:
// the Mahalanobis test that triggers replanning (naish2001a, "Replanning").
bool outside_confidence_region(const PointPrediction& prediction, const VecN& observed, double confidence);

}  // namespace argus
