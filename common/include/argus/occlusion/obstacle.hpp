#pragma once
// Occlusion of a demand point by obstacles modelled as single primitives (seed 002 §2.3):
// circles in a planar world, spheres in 3-D.

#include "argus/core/types.hpp"

#include <span>
#include <vector>

namespace argus {

struct Obstacle {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;  // metres, > 0
};

// True when the straight segment from `sensor` to `target` passes through the obstacle's
// interior. In a planar world only x and y count. A segment that only grazes the boundary
// (closest distance == radius) is not occluded.
bool occludes(const Obstacle& obstacle, const Vec3& sensor, const Vec3& target, int dimension);

bool any_occludes(std::span<const Obstacle> obstacles, const Vec3& sensor, const Vec3& target,
                  int dimension);

}  // namespace argus
