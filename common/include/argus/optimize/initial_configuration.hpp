#pragma once
// naish2001b's off-line initial configuration: choose every sensor's initial rail position and
// pan angle to maximise the configuration visibility over one expected trajectory,
//   v_c = w1 min_i (v_n)_i + w2 (v_n)_1            (eqs 7/10, normalized),
// or over several weighted by their probabilities, sum_j P_j (v_c)_j (eq 9), with a full
// dispatching simulation (run_episode) in the loop, searched by the Flexible Tolerance Method.

#include "argus/optimize/flexible_tolerance.hpp"
#include "argus/scenario/scenario.hpp"

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace argus {

struct WeightedTrajectory {
  Trajectory trajectory;
  double probability = 1.0;
  std::string source;  // where it came from, for messages
};

struct InitialConfigurationProblem {
  const Scenario* scenario = nullptr;
  std::string system;
  std::vector<WeightedTrajectory> trajectories;  // empty: the scenario's own, probability 1
  std::uint64_t seed = 1;
  // Also choose which carriages stay where they start (SystemSpec::fixed_carriages): from the
  // better of the system's own choice and every movable carriage fixed, one carriage at a time
  // is fixed or freed while v_c improves, before and after each FTM search, and FTM runs again
  // from a changed choice (docs/models.md, "Fixed carriages"). false: the system's own choice
  // is kept, as naish2001b searched.
  bool choose_fixed_carriages = false;

  // Empty when valid; otherwise what is wrong (unknown system, probabilities not summing to 1).
  std::string violation() const;
};

// x = [u_1, alpha_1, ..., u_n, alpha_n] for the scenario's sensors, in order.
Eigen::VectorXd initial_vector(const Scenario& scenario, const SystemSpec& system);
Eigen::VectorXd lower_bounds(const Scenario& scenario);
Eigen::VectorXd upper_bounds(const Scenario& scenario);

// sum_j P_j (v_c)_j of the system started from `x` (positions and angles clamped to their
// limits: the search may step a tolerance outside them), with the system's own fixed carriages
// or with `fixed`.
double configuration_visibility(const InitialConfigurationProblem& problem, const Eigen::VectorXd& x);
double configuration_visibility(const InitialConfigurationProblem& problem, const Eigen::VectorXd& x,
                                const std::set<std::string>& fixed);

// What a search found: the poses (search.x, v_c in search.value) and the carriages fixed.
struct InitialConfiguration {
  FtmResult search;
  std::set<std::string> fixed_carriages;
};

// Runs `starts` FTM searches side by side, one per thread (so both cores evaluate
// simulations), and keeps the best: from the system's given configuration, from its mirror
// image (u -> L - u, alpha -> lo + hi - alpha), and from points between them, and one more from
// each of `extra_starts` (configurations found before, say for another trajectory). FTM finds
// a local optimum; several starts find better ones. Deterministic: the winner is the best
// value, ties to the earlier start. Throws ArgusError for a start outside the limits or of
// the wrong size. `options.max_evaluations` bounds each FTM search; choosing fixed carriages adds up to two more FTM
// searches per start and one simulation per carriage tried (n per pass of the descent, at most n passes per descent).
// `progress` sees the first FTM search of the first start only.
InitialConfiguration optimize_initial_configuration(const InitialConfigurationProblem& problem,
                                                    const FtmOptions& options, const FtmProgress& progress = {},
                                                    int starts = 2,
                                                    const std::vector<Eigen::VectorXd>& extra_starts = {});

// "FILE:PROBABILITY" (argus-optimize --trajectory): the trajectory of scenario FILE, observed
// with that probability. Throws ScenarioError naming the flag and what is wrong.
WeightedTrajectory weighted_trajectory(const std::string& spec);

// "FILE[:SYSTEM]" (argus-optimize --start): the initial poses of SYSTEM (default `system`) in
// scenario FILE as a start for `scenario`'s search; FILE must have the same sensors, in order.
Eigen::VectorXd start_from(const std::string& spec, const Scenario& scenario, const std::string& system);

// The scenario's YAML with `system`'s initial poses set to `x` and its fixed carriages to
// `fixed` (the key left out when none), ready for argus-sim and argus-launch (comments are not
// kept).
// `destination` is where the text will be written: relative policy paths (systems[].policy,
// relative to the scenario's own directory) are rewritten relative to it, so that the written
// scenario finds its policies wherever it is written.
std::string scenario_with_initial(const Scenario& scenario, const std::string& system, const Eigen::VectorXd& x,
                                  const std::set<std::string>& fixed, const std::filesystem::path& destination);

}  // namespace argus
