#include "argus/dispatch/normalized_visibility.hpp"

#include "argus/dispatch/joint_positioning.hpp"
#include "argus/visibility/fusion.hpp"

#include <algorithm>

namespace argus {

double subset_visibility(const SensorCell& cell, const std::vector<size_t>& members,
                         const std::vector<RailState>& states, const Demand& demand) {
  std::vector<std::optional<Covariance>> informations;
  informations.reserve(members.size());
  for (size_t i : members) informations.push_back(sensor_information(cell, i, states[i], demand));
  return fused_visibility_of_information(informations, cell.norm);
}

double best_possible_visibility(const SensorCell& cell, size_t k, const Demand& demand,
                                const PoseSearchOptions& options) {
  const size_t n = cell.size();
  std::vector<RailState> individual(n);
  std::vector<FeasibleRegion> regions(n);
  for (size_t i = 0; i < n; ++i) {
    individual[i] = best_possible_pose(cell, i, demand, options).state;
    regions[i] = whole_range(cell, i);
  }
  // Walk every k-subset as a selection mask (prev_permutation from 1..10..0).
  std::vector<bool> selected(n, false);
  std::fill(selected.begin(), selected.begin() + static_cast<long>(std::min(k, n)), true);
  std::vector<size_t> members;
  std::vector<FeasibleRegion> member_regions;
  std::vector<RailState> member_states;
  double best = 0.0;
  do {
    members.clear();
    member_regions.clear();
    member_states.clear();
    for (size_t i = 0; i < n; ++i) {
      if (!selected[i]) continue;
      members.push_back(i);
      member_regions.push_back(regions[i]);
      member_states.push_back(individual[i]);
    }
    best = std::max(best, position_jointly(cell, members, member_regions, demand, options, member_states));
  } while (std::prev_permutation(selected.begin(), selected.end()));
  return best;
}

double normalized_visibility(double achieved, double best_possible) {
  return best_possible > 0.0 ? achieved / best_possible : 0.0;
}

}  // namespace argus
