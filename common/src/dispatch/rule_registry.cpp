#include "argus/dispatch/rule_registry.hpp"

#include "argus/core/types.hpp"

#include <algorithm>
#include <sstream>

namespace argus {

namespace {

// How a scenario writes the rule: its bare name, or a map from its name to its value.
std::string as_written(const RuleEntry& entry) {
  return entry.takes_value ? "{" + std::string(entry.name) + ": V}" : std::string(entry.name);
}

// A value as the message that refuses it shows it.
std::string value_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

const std::vector<RuleEntry>& registered_rules() {
  // The one list: a new rule is one entry here (docs/extending.md). A local static, so
  // that a test's parameter list may read it before main().
  static const std::vector<RuleEntry> entries = {
      {"at-least-one-per-instant", false, 0.0, 0.0,
       [](const RuleParameters&) -> std::unique_ptr<RefereeRule> { return std::make_unique<AtLeastOnePerInstant>(); }},
      {"at-most-k-per-instant", false, 0.0, 0.0,
       [](const RuleParameters& p) -> std::unique_ptr<RefereeRule> {
         return std::make_unique<AtMostKPerInstant>(p.k);
       }},
      // v_min of §2.1 in the units of the fused visibility (eq 6): from 1e-12 (any reading) to
      // 1e12, beyond which no cell's information reaches.
      {"min-fused-visibility", true, 1e-12, 1e12,
       [](const RuleParameters& p) -> std::unique_ptr<RefereeRule> {
         return std::make_unique<MinFusedVisibility>(p.value);
       }},
  };
  return entries;
}

std::string registered_rule_names() {
  std::string out;
  for (const RuleEntry& entry : registered_rules()) out += (out.empty() ? "" : ", ") + as_written(entry);
  return out;
}

const RuleEntry* find_rule(std::string_view name) {
  const std::vector<RuleEntry>& entries = registered_rules();
  const auto it = std::find_if(entries.begin(), entries.end(), [&](const RuleEntry& e) { return e.name == name; });
  return it == entries.end() ? nullptr : &*it;
}

const RuleEntry& rule_entry(std::string_view name) {
  if (const RuleEntry* entry = find_rule(name)) return *entry;
  throw ArgusError("unknown referee rule '" + std::string(name) + "' (registered: " + registered_rule_names() + ")");
}

std::unique_ptr<RefereeRule> make_rule(const RuleSpec& spec, size_t k) {
  const RuleEntry& entry = rule_entry(spec.name);
  const bool in_range = spec.value >= entry.min_value && spec.value <= entry.max_value;
  if (entry.takes_value && !in_range)
    throw ArgusError("referee rule " + spec.name + ": value " + value_text(spec.value) + " outside [" +
                     value_text(entry.min_value) + ", " + value_text(entry.max_value) + "]");
  return entry.make({entry.takes_value ? spec.value : 0.0, k});
}

Referee make_referee(const std::vector<RuleSpec>& specs, size_t k) {
  Referee referee;
  for (const RuleSpec& spec : specs) referee.add(make_rule(spec, k));
  return referee;
}

}  // namespace argus
