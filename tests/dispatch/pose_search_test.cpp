#include "argus/dispatch/joint_positioning.hpp"
#include "argus/dispatch/normalized_visibility.hpp"
#include "argus/dispatch/pose_search.hpp"

#include "test_cell.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <random>

namespace argus {
namespace {

using testing::cell_of;

// A demand point with nothing in the way.
Demand clear(double x, double y) { return {Target(Vec3(x, y, 0.0)), {}}; }

// S1 runs along the bottom edge (y = 0) facing +y, S3 along the top edge.
constexpr size_t kS1 = 0, kS3 = 2;

// The unscented points of a demand's distribution keep its mean and covariance, in 2-D and 3-D.
TEST(ExpectedObjective, DemandSamplesMatchTheDistribution) {
  for (int d : {2, 3}) {
    SensorCell cell = cell_of("fast");
    cell.dimension = d;
    Covariance spread = Covariance::Identity(d, d) * 4e-4;
    spread(0, 1) = spread(1, 0) = 1e-4;
    const Vec3 point(0.3, 0.5, d == 3 ? 0.1 : 0.0);
    const Demand demand = cell.demand_over(point, spread, 0.6);
    ASSERT_EQ(demand.samples.size(), static_cast<size_t>(2 * d + 1));
    Vec3 mean = Vec3::Zero();
    double total = 0.0;
    for (const DemandSample& s : demand.samples) {
      mean += s.weight * s.target.position;
      total += s.weight;
    }
    EXPECT_NEAR(total, 1.0, 1e-15);
    EXPECT_LT((mean - point).norm(), 1e-15);
    Covariance second = Covariance::Zero(d, d);
    for (const DemandSample& s : demand.samples) {
      const VecN e = (s.target.position - point).head(d);
      second += s.weight * e * e.transpose();
    }
    EXPECT_LT((second - spread).cwiseAbs().maxCoeff(), 1e-15) << "d = " << d;
  }
}

// Monte Carlo E[R^-1] of sensor 0 at `state` over N(point, spread): what the planar expected
// objective integrates on its graded mesh.
Covariance sampled_information(const SensorCell& cell, const RailState& state, const Vec3& point,
                               const Covariance& spread, int draws) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  const Eigen::LLT<Covariance> root(spread);
  Covariance sum = Covariance::Zero(2, 2);
  for (int k = 0; k < draws; ++k) {
    const VecN z = root.matrixL() * VecN(Eigen::Vector2d(normal(rng), normal(rng)));
    const auto info = sensor_information(cell, 0, state, cell.demand_at(point + Vec3(z(0), z(1), 0.0), 0.6));
    if (info) sum += *info;
  }
  return sum / draws;
}

// With the expected objective a planar sensor's information is its expectation over the
// prediction's distribution: that of the point as the spread vanishes, and a Monte Carlo
// average's when it is wide, aimed at the mean or 2 sigma off it (the information is peaked on
// the axis, far narrower than the spread: the graded mesh must find the peak wherever it is).
TEST(ExpectedObjective, PlanarInformationIsItsExpectationOverTheDistribution) {
  const SensorCell cell = cell_of("fast");
  const Vec3 point(0.35, 0.45, 0.0);
  const RailState aimed{0.4, 0.0, std::atan2(0.45, 0.35 - 0.4)};
  const Demand at = cell.demand_at(point, 0.6);
  const Demand tight = cell.demand_over(point, Covariance::Identity(2, 2) * 1e-14, 0.6);
  EXPECT_NEAR(sensor_visibility(cell, 0, aimed, tight), sensor_visibility(cell, 0, aimed, at),
              1e-5 * sensor_visibility(cell, 0, aimed, at));
  Covariance spread(2, 2);
  spread << 9e-6, 2e-6, 2e-6, 4e-6;  // 3 mm and 2 mm, correlated
  const Demand wide = cell.demand_over(point, spread, 0.6);
  for (const double off : {0.0, 2.0 * 0.003 / 0.45}) {
    const RailState state{aimed.u, 0.0, aimed.alpha + off};
    const Covariance expected = *sensor_information(cell, 0, state, wide);
    const Covariance sampled = sampled_information(cell, state, point, spread, 400000);
    EXPECT_LT((expected - sampled).norm(), 0.02 * sampled.norm()) << "off the mean by " << off << " rad\n"
                                                                  << expected << "\n"
                                                                  << sampled;
    EXPECT_NEAR(sensor_visibility(cell, 0, state, wide),
                1.0 / covariance_norm(Covariance(expected.inverse()), cell.norm),
                1e-9 * sensor_visibility(cell, 0, state, wide));
  }
  // Aimed 9 sigma off, where the mesh's fine cuts lie beyond the Gaussian's bulk, and a spread
  // strongly correlated across and along the line of sight, where the axis crosses the slices
  // along it at different lateral offsets.
  Covariance correlated(2, 2);
  correlated << 9e-6, 8.5e-6, 8.5e-6, 9e-6;
  const std::vector<std::pair<Covariance, double>> cases{
      {spread, 9.0 * 0.003 / 0.45}, {correlated, 0.0}, {correlated, 0.004 / 0.45}};
  for (const auto& [distribution, off] : cases) {
    const RailState state{aimed.u, 0.0, aimed.alpha + off};
    const Covariance expected = *sensor_information(cell, 0, state, cell.demand_over(point, distribution, 0.6));
    const Covariance sampled = sampled_information(cell, state, point, distribution, 400000);
    EXPECT_LT((expected - sampled).norm(), 0.02 * sampled.norm()) << "off the mean by " << off << " rad\n"
                                                                  << expected << "\n"
                                                                  << sampled;
  }
  // A good aim is worth far more than the averaged covariance says (it averages the misses).
  Covariance average = Covariance::Zero(2, 2);
  for (const DemandSample& s : wide.samples)
    average += s.weight * *sensor_covariance(cell, 0, aimed, cell.demand_at(s.target.position, 0.6));
  EXPECT_GT(sensor_visibility(cell, 0, aimed, wide), 2.0 / covariance_norm(average, cell.norm));
}

// The searches prune with visibility_ceiling. A prediction's distribution reaches points nearer
// the sensor than its mean, seen along other lines of sight, so its ceiling must hold for
// them too: no pose within the positions beats it, for spreads from millimetres to centimetres
// about points near the rail and far from it. (A spread that reaches the rail has no finite
// ceiling: the bearing's floor r^2 c is 0 there.)
TEST(ExpectedObjective, NoPoseBeatsTheCeilingOfTheDistribution) {
  const SensorCell cell = cell_of("fast");
  const Interval positions{0.3, 0.5};
  const std::vector<std::pair<double, double>> cases{{0.055, 0.002}, {0.055, 0.005}, {0.08, 0.002}, {0.08, 0.008},
                                                     {0.3, 0.002},   {0.3, 0.01},    {0.3, 0.03}};
  for (const auto& [y, sigma] : cases) {
    const Vec3 point(0.42, y, 0.0);
    Covariance spread(2, 2);
    spread << sigma * sigma, 0.3 * sigma * sigma, 0.3 * sigma * sigma, 2.0 * sigma * sigma;
    const Demand wide = cell.demand_over(point, spread, 0.6);
    const double ceiling = visibility_ceiling(cell, 0, positions, wide);
    EXPECT_TRUE(std::isfinite(ceiling)) << "y " << y << ", sigma " << sigma;
    double best = 0.0;
    for (int i = 0; i <= 40; ++i)
      for (int j = -20; j <= 20; ++j) {
        const double u = positions.lo + positions.width() * i / 40.0;
        const RailState state{u, 0.0, std::atan2(point.y(), point.x() - u) + 0.005 * j};
        best = std::max(best, sensor_visibility(cell, 0, state, wide));
      }
    EXPECT_GT(best, 0.0);
    EXPECT_LE(best, ceiling) << "y " << y << ", sigma " << sigma;
  }
}

// In 3-D the expected objective judges a sensor by its covariance averaged over the unscented
// points, p E[R]^-1 (p: the weight of the points it sees).
TEST(ExpectedObjective, ThreeDimensionalInformationIsThatOfTheAveragedCovariance) {
  const Scenario s = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/bakhtari2008-sim.yaml");
  const SensorCell cell = make_cell(s, s.systems.front());
  const RailState state = s.sensors.front().initial;
  const Vec3 point =
      cell.sensors.front().pose(state).position + 0.5 * head_frame(state.alpha, cell.sensors.front().tilt).col(0);
  const Demand wide = cell.demand_over(point, Covariance::Identity(3, 3) * 1e-6, 0.6);
  Covariance sum = Covariance::Zero(3, 3);
  double seen = 0.0;
  for (const DemandSample& sample : wide.samples) {
    const auto r = sensor_covariance(cell, 0, state, cell.demand_at(sample.target.position, 0.6));
    if (!r) continue;
    sum += sample.weight * *r;
    seen += sample.weight;
  }
  ASSERT_GT(seen, 0.0);
  const Covariance expected = seen * (sum / seen).inverse();
  const auto info = sensor_information(cell, 0, state, wide);
  ASSERT_TRUE(info.has_value());
  EXPECT_LT((*info - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
}

TEST(PoseSearch, BestPossiblePoseFacesTheTargetFromTheClosestRailPoint) {
  const SensorCell cell = cell_of("fast");
  const Demand target = clear(0.4, 0.5);  // 0.5 m from the bottom rail, well beyond r* = 0.05
  const PoseChoice best = best_possible_pose(cell, kS1, target, {});
  EXPECT_NEAR(best.state.u, 0.4, 1e-3);
  EXPECT_NEAR(best.state.alpha, kPi / 2, 1e-3);
  // v_s = 1 / max(sigma_r^2, r^2 c) = 1 / (2.5e-5 + 6.25e-5 * 0.45^2).
  EXPECT_NEAR(best.visibility, 1.0 / 3.765625e-5, 1.0);
}

TEST(PoseSearch, BestAchievablePoseStopsAtTheReachLimit) {
  const SensorCell cell = cell_of("slow");  // 0.1 m/s, pi/3 rad/s, no acceleration limit
  const RailState now{0.1, 0.0, kPi / 2};
  const PoseChoice best = best_achievable_pose(cell, kS1, now, 0.6, clear(0.4, 0.5), {});
  EXPECT_NEAR(best.state.u, 0.16, 1e-9);  // 0.1 + 0.1 m/s * 0.6 s, the closest it can get
  const Vec3 from = cell.sensors[kS1].rail.point(0.16);
  EXPECT_NEAR(best.state.alpha, std::atan2(0.5 - from.y(), 0.4 - from.x()), 1e-9);  // aimed
}

TEST(PoseSearch, MatchesADenseGridOnRandomCases) {
  const SensorCell cell = cell_of("medium");
  std::mt19937_64 engine(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const size_t sensor = trial % 4;
    const RailSensor& s = cell.sensors[sensor];
    const RailState start{unit(engine), 0.0, s.pan.lo + unit(engine) * (s.pan.hi - s.pan.lo)};
    const Demand target = clear(unit(engine), 0.875 * unit(engine));
    const double dt = 0.1 + unit(engine);
    const PoseChoice found = best_achievable_pose(cell, sensor, start, dt, target, {});
    const FeasibleRegion region = feasible_region(cell, sensor, start, dt);
    double grid_best = 0.0;
    for (int i = 0; i <= 4000; ++i) {
      const double u = region.positions.lo + region.positions.width() * i / 4000.0;
      grid_best = std::max(grid_best, sensor_visibility(cell, sensor, aimed_state(s, u, region.angles, target), target));
    }
    ASSERT_GE(found.visibility, 0.999 * grid_best) << "trial " << trial;
    ASSERT_TRUE(region.positions.contains(found.state.u));
  }
}

TEST(JointPositioning, NeverLowersTheFusedVisibilityAndCanRaiseIt) {
  const SensorCell cell = cell_of("fast");
  const Demand target = clear(0.4, 0.75);  // close to the top rail
  const std::vector<size_t> members{kS3, kS3 + 1};
  std::vector<FeasibleRegion> regions{whole_range(cell, kS3), whole_range(cell, kS3 + 1)};
  std::vector<RailState> states{best_possible_pose(cell, kS3, target, {}).state,
                                best_possible_pose(cell, kS3 + 1, target, {}).state};
  std::vector<RailState> all(cell.size());
  all[kS3] = states[0];
  all[kS3 + 1] = states[1];
  const double individual = subset_visibility(cell, members, all, target);
  const double joint = position_jointly(cell, members, regions, target, {}, states);
  // Two sensors in the same spot fuse to R/2; spreading them crosses their range axes.
  EXPECT_GT(joint, 1.2 * individual);
  EXPECT_GT(std::abs(states[0].u - states[1].u), 0.05);
}

TEST(NormalizedVisibility, BestPossibleBoundsRandomConfigurations) {
  const SensorCell cell = cell_of("fast");
  std::mt19937_64 engine(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Demand target = clear(0.1 + 0.8 * unit(engine), 0.1 + 0.675 * unit(engine));
    const double v_p = best_possible_visibility(cell, 3, target, {});
    for (int sample = 0; sample < 300; ++sample) {
      std::vector<RailState> states(cell.size());
      for (size_t i = 0; i < cell.size(); ++i)
        states[i] = aimed_state(cell.sensors[i], unit(engine), {cell.sensors[i].pan.lo, cell.sensors[i].pan.hi}, target);
      std::vector<size_t> members{0, 1, 2, 3};
      members.erase(members.begin() + static_cast<long>(sample % 4));
      ASSERT_LE(subset_visibility(cell, members, states, target), 1.01 * v_p) << "trial " << trial;
    }
  }
  EXPECT_EQ(normalized_visibility(1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(normalized_visibility(1.0, 4.0), 0.25);
}

}  // namespace
}  // namespace argus
