#include "argus/dispatch/sensor_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace argus {

int ServicePlan::first_serviced() const {
  for (size_t i = 0; i < serviced.size(); ++i)
    if (serviced[i]) return static_cast<int>(i);
  return -1;
}

std::vector<double> horizon_weights(size_t m, const std::vector<double>& given) {
  std::vector<double> w(m);
  if (given.empty()) {
    for (size_t i = 0; i < m; ++i) w[i] = static_cast<double>(m - i);
  } else {
    for (size_t i = 0; i < m; ++i) w[i] = i < given.size() ? given[i] : 0.0;
  }
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  if (!(total > 0.0)) throw ArgusError("horizon weights must not all be zero for the instants in the horizon");
  for (double& a : w) a /= total;
  return w;
}

namespace {

// Ranking order of acceptable combinations: higher v_j first; ties: the combination
// servicing earlier instants first (a strict order, since no two combinations share
// `serviced`).
bool ranks_before(const ServicePlan& a, const ServicePlan& b) {
  if (a.combined != b.combined) return a.combined > b.combined;
  return a.serviced > b.serviced;
}

bool same_region(const FeasibleRegion& a, const FeasibleRegion& b) {
  return a.positions.lo == b.positions.lo && a.positions.hi == b.positions.hi && a.angles.lo == b.angles.lo &&
         a.angles.hi == b.angles.hi;
}

class CombinationSearch {
 public:
  CombinationSearch(const SensorCell& cell, size_t sensor, const HorizonInput& horizon,
                    const SensorSearchOptions& options, const StopPredicate& should_stop)
      : cell_(cell), sensor_(sensor), horizon_(horizon), options_(options), should_stop_(should_stop),
        poses_met_(horizon.times.size()) {
    const size_t m = horizon.times.size();
    current_.sensor = sensor;
    current_.serviced.assign(m, false);
    current_.poses.assign(m, RailState{});
    current_.visibilities.assign(m, 0.0);
  }

  SearchOutcome run(const RailState& start) {
    if (options_.keep > 0) best_case_after_ = best_case_ahead(start);
    expand(0, start, horizon_.now, 0.0, false);
    finish(start);
    return std::move(outcome_);
  }

 private:
  // best_case_after_[i]: the most instants i.. can add, sum a_l * (ceiling of v_s over every
  // pose reachable by t_l from the start).
  std::vector<double> best_case_ahead(const RailState& start) const {
    const size_t m = horizon_.times.size();
    std::vector<double> ahead(m + 1, 0.0);
    for (size_t l = m; l-- > 0;) {
      const Interval reach = reach_of_any_path(start, horizon_.times[l] - horizon_.now);
      // A weight of 0 adds nothing, even against an unbounded ceiling (0 x inf would be NaN).
      if (horizon_.weights[l] == 0.0) {
        ahead[l] = ahead[l + 1];
        continue;
      }
      ahead[l] = ahead[l + 1] + horizon_.weights[l] * visibility_ceiling(cell_, sensor_, reach, horizon_.demands[l]);
    }
    return ahead;
  }

  // Every rail position at which a path through earlier stops can have the sensor at rest
  // after dt: the feasible region from the start (the motion through the stops is itself
  // admissible), and, because the feasible region lets a sensor that cannot stop in time be at
  // rest at its stopping point at once, the region from that point at rest too.
  Interval reach_of_any_path(const RailState& start, double dt) const {
    const RailSensor& s = cell_.sensors[sensor_];
    const Dynamics& limits = cell_.dynamics[sensor_];
    Interval reach = reachable_positions(start, limits, dt, s.rail.length());
    const double v0 = std::clamp(start.u_dot, -limits.max_speed, limits.max_speed);
    if (std::isinf(limits.max_accel) || v0 == 0.0) return reach;
    const double stop = std::clamp(start.u + v0 * std::abs(v0) / (2.0 * limits.max_accel), 0.0, s.rail.length());
    const Interval from_stop = reachable_positions({stop, 0.0, start.alpha}, limits, dt, s.rail.length());
    return {std::min(reach.lo, from_stop.lo), std::max(reach.hi, from_stop.hi)};
  }

  // The keep-th best v_j found so far, once `keep` are found.
  bool cannot_rank(double combined, size_t i) const {
    if (options_.keep == 0 || outcome_.ranked.size() < options_.keep) return false;
    return combined + best_case_after_[i] < outcome_.ranked.back().combined;
  }

