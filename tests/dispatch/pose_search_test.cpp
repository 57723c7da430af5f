#include "argus/dispatch/joint_positioning.hpp"
#include "argus/dispatch/normalized_visibility.hpp"
#include "argus/dispatch/pose_search.hpp"

#include "test_cell.hpp"

#include <gtest/gtest.h>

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

// With the expected objective a sensor's visibility is that of its covariance averaged over
// the points: it tends to the point's as the spread vanishes, and it is what the joint
// positioning and the pose searches maximise.
TEST(ExpectedObjective, ExpectedVisibilityIsThatOfTheAveragedCovariance) {
  const SensorCell cell = cell_of("fast");
  const RailState state{0.4, 0.0, 1.2};
  const Vec3 point(0.35, 0.45, 0.0);
  const Demand at = cell.demand_at(point, 0.6);
  const Demand tight = cell.demand_over(point, Covariance::Identity(2, 2) * 1e-14, 0.6);
  EXPECT_NEAR(sensor_visibility(cell, 0, state, tight), sensor_visibility(cell, 0, state, at),
              1e-5 * sensor_visibility(cell, 0, state, at));
  const Demand wide = cell.demand_over(point, Covariance::Identity(2, 2) * 1e-4, 0.6);
  Covariance average = Covariance::Zero(2, 2);
  for (const DemandSample& s : wide.samples) average += s.weight * *sensor_covariance(cell, 0, state, cell.demand_at(s.target.position, 0.6));
  EXPECT_NEAR(sensor_visibility(cell, 0, state, wide), 1.0 / covariance_norm(average, cell.norm),
              1e-9 * sensor_visibility(cell, 0, state, wide));
  EXPECT_LT((*sensor_information(cell, 0, state, wide) - Covariance(average.inverse())).cwiseAbs().maxCoeff(),
            1e-9 * average.inverse().cwiseAbs().maxCoeff());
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
