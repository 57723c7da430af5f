#include "argus/occlusion/obstacle.hpp"

#include <gtest/gtest.h>

#include <random>

namespace argus {
namespace {

Obstacle round(const Vec3& centre, double radius) { return {ObstacleShape::kRound, centre, radius, 0.0, 0.0}; }

TEST(Occlusion, CircleOnTheLineOfSightOccludes) {
  EXPECT_TRUE(occludes(round(Vec3(0.5, 0.5, 0.0), 0.05), Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.875, 0.0), 2));
  // Offset 0.06 > radius 0.05 from the line x = 0.5: clear.
  EXPECT_FALSE(occludes(round(Vec3(0.56, 0.5, 0.0), 0.05), Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.875, 0.0), 2));
}

TEST(Occlusion, ObstacleBeyondTheTargetDoesNotOcclude) {
  EXPECT_FALSE(occludes(round(Vec3(0.5, 0.8, 0.0), 0.05), Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.6, 0.0), 2));
  EXPECT_FALSE(occludes(round(Vec3(0.5, -0.2, 0.0), 0.05), Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.6, 0.0), 2));
}

TEST(Occlusion, GrazingIsNotOccluded) {
  // The line y = 0 passes exactly at distance 0.1 from (0.5, 0.1): tangent, not inside.
  EXPECT_FALSE(occludes(round(Vec3(0.5, 0.1, 0.0), 0.1), Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), 2));
}

TEST(Occlusion, SphereAboveThePlanarLineOccludesOnlyIn2D) {
  const Obstacle sphere = round(Vec3(0.5, 0.0, 0.3), 0.1);
  const Vec3 a(0.0, 0.0, 0.0), b(1.0, 0.0, 0.0);
  EXPECT_TRUE(occludes(sphere, a, b, 2));   // z is ignored in a planar world: a circle at (0.5, 0)
  EXPECT_FALSE(occludes(sphere, a, b, 3));  // 0.3 m above the segment, radius 0.1
  EXPECT_TRUE(any_occludes(std::vector<Obstacle>{round(Vec3(5, 5, 5), 0.1), sphere}, a, b, 2));
}

TEST(Occlusion, VerticalCylinderBlocksOnlyWithinItsHeight) {
  const Obstacle post{ObstacleShape::kVerticalCylinder, Vec3(0.5, 0.0, 0.0), 0.05, 0.0, 0.2};
  EXPECT_TRUE(occludes(post, Vec3(0.0, 0.0, 0.1), Vec3(1.0, 0.0, 0.1), 3));
  EXPECT_FALSE(occludes(post, Vec3(0.0, 0.0, 0.3), Vec3(1.0, 0.0, 0.3), 3));   // passes over it
  // Descending line: at x = 0.45..0.55 its height is 0.205..0.195, just inside the top.
  EXPECT_TRUE(occludes(post, Vec3(0.0, 0.0, 0.25), Vec3(1.0, 0.0, 0.15), 3));
  EXPECT_FALSE(occludes(post, Vec3(0.0, 0.06, 0.1), Vec3(1.0, 0.06, 0.1), 3));  // beside it
}

TEST(MovingObstacle, FollowsItsPath) {
  const MovingObstacle m{round(Vec3::Zero(), 0.03), Trajectory::straight(Vec3(0.0, 0.5, 0.0), Vec3(1.0, 0.5, 0.0), 0.007)};
  EXPECT_TRUE(m.at(10.0).centre.isApprox(Vec3(0.07, 0.5, 0.0)));
  EXPECT_EQ(m.at(10.0).radius, 0.03);
  const MovingObstacle still{round(Vec3(0.2, 0.2, 0.0), 0.03), std::nullopt};
  EXPECT_EQ(obstacles_at(std::vector<MovingObstacle>{still, m}, 5.0)[0].centre, Vec3(0.2, 0.2, 0.0));
}

// The shadow with the object as the light source is exactly where a sensor cannot see it.
TEST(Shadow, PolygonAgreesWithTheLineOfSightTest) {
  const Obstacle circle = round(Vec3(0.5, 0.4, 0.0), 0.06);
  const Vec3 light(0.3, 0.3, 0.0);
  const std::vector<Vec3> shadow = shadow_polygon(circle, light, 2.0);
  ASSERT_FALSE(shadow.empty());
  std::mt19937_64 engine(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int disagreements = 0, shadowed = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(unit(engine), unit(engine), 0.0);
    const bool in_shadow = inside_polygon(shadow, p);
    shadowed += in_shadow;
    // The near boundary is approximated by a 16-segment arc; allow a sliver of points there.
    if (in_shadow != occludes(circle, p, light, 2) && (p - circle.centre).norm() > circle.radius + 1e-3) ++disagreements;
  }
  EXPECT_GT(shadowed, 1000);
  EXPECT_EQ(disagreements, 0);
  EXPECT_TRUE(shadow_polygon(circle, circle.centre, 1.0).empty());  // light inside the obstacle
}

}  // namespace
}  // namespace argus
