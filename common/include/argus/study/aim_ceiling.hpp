#pragma once
// What aiming at a prediction can give at best, for a system whose carriages stay where they
// start (rotate-only, or every carriage in fixed_carriages): at every demand instant of the
// scenario's path, the sensors are turned to a point that misses the object by N(0, sigma^2 I),
// and the fused visibility of the object's true position is averaged over many such misses.
// For each miss the best fusion subset the system may fuse is taken, as if chosen knowing the
// miss, and the stages turn without limit, so no dispatcher that aims every sensor at one
// prediction missing so does better on average (docs/models.md, "Aiming at the object"). It
// says how sharp a prediction must be for v_n(true) to reach a target.

#include "argus/scenario/scenario.hpp"

#include <cstdint>
#include <vector>

namespace argus {

struct AimCeilingOptions {
  std::vector<double> sigmas{0.0, 0.002, 0.005, 0.0075, 0.01, 0.015};  // m per axis of the aim's miss
  int draws = 400;  // misses per instant and sigma (the same for every subset)
  std::uint64_t seed = 1;
};

struct AimCeilingRow {
  double sigma = 0.0;
  double mean_v_n_true = 0.0;  // over the path's demand instants: E[best subset's v_f(truth)] / v_p(truth)
};

// Throws InputError when a sensor of `system` can move its carriage, when the cell has more
// than 5000 fusion subsets, or for a sigma that is negative or not finite, or draws < 1.
std::vector<AimCeilingRow> aim_ceiling(const Scenario& scenario, const SystemSpec& system,
                                       const AimCeilingOptions& options);

}  // namespace argus
