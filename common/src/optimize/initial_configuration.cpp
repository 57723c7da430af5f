#include "argus/optimize/initial_configuration.hpp"

#include "argus/core/version.hpp"
#include "argus/core/yaml_field.hpp"
#include "argus/sim/episode.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <optional>

namespace argus {

using Eigen::VectorXd;

std::string InitialConfigurationProblem::violation() const {
  if (!scenario) return "no scenario";
  bool known = false;
  for (const SystemSpec& s : scenario->systems) known = known || s.name == system;
  if (!known) return "no system named '" + system + "' in " + scenario->source;
  if (trajectories.empty()) return "";
  double total = 0.0;
  for (const WeightedTrajectory& t : trajectories) {
    if (!(t.probability >= 0.0 && t.probability <= 1.0)) return t.source + ": probability must be in [0, 1]";
    total += t.probability;
  }
  if (std::abs(total - 1.0) > 1e-9)
    return "trajectory probabilities sum to " + std::to_string(total) + ", not 1 (naish2001b eq 9)";
  return "";
}

VectorXd initial_vector(const Scenario& scenario, const SystemSpec& system) {
  const std::vector<RailState> states = initial_states(scenario, system);
  VectorXd x(2 * static_cast<long>(states.size()));
  for (size_t i = 0; i < states.size(); ++i) {
    x(2 * static_cast<long>(i)) = states[i].u;
    x(2 * static_cast<long>(i) + 1) = states[i].alpha;
  }
  return x;
}

VectorXd lower_bounds(const Scenario& scenario) {
  VectorXd lo(2 * static_cast<long>(scenario.sensors.size()));
  for (size_t i = 0; i < scenario.sensors.size(); ++i) {
    lo(2 * static_cast<long>(i)) = 0.0;
    lo(2 * static_cast<long>(i) + 1) = scenario.sensors[i].sensor.pan.lo;
  }
  return lo;
}

VectorXd upper_bounds(const Scenario& scenario) {
  VectorXd hi(2 * static_cast<long>(scenario.sensors.size()));
  for (size_t i = 0; i < scenario.sensors.size(); ++i) {
    hi(2 * static_cast<long>(i)) = scenario.sensors[i].sensor.rail.length();
    hi(2 * static_cast<long>(i) + 1) = scenario.sensors[i].sensor.pan.hi;
  }
  return hi;
}

namespace {

Scenario configured(const Scenario& base, const std::string& system, const VectorXd& x,
                    const std::set<std::string>& fixed) {
  Scenario s = base;
  const VectorXd lo = lower_bounds(base), hi = upper_bounds(base);
  for (SystemSpec& spec : s.systems) {
    if (spec.name != system) continue;
    spec.fixed_carriages = fixed;
    for (size_t i = 0; i < s.sensors.size(); ++i) {
      const long k = 2 * static_cast<long>(i);
      spec.initial[s.sensors[i].sensor.id] = {std::clamp(x(k), lo(k), hi(k)), 0.0, std::clamp(x(k + 1), lo(k + 1), hi(k + 1))};
    }
  }
  return s;
}

}  // namespace

double configuration_visibility(const InitialConfigurationProblem& problem, const VectorXd& x) {
  return configuration_visibility(problem, x, problem.scenario->system(problem.system).fixed_carriages);
}

double configuration_visibility(const InitialConfigurationProblem& problem, const VectorXd& x,
                                const std::set<std::string>& fixed) {
  const Scenario s = configured(*problem.scenario, problem.system, x, fixed);
  const SystemSpec& system = s.system(problem.system);
  if (problem.trajectories.empty()) return run_episode(s, system, problem.seed).summary.v_c;
  // Each trajectory's simulation on its own thread: the two cores share the work.
  std::vector<std::future<double>> parts;
  for (const WeightedTrajectory& t : problem.trajectories) {
    parts.push_back(std::async(std::launch::async, [&s, &system, &t, seed = problem.seed] {
      Scenario one = s;
      one.trajectory = t.trajectory;
      return t.probability * run_episode(one, one.system(system.name), seed).summary.v_c;
    }));
  }
  double total = 0.0;
  for (auto& p : parts) total += p.get();
  return total;
}

namespace {

// The sensors whose carriage the system can move when none is fixed: the only ones a choice of
// fixed carriages changes.
std::vector<std::string> movable_carriages(const Scenario& s, const std::string& system) {
  SystemSpec all_free = s.system(system);
  all_free.fixed_carriages.clear();
  const SensorCell cell = make_cell(s, all_free);
  std::vector<std::string> ids;
  for (size_t i = 0; i < cell.size(); ++i)
    if (cell.dynamics[i].max_speed > 0.0) ids.push_back(s.sensors[i].sensor.id);
  return ids;
}

// A configuration and its v_c (also in configuration.search.value), with the simulations spent
// to find it.
struct Candidate {
  InitialConfiguration configuration;
  double v_c = 0.0;
  int evaluations = 0;
  bool valued = false;  // v_c is the simulated value of configuration's poses and carriages
};

// Makes `fixed` `c`'s choice when it raises v_c at `c`'s poses; one simulation.
bool try_fixed_carriages(const InitialConfigurationProblem& problem, std::set<std::string> fixed, Candidate& c) {
  const double value = configuration_visibility(problem, c.configuration.search.x, fixed);
  ++c.evaluations;
  if (value <= c.v_c) return false;
  c.configuration.fixed_carriages = std::move(fixed);
  c.configuration.search.value = c.v_c = value;
  return true;
}

// Best-improvement descent over the fixed carriages at `c`'s poses: each pass tries fixing or
// freeing every movable carriage (one simulation each) and keeps the best change that raises
// v_c; at most one pass per carriage. Returns whether the choice changed.
bool improve_fixed_carriages(const InitialConfigurationProblem& problem, const std::vector<std::string>& movable,
                             Candidate& c) {
  bool changed = false;
  for (size_t pass = 0; pass < movable.size(); ++pass) {
    std::optional<std::set<std::string>> best_fixed;
    double best_value = c.v_c;
    for (const std::string& id : movable) {
      std::set<std::string> fixed = c.configuration.fixed_carriages;
      if (fixed.erase(id) == 0) fixed.insert(id);
      const double value = configuration_visibility(problem, c.configuration.search.x, fixed);
      ++c.evaluations;
      if (value > best_value) {
        best_value = value;
        best_fixed = std::move(fixed);
      }
    }
    if (!best_fixed) break;
    c.configuration.fixed_carriages = std::move(*best_fixed);
    c.configuration.search.value = c.v_c = best_value;
    changed = true;
  }
  return changed;
}

// One FTM search of the poses from `c`'s, with `c`'s fixed carriages. `c` keeps the better poses
// of the two and the search's account (status, iterations, message).
void search_poses(const InitialConfigurationProblem& problem, const ConstrainedProblem& bounds,
                  const FtmOptions& options, const FtmProgress& progress, Candidate& c) {
  ConstrainedProblem p = bounds;
  const std::set<std::string> fixed = c.configuration.fixed_carriages;
  p.objective = [&problem, fixed](const VectorXd& x) { return -configuration_visibility(problem, x, fixed); };
  FtmResult r = minimize_flexible_tolerance(p, c.configuration.search.x, options, progress);
  c.evaluations += r.evaluations;
  if (c.valued && -r.value <= c.v_c) {
    r.x = c.configuration.search.x;
  } else {
    c.v_c = -r.value;
  }
  r.value = c.v_c;
  c.configuration.search = std::move(r);
  c.valued = true;
}

// FTM runs again after a descent changed the choice of fixed carriages at most this often.
constexpr int kSearchesAfterAChange = 2;

// The search from one start: FTM over the poses, and, when the problem chooses fixed carriages,
// a descent over them before and after each FTM search, with FTM again from a changed choice.
// The descent starts from the better of the system's own choice and every movable carriage
// fixed, so that a start is never left below the system with rails that do not move.
Candidate search_from(const InitialConfigurationProblem& problem, const ConstrainedProblem& bounds,
                      const FtmOptions& options, const FtmProgress& progress, const VectorXd& start) {
  Candidate c;
  c.configuration.search.x = start;
  c.configuration.fixed_carriages = problem.scenario->system(problem.system).fixed_carriages;
  if (!problem.choose_fixed_carriages) {
    search_poses(problem, bounds, options, progress, c);
    return c;
  }
  const std::vector<std::string> movable = movable_carriages(*problem.scenario, problem.system);
  c.configuration.search.value = c.v_c = configuration_visibility(problem, start, c.configuration.fixed_carriages);
  c.evaluations = 1;
  c.valued = true;
  try_fixed_carriages(problem, {movable.begin(), movable.end()}, c);
  improve_fixed_carriages(problem, movable, c);
  search_poses(problem, bounds, options, progress, c);
  // The descent runs after every FTM search, the last one included.
  for (int again = 0; improve_fixed_carriages(problem, movable, c) && again < kSearchesAfterAChange; ++again)
    search_poses(problem, bounds, options, {}, c);
  return c;
}

}  // namespace

InitialConfiguration optimize_initial_configuration(const InitialConfigurationProblem& problem,
                                                    const FtmOptions& options, const FtmProgress& progress, int starts,
                                                    const std::vector<VectorXd>& extra_starts) {
  if (starts < 1) throw ArgusError("initial configuration: starts must be >= 1");
  if (const std::string why = problem.violation(); !why.empty()) throw ArgusError("initial configuration: " + why);
  const Scenario& s = *problem.scenario;
  ConstrainedProblem bounds;
  bounds.lower = lower_bounds(s);
  bounds.upper = upper_bounds(s);
  const VectorXd x0 = initial_vector(s, s.system(problem.system));
  if (infeasibility(bounds, x0) > 0.0)
    throw ArgusError("initial configuration: the start lies outside the rails' or stages' limits");
  const VectorXd mirror = bounds.lower + bounds.upper - x0;
  std::vector<VectorXd> points;
  for (int k = 0; k < starts; ++k) {
    const double w = starts == 1 ? 0.0 : static_cast<double>(k) / (starts - 1);  // 0: given, 1: mirror
    points.push_back((1.0 - w) * x0 + w * mirror);
  }
  for (size_t e = 0; e < extra_starts.size(); ++e) {
    const VectorXd& x = extra_starts[e];
    if (x.size() != x0.size())
      throw ArgusError("initial configuration: start " + std::to_string(e + 1) + " has " + std::to_string(x.size()) +
                       " parameters, the problem " + std::to_string(x0.size()));
    if (infeasibility(bounds, x) > 0.0)
      throw ArgusError("initial configuration: start " + std::to_string(e + 1) + " lies outside the rails' or stages' limits");
    points.push_back(x);
  }
  std::vector<std::future<Candidate>> searches;
  for (size_t k = 0; k < points.size(); ++k) {
    searches.push_back(
        std::async(std::launch::async, [&, start = points[k], report = k == 0 ? progress : FtmProgress{}] {
          return search_from(problem, bounds, options, report, start);
        }));
  }
  Candidate best;
  int evaluations = 0;
  for (size_t k = 0; k < searches.size(); ++k) {
    Candidate c = searches[k].get();
    evaluations += c.evaluations;
    if (k == 0 || c.v_c > best.v_c) best = std::move(c);
  }
  InitialConfiguration found = std::move(best.configuration);
  found.search.evaluations = evaluations;
  found.search.message += " (best of " + std::to_string(points.size()) + " starts)";
  return found;
}

namespace {

// A scenario's relative path `file` (from its own directory) as seen from `destination`'s.
std::string moved_path(const std::string& file, const Scenario& scenario, const std::filesystem::path& destination) {
  namespace fs = std::filesystem;
  if (fs::path(file).is_absolute()) return file;
  const fs::path target = fs::absolute(fs::path(scenario.source).parent_path() / file).lexically_normal();
  const fs::path from = fs::absolute(destination).parent_path().lexically_normal();
  const fs::path relative = target.lexically_relative(from);
  return relative.empty() ? target.string() : relative.string();
}

}  // namespace

std::string scenario_with_initial(const Scenario& scenario, const std::string& system, const VectorXd& x,
                                  const std::set<std::string>& fixed, const std::filesystem::path& destination) {
  const Scenario s = configured(scenario, system, x, fixed);
  YAML::Node root = YAML::Load(scenario.text);
  for (auto spec : root["systems"])
    if (spec["policy"]) spec["policy"] = moved_path(spec["policy"].as<std::string>(), scenario, destination);
  for (auto spec : root["systems"]) {
    if (spec["name"].as<std::string>() != system) continue;
    YAML::Node initial(YAML::NodeType::Map);
    for (const auto& [id, state] : s.system(system).initial) {
      YAML::Node pose;
      pose["position"] = state.u;
      pose["alpha"] = state.alpha;
      initial[id] = pose;
    }
    spec["initial"] = initial;
    spec.remove("fixed_carriages");
    if (fixed.empty()) continue;
    YAML::Node ids(YAML::NodeType::Sequence);
    ids.SetStyle(YAML::EmitterStyle::Flow);
    for (const SensorSpec& sensor : s.sensors)
      if (fixed.count(sensor.sensor.id) > 0) ids.push_back(sensor.sensor.id);
    spec["fixed_carriages"] = ids;
  }
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::Comment("initial poses of " + system + " optimised by argus-optimize, " + version_line());
  out << YAML::Newline << root;
  return std::string(out.c_str()) + "\n";
}

WeightedTrajectory weighted_trajectory(const std::string& spec) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw ScenarioError("--trajectory " + spec + ": expected FILE:PROBABILITY");
  const std::string file = spec.substr(0, colon);
  double p = 0.0;
  try {
    p = std::stod(spec.substr(colon + 1));
  } catch (const std::exception&) {
    throw ScenarioError("--trajectory " + spec + ": the probability is not a number");
  }
  return {load_scenario(file).trajectory, p, file};
}

Eigen::VectorXd start_from(const std::string& spec, const Scenario& scenario, const std::string& system) {
  std::string file = spec, its_system = system;
  if (const auto colon = spec.rfind(':'); colon != std::string::npos && colon > 0 && colon + 1 < spec.size()) {
    file = spec.substr(0, colon);
    its_system = spec.substr(colon + 1);
  }
  const Scenario other = load_scenario(file);
  if (other.sensors.size() != scenario.sensors.size())
    throw ScenarioError("--start " + file + ": has " + std::to_string(other.sensors.size()) + " sensors, the scenario " +
                        std::to_string(scenario.sensors.size()));
  for (size_t i = 0; i < other.sensors.size(); ++i)
    if (other.sensors[i].sensor.id != scenario.sensors[i].sensor.id)
      throw ScenarioError("--start " + file + ": sensor " + std::to_string(i + 1) + " is " + other.sensors[i].sensor.id +
                          ", the scenario's is " + scenario.sensors[i].sensor.id);
  return initial_vector(other, other.system(its_system));
}

}  // namespace argus
