#include "argus/occlusion/obstacle.hpp"

#include <algorithm>

namespace argus {

bool occludes(const Obstacle& obstacle, const Vec3& sensor, const Vec3& target, int dimension) {
  const VecN a = head(sensor, dimension);
  const VecN b = head(target, dimension);
  const VecN c = head(obstacle.centre, dimension);
  const VecN ab = b - a;
  const double length2 = ab.squaredNorm();
  // Closest point of the segment to the centre: clamp the projection onto [a, b].
  const double t = length2 > 0.0 ? std::clamp((c - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  const double distance2 = (a + t * ab - c).squaredNorm();
  return distance2 < obstacle.radius * obstacle.radius;
}

bool any_occludes(std::span<const Obstacle> obstacles, const Vec3& sensor, const Vec3& target,
                  int dimension) {
  return std::any_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& o) {
    return occludes(o, sensor, target, dimension);
  });
}

}  // namespace argus
