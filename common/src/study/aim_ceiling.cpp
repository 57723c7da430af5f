#include "argus/study/aim_ceiling.hpp"

#include "argus/core/random.hpp"
#include "argus/core/subsets.hpp"
#include "argus/dispatch/normalized_visibility.hpp"
#include "argus/dispatch/pose_search.hpp"
#include "argus/roles/roles.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace argus {

namespace {

void require_fixed_carriages(const Scenario& scenario, const SystemSpec& system, const SensorCell& cell) {
  for (size_t i = 0; i < cell.size(); ++i) {
    const std::string& id = scenario.sensors[i].sensor.id;
    if (cell.dynamics[i].max_speed > 0.0 && !system.fixed_carriages.count(id))
      throw InputError("aim ceiling: system '" + system.name + "' moves sensor " + id +
                       "'s carriage; the ceiling is for carriages that stay where they start");
  }
}

// Every subset of k of the cell's n sensors, in index order.
std::vector<std::vector<size_t>> subsets_of(size_t n, size_t k) {
  std::vector<std::vector<size_t>> out;
  for_each_subset(n, k, [&](const std::vector<size_t>& members) {
    out.push_back(members);
    if (out.size() > 5000) throw InputError("aim ceiling: more than 5000 fusion subsets of " + std::to_string(k));
  });
  return out;
}

// The best fused visibility of `truth` over `subsets`, every sensor turned to truth + miss.
double best_visibility_of_miss(const SensorCell& cell, const std::vector<std::vector<size_t>>& subsets,
                               std::vector<RailState> states, const Vec3& truth, double time, const Vec3& miss) {
  const Demand at_truth = cell.demand_at(truth, time), aimed_at = cell.demand_at(truth + miss, time);
  for (size_t i = 0; i < cell.size(); ++i)
    states[i] = aimed_state(cell.sensors[i], states[i].u, whole_range(cell, i).angles, aimed_at);
  double best = 0.0;
  for (const auto& members : subsets) best = std::max(best, subset_visibility(cell, members, states, at_truth));
  return best;
}

}  // namespace

std::vector<AimCeilingRow> aim_ceiling(const Scenario& scenario, const SystemSpec& system,
                                       const AimCeilingOptions& options) {
  if (options.draws < 1) throw InputError("aim ceiling: draws must be at least 1");
  for (double sigma : options.sigmas)
    if (!(sigma >= 0.0) || !std::isfinite(sigma))
      throw InputError("aim ceiling: a sigma must be a finite number >= 0, not " + std::to_string(sigma));
  const SensorCell cell = make_cell(scenario, system);
  require_fixed_carriages(scenario, system, cell);
  const std::vector<RailState> starts = initial_states(scenario, system);
  // More members never see less (information adds up), so the largest subsets the system may fuse.
  const auto subsets = subsets_of(cell.size(), fusion_limit(system, scenario.dispatch.k, cell.size()));
  struct Instant {
    double time;
    Vec3 truth;
    double best_possible;
  };
  std::vector<Instant> instants;
  for (double t : demand_times(scenario)) {
    const Vec3 truth = object_position(scenario, t);
    instants.push_back(
        {t, truth,
         best_possible_visibility(cell, scenario.dispatch.k, cell.demand_at(truth, t), scenario.dispatch.search)});
  }
  std::vector<AimCeilingRow> rows;
  for (double sigma : options.sigmas) {
    GaussianNoise noise(options.seed);
    AimCeilingRow row{sigma, 0.0};
    for (const Instant& instant : instants) {
      double total = 0.0;
      for (int k = 0; k < options.draws; ++k) {
        Vec3 miss = Vec3::Zero();
        for (int a = 0; a < cell.dimension; ++a) miss(a) = sigma * noise.next();
        total += best_visibility_of_miss(cell, subsets, starts, instant.truth, instant.time, miss);
      }
      // An instant nothing can see counts as 0, as a run's record counts it.
      if (instant.best_possible > 0.0) row.mean_v_n_true += total / options.draws / instant.best_possible;
    }
    if (!instants.empty()) row.mean_v_n_true /= static_cast<double>(instants.size());
    rows.push_back(row);
  }
  return rows;
}

}  // namespace argus
