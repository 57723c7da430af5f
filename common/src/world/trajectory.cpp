#include "argus/world/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace argus {

Trajectory::Trajectory(std::vector<Vec3> waypoints, double speed)
    : points_(std::move(waypoints)), speed_(speed) {
  if (points_.size() < 2) throw ArgusError("trajectory needs at least 2 points");
  if (!(std::isfinite(speed) && speed > 0.0)) throw ArgusError("trajectory speed must be a finite number > 0");
  cumulative_.reserve(points_.size());
  cumulative_.push_back(0.0);
  for (size_t i = 1; i < points_.size(); ++i) {
    const double segment = (points_[i] - points_[i - 1]).norm();
    if (!(segment > 0.0) || !std::isfinite(segment)) {
      throw ArgusError("trajectory points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                       " coincide or are not finite (degenerate path)");
    }
    cumulative_.push_back(cumulative_.back() + segment);
  }
  length_ = cumulative_.back();
}

Trajectory Trajectory::straight(const Vec3& from, const Vec3& to, double speed) {
  return Trajectory({from, to}, speed);
}

Trajectory Trajectory::parabola(const Vec3& from, const Vec3& through, const Vec3& to, double speed,
                                int samples) {
  const double x0 = from.x(), x1 = through.x(), x2 = to.x();
  if (x0 == x1 || x1 == x2 || x0 == x2) throw ArgusError("parabola points need distinct x coordinates");
  if ((x1 - x0) * (x2 - x1) <= 0.0) throw ArgusError("parabola 'through' point must lie between 'from' and 'to' in x");
  // Lagrange form of the quadratic through the three points.
  auto y_of = [&](double x) {
    return from.y() * (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2)) +
           through.y() * (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2)) +
           to.y() * (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
  };
  std::vector<Vec3> points;
  points.reserve(samples + 1);
  for (int i = 0; i <= samples; ++i) {
    const double s = static_cast<double>(i) / samples;
    const double x = x0 + s * (x2 - x0);
    points.emplace_back(x, y_of(x), from.z() + s * (to.z() - from.z()));
  }
  return Trajectory(std::move(points), speed);
}

Vec3 Trajectory::at_arc_length(double s) const {
  if (s <= 0.0) {
    const Vec3 direction = (points_[1] - points_[0]) / cumulative_[1];
    return points_[0] + s * direction;
  }
  if (s >= length_) {
    const size_t n = points_.size();
    const Vec3 direction = (points_[n - 1] - points_[n - 2]) / (cumulative_[n - 1] - cumulative_[n - 2]);
    return points_[n - 1] + (s - length_) * direction;
  }
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const size_t i = static_cast<size_t>(it - cumulative_.begin());  // cumulative_[i-1] <= s < cumulative_[i]
  const double fraction = (s - cumulative_[i - 1]) / (cumulative_[i] - cumulative_[i - 1]);
  return points_[i - 1] + fraction * (points_[i] - points_[i - 1]);
}

Vec3 Trajectory::position(double t) const { return at_arc_length(t * speed_); }

}  // namespace argus
