#include "argus/fusion/fuse.hpp"

#include "argus/roles/fusion_role.hpp"
#include "argus/dispatch/pose_search.hpp"
#include "argus/models/camera.hpp"
#include "argus/models/proximity_sensor.hpp"
#include "argus/scenario/scenario.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace argus {
namespace {

Measurement at(size_t sensor, const Vec3& p, double sigma, int dimension = 2) {
  Measurement m;
  m.sensor = sensor;
  m.position = p;
  m.covariance = Covariance::Identity(dimension, dimension) * sigma * sigma;
  return m;
}

TEST(InformationFusion, WeighsByInverseCovariance) {
  const std::vector<Measurement> ms{at(0, {0.0, 0.0, 0.0}, 1.0), at(1, {3.0, 0.0, 0.0}, std::sqrt(0.5))};
  const Estimate e = information_fusion(ms, 2);
  EXPECT_NEAR(e.position.x(), 2.0, 1e-12);  // weights 1 and 2
  EXPECT_NEAR(e.position.y(), 0.0, 1e-12);
  EXPECT_FALSE(e.normal.has_value());
}

// Sound sensors read the object at the origin within their stated accuracy; the faulty one is
// the most precise and biased, the case where inverse-covariance fusion follows it.
std::vector<Measurement> four_with_faulty(size_t faulty) {
  std::vector<Measurement> ms{at(0, {0.010, -0.005, 0}, 0.01), at(1, {-0.008, 0.004, 0}, 0.01),
                              at(2, {0.004, 0.009, 0}, 0.01), at(3, {-0.006, -0.007, 0}, 0.01)};
  for (size_t i = 0; i < faulty; ++i) ms[i] = at(i, {0.20 + 0.3 * static_cast<double>(i), 0.15, 0}, 0.002);
  return ms;
}

// The bound of the sound sensors on one axis: the hull of their 3-sigma intervals.
Interval sound_bound(const std::vector<Measurement>& ms, size_t faulty, int axis) {
  Interval b{1e9, -1e9};
  for (size_t i = faulty; i < ms.size(); ++i) {
    const double d = 3.0 * std::sqrt(ms[i].covariance(axis, axis));
    b = {std::min(b.lo, ms[i].position(axis) - d), std::max(b.hi, ms[i].position(axis) + d)};
  }
  return b;
}

TEST(OptimalRegionFusion, OneFaultyOfFourStaysWithinTheSoundSensors) {
  const auto ms = four_with_faulty(1);
  const Estimate robust = optimal_region_fusion(ms, 2, 3.0);
  const Estimate plain = information_fusion(ms, 2);
  EXPECT_TRUE(robust.guaranteed);
  ASSERT_EQ(robust.inconsistent, std::vector<size_t>{0});
  for (int a = 0; a < 2; ++a) EXPECT_TRUE(sound_bound(ms, 1, a).contains(robust.position(a))) << "axis " << a;
  EXPECT_FALSE(sound_bound(ms, 1, 0).contains(plain.position.x()));
  EXPECT_LT(estimation_error(robust, Target(Vec3::Zero()), 2).position, 0.03);
  EXPECT_GT(estimation_error(plain, Target(Vec3::Zero()), 2).position, 0.1);
}

// Per axis, two of three intervals meet on x and on y, but with different sensors: no point is
// in two of the boxes, so more than n_f = 1 sensor is faulty and nothing is guaranteed.
TEST(OptimalRegionFusion, AxesMeetingWithDifferentSensorsGuaranteeNothing) {
  const std::vector<Measurement> ms{at(0, {1, 1, 0}, 1.0 / 3), at(1, {2, 11, 0}, 1.0 / 3), at(2, {11, 2, 0}, 1.0 / 3)};
  const Estimate e = optimal_region_fusion(ms, 2, 3.0);
  EXPECT_FALSE(e.guaranteed);
  EXPECT_EQ(e.inconsistent, (std::vector<size_t>{1, 2}));
  // Two whole boxes meeting, the third far off: guaranteed, with the third flagged.
  const std::vector<Measurement> sound{at(0, {1, 1, 0}, 1.0 / 3), at(1, {1.5, 1.5, 0}, 1.0 / 3), at(2, {11, 2, 0}, 1.0 / 3)};
  const Estimate g = optimal_region_fusion(sound, 2, 3.0);
  EXPECT_TRUE(g.guaranteed);
  EXPECT_EQ(g.inconsistent, std::vector<size_t>{2});
}

TEST(OptimalRegionFusion, TwoFaultyOfFourSaysTheBoundIsGone) {
  const Estimate robust = optimal_region_fusion(four_with_faulty(2), 2, 3.0);
  EXPECT_FALSE(robust.guaranteed);
}

TEST(OptimalRegionFusion, FusesNormalsAndRefusesBadInput) {
  std::vector<Measurement> ms{at(0, Vec3::Zero(), 0.01, 3), at(1, Vec3::Zero(), 0.01, 3), at(2, Vec3::Zero(), 0.01, 3)};
  const Vec3 n = Vec3(0.0, -1.0, 1.0).normalized();
  for (Measurement& m : ms) m.normal = n, m.normal_variance = 1e-3;
  const Estimate e = optimal_region_fusion(ms, 3, 3.0);
  ASSERT_TRUE(e.normal.has_value());
  EXPECT_NEAR(estimation_error(e, Target(Vec3::Zero(), n), 3).orientation.value(), 0.0, 1e-9);
  EXPECT_THROW(optimal_region_fusion({}, 2, 3.0), ArgusError);
  EXPECT_THROW(information_fusion({}, 2), ArgusError);
  EXPECT_THROW(optimal_region_fusion(ms, 3, 0.0), ArgusError);
}

const Scenario& straight() {
  static const Scenario s = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml");
  return s;
}

ReadingsMessage readings_of(int demand, std::initializer_list<size_t> sensors) {
  ReadingsMessage r;
  r.demand = demand;
  for (size_t s : sensors) r.readings.push_back({s, demand, 0.0, {}, Vec3::Zero(), std::nullopt});
  return r;
}

Measurement of(size_t sensor, int demand) {
  Measurement m = at(sensor, {0.5, 0.5, 0.0}, 0.01);
  m.demand = demand;
  return m;
}

TEST(FusionRole, RejectsBadMeasurementsWithAReason) {
  FusionRole agent(straight());
  agent.expect(readings_of(0, {0, 1, 2}));
  EXPECT_FALSE(agent.offer(of(0, 0)).has_value());
  Measurement nan = of(1, 0);
  nan.position.x() = std::nan("");
  EXPECT_NE(agent.offer(nan).value().find("not a finite number"), std::string::npos);
  EXPECT_NE(agent.offer(of(3, 0)).value().find("did not read"), std::string::npos);
  EXPECT_NE(agent.offer(of(0, 0)).value().find("second measurement"), std::string::npos);
  EXPECT_NE(agent.offer(of(2, 5)).value().find("has no readings"), std::string::npos);
  Measurement singular = of(2, 0);
  singular.covariance(0, 0) = -1.0;
  EXPECT_NE(agent.offer(singular).value().find("positive definite"), std::string::npos);
  EXPECT_TRUE(agent.complete(0));  // every sensor answered, two of them unusably
  const FusedMessage fused = agent.fuse(0);
  EXPECT_EQ(fused.estimates.size(), 2u);
  EXPECT_EQ(fused.rejected.size(), 2u);
  EXPECT_NE(agent.offer(of(1, 0)).value().find("stale"), std::string::npos);
  EXPECT_THROW(agent.expect(readings_of(0, {0})), ArgusError);
}

// tracker.feedback: fused hands the tracker a fix at the instant's time: a measurement that
// claims another time is turned away (over DDS a sensor agent says what its time is), and the fix
// carries the time the world read the instant at.
TEST(FusionRole, AMeasurementOfAnotherTimeIsRefusedAndTheFixHasTheInstantsTime) {
  Scenario s = straight();
  s.fused_feedback = true;
  FusionRole agent(s);
  ReadingsMessage readings = readings_of(0, {0, 1});
  readings.time = 0.6;
  agent.expect(readings);
  Measurement now = of(0, 0), later = of(1, 0);
  now.time = 0.6;
  later.time = 1e9;
  EXPECT_FALSE(agent.offer(now).has_value());
  EXPECT_NE(agent.offer(later).value_or("taken").find("not at the instant's t = 0.6"), std::string::npos);
  const FusedMessage fused = agent.fuse(0);
  ASSERT_TRUE(fused.fix.has_value());
  EXPECT_EQ(fused.fix->time, 0.6);
  readings = readings_of(1, {0});
  readings.time = std::nan("");
  EXPECT_THROW(agent.expect(readings), ArgusError);
}

// A camera that found no whole marker in its image has answered: the instant is complete, the
// others are fused, and the reason is recorded; it is not an unusable measurement.
TEST(FusionRole, ACameraThatSawNothingHasAnswered) {
  FusionRole agent(straight());
  agent.expect(readings_of(0, {0, 1}));
  Measurement nothing;
  nothing.sensor = 1;
  nothing.nothing_in_view = true;
  EXPECT_FALSE(agent.offer(nothing).has_value());
  EXPECT_FALSE(agent.complete(0));
  EXPECT_FALSE(agent.offer(of(0, 0)).has_value());
  EXPECT_TRUE(agent.complete(0));
  const FusedMessage fused = agent.fuse(0);
  EXPECT_EQ(fused.estimates.size(), 2u);
  ASSERT_EQ(fused.rejected.size(), 1u);
  EXPECT_EQ(fused.rejected[0].first, 1u);
  EXPECT_EQ(fused.rejected[0].second, "no whole marker in its image");
}

// A measurement whose covariance has standard deviations `along` the line of sight at angle
// `sight` and `across` it, read `range_error` off the true point along the line of sight.
Measurement along_sight(size_t sensor, const Vec3& truth, double sight, double along, double across, double range_error) {
  const Vec3 los(std::cos(sight), std::sin(sight), 0.0), side(-std::sin(sight), std::cos(sight), 0.0);
  Measurement m;
  m.sensor = sensor;
  m.position = truth + range_error * los;
  m.covariance = along * along * los.head(2) * los.head(2).transpose() + across * across * side.head(2) * side.head(2).transpose();
  return m;
}

// Two proximity sensors looking at the object along nearly the same line (1 degree apart), each
// 2 sigma off in range, in opposite senses: their range circles cross far from the object, and
// inverse-covariance fusion follows them there. The tracker's prediction (2 cm) as a prior
// keeps the estimate where the object is known to be; the workspace bounds it in any case.
TEST(InformationFusion, ThePriorKeepsNearlyParallelSightsFromWanderingOff) {
  const Vec3 truth(0.5, 0.5, 0.0);
  const double pi = std::acos(-1.0), along = 0.003, across = 1.0;
  const std::vector<Measurement> ms{along_sight(0, truth, pi / 2 - 0.0087, along, across, 2 * along),
                                    along_sight(1, truth, pi / 2 + 0.0087, along, across, -2 * along)};
  const Estimate alone = information_fusion(ms, 2);
  const double wandered = (alone.position - truth).head(2).norm();
  EXPECT_GT(wandered, 0.3);  // a third of the workspace off, from two 3 mm-accurate sensors
  PointPrediction prior;
  prior.mean = (truth + Vec3(0.01, -0.01, 0.0)).head(2);
  prior.covariance = Covariance::Identity(2, 2) * 0.02 * 0.02;
  const Estimate with_prior = information_fusion(ms, 2, prior);
  EXPECT_LT((with_prior.position - truth).head(2).norm(), 0.03);
  // Without a prior, the workspace still bounds it.
  Estimate far = alone;
  far.position = Vec3(59.0, -3.0, 0.0);
  keep_in_workspace(far, Vec3::Zero(), Vec3::Ones(), 2);
  EXPECT_EQ(far.position, Vec3(1.0, 0.0, 0.0));
  PointPrediction singular = prior;
  singular.covariance(0, 0) = 0.0;
  EXPECT_THROW(information_fusion(ms, 2, singular), ArgusError);
}

// naish2001a's cell, sensors aimed at a prediction whose error is what it says, N(0, (2 cm)^2)
// per axis, as a consistent tracker's is: the object is off their axes, where d = 50 makes the
// bearing noise tenths of a radian. Read by their Cartesian points and covariances, the
// measurements put the estimate further off than the prediction; read by range and bearing, as
// the posterior's mean, it is well within the prediction's error. Two sensors facing each other
// across the object (along the line between them only bearings tell where it is), and three.
struct FusionErrors {
  double prediction = 0.0, cartesian = 0.0, range_bearing = 0.0;  // mean, m
};

FusionErrors errors_aiming_at_a_prediction(const std::vector<size_t>& sensors,
                                           const std::vector<double>& rail_positions) {
  const Scenario& s = straight();
  const SensorCell cell = make_cell(s, s.system("fast"));
  const Vec3 predicted(0.50, 0.44, 0.0);
  const Demand aim = cell.demand_at(predicted, 1.0);
  std::vector<RailState> states;
  std::vector<const SensorModel*> models;
  for (size_t i = 0; i < sensors.size(); ++i) {
    states.push_back(
        aimed_state(cell.sensors[sensors[i]], rail_positions[i], whole_range(cell, sensors[i]).angles, aim));
    models.push_back(cell.sensors[sensors[i]].model.get());
  }
  PointPrediction prior;
  prior.mean = predicted.head(2);
  prior.covariance = Covariance::Identity(2, 2) * 0.02 * 0.02;
  ReadingSimulator sim(cell, {}, 7);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  FusionErrors e;
  int fused = 0;
  for (int k = 0; k < 300; ++k) {
    const Vec3 truth = predicted + Vec3(0.02 * normal(rng), 0.02 * normal(rng), 0.0);
    std::vector<Measurement> ms;
    for (size_t i = 0; i < sensors.size(); ++i)
      ms.push_back(to_world(cell.sensors[sensors[i]], 2, sim.read(sensors[i], states[i], Target(truth), k, 1.0)));
    if (std::any_of(ms.begin(), ms.end(), [](const Measurement& m) { return !m.sighting; })) continue;
    e.prediction += (predicted - truth).norm();
    e.cartesian += (information_fusion(ms, 2, prior).position - truth).norm();
    e.range_bearing += (range_bearing_fusion(ms, models, prior).position - truth).norm();
    ++fused;
  }
  EXPECT_GT(fused, 250);
  for (double* x : {&e.prediction, &e.cartesian, &e.range_bearing}) *x /= std::max(fused, 1);
  return e;
}

TEST(RangeBearingFusion, BeatsTheCartesianReadingOffTheAxis) {
  const FusionErrors facing = errors_aiming_at_a_prediction({0, 2}, {0.5, 0.5});
  EXPECT_GT(facing.cartesian, facing.prediction);
  EXPECT_LT(facing.range_bearing, 0.7 * facing.prediction) << "Cartesian " << facing.cartesian;
  const FusionErrors three = errors_aiming_at_a_prediction({0, 1, 3}, {0.3, 0.5, 0.9});
  EXPECT_GT(three.cartesian, three.prediction);
  EXPECT_LT(three.range_bearing, 0.4 * three.prediction) << "Cartesian " << three.cartesian;
  const std::vector<const SensorModel*> models{nullptr};
  PointPrediction prior;
  prior.mean = Eigen::Vector2d(0.5, 0.5);
  prior.covariance = Covariance::Identity(2, 2) * 1e-4;
  EXPECT_THROW(range_bearing_fusion({}, models, prior), ArgusError);
}

TEST(FusionRole, TakesTheReadingsPriorUnlessTheScenarioSaysNone) {
  PointPrediction prior;
  prior.mean = VecN::Constant(2, 0.5);
  prior.covariance = Covariance::Identity(2, 2) * 1e-4;
  const Scenario& with = straight();
  Scenario without = straight();
  without.fusion.tracker_prior = false;
  std::vector<double> x;
  for (const Scenario* s : std::initializer_list<const Scenario*>{&with, &without}) {
    FusionRole agent(*s);
    ReadingsMessage r = readings_of(0, {0});
    r.prior = prior;
    agent.expect(r);
    Measurement m = of(0, 0);
    m.position.x() = 0.6;  // sigma 0.01, as the prior: the prior pulls the estimate half-way
    EXPECT_FALSE(agent.offer(m).has_value());
    x.push_back(agent.fuse(0).estimates.front().position.x());
  }
  EXPECT_NEAR(x[0], 0.55, 1e-9);
  EXPECT_NEAR(x[1], 0.6, 1e-9);
  FusionRole agent(with);
  ReadingsMessage bad = readings_of(1, {0});
  bad.prior = prior;
  bad.prior->covariance(1, 1) = -1.0;
  EXPECT_THROW(agent.expect(bad), ArgusError);
}

TEST(FusionRole, FusesWhatArrivedAndNamesTheMissing) {
  FusionRole agent(straight());
  agent.expect(readings_of(3, {0, 1, 2}));
  EXPECT_FALSE(agent.offer(of(1, 3)).has_value());
  EXPECT_FALSE(agent.complete(3));
  EXPECT_EQ(agent.missing(3), (std::vector<size_t>{0, 2}));
  const FusedMessage fused = agent.fuse(3, "no measurement by the deadline");
  EXPECT_EQ(fused.estimates.size(), 2u);
  ASSERT_EQ(fused.rejected.size(), 2u);
  EXPECT_EQ(fused.rejected[0].second, "no measurement by the deadline");
  agent.expect(readings_of(4, {0}));
  EXPECT_TRUE(agent.fuse(4).estimates.empty());
}

// tracker.feedback: continuous. A sighting as a position measurement is the extended Kalman
// filter's update at the prediction: the same posterior as an EKF that linearises the range
// and bearing there, with naish2001a's bearing variance c + d theta^2 averaged over the
// prediction's spread across the line of sight, c + d (theta^2 + sigma_theta^2).
TEST(SightingAsPosition, GivesTheExtendedKalmanUpdateAtThePrediction) {
  const Scenario& s = straight();
  const SensorModel& model = *s.sensors[0].sensor.model;
  const double a = 2.5e-5, b2 = 6.25e-5, r_star = 0.05, c = 8.0e-5, d = 50.0;  // the scenario's
  Measurement m;
  m.time = 1.0;
  m.sighting = Sighting{Vec3(0.2, 0.0, 0.0), 1.3, 0.33, 0.03};
  PointPrediction predicted{Eigen::Vector2d(0.28, 0.31), Covariance(2, 2), 1.0};
  predicted.covariance << 1.2e-4, 3e-5, 3e-5, 0.8e-4;
  const auto pseudo = sighting_as_position(m, model, predicted);
  ASSERT_TRUE(pseudo.has_value());

  const Eigen::Vector2d p = predicted.mean, off = p - m.sighting->origin.head(2);
  const double r = off.norm(), theta = wrap_angle(std::atan2(off.y(), off.x()) - m.sighting->axis);
  Eigen::Matrix2d jacobian;  // of (range, bearing) at the prediction
  jacobian << off.x() / r, off.y() / r, -off.y() / (r * r), off.x() / (r * r);
  const Eigen::Vector2d across(-off.y() / r, off.x() / r);
  const double spread2 = across.dot(predicted.covariance * across) / (r * r);
  const Eigen::Matrix2d noise =
      Eigen::Vector2d(a + b2 * (r - r_star) * (r - r_star), c + d * (theta * theta + spread2)).asDiagonal();
  const Eigen::Matrix2d prior = predicted.covariance;
  const Eigen::Matrix2d gain =
      prior * jacobian.transpose() * (jacobian * prior * jacobian.transpose() + noise).inverse();
  const Eigen::Vector2d innovation(m.sighting->range - r, m.sighting->bearing - theta);
  const Eigen::Vector2d ekf_mean = p + gain * innovation;
  const Eigen::Matrix2d ekf_covariance = (Eigen::Matrix2d::Identity() - gain * jacobian) * prior;

  const Eigen::Matrix2d kalman = prior * (prior + pseudo->covariance).inverse();
  const Eigen::Vector2d mean = p + kalman * (pseudo->mean - p);
  const Eigen::Matrix2d covariance = (Eigen::Matrix2d::Identity() - kalman) * prior;
  EXPECT_LT((mean - ekf_mean).norm(), 1e-9);
  EXPECT_LT((covariance - ekf_covariance).norm(), 1e-6 * ekf_covariance.norm());
  EXPECT_DOUBLE_EQ(pseudo->time, 1.0);
}

TEST(SightingAsPosition, SaysNothingWithoutASightingOrWhereTheSensorCannotSee) {
  const SensorModel& model = *straight().sensors[0].sensor.model;
  Measurement m;
  PointPrediction predicted{Eigen::Vector2d(0.3, 0.3), 1e-4 * Covariance::Identity(2, 2), 0.0};
  EXPECT_FALSE(sighting_as_position(m, model, predicted));  // no sighting: a camera's
  m.sighting = Sighting{Vec3(0.3, 0.0, 0.0), kPi / 2, 0.3, 0.0};
  EXPECT_TRUE(sighting_as_position(m, model, predicted));
  m.sighting->axis = -kPi / 2;  // turned away: the prediction is behind the sensor
  EXPECT_FALSE(sighting_as_position(m, model, predicted));
  m.sighting->origin = Vec3(0.3, 0.3, 0.0);  // at the predicted point itself
  EXPECT_FALSE(sighting_as_position(m, model, predicted));
}

}  // namespace
}  // namespace argus
