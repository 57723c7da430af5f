#pragma once
// The object-of-interest's path: a curve travelled at constant speed from t = 0.
//
// Every shape is sampled into a polyline parametrised by arc length, so that "speed" means
// speed along the path for every shape. Before t = 0 and after the end the object moves on
// the tangent line of the first or last segment (it comes from, and leaves to, outside the
// workspace), which is what an overhead camera that starts early would see.

#include "argus/core/types.hpp"

#include <vector>

namespace argus {

class Trajectory {
 public:
  // `waypoints` (>= 2 distinct consecutive points) travelled at `speed` (> 0) m/s.
  Trajectory(std::vector<Vec3> waypoints, double speed);

  static Trajectory straight(const Vec3& from, const Vec3& to, double speed);
  // The parabola y(x) through three points with distinct x (z varies linearly with x),
  // from `from` to `to` through `through`, sampled into `samples` segments.
  static Trajectory parabola(const Vec3& from, const Vec3& through, const Vec3& to, double speed,
                             int samples = 400);

  Vec3 position(double t) const;
  double duration() const { return length_ / speed_; }
  double length() const { return length_; }
  double speed() const { return speed_; }
  const std::vector<Vec3>& waypoints() const { return points_; }

 private:
  Vec3 at_arc_length(double s) const;

  std::vector<Vec3> points_;
  std::vector<double> cumulative_;  // arc length at each waypoint
  double length_ = 0.0;
  double speed_ = 0.0;
};

}  // namespace argus
