// The systems to compare: who dispatches, with which dynamics, initial poses, multi-agent options,
// referee rules and positioning.

#include "reading.hpp"

#include "argus/dispatch/dispatcher_registry.hpp"
#include "argus/dispatch/rule_registry.hpp"

#include <filesystem>
#include <set>

namespace argus::reading {

namespace {

// A rule as a scenario writes it: a bare name, or `{name: V}` for a rule that takes a value;
// either must be a registered rule (rule_registry.hpp).
std::string unknown_rule(const std::string& name) {
  return "unknown referee rule '" + name + "' (registered: " + registered_rule_names() + ")";
}

RuleSpec read_rule(const YamlField& r) {
  if (!r.is_map()) {
    const RuleEntry* entry = find_rule(r.text());
    if (!entry) r.fail(unknown_rule(r.text()));
    if (entry->takes_value) r.fail("referee rule '" + r.text() + "' takes a value: {" + r.text() + ": V}");
    return {r.text(), 0.0};
  }
  const auto entries = r.entries();
  if (entries.size() != 1) r.fail("a referee rule with a value is one key, its name: {name: V}");
  const auto& [name, value] = entries.front();
  const RuleEntry* entry = find_rule(name);
  if (!entry) r.fail(unknown_rule(name));
  if (!entry->takes_value) value.fail("referee rule '" + name + "' takes no value: write it as " + name);
  return {name, value.number_in(entry->min_value, entry->max_value)};
}

std::vector<RuleSpec> read_rules(const YamlField& f) {
  std::vector<RuleSpec> rules;
  for (const YamlField& r : f.items()) rules.push_back(read_rule(r));
  return rules;
}

MultiAgentOptions read_agents(const YamlField& field) {
  const Section f(field, "systems[].multi_agent");
  MultiAgentOptions a;
  if (auto judge = f.optional_choice<JudgeKind>(
          "judge", {{"branch-and-bound", JudgeKind::kBranchAndBound}, {"iddfs", JudgeKind::kIddfs}}))
    a.judge.kind = *judge;
  if (auto o = f.optional("objective")) {
    if (a.judge.kind == JudgeKind::kIddfs)
      o->fail("the iddfs judge maximises the sum of the sensors' v_j (bakhtari2008); objective is for judge: "
              "branch-and-bound");
    a.judge.objective = f.choice<JudgeObjective>(
        "objective", {{"fused", JudgeObjective::kFusedVisibility}, {"sum", JudgeObjective::kSumOfVisibilities}});
  }
  if (auto v = f.optional_integer("judge_ranks")) a.judge.ranks = static_cast<size_t>(*v);
  if (auto v = f.optional_boolean("joint_positioning")) a.joint_positioning = *v;
  if (auto r = f.optional("rules")) a.rules = read_rules(*r);
  if (auto v = f.optional_integer("search_budget")) a.search_budget = static_cast<size_t>(*v);
  if (auto v = f.optional_integer("judge_budget")) a.judge_budget = static_cast<size_t>(*v);
  if (auto v = f.optional_integer("unasked_ranks")) a.unasked_ranks = static_cast<size_t>(*v);
  if (auto v = f.optional_integer("max_depth")) a.judge.max_depth = static_cast<size_t>(*v);
  if (auto v = f.optional_boolean("prune")) a.search.prune = *v;
  return a;
}

void read_positioning(const Section& f, const Scenario& s, SystemSpec& system) {
  if (auto kind = f.optional_word("positioning")) {
    if (!find_dispatcher(system.dispatcher_name, *kind))
      f.required("positioning")
          .fail("positioning: " + *kind + " needs dispatcher: " + dispatchers_positioned_by(*kind) + " (got " +
                system.dispatcher_name + ")");
    if (*kind == kLearnedPositioning) system.positioning = Positioning::kLearned;
  }
  const auto policy = f.optional("policy");
  const auto joint = f.optional("joint_positioning");
  if (system.positioning != Positioning::kLearned) {
    if (policy) policy->fail("only a system with positioning: rl takes a policy");
    if (joint)
      joint->fail("only a system with positioning: rl takes joint_positioning (the heuristic always positions its "
                  "fusion subset jointly; multi-agent systems have multi_agent: {joint_positioning})");
    return;
  }
  if (joint) system.learned.joint_positioning = read_boolean(*joint);
  if (!policy) f.required("policy");  // says it is missing
  const std::filesystem::path file = policy->text();
  if (file.empty()) policy->fail("must name a policy file (argus-train writes one)");
  const std::filesystem::path base = std::filesystem::path(s.source).parent_path();
  system.policy = (file.is_relative() && !base.empty() ? base / file : file).string();
}

void read_initial_poses(const Section& f, const Scenario& s, SystemSpec& system) {
  const auto initial = f.optional("initial");
  if (!initial) return;
  for (const auto& [id, pose] : initial->entries()) {
    const auto sensor = sensor_with_id(s, id);
    if (!sensor) pose.fail("unknown sensor id '" + id + "'");
    system.initial[id] = read_initial(pose, s.sensors[*sensor].sensor);
  }
}

void read_fixed_carriages(const Section& f, const Scenario& s, SystemSpec& system) {
  const auto fixed = f.optional("fixed_carriages");
  if (!fixed) return;
  for (const YamlField& item : fixed->items()) {
    const std::string id = item.text();
    if (!sensor_with_id(s, id)) item.fail("unknown sensor id '" + id + "'");
    if (!system.fixed_carriages.insert(id).second) item.fail("duplicate sensor id '" + id + "'");
  }
}

SystemSpec read_system(const YamlField& field, const Scenario& s) {
  const Section f(field, "systems[]");
  SystemSpec system;
  system.name = checked_name(f.required("name"), "system name", false);
  system.dispatcher_name = f.word("dispatcher");
  system.dispatcher = dispatcher_entry(system.dispatcher_name).cluster;
  if (auto a = f.optional("multi_agent")) {
    if (system.dispatcher != DispatcherKind::kMultiAgent)
      a->fail("only a system with dispatcher: multi-agent takes multi_agent options");
    system.multi_agent = read_agents(*a);
  }
  read_positioning(f, s, system);
  system.multi_agent.search.positioning = s.dispatch.search;
  system.multi_agent.horizon_weights = s.horizon_weights;
  if (auto d = f.optional("dynamics")) system.dynamics = read_dynamics(*d, "systems[].dynamics");
  read_initial_poses(f, s, system);
  read_fixed_carriages(f, s, system);
  return system;
}

}  // namespace

void read_systems(const Section& root, Scenario& s) {
  const YamlField systems = root.required("systems");
  std::set<std::string> names;
  for (const YamlField& f : systems.items()) {
    SystemSpec system = read_system(f, s);
    if (!names.insert(system.name).second) f.required("name").fail("duplicate system name '" + system.name + "'");
    s.systems.push_back(std::move(system));
  }
  if (s.systems.empty()) systems.fail("must list at least one system");
}

}  // namespace argus::reading
