#include "argus/occlusion/obstacle.hpp"

#include <gtest/gtest.h>

namespace argus {
namespace {

TEST(Occlusion, CircleOnTheLineOfSightOccludes) {
  const Obstacle o{Vec3(0.5, 0.5, 0.0), 0.05};
  EXPECT_TRUE(occludes(o, Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.875, 0.0), 2));
  // Offset 0.06 > radius 0.05 from the line x = 0.5: clear.
  EXPECT_FALSE(occludes({Vec3(0.56, 0.5, 0.0), 0.05}, Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.875, 0.0), 2));
}

TEST(Occlusion, ObstacleBeyondTheTargetDoesNotOcclude) {
  const Obstacle behind{Vec3(0.5, 0.8, 0.0), 0.05};
  EXPECT_FALSE(occludes(behind, Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.6, 0.0), 2));
  const Obstacle behind_sensor{Vec3(0.5, -0.2, 0.0), 0.05};
  EXPECT_FALSE(occludes(behind_sensor, Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.6, 0.0), 2));
}

TEST(Occlusion, GrazingIsNotOccluded) {
  // The line y = 0 passes exactly at distance 0.1 from (0.5, 0.1): tangent, not inside.
  EXPECT_FALSE(occludes({Vec3(0.5, 0.1, 0.0), 0.1}, Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), 2));
}

TEST(Occlusion, SphereAboveThePlanarLineOccludesOnlyIn2D) {
  const Obstacle sphere{Vec3(0.5, 0.0, 0.3), 0.1};
  const Vec3 a(0.0, 0.0, 0.0), b(1.0, 0.0, 0.0);
  EXPECT_TRUE(occludes(sphere, a, b, 2));   // z is ignored in a planar world: a circle at (0.5, 0)
  EXPECT_FALSE(occludes(sphere, a, b, 3));  // 0.3 m above the segment, radius 0.1
  EXPECT_TRUE(any_occludes(std::vector<Obstacle>{{Vec3(5, 5, 5), 0.1}, sphere}, a, b, 2));
}

}  // namespace
}  // namespace argus
