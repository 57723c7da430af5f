#pragma once
// A sensor agent's deliberation (seed 002 §2.2.1): a depth-first search over the 2^m
// combinations of servicing or skipping the demand instants of the rolling horizon. For
// each combination the sensor is positioned for the serviced instants in turn, each from
// the pose of the one before (its best-achievable pose within the feasible region, §2.3);
// skipping an instant leaves more time to reach the next. Internal rules: an occluded
// instant cannot be serviced; [0, ..., 0] is acceptable only when nothing else is.
// Acceptable combinations are ranked by v_j = sum_i a_i v_ij (eq 5).
//
// Dominance pruning: a combination whose trailing skipped instants include one the sensor
// could have serviced from its last pose is never searched to a leaf: servicing that instant
// instead adds a_i v_ij > 0 and changes nothing before it, so it cannot rank first.

#include "argus/core/budget.hpp"
#include "argus/dispatch/pose_search.hpp"

#include <cstdint>
#include <vector>

namespace argus {

// One ranked solution S_jr of one sensor.
struct ServicePlan {
  size_t sensor = 0;
  std::vector<bool> serviced;        // per horizon instant
  std::vector<RailState> poses;      // desired pose at each instant (unserviced: see search)
  std::vector<double> visibilities;  // v_ij, 0 where not serviced
  double combined = 0.0;             // v_j = sum_i a_i v_ij

  // The first serviced instant, or -1 for [0, ..., 0].
  int first_serviced() const;
};

struct HorizonInput {
  double now = 0.0;
  std::vector<double> times;    // demand instants of the horizon
  std::vector<Demand> demands;  // predicted demand points and obstacles at those instants
  std::vector<double> weights;  // a_i, non-negative, summing to 1 (eq 6)
};

enum class SearchStatus { kComplete, kStopped };

struct SearchOutcome {
  SearchStatus status = SearchStatus::kComplete;
  std::vector<ServicePlan> ranked;  // acceptable combinations, best first
  std::size_t nodes = 0;            // search-tree nodes expanded
  std::size_t pruned = 0;           // leaves cut by dominance
};

struct SensorSearchOptions {
  PoseSearchOptions positioning;
  bool prune = true;
};

// Runs the search for one sensor from `state`. `should_stop` is called once per node; when
// it says stop, the outcome holds the combinations completed so far, ranked (kStopped).
SearchOutcome search_service_combinations(const SensorCell& cell, size_t sensor, const RailState& state,
                                          const HorizonInput& horizon, const SensorSearchOptions& options,
                                          const StopPredicate& should_stop);

// Weights a_i for an m-instant horizon that decrease linearly (m, m-1, ..., 1) / sum: later
// predictions are less certain (seed 002 §2.1). `given` (if not empty) is truncated to m and
// renormalised instead.
std::vector<double> horizon_weights(size_t m, const std::vector<double>& given = {});

}  // namespace argus
