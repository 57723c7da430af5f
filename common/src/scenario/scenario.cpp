#include "argus/scenario/scenario.hpp"

#include "argus/dispatch/normalized_visibility.hpp"
#include "argus/core/yaml_field.hpp"

#include "reading.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace argus {

const SystemSpec& Scenario::system(const std::string& wanted) const {
  std::string known;
  for (const SystemSpec& s : systems) {
    if (s.name == wanted) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw ScenarioError(source + ": systems: no system named '" + wanted + "' (known: " + known + ")");
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Counts and limits in full ("4194304", "2000000000"), not as 4.1943e+06.
constexpr int kCountDigits = 12;

std::string limit_text(double limit, const ScenarioLimits& limits) {
  std::ostringstream out;
  out << std::setprecision(kCountDigits) << limit * limits.scale;
  if (limits.scale == 1.0) out << "; --limits-scale raises it";
  return out.str();
}

// yaml-cpp keeps the first of two equal keys and drops the second without a word: a scenario
// edited by hand would silently run with the value the editor did not mean.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) refuse_duplicate_keys(node[i], path + "[" + std::to_string(i) + "]", file);
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const std::string child = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second)
      throw ScenarioError(file + ":" + std::to_string(kv.first.Mark().line + 1) + ": " + child +
                          ": duplicate key (YAML would keep only the first)");
    refuse_duplicate_keys(kv.second, child, file);
  }
}

// The sections in the order their checks need: the workspace before anything placed in it,
// the overhead camera before the tracker it feeds, the sensors before k, the faults and the
// systems that name them, the cameras before the measurement that needs one.
Scenario read_scenario(const YAML::Node& document, const std::string& source) {
  using namespace reading;
  const Section root(YamlField(document, "", source), "");
  Scenario s;
  s.source = source;
  s.name = checked_name(root.required("name"), "scenario name");
  if (auto d = root.optional("description")) s.description = d->text();
  if (auto seed = root.optional_integer("seed")) s.seed = static_cast<std::uint64_t>(*seed);
  read_workspace(root, s);
  s.trajectory = read_trajectory(root, s);
  read_overhead(root, s);
  read_tracker(root, s);
  read_sensors(root, s);
  read_dispatch(root, s);
  read_obstacles(root, s);
  read_fusion(root, s);
  read_measurement(root, s);
  read_faults(root, s);
  read_realtime(root, s);
  read_systems(root, s);
  return s;
}

std::string count_text(double value) {
  std::ostringstream out;
  out << std::setprecision(kCountDigits) << value;
  return out.str();
}

// How many demand instants the schedule has (a double: it is checked against the limits
// before any list of that length is made).
double demand_count(const Scenario& scenario) {
  const DemandSchedule& s = scenario.schedule;
  if (s.count > 0) return s.count;
  const double span = scenario.trajectory.duration() - s.first_demand;
  // The 1e-9 s tolerance keeps an instant that lands on the path's end by rounding.
  const double count = span < 0.0 ? 0.0 : std::floor(span / s.delta + 1e-9) + 1.0;
  if (count <= 0.0)
    throw ScenarioError(scenario.source + ": dispatch.first_demand: comes after the object has left its path (at " +
                        count_text(scenario.trajectory.duration()) + " s)");
  return count;
}

// The work the scenario asks for, against ScenarioLimits, before anything runs.
void check_work(const Scenario& s, const ScenarioLimits& limits) {
  auto refuse_above = [&](double value, double limit, const std::string& keys, const std::string& what) {
    if (value > limit * limits.scale)
      throw ScenarioError(s.source + ": " + keys + ": " + what + " " + count_text(value) + ", more than a run may (" +
                          limit_text(limit, limits) + ")");
  };
  const double sensors = static_cast<double>(s.sensors.size());
  refuse_above(sensors, ScenarioLimits::kSensors, "sensors", "lists sensors:");
  const double instants = demand_count(s);
  refuse_above(instants, ScenarioLimits::kDemandInstants, "dispatch.demands, dispatch.delta",
               "asks for demand instants:");
  const double last_instant = s.schedule.first_demand + (instants - 1.0) * s.schedule.delta;
  const double frames = std::floor((last_instant + s.overhead.lead_time) * s.overhead.rate) + 1.0;
  refuse_above(frames, ScenarioLimits::kFrames, "overhead.rate, overhead.lead_time",
               "asks for overhead frames (rate x (lead_time + the last demand instant)):");
  // Every system's cell has the same rails, pan limits and models: v_p's subsets are the same.
  const double subsets = best_possible_search_size(make_cell(s, s.systems.front()), s.dispatch.k);
  refuse_above(subsets, ScenarioLimits::kSubsetsPerInstant, "dispatch.k, sensors",
               "v_p positions distinct fusion subsets of k sensors per demand instant, up to");
  const double poses = instants * static_cast<double>(s.schedule.m) * sensors *
                       static_cast<double>(s.dispatch.search.positions) * (1.0 + s.dispatch.search.refinements);
  refuse_above(poses, ScenarioLimits::kPoseEvaluations, "dispatch.positions, dispatch.refinements, dispatch.m",
               "the positioning searches evaluate poses (instants x m x sensors x positions x (1 + refinements)):");
}

}  // namespace

