#include "argus/dispatch/agent_dispatcher.hpp"

#include "argus/tracker/chi_square.hpp"

#include <algorithm>

namespace argus {

Referee make_referee(const std::vector<RuleSpec>& specs, size_t k) {
  Referee referee;
  for (const RuleSpec& spec : specs) {
    switch (spec.kind) {
      case RuleKind::kAtLeastOnePerInstant: referee.add(std::make_unique<AtLeastOnePerInstant>()); break;
      case RuleKind::kAtMostKPerInstant: referee.add(std::make_unique<AtMostKPerInstant>(k)); break;
      case RuleKind::kMinFusedVisibility: referee.add(std::make_unique<MinFusedVisibility>(spec.value)); break;
    }
  }
  return referee;
}

HorizonInput horizon_of(const SensorCell& cell, const DispatchPlan& plan, double now,
                        const std::vector<double>& weights) {
  HorizonInput h;
  h.now = now;
  for (const HorizonSlot& slot : plan.slots) {
    h.times.push_back(slot.planned.time);
    h.demands.push_back(planned_demand(cell, slot));
  }
  h.weights = horizon_weights(plan.slots.size(), weights);
  return h;
}

AgentDispatcher::AgentDispatcher(const SensorCell& cell, const DispatchOptions& dispatch, const AgentOptions& agents)
    : cell_(cell), dispatch_(dispatch), agents_(agents), referee_(make_referee(agents.rules, dispatch.k)),
      threshold_(chi_square_quantile(dispatch.replan_confidence, cell.dimension)) {
  // Pruning drops combinations that service fewer instants: a rule such as "at most k" may
  // need exactly those, so the agents search everything then.
  agents_.search.prune = agents_.search.prune && referee_.monotone_in_service();
}

DispatchPlan AgentDispatcher::plan(const DispatchRequest& request) const {
  DispatchPlan plan = start_plan(cell_, request);
  const HorizonInput horizon = horizon_of(cell_, plan, request.now, agents_.horizon_weights);

  // Each sensor agent deliberates on its own, within its budget.
  std::vector<SearchOutcome> outcomes;
  for (size_t j = 0; j < cell_.size(); ++j)
    outcomes.push_back(search_service_combinations(cell_, j, (*request.states)[j], horizon, agents_.search,
                                                   step_budget(agents_.search_budget)));
  const RankProvider ranks = [&](size_t j, size_t r) -> const ServicePlan* {
    return r <= outcomes[j].ranked.size() ? &outcomes[j].ranked[r - 1] : nullptr;
  };
  const RuleContext context{&cell_, &horizon.demands};
  const JudgeDecision decision =
      judge(cell_.size(), ranks, referee_, context, agents_.judge, step_budget(agents_.judge_budget));
  plan.coordination = to_string(decision.status);

  for (size_t j = 0; j < cell_.size(); ++j) {
    const ServicePlan* chosen = ranks(j, decision.ranks[j]);
    if (!chosen) continue;
    const int first = chosen->first_serviced();
    SensorTask& task = plan.tasks[j];
    task.goal = chosen->poses[first < 0 ? 0 : first];
    if (first < 0) continue;  // [0, ..., 0]: idle, following
    task.role = first == 0 ? Role::kAssigned : Role::kPreassigned;
    task.slot = first;
    if (first == 0) plan.fusion_subset.push_back(j);
  }
  std::stable_sort(plan.fusion_subset.begin(), plan.fusion_subset.end(), [&](size_t a, size_t b) {
    return ranks(a, decision.ranks[a])->visibilities[0] > ranks(b, decision.ranks[b])->visibilities[0];
  });
  return plan;
}

int AgentDispatcher::replan(DispatchPlan& plan, const DispatchRequest& request) const {
  const std::vector<size_t> changed = refresh_planned_points(plan, request, threshold_);
  for (size_t s : changed) reposition_slot(cell_, dispatch_.search, plan, s, *request.states, request.now);
  return static_cast<int>(changed.size());
}

}  // namespace argus
