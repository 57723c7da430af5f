#include "argus/kinematics/rail.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace argus {

Vec3 Rail::point(double u) const {
  const double l = length();
  return l > 0.0 ? Vec3(from + (to - from) * (u / l)) : from;
}

double Rail::closest(const Vec3& p) const {
  const Vec3 axis = to - from;
  const double l2 = axis.squaredNorm();
  if (l2 == 0.0) return 0.0;
  return std::clamp((p - from).dot(axis) / std::sqrt(l2), 0.0, std::sqrt(l2));
}

double AngleLimits::nearest(double angle) const {
  // Shift the angle into [lo, lo + 2 pi) and take it if the stage can reach it; otherwise
  // the nearer end stop on the circle.
  const double shifted = lo + std::fmod(std::fmod(angle - lo, 2 * kPi) + 2 * kPi, 2 * kPi);
  if (shifted <= hi) return shifted;
  const double past_hi = shifted - hi;
  const double before_lo = lo + 2 * kPi - shifted;
  return past_hi <= before_lo ? hi : lo;
}

double AngleLimits::clamp(double alpha) const { return std::clamp(alpha, lo, hi); }

std::string Dynamics::violation() const {
  std::ostringstream out;
  if (!(std::isfinite(max_speed) && max_speed >= 0.0)) {
    out << "max_speed: must be a finite number >= 0 (got " << max_speed << ")";
  } else if (!(max_accel > 0.0) || std::isnan(max_accel)) {
    out << "max_accel: must be > 0 or .inf (got " << max_accel << ")";
  } else if (!(std::isfinite(max_rot_speed) && max_rot_speed >= 0.0)) {
    out << "max_rot_speed: must be a finite number >= 0 (got " << max_rot_speed << ")";
  }
  return out.str();
}

namespace {

// Largest displacement in the +u direction after which the axis is at rest at time dt,
// starting with signed velocity v0 (|v0| <= vmax, a*dt >= |v0|): accelerate to the peak
// speed, cruise at vmax if there is time, brake to rest. v^2 - v0^2 = 2 a s gives each leg.
double forward_reach(double v0, double vmax, double a, double dt) {
  if (std::isinf(a)) return vmax * dt;
  const double no_cruise_time = (2.0 * vmax - v0) / a;
  if (no_cruise_time <= dt) {
    return (vmax * vmax - v0 * v0) / (2.0 * a) + vmax * vmax / (2.0 * a) + vmax * (dt - no_cruise_time);
  }
  const double peak = 0.5 * (a * dt + v0);
  return (peak * peak - v0 * v0) / (2.0 * a) + peak * peak / (2.0 * a);
}

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

Interval reachable_positions(const RailState& state, const Dynamics& limits, double dt,
                             double rail_length) {
  const double a = limits.max_accel;
  const double v0 = std::clamp(state.u_dot, -limits.max_speed, limits.max_speed);
  Interval reach{state.u, state.u};
  if (dt > 0.0 && limits.max_speed > 0.0) {
    if (!std::isinf(a) && a * dt < std::abs(v0)) {
      const double stop = state.u + v0 * std::abs(v0) / (2.0 * a);
      reach = {stop, stop};
    } else {
      reach = {state.u - forward_reach(-v0, limits.max_speed, a, dt),
               state.u + forward_reach(v0, limits.max_speed, a, dt)};
    }
  }
  reach.lo = std::clamp(reach.lo, 0.0, rail_length);
  reach.hi = std::clamp(reach.hi, 0.0, rail_length);
  return reach;
}

Interval reachable_angles(double alpha, const Dynamics& limits, double dt, const AngleLimits& stage) {
  const double sweep = limits.max_rot_speed * std::max(dt, 0.0);
  return {stage.clamp(alpha - sweep), stage.clamp(alpha + sweep)};
}

namespace {

struct AxisState {
  double u;
  double v;
};

// Time-optimal rest-to-rest style motion of one axis toward `target`, integrated exactly
// over h as a sequence of constant-acceleration phases.
AxisState advance_axis(AxisState s, double target, double vmax, double a, double h) {
  constexpr double kEps = 1e-12;
  if (vmax <= 0.0) return {s.u, 0.0};
  if (std::isinf(a)) {
    const double move = std::clamp(target - s.u, -vmax * h, vmax * h);
    return {s.u + move, h > 0.0 ? move / h : 0.0};
  }
  double remaining = h;
  for (int phase = 0; phase < 8 && remaining > kEps; ++phase) {
    const double error = target - s.u;
    if (std::abs(error) <= kEps && std::abs(s.v) <= kEps) return {target, 0.0};
    const double stop_displacement = s.v * std::abs(s.v) / (2.0 * a);
    double accel = 0.0;
    double duration = remaining;
    double exact_end_speed = s.v;
    const bool moving_away = s.v != 0.0 && sign(s.v) != sign(error);
    const bool overshooting = std::abs(stop_displacement) > std::abs(error) + kEps;
    if (std::abs(s.v) > vmax + kEps || moving_away || overshooting) {
      // Brake: to vmax when too fast, otherwise to rest, then plan again.
      const double floor_speed = std::abs(s.v) > vmax + kEps && !moving_away && !overshooting ? vmax : 0.0;
      accel = -sign(s.v) * a;
      duration = (std::abs(s.v) - floor_speed) / a;
      exact_end_speed = sign(s.v) * floor_speed;
    } else {
      const double dir = sign(error);
      const double speed = std::abs(s.v);
      const double peak = std::min(vmax, std::sqrt(a * std::abs(error) + 0.5 * s.v * s.v));
      const double braking_distance = speed * speed / (2.0 * a);
      if (speed < peak - kEps) {
        accel = dir * a;
        duration = (peak - speed) / a;
        exact_end_speed = dir * peak;
      } else if (std::abs(error) - braking_distance > kEps && speed > kEps) {
        duration = (std::abs(error) - braking_distance) / speed;  // cruise
      } else {
        // Brake onto the target; the exact deceleration v^2 / (2 |e|) lands on it.
        const double decel = std::abs(error) > kEps ? speed * speed / (2.0 * std::abs(error)) : a;
        accel = -dir * decel;
        duration = speed / decel;
        exact_end_speed = 0.0;
      }
    }
    const double t = std::min(duration, remaining);
    s.u += s.v * t + 0.5 * accel * t * t;
    // A completed phase ends exactly on its target speed, so rounding never leaves a
    // residual velocity of the wrong sign to brake again.
    s.v = t == duration ? exact_end_speed : s.v + accel * t;
    remaining -= t;
    if (t == duration && std::abs(target - s.u) < 1e-9 && std::abs(s.v) < 1e-9) return {target, 0.0};
  }
  return s;
}

}  // namespace

RailState advance(const RailState& state, double u_target, double alpha_target,
                  const Dynamics& limits, double h) {
  const AxisState axis = advance_axis({state.u, state.u_dot}, u_target, limits.max_speed,
                                      limits.max_accel, h);
  const double turn = std::clamp(alpha_target - state.alpha, -limits.max_rot_speed * h,
                                 limits.max_rot_speed * h);
  return {axis.u, axis.v, state.alpha + turn};
}

}  // namespace argus