std::vector<double> demand_times(const Scenario& scenario) {
  // load_scenario has checked the count against the limits.
  std::vector<double> times(static_cast<size_t>(demand_count(scenario)));
  for (size_t j = 0; j < times.size(); ++j)
    times[j] = scenario.schedule.first_demand + static_cast<double>(j) * scenario.schedule.delta;
  return times;
}

Vec3 object_position(const Scenario& scenario, double t) {
  return scenario.trajectory.position(std::min(t, scenario.trajectory.duration()));
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name, const ScenarioLimits& limits) {
  if (static_cast<double>(yaml_text.size()) > ScenarioLimits::kFileBytes * limits.scale)
    throw ScenarioError(source_name + ": holds " + std::to_string(yaml_text.size()) +
                        " bytes, more than a scenario may (" + limit_text(ScenarioLimits::kFileBytes, limits) + ")");
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (documents.size() > 1)
    throw ScenarioError(source_name + ":" + std::to_string(documents[1].Mark().line + 1) +
                        ": a second YAML document ('---'); "
                        "a scenario is one document");
  if (documents.empty() || !documents.front().IsMap())
    throw ScenarioError(source_name + ": (top level): must be a mapping of keys to values");
  const YAML::Node& document = documents.front();
  refuse_duplicate_keys(document, "", source_name);
  try {
    Scenario s = read_scenario(document, source_name);
    check_work(s, limits);
    s.text = yaml_text;
    return s;
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Scenario load_scenario(const std::string& path, const ScenarioLimits& limits) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) throw ScenarioError(path + ": cannot open scenario file (no such file)");
  if (!std::filesystem::is_regular_file(status))
    throw ScenarioError(path + ": cannot read a scenario from it (not a regular file)");
  if (static_cast<double>(std::filesystem::file_size(path, error)) > ScenarioLimits::kFileBytes * limits.scale)
    throw ScenarioError(path + ": larger than a scenario may be (" + limit_text(ScenarioLimits::kFileBytes, limits) +
                        ")");
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, limits);
}

void override_policy(Scenario& scenario, const std::string& policy) {
  for (SystemSpec& system : scenario.systems)
    if (system.positioning == Positioning::kLearned) system.policy = policy;
}

SensorCell make_cell(const Scenario& scenario, const SystemSpec& system) {
  SensorCell cell;
  cell.dimension = scenario.dimension;
  cell.norm = scenario.norm;
  cell.objective = scenario.objective;
  cell.obstacles = scenario.obstacles;
  cell.target_normal = scenario.target_normal;
  cell.workspace_diagonal = (scenario.workspace_max - scenario.workspace_min).head(scenario.dimension).norm();
  for (const SensorSpec& spec : scenario.sensors) {
    cell.sensors.push_back(spec.sensor);
    Dynamics d = system.dynamics.value_or(spec.dynamics);
    if (system.dispatcher == DispatcherKind::kNonDispatching) d = {0.0, kInf, 0.0};  // static by definition
    if (system.fixed_carriages.count(spec.sensor.id) > 0) d.max_speed = 0.0;
    cell.dynamics.push_back(d);
  }
  return cell;
}

std::vector<RailState> initial_states(const Scenario& scenario, const SystemSpec& system) {
  std::vector<RailState> states;
  for (const SensorSpec& spec : scenario.sensors) {
    const auto it = system.initial.find(spec.sensor.id);
    states.push_back(it != system.initial.end() ? it->second : spec.initial);
  }
  return states;
}

}  // namespace argus
