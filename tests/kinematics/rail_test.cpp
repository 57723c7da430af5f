#include "argus/kinematics/rail.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace argus {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Reach, UnlimitedAccelerationMovesAtTopSpeed) {
  const Dynamics d{0.1, kInf, 1.0};
  const Interval r = reachable_positions({0.5, 0.0, 0.0}, d, 0.6, 1.0);
  EXPECT_NEAR(r.lo, 0.44, 1e-12);  // 0.5 - 0.1 * 0.6
  EXPECT_NEAR(r.hi, 0.56, 1e-12);
}

TEST(Reach, ShortHopAcceleratesHalfTheTimeAndBrakesTheOtherHalf) {
  // From rest with a = 1 m/s^2, dt = 0.2 s and no speed limit reached: a dt^2 / 4 = 0.01 m.
  const Dynamics d{1.0, 1.0, 1.0};
  const Interval r = reachable_positions({0.5, 0.0, 0.0}, d, 0.2, 1.0);
  EXPECT_NEAR(r.hi - 0.5, 0.01, 1e-12);
  EXPECT_NEAR(0.5 - r.lo, 0.01, 1e-12);
}

TEST(Reach, LongHopCruises) {
  // vmax = 0.1, a = 1, dt = 2: accelerate 0.1 s (5 mm), cruise 1.8 s (180 mm), brake 0.1 s (5 mm).
  const Dynamics d{0.1, 1.0, 1.0};
  const Interval r = reachable_positions({0.0, 0.0, 0.0}, d, 2.0, 1.0);
  EXPECT_NEAR(r.hi, 0.19, 1e-12);
  EXPECT_EQ(r.lo, 0.0);  // clipped at the rail's end stop
}

TEST(Reach, AxisThatCannotStopInTimeReducesToItsStoppingPoint) {
  const Dynamics d{1.0, 1.0, 1.0};
  const Interval r = reachable_positions({0.5, 0.8, 0.0}, d, 0.5, 1.0);  // needs 0.8 s to stop
  EXPECT_NEAR(r.lo, 0.5 + 0.32, 1e-12);                                // v^2 / (2a)
  EXPECT_EQ(r.lo, r.hi);
}

TEST(AngleLimits, NearestPicksTheClosestReachableAngle) {
  const AngleLimits bottom{0.0, kPi};
  EXPECT_NEAR(bottom.nearest(1.0), 1.0, 1e-12);
  EXPECT_NEAR(bottom.nearest(-0.1), 0.0, 1e-12);          // just below the lower stop
  EXPECT_NEAR(bottom.nearest(-kPi + 0.1), kPi, 1e-12);    // closer to pi around the back
  EXPECT_NEAR(bottom.nearest(1.0 + 2 * kPi), 1.0, 1e-12);
  const AngleLimits top{-kPi, 0.0};
  EXPECT_NEAR(top.nearest(kPi - 0.2), -kPi, 1e-12);
}

// Property: driving toward the reach limit for exactly dt ends there at rest; a target 2 %
// farther is not reached. Covers starts moving toward and away from the limit.
TEST(Reach, AgreesWithTheMotionItPromises) {
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Dynamics d{0.05 + unit(engine), 0.1 + 3.0 * unit(engine), 1.0};
    const double dt = 0.05 + 2.0 * unit(engine);
    const double v0 = (2.0 * unit(engine) - 1.0) * std::min(d.max_speed, d.max_accel * dt);
    const RailState start{100.0, v0, 0.0};
    const Interval r = reachable_positions(start, d, dt, 1000.0);
    for (double outward : {-1.0, 1.0}) {
      const double limit = outward > 0 ? r.hi : r.lo;
      const RailState end = advance(start, limit, 0.0, d, dt);
      ASSERT_NEAR(end.u, limit, 1e-6) << "trial " << trial << " v0 " << v0 << " vmax " << d.max_speed << " a " << d.max_accel << " dt " << dt << " r " << r.lo << "," << r.hi;
      ASSERT_NEAR(end.u_dot, 0.0, 1e-6) << "trial " << trial;
      const double beyond = limit + outward * (0.02 * r.width() + 1e-4);
      const RailState short_of = advance(start, beyond, 0.0, d, dt);
      const bool arrived = std::abs(short_of.u - beyond) < 1e-7 && std::abs(short_of.u_dot) < 1e-7;
      ASSERT_FALSE(arrived) << "trial " << trial;
    }
  }
}

// Property: in small steps, the executed motion never exceeds the speed or acceleration limit.
TEST(Advance, RespectsSpeedAndAccelerationLimits) {
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Dynamics d{0.05 + unit(engine), 0.1 + 3.0 * unit(engine), 2.0};
    RailState s{unit(engine), (2 * unit(engine) - 1) * d.max_speed, 0.0};
    const double target = unit(engine);
    const double h = 0.01;
    for (int step = 0; step < 2000; ++step) {
      const RailState next = advance(s, target, 1.0, d, h);
      ASSERT_LE(std::abs(next.u_dot), d.max_speed + 1e-9);
      ASSERT_LE(std::abs(next.u_dot - s.u_dot), d.max_accel * h + 1e-9);
      ASSERT_LE(std::abs(next.alpha - s.alpha), d.max_rot_speed * h + 1e-12);
      s = next;
    }
    EXPECT_NEAR(s.u, target, 1e-9);
    EXPECT_NEAR(s.alpha, 1.0, 1e-12);
  }
}

TEST(Dynamics, ViolationNamesTheField) {
  EXPECT_EQ(Dynamics({0.1, kInf, 1.0}).violation(), "");
  EXPECT_NE(Dynamics({-0.1, kInf, 1.0}).violation().find("max_speed"), std::string::npos);
  EXPECT_NE(Dynamics({0.1, 0.0, 1.0}).violation().find("max_accel"), std::string::npos);
  EXPECT_NE(Dynamics({0.1, kInf, std::nan("")}).violation().find("max_rot_speed"), std::string::npos);
}

TEST(Rail, PointAndClosest) {
  const Rail top{Vec3(0.0, 0.875, 0.0), Vec3(1.0, 0.875, 0.0)};
  EXPECT_TRUE(top.point(0.3).isApprox(Vec3(0.3, 0.875, 0.0)));
  EXPECT_NEAR(top.closest(Vec3(0.4, 0.2, 0.0)), 0.4, 1e-12);
  EXPECT_NEAR(top.closest(Vec3(1.4, 0.2, 0.0)), 1.0, 1e-12);
}

}  // namespace
}  // namespace argus
