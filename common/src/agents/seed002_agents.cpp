#include "argus/agents/seed002_agents.hpp"

#include "argus/tracker/chi_square.hpp"

namespace argus {

namespace {

DispatchRequest request_of(const TickMessage& tick, const ForecastMessage& forecast) {
  DispatchRequest r;
  r.now = tick.time;
  r.states = &tick.states;
  r.horizon = &forecast.horizon;
  r.demands = forecast.demands;
  return r;
}

AgentOptions options_of(const SystemSpec& system) {
  if (system.dispatcher != DispatcherKind::kAgents)
    throw ArgusError("system '" + system.name + "' is not dispatched by agents (dispatcher: " + to_string(system.dispatcher) + ")");
  return system.agents;
}

}  // namespace

HorizonInput round_horizon(const SensorCell& cell, const TickMessage& tick, const ForecastMessage& forecast,
                           const std::vector<double>& weights) {
  return horizon_of(cell, start_plan(cell, request_of(tick, forecast)), tick.time, weights);
}

SensorAgent::SensorAgent(const Scenario& scenario, const SystemSpec& system, size_t sensor)
    : cell_(make_cell(scenario, system)), sensor_(sensor), agents_(options_of(system)) {
  if (sensor >= cell_.size()) throw ArgusError("sensor agent: no sensor number " + std::to_string(sensor));
  agents_.search.prune = effective_prune(agents_, make_referee(agents_.rules, scenario.dispatch.k));
}

void SensorAgent::deliberate(const TickMessage& tick, const ForecastMessage& forecast) {
  deliberate(tick, forecast, step_budget(agents_.search_budget));
}

void SensorAgent::deliberate(const TickMessage& tick, const ForecastMessage& forecast, const StopPredicate& deadline) {
  const HorizonInput horizon = round_horizon(cell_, tick, forecast, agents_.horizon_weights);
  outcome_ = argus::deliberate(cell_, sensor_, tick.states.at(sensor_), horizon, agents_, deadline);
  round_ = tick.round;
}

const ServicePlan* SensorAgent::ranked(size_t rank) const {
  return rank >= 1 && rank <= outcome_.ranked.size() ? &outcome_.ranked[rank - 1] : nullptr;
}

RefereeAgent::RefereeAgent(const Scenario& scenario, const SystemSpec& system)
    : cell_(make_cell(scenario, system)), agents_(options_of(system)),
      referee_(make_referee(agents_.rules, scenario.dispatch.k)) {}

std::vector<Violation> RefereeAgent::check(const TickMessage& tick, const ForecastMessage& forecast,
                                           const ProposalSet& first) const {
  const HorizonInput horizon = round_horizon(cell_, tick, forecast, agents_.horizon_weights);
  return referee_.violations(first, {&cell_, &horizon.demands});
}

JudgeAgent::JudgeAgent(const Scenario& scenario, const SystemSpec& system)
    : cell_(make_cell(scenario, system)), agents_(options_of(system)),
      referee_(make_referee(agents_.rules, scenario.dispatch.k)), search_(scenario.dispatch.search),
      threshold_(chi_square_quantile(scenario.dispatch.replan_confidence, cell_.dimension)) {}

DecisionMessage JudgeAgent::decide(const TickMessage& tick, const ForecastMessage& forecast, const RankProvider& ranks,
                                   bool conflict) {
  return decide(tick, forecast, ranks, conflict, step_budget(agents_.judge_budget), {});
}

DecisionMessage JudgeAgent::decide(const TickMessage& tick, const ForecastMessage& forecast, const RankProvider& ranks,
                                   bool conflict, const StopPredicate& deadline,
                                   const std::vector<std::pair<size_t, std::string>>& left_out) {
  DispatchPlan plan = start_plan(cell_, request_of(tick, forecast));
  const HorizonInput horizon = horizon_of(cell_, plan, tick.time, agents_.horizon_weights);
  JudgeDecision decision;
  if (conflict) {
    decision = arbitrate(cell_, horizon, ranks, referee_, agents_, deadline);
  } else {
    decision.ranks.assign(cell_.size(), 1);  // the referee found the first choices lawful
  }
  apply_decision(cell_, ranks, decision, plan);
  plan_ = plan;
  return {tick.round, plan, 0, left_out};
}

DecisionMessage JudgeAgent::replan(const TickMessage& tick, const ForecastMessage& forecast) {
  if (!plan_) throw ArgusError("judge: round " + std::to_string(tick.round) + " asks to replan before any plan");
  const int replanned = replan_individually(cell_, search_, threshold_, *plan_, request_of(tick, forecast));
  return {tick.round, *plan_, replanned};
}

}  // namespace argus
