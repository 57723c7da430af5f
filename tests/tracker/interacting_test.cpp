#include "argus/study/tracker_consistency.hpp"
#include "argus/tracker/interacting.hpp"

#include <gtest/gtest.h>

namespace argus {
namespace {

TrackerOptions planar(MotionModel model, double q) {
  TrackerOptions o;
  o.model = model;
  o.dimension = 2;
  o.process_noise = q;
  o.measurement_sigma = 0.02;
  o.initial_velocity_sigma = 0.5;
  return o;
}

VecN planar_point(double x, double y) {
  VecN p(2);
  p << x, y;
  return p;
}

TEST(InteractingTracker, OneModeIsItsKalmanFilterBitForBit) {
  const TrackerOptions o = planar(MotionModel::kConstantVelocity, 0.02);
  const KalmanTracker kalman(o);
  const InteractingTracker imm(o);
  ASSERT_EQ(imm.mode_count(), 1u);
  TrackState k = kalman.initialize(planar_point(0.1, 0.2), 0.0);
  MixtureTrack m = imm.initialize(planar_point(0.1, 0.2), 0.0);
  for (int i = 1; i <= 30; ++i) {
    const VecN z = planar_point(0.1 + 0.01 * i + 0.003 * (i % 3), 0.2 - 0.004 * i);
    k = kalman.update(kalman.predict(k, 0.05 * i), z);
    m = imm.update(imm.predict(m, 0.05 * i), z);
  }
  const PointPrediction a = kalman.predict_point(k, 2.1), b = imm.predict_point(m, 2.1);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.covariance, b.covariance);
}

TEST(InteractingTracker, AStopMovesProbabilityToTheManoeuvringMode) {
  TrackerOptions o = planar(MotionModel::kConstantVelocity, 1e-5);
  o.manoeuvre_noise = 0.03;
  o.mode_sojourn = 1.0;
  const InteractingTracker imm(o);
  ASSERT_EQ(imm.mode_count(), 2u);
  // 4 s at 0.2 m/s, noise-free, then a sudden stop.
  MixtureTrack m = imm.initialize(planar_point(0.0, 0.5), 0.0);
  for (int i = 1; i <= 80; ++i) m = imm.update(imm.predict(m, 0.05 * i), planar_point(0.01 * i, 0.5));
  const double steady = m.probability[1];
  for (int i = 81; i <= 90; ++i) m = imm.update(imm.predict(m, 0.05 * i), planar_point(0.8, 0.5));
  EXPECT_LT(steady, 0.3);
  EXPECT_GT(m.probability[1], 0.7);
  EXPECT_NEAR(m.probability[0] + m.probability[1], 1.0, 1e-12);
}

TEST(InteractingTracker, RefusesAManoeuvreModeQuieterThanTheSteadyOne) {
  TrackerOptions o = planar(MotionModel::kConstantVelocity, 0.05);
  o.manoeuvre_noise = 0.01;
  EXPECT_THROW(InteractingTracker{o}, ArgusError);
  o.manoeuvre_noise = 0.1;
  o.mode_sojourn = 0.0;
  EXPECT_THROW(InteractingTracker{o}, ArgusError);
}

// Monte Carlo consistency (Bar-Shalom's NEES test) of the settings docs/models.md gives for
// each kind of path, as the shipped scenarios use them: the mean NEES over 200 runs, of the
// position-velocity estimate (4 dof) and of the 0.6 s prediction (2 dof), averaged over the
// frames, lies in the 95 % band of a consistent filter's mean.
void expect_consistent(const TrackerOptions& tracker, const PathFunction& path, double duration, double lead) {
  ConsistencyOptions study;
  study.duration = duration;
  study.lead = lead;
  const ConsistencyResult r = tracker_consistency(tracker, path, 0.02, study);
  EXPECT_GE(r.state_nees, r.state_band.first);
  EXPECT_LE(r.state_nees, r.state_band.second);
  EXPECT_GE(r.prediction_nees, r.prediction_band.first);
  EXPECT_LE(r.prediction_nees, r.prediction_band.second);
}

const Trajectory kStraight = Trajectory::straight(Vec3(0.0, 0.75, 0.0), Vec3(1.0, 0.125, 0.0), 0.2);

TEST(TrackerConsistency, StraightPathConstantVelocity) {
  expect_consistent(planar(MotionModel::kConstantVelocity, 1e-8), path_of(kStraight), 5.0, 0.6);
}

TEST(TrackerConsistency, CurvedPathsConstantAcceleration) {
  const TrackerOptions ca = planar(MotionModel::kConstantAcceleration, 0.003);
  const Trajectory parabola = Trajectory::parabola(Vec3(0.0, 0.125, 0.0), Vec3(0.5, 0.7, 0.0), Vec3(1.0, 0.125, 0.0), 0.2);
  expect_consistent(ca, path_of(parabola), parabola.duration(), 0.6);
  expect_consistent(planar(MotionModel::kConstantAcceleration, 0.005), circle_path(Vec3(0.5, 0.4, 0.0), 0.3, 0.2), 10.0, 0.6);
}

TEST(TrackerConsistency, StopAndGoAndCornersInteractingModes) {
  TrackerOptions imm = planar(MotionModel::kConstantVelocity, 1e-5);
  imm.manoeuvre_noise = 0.03;
  imm.mode_sojourn = 1.0;
  const Trajectory across = Trajectory::straight(Vec3(0.1, 0.4, 0.0), Vec3(0.9, 0.4, 0.0), 0.2);
  expect_consistent(imm, stop_and_go_path(across, 2.0, 1.0), 10.0, 0.2);
  const Trajectory square({Vec3(0.15, 0.15, 0.0), Vec3(0.85, 0.15, 0.0), Vec3(0.85, 0.725, 0.0),
                           Vec3(0.15, 0.725, 0.0), Vec3(0.15, 0.15, 0.0)}, 0.2);
  expect_consistent(imm, path_of(square), 10.0, 0.2);
}

// The test is not blind: the filter of the earlier scenarios (CV, q = 0.02) is twice too
// cautious on the straight path, and a quiet CV filter far too sure at a stop.
TEST(TrackerConsistency, CatchesCautiousAndOverconfidentFilters) {
  ConsistencyOptions study;
  study.duration = 5.0;
  const ConsistencyResult cautious =
      tracker_consistency(planar(MotionModel::kConstantVelocity, 0.02), path_of(kStraight), 0.02, study);
  EXPECT_LT(cautious.state_nees, cautious.state_band.first);
  study.duration = 10.0;
  const Trajectory across = Trajectory::straight(Vec3(0.1, 0.4, 0.0), Vec3(0.9, 0.4, 0.0), 0.2);
  const ConsistencyResult sure = tracker_consistency(planar(MotionModel::kConstantVelocity, 1e-5),
                                                     stop_and_go_path(across, 2.0, 1.0), 0.02, study);
  EXPECT_GT(sure.state_nees, 3.0 * sure.state_band.second);
}

TEST(TrackerConsistency, MeanChiSquareBand) {
  // chi^2(800)/200: mean 4, sd sqrt(1600)/200 = 0.2; the 95 % band is about 4 -+ 0.39.
  const auto [low, high] = mean_chi_square_band(4, 200, 0.95);
  EXPECT_NEAR(low, 3.62, 0.01);
  EXPECT_NEAR(high, 4.40, 0.01);
}

}  // namespace
}  // namespace argus
