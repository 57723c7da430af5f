#pragma once
// The tracker the tracking/prediction agent runs: an Interacting Multiple Model (IMM) filter
// (Blom & Bar-Shalom, 1988) over Kalman filters that share one motion model and state layout
// and differ in process noise, a quiet mode for steady motion and a manoeuvring mode for turns,
// stops and starts. With one mode (no `manoeuvre_noise`) it is that mode's Kalman filter, bit
// for bit. Functional like KalmanTracker: predict and update return new tracks.
//
// Why: a single constant-velocity filter has one process noise for a whole path. Tuned for
// the corners of a path it is twice too cautious on its straight parts (no replanning ever
// fires); tuned for straight parts it is overconfident at a stop or a turn (NEES 10-20).
// docs/models.md, "Tracker", has the measurements.

#include "argus/tracker/kalman.hpp"

#include <functional>
#include <vector>

namespace argus {

// One Gaussian per mode, each mode's probability, at `time`.
struct MixtureTrack {
  std::vector<TrackState> modes;
  std::vector<double> probability;
  double time = 0.0;
};

class InteractingTracker {
 public:
  explicit InteractingTracker(const TrackerOptions& options);

  const TrackerOptions& options() const { return options_; }
  size_t mode_count() const { return filters_.size(); }

  // Every mode from the first observation (KalmanTracker::initialize), the modes equally
  // likely (the switching chain's stationary distribution: nothing is known yet).
  MixtureTrack initialize(const VecN& observed_position, double time) const;
  // Interaction (mixing) over the interval's mode switches, then each mode's prediction.
  MixtureTrack predict(const MixtureTrack& track, double time) const;
  // Each mode's update, mode probabilities by the likelihood of its innovation.
  MixtureTrack update(const MixtureTrack& track, const VecN& observed_position) const;
  // The same with the position's own covariance `r` (a fused fix of the sensors).
  MixtureTrack update(const MixtureTrack& track, const VecN& observed_position, const Covariance& r) const;

  // The mixture's mean and covariance (moment matching).
  TrackState combined(const MixtureTrack& track) const;
  // The position part of combined(predict(track, time)).
  PointPrediction predict_point(const MixtureTrack& track, double time) const;

 private:
  // P(mode changes) over dt for the symmetric two-state Markov chain of mean sojourn tau:
  // (1 - exp(-2 dt / tau)) / 2, which is dt / tau for short intervals.
  double switch_probability(double dt) const;
  MixtureTrack mixed(const MixtureTrack& track, double dt) const;
  // Each mode updated by `update_mode`, the probabilities by the likelihood of its innovation
  // under the measurement covariance `r`.
  using ModeUpdate = std::function<TrackState(const KalmanTracker&, const TrackState&)>;
  MixtureTrack reweighed(const MixtureTrack& track, const VecN& observed_position, const Covariance& r,
                         const ModeUpdate& update_mode) const;

  TrackerOptions options_;
  std::vector<KalmanTracker> filters_;
};

}  // namespace argus
