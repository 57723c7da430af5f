#include "argus/tracker/kalman.hpp"

#include "argus/tracker/chi_square.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <random>

namespace argus {
namespace {

TrackerOptions planar_cv(double q) {
  TrackerOptions o;
  o.dimension = 2;
  o.process_noise = q;
  o.measurement_sigma = 0.02;
  o.initial_velocity_sigma = 0.5;
  return o;
}

TEST(Kalman, PredictionCovarianceMatchesTheClosedForm) {
  const KalmanTracker kf(planar_cv(0.3));
  VecN z(2);
  z << 0.1, 0.2;
  const TrackState s0 = kf.initialize(z, 0.0);
  const TrackState s1 = kf.predict(s0, 0.6);
  // Position variance: sigma_z^2 + dt^2 sigma_v^2 + q dt^3 / 3 = 4e-4 + 0.36 * 0.25 + 0.3 * 0.216 / 3.
  EXPECT_NEAR(s1.covariance(0, 0), 4e-4 + 0.09 + 0.0216, 1e-12);
  // Position-velocity covariance: dt sigma_v^2 + q dt^2 / 2 = 0.15 + 0.054.
  EXPECT_NEAR(s1.covariance(0, 2), 0.15 + 0.054, 1e-12);
  EXPECT_NEAR(s1.covariance(2, 2), 0.25 + 0.18, 1e-12);  // sigma_v^2 + q dt
  EXPECT_EQ(s1.covariance(0, 1), 0.0);                   // axes stay independent
}

TEST(Kalman, NoiseFreeConstantVelocityIsLearnedExactly) {
  TrackerOptions o = planar_cv(1e-6);
  o.measurement_sigma = 1e-4;
  const KalmanTracker kf(o);
  auto truth = [](double t) { VecN p(2); p << 0.1 + 0.15 * t, 0.7 - 0.1 * t; return p; };
  TrackState s = kf.initialize(truth(0.0), 0.0);
  for (int i = 1; i <= 40; ++i) s = kf.update(kf.predict(s, 0.05 * i), truth(0.05 * i));
  EXPECT_NEAR(s.mean(2), 0.15, 1e-3);
  EXPECT_NEAR(s.mean(3), -0.1, 1e-3);
  const PointPrediction ahead = kf.predict_point(s, 2.0 + 0.6);
  EXPECT_NEAR((ahead.mean - truth(2.6)).norm(), 0.0, 1e-3);
}

// Monte-Carlo consistency: simulate the filter's own motion model and check that the mean
// normalized estimation error squared is the state dimension (Bar-Shalom's NEES test).
double mean_final_nees(double true_q, double filter_q, int runs, bool position_only) {
  const KalmanTracker kf(planar_cv(filter_q));
  std::mt19937_64 engine(11);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double h = 0.05;
  // Discrete process noise of one step, per axis: q [h^3/3 h^2/2; h^2/2 h].
  Eigen::Matrix2d q_axis;
  q_axis << h * h * h / 3, h * h / 2, h * h / 2, h;
  const Eigen::Matrix2d chol = (true_q * q_axis).llt().matrixL();
  double total = 0.0;
  for (int run = 0; run < runs; ++run) {
    Eigen::Vector4d x(0.2, 0.6, 0.5 * unit(engine), 0.5 * unit(engine));  // drawn from the prior
    auto observe = [&]() { VecN z(2); z << x(0) + 0.02 * unit(engine), x(1) + 0.02 * unit(engine); return z; };
    // The first observation sets the position; the prior velocity is the truth's distribution.
    TrackState s = kf.initialize(observe(), 0.0);
    for (int step = 1; step <= 60; ++step) {
      for (int axis = 0; axis < 2; ++axis) {
        const Eigen::Vector2d w = chol * Eigen::Vector2d(unit(engine), unit(engine));
        x(axis) += h * x(2 + axis) + w(0);
        x(2 + axis) += w(1);
      }
      s = kf.update(kf.predict(s, step * h), observe());
    }
    if (position_only) {
      const PointPrediction p{s.mean.head(2), s.covariance.topLeftCorner(2, 2), s.time};
      total += nees(x.head(2), p.mean, p.covariance);
    } else {
      total += nees(StateVector(x), s.mean, s.covariance);
    }
  }
  return total / runs;
}

TEST(Kalman, FilterIsConsistentOnItsOwnModel) {
  // 400 runs: the mean of chi^2(4) has standard deviation sqrt(8/400) = 0.14; allow 3 sigma.
  EXPECT_NEAR(mean_final_nees(0.05, 0.05, 400, false), 4.0, 0.45);
  EXPECT_NEAR(mean_final_nees(0.05, 0.05, 400, true), 2.0, 0.3);
}

TEST(Kalman, UnderestimatedProcessNoiseIsCaughtByNees) {
  EXPECT_GT(mean_final_nees(0.5, 0.005, 200, false), 8.0);
}

TEST(Kalman, ConfidenceRegionTest) {
  PointPrediction p;
  p.mean = VecN::Zero(2);
  p.covariance = Covariance::Identity(2, 2) * 0.01;  // sigma 0.1 per axis
  VecN inside(2), outside(2);
  inside << 0.1, 0.1;    // Mahalanobis^2 = 2 < 5.99
  outside << 0.2, 0.2;   // Mahalanobis^2 = 8 > 5.99
  EXPECT_FALSE(outside_confidence_region(p, inside, 0.95));
  EXPECT_TRUE(outside_confidence_region(p, outside, 0.95));
}

TEST(Kalman, ConstantAccelerationModelTracksAParabola) {
  TrackerOptions o = planar_cv(1e-4);
  o.model = MotionModel::kConstantAcceleration;
  o.measurement_sigma = 1e-4;
  const KalmanTracker kf(o);
  EXPECT_EQ(kf.state_size(), 6);
  auto truth = [](double t) { VecN p(2); p << 0.2 * t, 0.1 + 0.5 * 0.3 * t * t; return p; };
  TrackState s = kf.initialize(truth(0.0), 0.0);
  for (int i = 1; i <= 60; ++i) s = kf.update(kf.predict(s, 0.05 * i), truth(0.05 * i));
  EXPECT_NEAR(s.mean(5), 0.3, 0.02);  // y acceleration
  EXPECT_NEAR((kf.predict_point(s, 3.6).mean - truth(3.6)).norm(), 0.0, 5e-3);
}

TEST(Kalman, RejectsBadOptions) {
  TrackerOptions o = planar_cv(0.1);
  o.measurement_sigma = 0.0;
  EXPECT_THROW(KalmanTracker{o}, ArgusError);
  o = planar_cv(std::nan(""));
  EXPECT_THROW(KalmanTracker{o}, ArgusError);
}

}  // namespace
}  // namespace argus
