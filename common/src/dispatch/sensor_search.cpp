#include "argus/dispatch/sensor_search.hpp"

#include <algorithm>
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

class CombinationSearch {
 public:
  CombinationSearch(const SensorCell& cell, size_t sensor, const HorizonInput& horizon,
                    const SensorSearchOptions& options, const StopPredicate& should_stop)
      : cell_(cell), sensor_(sensor), horizon_(horizon), options_(options), should_stop_(should_stop) {
    const size_t m = horizon.times.size();
    current_.sensor = sensor;
    current_.serviced.assign(m, false);
    current_.poses.assign(m, RailState{});
    current_.visibilities.assign(m, 0.0);
  }

  SearchOutcome run(const RailState& start) {
    expand(0, start, horizon_.now, 0.0, false);
    finish();
    return std::move(outcome_);
  }

 private:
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
    const PoseChoice service = best_achievable_pose(cell_, sensor_, from, horizon_.times[i] - since,
                                                    horizon_.demands[i], options_.positioning);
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
    ServicePlan plan = current_;
    plan.combined = combined;
    fill_unserviced_poses(plan, last);
    (none ? all_skipped_ : outcome_.ranked).push_back(std::move(plan));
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

  void finish() {
    // Internal rule 2: [0, ..., 0] only when every other combination is occluded.
    if (outcome_.ranked.empty() && !any_serviceable_) {
      for (ServicePlan& p : all_skipped_) outcome_.ranked.push_back(std::move(p));
    }
    std::stable_sort(outcome_.ranked.begin(), outcome_.ranked.end(), [](const ServicePlan& a, const ServicePlan& b) {
      if (a.combined != b.combined) return a.combined > b.combined;
      return a.serviced > b.serviced;  // ties: the combination servicing earlier instants first
    });
    outcome_.status = stopped_ ? SearchStatus::kStopped : SearchStatus::kComplete;
  }

  const SensorCell& cell_;
  size_t sensor_;
  const HorizonInput& horizon_;
  const SensorSearchOptions& options_;
  const StopPredicate& should_stop_;
  ServicePlan current_;
  std::vector<ServicePlan> all_skipped_;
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