  // The best pose for instant `i` from `from` since `since`; one search per feasible region.
  PoseChoice best_pose(size_t i, const RailState& from, double since) {
    const FeasibleRegion region = feasible_region(cell_, sensor_, from, horizon_.times[i] - since);
    auto& met = poses_met_[i];
    for (const auto& [r, choice] : met)
      if (same_region(r, region)) return choice;
    const PoseChoice choice =
        best_pose_within(cell_, sensor_, region.positions, region.angles, horizon_.demands[i], options_.positioning);
    ++outcome_.pose_searches;
    constexpr size_t kRegionsRemembered = 256;  // per instant: a bound on memory and on the scan
    if (met.size() < kRegionsRemembered) met.emplace_back(region, choice);
    return choice;
  }

  // Node `i`: the sensor is at `from` since `since`; `skipped_serviceable` says whether an
  // instant skipped since the last serviced one could have been serviced from `from`.
  void expand(size_t i, const RailState& from, double since, double combined, bool skipped_serviceable) {
    if (stopped_) return;
    if (should_stop_()) {
      stopped_ = true;
      return;
    }
    ++outcome_.nodes;
    if (i == horizon_.times.size()) {
      leaf(from, combined, skipped_serviceable);
      return;
    }
    if (cannot_rank(combined, i)) {
      ++outcome_.bounded;
      return;
    }
    const PoseChoice service = best_pose(i, from, since);
    const bool serviceable = service.visibility > 0.0;  // internal rule 1: never service an occluded instant
    if (serviceable) {
      current_.serviced[i] = true;
      current_.poses[i] = service.state;
      current_.visibilities[i] = service.visibility;
      expand(i + 1, service.state, horizon_.times[i], combined + horizon_.weights[i] * service.visibility, false);
      current_.serviced[i] = false;
      current_.visibilities[i] = 0.0;
    }
    expand(i + 1, from, since, combined, skipped_serviceable || serviceable);
  }

  void leaf(const RailState& last, double combined, bool dominated) {
    const bool none = current_.first_serviced() < 0;
    if (none) any_serviceable_ = any_serviceable_ || dominated;
    if (dominated && options_.prune) {
      ++outcome_.pruned;
      return;
    }
    if (none) return;  // [0, ..., 0] is offered, if at all, after the others (finish)
    ServicePlan plan = current_;
    plan.combined = combined;
    fill_unserviced_poses(plan, last);
    keep(std::move(plan));
  }

  void keep(ServicePlan plan) {
    auto& ranked = outcome_.ranked;
    if (options_.keep > 0 && ranked.size() == options_.keep) {
      if (!ranks_before(plan, ranked.back())) return;
      ranked.pop_back();
    }
    ranked.insert(std::upper_bound(ranked.begin(), ranked.end(), plan, ranks_before), std::move(plan));
  }

  // An unserviced instant before a serviced one: the sensor is on its way there. After the
  // last serviced instant: it stays where it serviced it (or where it is, for [0, ..., 0]).
  void fill_unserviced_poses(ServicePlan& plan, const RailState& last) const {
    RailState next = last;
    for (size_t i = plan.serviced.size(); i-- > 0;) {
      if (plan.serviced[i]) next = plan.poses[i];
      else plan.poses[i] = next;
    }
  }

  ServicePlan standing_by(const RailState& start) const {
    ServicePlan plan = current_;
    plan.serviced.assign(plan.serviced.size(), false);
    plan.visibilities.assign(plan.visibilities.size(), 0.0);
    plan.poses.assign(plan.poses.size(), start);
    plan.combined = 0.0;
    return plan;
  }

  void finish(const RailState& start) {
    // Internal rule 2: [0, ..., 0] only when every other combination is occluded, unless the
    // rules may need it (offer_standby). It ranks last either way (v_j = 0).
    const bool nothing_else = outcome_.ranked.empty() && !any_serviceable_;
    if (options_.offer_standby || (nothing_else && !stopped_)) outcome_.ranked.push_back(standing_by(start));
    outcome_.status = stopped_ ? SearchStatus::kStopped : SearchStatus::kComplete;
  }

  const SensorCell& cell_;
  size_t sensor_;
  const HorizonInput& horizon_;
  const SensorSearchOptions& options_;
  const StopPredicate& should_stop_;
  ServicePlan current_;
  std::vector<double> best_case_after_;
  std::vector<std::vector<std::pair<FeasibleRegion, PoseChoice>>> poses_met_;
  bool any_serviceable_ = false;
  bool stopped_ = false;
  SearchOutcome outcome_;
};

}  // namespace

SearchOutcome search_service_combinations(const SensorCell& cell, size_t sensor, const RailState& state,
                                          const HorizonInput& horizon, const SensorSearchOptions& options,
                                          const StopPredicate& should_stop) {
  if (horizon.times.size() != horizon.demands.size() || horizon.times.size() != horizon.weights.size())
    throw ArgusError("sensor search: horizon times, demands and weights differ in length");
  return CombinationSearch(cell, sensor, horizon, options, should_stop).run(state);
}

}  // namespace argus
