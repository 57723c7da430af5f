#include "argus/world/trajectory.hpp"

#include <gtest/gtest.h>

namespace argus {
namespace {

TEST(Trajectory, StraightLineAtConstantSpeed) {
  const Trajectory t = Trajectory::straight(Vec3(0.0, 0.75, 0.0), Vec3(1.0, 0.125, 0.0), 0.2);
  EXPECT_NEAR(t.length(), std::sqrt(1.0 + 0.625 * 0.625), 1e-12);
  EXPECT_TRUE(t.position(0.0).isApprox(Vec3(0.0, 0.75, 0.0)));
  EXPECT_NEAR((t.position(1.6) - t.position(1.0)).norm(), 0.2 * 0.6, 1e-12);
  EXPECT_TRUE(t.position(t.duration()).isApprox(Vec3(1.0, 0.125, 0.0)));
}

TEST(Trajectory, ExtrapolatesAlongTheEndSegments) {
  const Trajectory t = Trajectory::straight(Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), 0.5);
  EXPECT_TRUE(t.position(-1.0).isApprox(Vec3(-0.5, 0.0, 0.0)));
  EXPECT_TRUE(t.position(3.0).isApprox(Vec3(1.5, 0.0, 0.0)));
}

TEST(Trajectory, ParabolaPassesThroughItsThreePoints) {
  const Vec3 a(0.0, 0.125, 0.0), b(0.5, 0.7, 0.0), c(1.0, 0.125, 0.0);
  const Trajectory t = Trajectory::parabola(a, b, c, 0.2);
  EXPECT_TRUE(t.position(0.0).isApprox(a));
  EXPECT_TRUE(t.position(t.duration()).isApprox(c));
  // By symmetry the apex is reached at half the arc length.
  EXPECT_NEAR((t.position(0.5 * t.duration()) - b).norm(), 0.0, 1e-6);
  // Speed is along the path: a chord is never longer than speed * time.
  EXPECT_LE((t.position(2.0) - t.position(1.0)).norm(), 0.2 + 1e-12);
  EXPECT_GT((t.position(2.0) - t.position(1.0)).norm(), 0.19);
}

TEST(Trajectory, RejectsDegenerateInput) {
  EXPECT_THROW(Trajectory({Vec3::Zero()}, 1.0), ArgusError);
  EXPECT_THROW(Trajectory::straight(Vec3::Zero(), Vec3::Zero(), 1.0), ArgusError);
  EXPECT_THROW(Trajectory::straight(Vec3::Zero(), Vec3::UnitX(), 0.0), ArgusError);
  EXPECT_THROW(Trajectory::parabola(Vec3::Zero(), Vec3(0.0, 1.0, 0.0), Vec3::UnitX(), 1.0), ArgusError);
}

}  // namespace
}  // namespace argus
