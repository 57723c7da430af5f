#pragma once
// Monte Carlo consistency of the tracker on a known path (Bar-Shalom, Li & Kirubarajan,
// "Estimation with Applications to Tracking and Navigation", 5.4): the overhead camera's
// noisy frames of a path, the tracker run over them many times, and the mean normalized
// estimation error squared (NEES) of its estimate and of its prediction `lead` seconds ahead,
// against the chi-square band a consistent filter's mean lies in.

#include "argus/tracker/interacting.hpp"
#include "argus/world/trajectory.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace argus {

using PathFunction = std::function<Vec3(double)>;  // position at time t

struct ConsistencyOptions {
  int runs = 200;
  double rate = 20.0;          // frames per second
  double duration = 10.0;      // s of frames from t = 0
  double settle = 1.0;         // s at the start left out of the means (the prior's transient)
  double lead = 0.6;           // s ahead of the last frame for the prediction NEES
  std::uint64_t seed = 1;
};

struct ConsistencyResult {
  // Means over runs and frames after `settle`: of the position-velocity NEES (2d dof) and
  // of the `lead`-ahead position NEES (d dof).
  double state_nees = 0.0;
  double prediction_nees = 0.0;
  int state_dof = 0;
  int prediction_dof = 0;
  // The 95 % bands of the mean of `runs` chi-square(dof) values: where a consistent
  // filter's mean over the runs at one frame lies 95 % of the time.
  std::pair<double, double> state_band, prediction_band;
  // The largest mean over the runs at one frame (a filter overconfident in a manoeuvre
  // shows here), for the state.
  double worst_frame_state_nees = 0.0;
  // The share of frames whose mean over the runs lies in the band.
  double state_frames_in_band = 0.0;
  double prediction_frames_in_band = 0.0;
  double mean_prediction_error = 0.0;  // m, of the lead-ahead prediction
};

ConsistencyResult tracker_consistency(const TrackerOptions& tracker, const PathFunction& path,
                                      double noise_sigma, const ConsistencyOptions& options);

// Test paths beside the shipped scenarios' trajectories.
PathFunction path_of(const Trajectory& trajectory);
PathFunction circle_path(const Vec3& centre, double radius, double speed);
// Along `trajectory`'s path at its speed for `go` seconds, then still for `stop`, repeated.
PathFunction stop_and_go_path(const Trajectory& trajectory, double go, double stop);

// The two-sided `probability` band of the mean of `runs` chi^2(dof) values, i.e. of
// chi^2(dof * runs) / runs (Wilson-Hilferty: within 1e-3 relative for dof * runs >= 100).
std::pair<double, double> mean_chi_square_band(int dof, int runs, double probability);

}  // namespace argus
