#include "argus/dispatch/dispatcher.hpp"

#include "argus/dispatch/joint_positioning.hpp"
#include "argus/tracker/chi_square.hpp"

#include <algorithm>
#include <numeric>

namespace argus {

std::string to_string(Role role) {
  switch (role) {
    case Role::kAssigned: return "assigned";
    case Role::kPreassigned: return "preassigned";
    case Role::kIdle: break;
  }
  return "idle";
}

Vec3 to_point(const VecN& mean) {
  Vec3 p = Vec3::Zero();
  p.head(mean.size()) = mean;
  return p;
}

Demand planned_demand(const SensorCell& cell, const HorizonSlot& slot) {
  return cell.demand_for(to_point(slot.planned.mean), slot.planned.covariance, slot.planned.time);
}

ReplanTest replan_test_for(const SensorCell& cell, const DispatchOptions& options) {
  return {chi_square_quantile(options.replan_confidence, cell.dimension), options.replan_rule};
}

namespace {

bool rules_out(const PointPrediction& latest, const PointPrediction& planned, const ReplanTest& test) {
  if (test.rule == ReplanRule::kEveryPrediction) return latest.time != planned.time || latest.mean != planned.mean;
  if (nees(latest.mean, planned.mean, planned.covariance) > test.threshold) return true;
  return test.rule == ReplanRule::kEitherOutside && nees(planned.mean, latest.mean, latest.covariance) > test.threshold;
}

}  // namespace

std::vector<size_t> refresh_planned_points(DispatchPlan& plan, const DispatchRequest& request, const ReplanTest& test) {
  std::vector<size_t> changed;
  const auto& horizon = *request.horizon;
  for (size_t s = 0; s < plan.slots.size() && s < horizon.size(); ++s) {
    HorizonSlot& slot = plan.slots[s];
    if (rules_out(horizon[s], slot.planned, test)) {
      slot.planned = horizon[s];
      changed.push_back(s);
    }
  }
  return changed;
}

namespace {

// Sensor indices ordered by the visibility of their answers for `demand`, highest first; of
// equal visibilities the more informative pose first (information_tie_break), then the lower
// index, so that runs are reproducible.
std::vector<size_t> rank_by_visibility(const SensorCell& cell, const std::vector<PoseChoice>& choices,
                                       const Demand& demand) {
  std::vector<size_t> order(choices.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (choices[a].visibility != choices[b].visibility) return choices[a].visibility > choices[b].visibility;
    return choices[a].visibility > 0.0 && information_tie_break(cell, a, choices[a].state, demand) >
                                              information_tie_break(cell, b, choices[b].state, demand);
  });
  return order;
}

PoseQuery query_for(const SensorCell& cell, size_t sensor, const RailState& from, double since, const HorizonSlot& slot) {
  PoseQuery q;
  q.sensor = sensor;
  q.from = from;
  q.dt = slot.planned.time - since;
  q.point = to_point(slot.planned.mean);
  q.time = slot.planned.time;
  if (cell.objective == DemandObjective::kExpected) q.spread = slot.planned.covariance;
  return q;
}

}  // namespace

DispatchPlan start_plan(const SensorCell& cell, const DispatchRequest& request) {
  DispatchPlan plan;
  for (size_t s = 0; s < request.horizon->size(); ++s)
    plan.slots.push_back({request.demands[s], (*request.horizon)[s]});
  plan.tasks.resize(cell.size());
  for (size_t i = 0; i < cell.size(); ++i) plan.tasks[i].goal = (*request.states)[i];
  return plan;
}

void reposition_slot(const SensorCell& cell, const PoseSearchOptions& search, DispatchPlan& plan, size_t s,
                     const std::vector<RailState>& states, double now) {
  const HorizonSlot& slot = plan.slots[s];
  const Demand demand = planned_demand(cell, slot);
  for (size_t i = 0; i < cell.size(); ++i) {
    SensorTask& task = plan.tasks[i];
    if (task.slot != static_cast<int>(s)) continue;
    task.goal = best_achievable_pose(cell, i, states[i], slot.planned.time - now, demand, search).state;
  }
}

void position_fusion_subset(const SensorCell& cell, const PoseSearchOptions& search, DispatchPlan& plan,
                            const std::vector<RailState>& states, double now) {
  if (plan.fusion_subset.size() < 2) return;
  const HorizonSlot& slot = plan.slots.front();
  const Demand demand = planned_demand(cell, slot);
  const double dt = slot.planned.time - now;
  std::vector<FeasibleRegion> regions;
  std::vector<RailState> poses;
  for (size_t i : plan.fusion_subset) {
    regions.push_back(feasible_region(cell, i, states[i], dt));
    poses.push_back(plan.tasks[i].goal);
  }
  position_jointly(cell, plan.fusion_subset, regions, demand, search, poses);
  for (size_t m = 0; m < plan.fusion_subset.size(); ++m) plan.tasks[plan.fusion_subset[m]].goal = poses[m];
}

PoseChoice answer_pose_query(const SensorCell& cell, const PoseSearchOptions& search, const PoseQuery& query) {
  if (query.sensor >= cell.size()) throw ArgusError("pose query for sensor " + std::to_string(query.sensor) + ": no such sensor");
  const Demand demand = query.spread.size() > 0 ? cell.demand_over(query.point, query.spread, query.time)
                                                : cell.demand_at(query.point, query.time);
  return best_achievable_pose(cell, query.sensor, query.from, query.dt, demand, search);
}

