#include "argus/study/aim_ceiling.hpp"

#include "argus/core/random.hpp"
#include "argus/dispatch/normalized_visibility.hpp"
#include "argus/dispatch/pose_search.hpp"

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
  std::vector<bool> chosen(n, false);
  std::fill(chosen.begin(), chosen.begin() + static_cast<std::ptrdiff_t>(std::min(k, n)), true);
  do {
    std::vector<size_t> members;
    for (size_t i = 0; i < n; ++i)
      if (chosen[i]) members.push_back(i);
    out.push_back(members);
    if (out.size() > 5000) throw InputError("aim ceiling: more than 5000 fusion subsets of " + std::to_string(k));
  } while (std::prev_permutation(chosen.begin(), chosen.end()));
  return out;
}

// The subset's fused visibility of `truth`, each member turned to truth + miss, averaged over the misses.
double mean_visibility_of_misses(const SensorCell& cell, const std::vector<size_t>& members,
                                 std::vector<RailState> states, const Vec3& truth, double time,
                                 const std::vector<Vec3>& misses) {
  const Demand at_truth = cell.demand_at(truth, time);
  double total = 0.0;
  for (const Vec3& miss : misses) {
    const Demand aimed_at = cell.demand_at(truth + miss, time);
    for (size_t i : members)
      states[i] = aimed_state(cell.sensors[i], states[i].u, whole_range(cell, i).angles, aimed_at);
    total += subset_visibility(cell, members, states, at_truth);
  }
  return total / static_cast<double>(misses.size());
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
  const auto subsets = subsets_of(cell.size(), scenario.dispatch.k);
  const std::vector<double> times = demand_times(scenario);
  std::vector<AimCeilingRow> rows;
  for (double sigma : options.sigmas) {
    GaussianNoise noise(options.seed);
    AimCeilingRow row{sigma, 0.0};
    int counted = 0;
    for (double t : times) {
      std::vector<Vec3> misses(static_cast<size_t>(options.draws), Vec3::Zero());
      for (Vec3& m : misses)
        for (int a = 0; a < cell.dimension; ++a) m(a) = sigma * noise.next();
      const Vec3 truth = object_position(scenario, t);
      const double best_possible =
          best_possible_visibility(cell, scenario.dispatch.k, cell.demand_at(truth, t), scenario.dispatch.search);
      if (!(best_possible > 0.0)) continue;
      double best = 0.0;
      for (const auto& members : subsets)
        best = std::max(best, mean_visibility_of_misses(cell, members, starts, truth, t, misses));
      row.mean_v_n_true += best / best_possible;
      ++counted;
    }
    if (counted > 0) row.mean_v_n_true /= counted;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace argus
