#include "argus/agents/agents.hpp"

#include "argus/vision/camera_view.hpp"

#include "argus/dispatch/agent_dispatcher.hpp"
#include "argus/dispatch/dispatcher_registry.hpp"
#include "argus/dispatch/learned_dispatcher.hpp"
#include "argus/dispatch/normalized_visibility.hpp"

#include <algorithm>
#include <cmath>

namespace argus {

namespace {

// Events closer than this are simultaneous (demand instants and observation frames are
// computed from different multiples and rarely agree to the last bit).
constexpr double kSameInstant = 1e-9;

}  // namespace

namespace {

// The most sensors one demand instant may fuse: seed 000's k under the heuristic, every sensor
// without dispatching, the referee's at-most rule (or every sensor) under seed 002's agents.
size_t fusion_limit(const SystemSpec& system, size_t k, size_t sensors) {
  switch (system.dispatcher) {
    case DispatcherKind::kHeuristic: return k;
    case DispatcherKind::kNonDispatching: return sensors;
    case DispatcherKind::kAgents: return std::min(sensors, make_referee(system.agents.rules, k).count_limits().at_most);
  }
  return sensors;
}

}  // namespace

std::uint32_t max_rounds(const Scenario& scenario) {
  const std::vector<double> demands = demand_times(scenario);
  const double observed_for = demands.back() + scenario.overhead.lead_time;
  const double observations = std::floor(std::max(0.0, observed_for) * scenario.overhead.rate) + 1.0;
  const double bound = observations + 2.0 * static_cast<double>(demands.size()) + 2.0;
  return bound >= 4e9 ? 4000000000u : static_cast<std::uint32_t>(bound);
}

WorldAgent::WorldAgent(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed)
    : scenario_(scenario),
      cell_(make_cell(scenario, system)),
      states_(initial_states(scenario, system)),
      noise_(seed),
      readings_sim_(cell_, scenario.faults, seed, scenario.measurement),
      demand_times_(demand_times(scenario)) {
  result_.system = system.name;
  now_ = std::min(observation_time(0), demand_times_.front());
  fusion_limit_ = fusion_limit(system, scenario.dispatch.k, cell_.size());
}

std::optional<std::string> WorldAgent::refusal(const DecisionMessage& decision, std::uint32_t latest_round) const {
  if (decision.round > latest_round)
    return "answers round " + std::to_string(decision.round) + ", which has not been ticked (the latest is " +
           std::to_string(latest_round) + ")";
  const std::vector<size_t>& subset = decision.plan.fusion_subset;
  for (size_t i = 0; i < subset.size(); ++i)
    if (std::find(subset.begin() + static_cast<std::ptrdiff_t>(i) + 1, subset.end(), subset[i]) != subset.end())
      return "names sensor " + cell_.sensors[subset[i]].id + " twice in its fusion subset";
  if (subset.size() > fusion_limit_)
    return "fuses " + std::to_string(subset.size()) + " sensors where the system allows " + std::to_string(fusion_limit_);
  if (decision.plan.tasks.size() != cell_.size())
    return "has " + std::to_string(decision.plan.tasks.size()) + " tasks for " + std::to_string(cell_.size()) + " sensors";
  return std::nullopt;
}

double WorldAgent::observation_time(size_t i) const {
  return -scenario_.overhead.lead_time + static_cast<double>(i) / scenario_.overhead.rate;
}

void WorldAgent::move_sensors(double until) {
  const double h = until - now_;
  if (plan_ && h > 0.0) {
    for (size_t i = 0; i < states_.size(); ++i) {
      const RailState& goal = plan_->tasks[i].goal;
      states_[i] = advance(states_[i], goal.u, goal.alpha, cell_.dynamics[i], h);
    }
  }
  now_ = until;
}

// One instant of simulated time: move, observe, and queue what the instant asks for (the
// first interval starts with the first frame; a demand instant is serviced and the next
// interval planned at once; any other frame triggers replanning).
void WorldAgent::schedule_step() {
  const double t_obs = observation_time(next_observation_);
  const double t_dem = demand_times_[next_demand_];
  const double t = std::min(t_obs, t_dem);
  move_sensors(t);
  const bool observation_due = t_obs - t < kSameInstant;
  const bool demand_due = t_dem - t < kSameInstant;
  if (observation_due) {
    const int d = scenario_.dimension;
    Vec3 z = object_position(scenario_, t);
    if (!scenario_.overhead.noise_free)
      for (int i = 0; i < d; ++i) z(i) += scenario_.overhead.noise_sigma * noise_.next();
    unsent_observation_ = z;
    observed_ = true;
    ++next_observation_;
  }
  const bool planned = plan_.has_value();
  // Real time: while the first plan's decision is on its way, frames replan instead of planning
  // again, or a plan that takes longer than a frame would be overtaken by the next forever.
  const bool plan_on_its_way = last_plan_round_ > applied_round_;
  if (!planned && observed_ && !plan_on_its_way)
    pending_.push_back({false, RoundAction::kPlan, static_cast<std::uint32_t>(next_demand_)});
  if (demand_due) {
    if (!planned && !observed_) throw ArgusError("no observation of the object before the first demand instant");
    pending_.push_back({true, RoundAction::kPlan, 0});
    if (next_demand_ + 1 < demand_times_.size())
      pending_.push_back({false, RoundAction::kPlan, static_cast<std::uint32_t>(next_demand_ + 1)});
  } else if (observation_due && (planned || plan_on_its_way)) {
    pending_.push_back({false, RoundAction::kReplan, static_cast<std::uint32_t>(next_demand_)});
  }
}

std::optional<TickMessage> WorldAgent::next_tick() {
  if (awaiting_) throw ArgusError("world: round " + std::to_string(*awaiting_) + " has no decision yet");
  return tick_without_waiting();
}

double WorldAgent::next_event_time() const {
  if (!pending_.empty() || next_demand_ >= demand_times_.size()) return now_;
  return std::min(observation_time(next_observation_), demand_times_[next_demand_]);
}

std::optional<TickMessage> WorldAgent::tick_without_waiting() {
  for (;;) {
    while (pending_.empty()) {
      if (next_demand_ >= demand_times_.size()) return std::nullopt;
      schedule_step();
    }
    const Pending step = pending_.front();
    pending_.pop_front();
    if (step.service) {
      service(next_demand_);
      ++next_demand_;
      continue;
    }
    TickMessage tick;
    tick.round = ++rounds_;
    tick.time = now_;
    tick.action = step.action;
    tick.observation = unsent_observation_;
    unsent_observation_.reset();
    tick.window_start = step.window;
    tick.states = states_;
    awaiting_ = tick.round;
    last_action_ = step.action;
    if (step.action == RoundAction::kPlan) last_plan_round_ = tick.round;
    return tick;
  }
}

void WorldAgent::on_decision(const DecisionMessage& decision) {
  if (!awaiting_ || decision.round != *awaiting_)
    throw ArgusError("world: decision for round " + std::to_string(decision.round) + " was not asked for");
  apply(decision, last_action_ == RoundAction::kPlan);
}

bool WorldAgent::offer_decision(const DecisionMessage& decision) {
  // A decision older than the latest plan, or than what is applied, belongs to the past.
  if (decision.round < last_plan_round_ || decision.round <= applied_round_) return false;
  apply(decision, decision.round == last_plan_round_);
  return true;
}

void WorldAgent::apply(const DecisionMessage& decision, bool plans_interval) {
  if (decision.plan.tasks.size() != states_.size())
    throw ArgusError("world: decision of round " + std::to_string(decision.round) + " has " +
                     std::to_string(decision.plan.tasks.size()) + " tasks for " + std::to_string(states_.size()) + " sensors");
  if (plans_interval) {
    replans_ = 0;
    left_out_ = decision.left_out;  // who is left out is decided with the interval's plan
  } else {
    replans_ += decision.replanned;
  }
  plan_ = decision.plan;
  applied_round_ = decision.round;
  awaiting_.reset();
}

void WorldAgent::service(size_t demand) {
  if (!plan_ || plan_->slots.front().demand != static_cast<int>(demand)) {
    // Real time: the decision for this instant did not arrive in time (in lockstep it always
    // has). Nobody was assigned.
    record_missed(demand);
    return;
  }
  const HorizonSlot& slot = plan_->slots.front();
  DemandRecord record;
  record.demand = static_cast<int>(demand);
  record.time = now_;
  record.truth = object_position(scenario_, now_);
  record.planned = to_point(slot.planned.mean);
  record.assigned = plan_->fusion_subset;
  const size_t k = scenario_.dispatch.k;
  const PoseSearchOptions& search = scenario_.dispatch.search;
  const Demand planned = cell_.demand_at(record.planned, now_);
  const Demand truth = cell_.demand_at(record.truth, now_);
  record.v_f = subset_visibility(cell_, record.assigned, states_, planned);
  const AchievedPoses achieved{record.assigned, states_};
  record.v_p = best_possible_visibility(cell_, k, planned, search, achieved);
  record.v_n = normalized_visibility(record.v_f, record.v_p);
  record.v_f_true = subset_visibility(cell_, record.assigned, states_, truth);
  record.v_p_true = best_possible_visibility(cell_, k, truth, search, achieved);
  record.v_n_true = normalized_visibility(record.v_f_true, record.v_p_true);
  record.replans = replans_;
  record.coordination = plan_->coordination;
  for (const auto& [sensor, why] : left_out_)
    record.left_out += (record.left_out.empty() ? "" : "; ") + cell_.sensors[sensor].id + ": " + why;
  std::replace(record.left_out.begin(), record.left_out.end(), ',', ' ');  // one CSV cell
  take_readings_at(record, slot.planned);
  result_.demands.push_back(std::move(record));

  for (size_t i = 0; i < states_.size(); ++i) {
    SensorRecord s;
    s.demand = static_cast<int>(demand);
    s.sensor = i;
    const SensorPose pose = cell_.sensors[i].pose(states_[i]);
    s.position = pose.position;
    s.alpha = pose.alpha;
    s.role = plan_->tasks[i].role;
    s.v_s = sensor_visibility(cell_, i, states_[i], planned);
    result_.sensors.push_back(s);
  }
}

void WorldAgent::take_readings_at(DemandRecord& record, const PointPrediction& planned) {
  const Demand truth = cell_.demand_at(record.truth, now_);
  ReadingsMessage message;
  message.demand = record.demand;
  message.time = now_;
  message.prior = planned;
  for (size_t i : record.assigned) {
    // A sensor that cannot see the object (occluded, out of view) has nothing to report.
    if (sensor_visibility(cell_, i, states_[i], truth) <= 0.0) continue;
    message.readings.push_back(readings_sim_.read(i, states_[i], truth.target, record.demand, now_));
  }
  record.measured = message.readings.size();
  if (!message.readings.empty()) readings_.push_back(std::move(message));
}

std::optional<ReadingsMessage> WorldAgent::take_readings() {
  if (readings_.empty()) return std::nullopt;
  ReadingsMessage next = std::move(readings_.front());
  readings_.pop_front();
  return next;
}

namespace {

std::string sensor_reasons(const SensorCell& cell, const std::vector<std::pair<size_t, std::string>>& reasons) {
  std::string out;
  for (const auto& [sensor, why] : reasons) out += (out.empty() ? "" : "; ") + cell.sensors[sensor].id + ": " + why;
  std::replace(out.begin(), out.end(), ',', ' ');  // one CSV cell
  return out;
}

}  // namespace

void WorldAgent::on_fused(const FusedMessage& fused) {
  const auto record = std::find_if(result_.demands.begin(), result_.demands.end(),
                                   [&](const DemandRecord& d) { return d.demand == fused.demand; });
  if (record == result_.demands.end())
    throw ArgusError("world: fused estimate for demand instant " + std::to_string(fused.demand) + ", which it has not serviced");
  const Target truth(record->truth, cell_.target_normal);
  for (const Estimate& e : fused.estimates) {
    const EstimationError error = estimation_error(e, truth, cell_.dimension);
    if (e.method == FusionMethod::kInformation) {
      record->error_information = error;
    } else {
      record->error_optimal_region = error;
      record->guaranteed = e.guaranteed;
      record->inconsistent.clear();
      for (size_t s : e.inconsistent) record->inconsistent += (record->inconsistent.empty() ? "" : ";") + cell_.sensors[s].id;
    }
  }
  record->rejected = sensor_reasons(cell_, fused.rejected);
}

void WorldAgent::record_missed(size_t demand) {
  DemandRecord record;
  record.demand = static_cast<int>(demand);
  record.time = now_;
  record.truth = object_position(scenario_, now_);
  record.planned = record.truth;
  const Demand truth = cell_.demand_at(record.truth, now_);
  record.v_p = record.v_p_true = best_possible_visibility(cell_, scenario_.dispatch.k, truth, scenario_.dispatch.search);
  record.coordination = "missed";
  record.missed = true;
  record.left_out = "no decision for this demand instant arrived in time";
  result_.demands.push_back(record);
  for (size_t i = 0; i < states_.size(); ++i) {
    const SensorPose pose = cell_.sensors[i].pose(states_[i]);
    result_.sensors.push_back({static_cast<int>(demand), i, pose.position, pose.alpha, Role::kIdle, 0.0});
  }
}

EpisodeResult WorldAgent::result() const {
  EpisodeResult r = result_;
  r.summary = summarize(r.demands, scenario_.weights);  // fused estimates may land after the last tick
  return r;
}

TrackerAgent::TrackerAgent(const Scenario& scenario)
    : scenario_(scenario), tracker_(scenario.tracker), demand_times_(demand_times(scenario)) {}

void TrackerAgent::observe(double time, const Vec3& position) {
  if (last_observed_ && time <= *last_observed_) return;
  const VecN z = head(position, scenario_.dimension);
  track_ = track_ ? tracker_.update(tracker_.predict(*track_, time), z) : tracker_.initialize(z, time);
  last_observed_ = time;
}

ForecastMessage TrackerAgent::on_tick(const TickMessage& tick) {
  if (tick.observation) observe(tick.time, *tick.observation);
  if (!track_) throw ArgusError("tracker: round " + std::to_string(tick.round) + " asks for a forecast before any observation");
  ForecastMessage forecast;
  forecast.round = tick.round;
  forecast.window_start = tick.window_start;
  for (size_t p = 0; p < scenario_.schedule.m && tick.window_start + p < demand_times_.size(); ++p) {
    forecast.horizon.push_back(tracker_.predict_point(*track_, demand_times_[tick.window_start + p]));
    forecast.demands.push_back(static_cast<int>(tick.window_start + p));
  }
  return forecast;
}

std::unique_ptr<Dispatcher> make_dispatcher(const SystemSpec& system, const SensorCell& cell,
                                            const DispatchOptions& options, PositioningService positioning) {
  DispatcherSettings settings{options, system.agents, system.learned, std::move(positioning), nullptr};
  // In one process the dispatcher answers its learned queries itself, with the policy read
  // here; over DDS every sensor agent has read its own copy.
  const bool learned = system.positioning == Positioning::kLearned;
  if (learned && !settings.positioning) settings.chooser = load_greedy_chooser(system.policy);
  return make_dispatcher(dispatcher_entry(system), cell, settings);
}

const DispatcherEntry& dispatcher_entry(const SystemSpec& system) {
  const bool learned = system.positioning == Positioning::kLearned;
  return dispatcher_entry(system.dispatcher_name, learned ? kLearnedPositioning : kHeuristicPositioning);
}

CoordinatorAgent::CoordinatorAgent(const Scenario& scenario, const SystemSpec& system, PositioningService positioning)
    : cell_(make_cell(scenario, system)),
      dispatcher_(make_dispatcher(system, cell_, scenario.dispatch, std::move(positioning))) {}

DecisionMessage CoordinatorAgent::on_round(const TickMessage& tick, const ForecastMessage& forecast) {
  if (forecast.round != tick.round)
    throw ArgusError("coordinator: forecast of round " + std::to_string(forecast.round) + " for tick " + std::to_string(tick.round));
  if (tick.states.size() != cell_.size())
    throw ArgusError("coordinator: tick of round " + std::to_string(tick.round) + " carries " +
                     std::to_string(tick.states.size()) + " sensor states for " + std::to_string(cell_.size()) + " sensors");
  return decide_round(*dispatcher_, plan_, tick, forecast);
}

DecisionMessage decide_round(const Dispatcher& dispatcher, std::optional<DispatchPlan>& plan, const TickMessage& tick,
                             const ForecastMessage& forecast) {
  const DispatchRequest request = request_of(tick, forecast);
  DecisionMessage decision;
  decision.round = tick.round;
  if (tick.action == RoundAction::kPlan || !plan) {
    plan = dispatcher.plan(request);
  } else {
    decision.replanned = dispatcher.replan(*plan, request);
  }
  decision.plan = *plan;
  return decision;
}

DispatchRequest request_of(const TickMessage& tick, const ForecastMessage& forecast) {
  DispatchRequest r;
  r.now = tick.time;
  r.states = &tick.states;
  r.horizon = &forecast.horizon;
  r.demands = forecast.demands;
  return r;
}

FusedMessage measure_and_fuse(const SensorMeasuring& sensors, FusionAgent& fusion, const ReadingsMessage& readings) {
  fusion.expect(readings);
  // An unusable measurement is turned away with its reason, which the fused message carries.
  for (const Reading& r : readings.readings) fusion.offer(sensors.measure(r));
  return fusion.fuse(readings.demand);
}

void fuse_pending_readings(WorldAgent& world, const SensorMeasuring& sensors, FusionAgent& fusion) {
  while (const auto readings = world.take_readings()) world.on_fused(measure_and_fuse(sensors, fusion, *readings));
}

EpisodeResult run_in_process(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed) {
  WorldAgent world(scenario, system, seed);
  TrackerAgent tracker(scenario);
  CoordinatorAgent coordinator(scenario, system);
  const SensorMeasuring sensors(world.cell(), scenario.measurement, seed);
  FusionAgent fusion(scenario);
  for (;;) {
    const auto tick = world.next_tick();
    fuse_pending_readings(world, sensors, fusion);
    if (!tick) break;
    world.on_decision(coordinator.on_round(*tick, tracker.on_tick(*tick)));
  }
  return world.result();
}

}  // namespace argus