PositioningService local_positioning(const SensorCell& cell, const PoseSearchOptions& search) {
  return [&cell, search](const std::vector<PoseQuery>& queries) {
    std::vector<PoseChoice> out;
    for (const PoseQuery& q : queries) out.push_back(answer_pose_query(cell, search, q));
    return out;
  };
}

HeuristicDispatcher::HeuristicDispatcher(const SensorCell& cell, const DispatchOptions& options,
                                         PositioningService positioning)
    : cell_(cell),
      options_(options),
      replan_test_(replan_test_for(cell, options)),
      positioning_(positioning ? std::move(positioning) : local_positioning(cell, options.search)) {
  if (options.k == 0 || options.k > cell.size()) throw ArgusError("heuristic dispatcher: k must be in [1, n]");
}

std::vector<PoseChoice> HeuristicDispatcher::ask(const std::vector<PoseQuery>& queries) const {
  std::vector<PoseChoice> answers = positioning_(queries);
  if (answers.size() != queries.size())
    throw ArgusError("heuristic dispatcher: " + std::to_string(queries.size()) + " pose queries got " +
                     std::to_string(answers.size()) + " answers");
  return answers;
}


DispatchPlan HeuristicDispatcher::plan(const DispatchRequest& request) const {
  DispatchPlan plan = start_plan(cell_, request);
  const auto& states = *request.states;
  const size_t n = cell_.size();
  std::vector<PoseChoice> choices(n);

  // Assignment & positioning: rank every sensor by its best-achievable v_s of D_j.
  std::vector<PoseQuery> queries;
  for (size_t i = 0; i < n; ++i) queries.push_back(query_for(cell_, i, states[i], request.now, plan.slots[0]));
  choices = ask(queries);
  const std::vector<size_t> ranked = rank_by_visibility(cell_, choices, planned_demand(cell_, plan.slots[0]));
  for (size_t r = 0; r < options_.k; ++r) {
    const size_t i = ranked[r];
    plan.tasks[i] = {Role::kAssigned, 0, choices[i].state};
    plan.fusion_subset.push_back(i);
  }
  position_fusion_subset(cell_, options_.search, plan, states, request.now);

  // Preassignment & prepositioning of the rest over the horizon. A sensor already given a
  // demand instant is evaluated from its desired pose there, and is not taken again.
  size_t busy = options_.k;
  for (size_t p = 1; p < plan.slots.size() && busy < n; ++p) {
    queries.clear();
    for (size_t i = 0; i < n; ++i) {
      const SensorTask& task = plan.tasks[i];
      const bool has_task = task.role != Role::kIdle;
      const RailState from = has_task ? task.goal : states[i];
      const double since = has_task ? plan.slots[task.slot].planned.time : request.now;
      queries.push_back(query_for(cell_, i, from, since, plan.slots[p]));
    }
    choices = ask(queries);
    const std::vector<size_t> order = rank_by_visibility(cell_, choices, planned_demand(cell_, plan.slots[p]));
    for (size_t r = 0; r < options_.k && r < n; ++r) {
      const size_t i = order[r];
      if (plan.tasks[i].role != Role::kIdle) continue;
      plan.tasks[i] = {Role::kPreassigned, static_cast<int>(p), choices[i].state};
      ++busy;
    }
  }
  return plan;
}

int HeuristicDispatcher::replan(DispatchPlan& plan, const DispatchRequest& request) const {
  const std::vector<size_t> changed = refresh_planned_points(plan, request, replan_test_);
  const auto& states = *request.states;
  for (size_t s : changed) {
    // Every sensor of the slot re-positions itself for the slot's new point, from where it is.
    std::vector<size_t> members;
    std::vector<PoseQuery> queries;
    for (size_t i = 0; i < cell_.size(); ++i) {
      if (plan.tasks[i].slot != static_cast<int>(s)) continue;
      members.push_back(i);
      queries.push_back(query_for(cell_, i, states[i], request.now, plan.slots[s]));
    }
    if (queries.empty()) continue;
    const std::vector<PoseChoice> answers = ask(queries);
    for (size_t m = 0; m < members.size(); ++m) plan.tasks[members[m]].goal = answers[m].state;
    if (s == 0) position_fusion_subset(cell_, options_.search, plan, states, request.now);
  }
  return static_cast<int>(changed.size());
}

NonDispatcher::NonDispatcher(const SensorCell& cell, const DispatchOptions& options)
    : cell_(cell), replan_test_(replan_test_for(cell, options)) {}

DispatchPlan NonDispatcher::plan(const DispatchRequest& request) const {
  DispatchPlan plan = start_plan(cell_, request);
  plan.coordination = "all-sensors";
  for (size_t i = 0; i < cell_.size(); ++i) {
    plan.tasks[i].role = Role::kAssigned;
    plan.tasks[i].slot = 0;
    plan.fusion_subset.push_back(i);
  }
  return plan;
}

int NonDispatcher::replan(DispatchPlan& plan, const DispatchRequest& request) const {
  // Nobody moves; the demand point the run is judged at still follows the predictions.
  return static_cast<int>(refresh_planned_points(plan, request, replan_test_).size());
}

}  // namespace argus
