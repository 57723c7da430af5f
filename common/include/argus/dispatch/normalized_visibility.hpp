#pragma once
// Best-possible combined visibility v_p and normalized visibility v_n = v_b / v_p
// (seed 001 eq 8).

#include "argus/dispatch/pose_search.hpp"

#include <vector>

namespace argus {

// Fused visibility of the subset `members` (indices into the cell) at `states` (one per
// sensor of the cell).
double subset_visibility(const SensorCell& cell, const std::vector<size_t>& members,
                         const std::vector<RailState>& states, const Demand& demand);

// v_p: for every fusion subset of size k (k <= n; all C(n, k) are enumerated), its members
// start in their best-possible poses and are positioned jointly over the whole rail and
// stage (workspace limits only); the best subset's fused visibility. Seed 001 stops at the
// individually best poses; the joint step makes v_p a bound that dispatching does not beat
// by luck of geometry (docs/models.md).
double best_possible_visibility(const SensorCell& cell, size_t k, const Demand& demand,
                                const PoseSearchOptions& options);

// v_b / v_p, 0 when nothing can see the point at all.
double normalized_visibility(double achieved, double best_possible);

}  // namespace argus
