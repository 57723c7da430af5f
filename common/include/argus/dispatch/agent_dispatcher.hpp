#pragma once
// Seed 002's multi-agent dispatcher as one Dispatcher: every sensor agent searches its 2^m
// service combinations, the referee checks the first-ranked proposals against the external
// rules, and the judge resolves conflicts over deeper ranks. The same three pieces run as
// separate agents over DDS (issue 4); here they are wired directly, in order.

#include "argus/dispatch/dispatcher.hpp"
#include "argus/dispatch/judge.hpp"

#include <string>
#include <vector>

namespace argus {

enum class RuleKind { kAtLeastOnePerInstant, kAtMostKPerInstant, kMinFusedVisibility };

struct RuleSpec {
  RuleKind kind = RuleKind::kAtLeastOnePerInstant;
  double value = 0.0;  // v_min for kMinFusedVisibility
};

// A referee holding the rules of `specs`; k is the fusion-subset size for kAtMostKPerInstant.
Referee make_referee(const std::vector<RuleSpec>& specs, size_t k);

struct AgentOptions {
  SensorSearchOptions search;
  std::vector<double> horizon_weights;  // a_i; empty: linearly decreasing (horizon_weights())
  std::vector<RuleSpec> rules{{RuleKind::kAtLeastOnePerInstant, 0.0}};
  JudgeOptions judge;
  // Processing budgets in steps (search nodes, judge rank combinations): deterministic
  // stand-ins for the strict time limits a real-time agent uses.
  size_t search_budget = 1u << 20;
  size_t judge_budget = 1u << 20;
};

class AgentDispatcher final : public Dispatcher {
 public:
  AgentDispatcher(const SensorCell& cell, const DispatchOptions& dispatch, const AgentOptions& agents);
  std::string name() const override { return "agents"; }
  DispatchPlan plan(const DispatchRequest& request) const override;
  int replan(DispatchPlan& plan, const DispatchRequest& request) const override;

 private:
  const SensorCell& cell_;
  DispatchOptions dispatch_;
  AgentOptions agents_;
  Referee referee_;
  double threshold_;
};

// The horizon as a sensor agent sees it: the slots' planned demands, instants and weights.
HorizonInput horizon_of(const SensorCell& cell, const DispatchPlan& plan, double now,
                        const std::vector<double>& weights);

}  // namespace argus
