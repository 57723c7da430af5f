#include "argus/occlusion/obstacle.hpp"

#include <algorithm>
#include <cmath>

namespace argus {

namespace {

// Closest distance^2 from c to the segment [a, b] (fixed-size vectors: this runs for every
// candidate pose of every search).
template <int D>
double segment_distance2(const Eigen::Matrix<double, D, 1>& a, const Eigen::Matrix<double, D, 1>& b,
                         const Eigen::Matrix<double, D, 1>& c) {
  const Eigen::Matrix<double, D, 1> ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((c - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).squaredNorm();
}

double segment_distance2(const Vec3& a, const Vec3& b, const Vec3& c, int dimension) {
  if (dimension == 2) return segment_distance2<2>(a.head<2>(), b.head<2>(), c.head<2>());
  return segment_distance2<3>(a, b, c);
}

// The part of the segment a + t (b - a), t in [0, 1], whose x-y projection lies strictly
// inside the circle (centre c, radius r); nothing when it misses.
std::optional<Interval> inside_circle_span(const Vec3& a, const Vec3& b, const Vec3& c, double r) {
  const Eigen::Vector2d d = (b - a).head<2>(), f = (a - c).head<2>();
  const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d), qc = f.squaredNorm() - r * r;
  if (qa == 0.0) return qc < 0.0 ? std::optional<Interval>(Interval{0.0, 1.0}) : std::nullopt;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc <= 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  const double t0 = std::max((-qb - root) / (2.0 * qa), 0.0), t1 = std::min((-qb + root) / (2.0 * qa), 1.0);
  if (!(t0 < t1)) return std::nullopt;
  return Interval{t0, t1};
}

bool cylinder_occludes(const Obstacle& o, const Vec3& a, const Vec3& b) {
  const auto span = inside_circle_span(a, b, o.centre, o.radius);
  if (!span) return false;
  const double z0 = a.z() + span->lo * (b.z() - a.z()), z1 = a.z() + span->hi * (b.z() - a.z());
  return std::max(z0, z1) > o.z_min && std::min(z0, z1) < o.z_max;
}

}  // namespace

bool occludes(const Obstacle& obstacle, const Vec3& sensor, const Vec3& target, int dimension) {
  if (obstacle.shape == ObstacleShape::kVerticalCylinder && dimension == 3)
    return cylinder_occludes(obstacle, sensor, target);
  return segment_distance2(sensor, target, obstacle.centre, dimension) < obstacle.radius * obstacle.radius;
}

bool any_occludes(std::span<const Obstacle> obstacles, const Vec3& sensor, const Vec3& target,
                  int dimension) {
  return std::any_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& o) {
    return occludes(o, sensor, target, dimension);
  });
}

Obstacle MovingObstacle::at(double time) const {
  Obstacle o = shape;
  if (path) o.centre = path->position(time);
  return o;
}

std::vector<Obstacle> obstacles_at(std::span<const MovingObstacle> obstacles, double time) {
  std::vector<Obstacle> out;
  out.reserve(obstacles.size());
  for (const MovingObstacle& o : obstacles) out.push_back(o.at(time));
  return out;
}

std::vector<Vec3> shadow_polygon(const Obstacle& circle, const Vec3& light, double reach) {
  const Eigen::Vector2d to_centre = (circle.centre - light).head<2>();
  const double distance = to_centre.norm();
  if (distance <= circle.radius) return {};
  // The tangents from the light make the half-angle asin(r / distance) with the axis; seen
  // from the centre, the tangent points lie beta = acos(r / distance) either side of the
  // direction back to the light.
  const double half_angle = std::asin(circle.radius / distance);
  const double beta = std::acos(circle.radius / distance);
  const double axis = std::atan2(to_centre.y(), to_centre.x());
  const double far = std::max(reach, distance + circle.radius);
  auto from_light = [&](double angle, double length) {
    return Vec3(light.x() + length * std::cos(angle), light.y() + length * std::sin(angle), 0.0);
  };
  auto on_circle = [&](double angle) {
    return Vec3(circle.centre.x() + circle.radius * std::cos(angle), circle.centre.y() + circle.radius * std::sin(angle), 0.0);
  };
  // Out along one tangent, across the far end, back along the other, then round the arc
  // that faces the light (the obstacle itself belongs to the region nobody can see through).
  std::vector<Vec3> polygon{on_circle(axis + kPi + beta), from_light(axis - half_angle, far),
                            from_light(axis, far / std::cos(half_angle)), from_light(axis + half_angle, far)};
  constexpr int kArcSteps = 16;
  for (int i = 0; i <= kArcSteps; ++i) polygon.push_back(on_circle(axis + kPi - beta + 2.0 * beta * i / kArcSteps));
  return polygon;
}

bool inside_polygon(const std::vector<Vec3>& polygon, const Vec3& point) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[j];
    if ((a.y() > point.y()) != (b.y() > point.y()) &&
        point.x() < (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

}  // namespace argus
