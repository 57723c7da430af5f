#include "argus/roles/roles.hpp"

#include "argus/vision/camera_view.hpp"

#include "argus/dispatch/multi_agent_dispatcher.hpp"
#include "argus/dispatch/dispatcher_registry.hpp"
#include "argus/dispatch/learned_dispatcher.hpp"
#include "argus/dispatch/normalized_visibility.hpp"

#include "argus/tracker/chi_square.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace argus {

size_t fusion_limit(const SystemSpec& system, size_t k, size_t sensors) {
  switch (system.dispatcher) {
    case DispatcherKind::kHeuristic:
      return k;
    case DispatcherKind::kNonDispatching:
      return sensors;
    case DispatcherKind::kMultiAgent:
      return std::min(sensors, make_referee(system.multi_agent.rules, k).count_limits().at_most);
  }
  return sensors;
}

std::uint32_t max_rounds(const Scenario& scenario) {
  const std::vector<double> demands = demand_times(scenario);
  const double observed_for = demands.back() + scenario.overhead.lead_time;
  const double observations = std::floor(std::max(0.0, observed_for) * scenario.overhead.rate) + 1.0;
  const double bound = observations + 2.0 * static_cast<double>(demands.size()) + 2.0;
  return bound >= 4e9 ? 4000000000u : static_cast<std::uint32_t>(bound);
}

WorldRole::WorldRole(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed)
    : scenario_(scenario), sim_(scenario, system, seed), clock_(scenario), record_(scenario, system, sim_.cell()) {
  sim_.start_at(clock_.first_time());
  fusion_limit_ = fusion_limit(system, scenario.dispatch.k, sim_.cell().size());
}

std::optional<std::string> WorldRole::refusal(const DecisionMessage& decision, std::uint32_t latest_round) const {
  const SensorCell& cell = sim_.cell();
  if (decision.round > latest_round)
    return "answers round " + std::to_string(decision.round) + ", which has not been ticked (the latest is " +
           std::to_string(latest_round) + ")";
  const std::vector<size_t>& subset = decision.plan.fusion_subset;
  for (size_t i = 0; i < subset.size(); ++i)
    if (std::find(subset.begin() + static_cast<std::ptrdiff_t>(i) + 1, subset.end(), subset[i]) != subset.end())
      return "names sensor " + cell.sensors[subset[i]].id + " twice in its fusion subset";
  if (subset.size() > fusion_limit_)
    return "fuses " + std::to_string(subset.size()) + " sensors where the system allows " +
           std::to_string(fusion_limit_);
  if (decision.plan.tasks.size() != cell.size())
    return "has " + std::to_string(decision.plan.tasks.size()) + " tasks for " + std::to_string(cell.size()) +
           " sensors";
  return std::nullopt;
}

// One instant of simulated time: the sensors move to it, the overhead camera takes its frame,
// and the clock queues what the instant asks for.
void WorldRole::step_to_next_instant() {
  const RoundScheduler::Instant instant = clock_.next_instant();
  sim_.advance_to(instant.time, plan_ ? &*plan_ : nullptr);
  if (instant.observation) {
    unsent_observation_ = sim_.observe();
    if (scenario_.continuous_feedback) unsent_sightings_ = sim_.sight(object_position(scenario_, sim_.now()));
  }
  clock_.queue(instant, plan_.has_value());
}

std::optional<TickMessage> WorldRole::next_tick() {
  if (clock_.awaiting())
    throw ArgusError("world: round " + std::to_string(*clock_.awaiting()) + " has no decision yet");
  return tick_without_waiting();
}

double WorldRole::next_event_time() const { return clock_.next_event_time(sim_.now()); }

std::optional<TickMessage> WorldRole::tick_without_waiting() {
  for (;;) {
    std::optional<RoundScheduler::Step> step;
    while (!(step = clock_.take_step())) {
      if (clock_.done()) return std::nullopt;
      step_to_next_instant();
    }
    if (step->service) {
      service(clock_.demand());
      clock_.demand_serviced();
      continue;
    }
    TickMessage tick;
    tick.round = clock_.open_round(step->action);
    tick.time = sim_.now();
    tick.action = step->action;
    tick.observation = unsent_observation_;
    unsent_observation_.reset();
    tick.sightings = std::exchange(unsent_sightings_, {});
    // A sighting is of its frame's instant, from the sensors' states the tick carries.
    std::erase_if(tick.sightings, [&](const Reading& r) { return r.time != tick.time; });
    tick.window_start = step->window;
    tick.states = sim_.states();
    attach_fix(tick);
    return tick;
  }
}

void WorldRole::on_decision(const DecisionMessage& decision) {
  if (!clock_.awaited(decision.round))
    throw ArgusError("world: decision for round " + std::to_string(decision.round) + " was not asked for");
  apply(decision);
}

bool WorldRole::offer_decision(const DecisionMessage& decision) {
  // A decision older than the latest plan, or than what is applied, belongs to the past.
  if (!clock_.current(decision.round)) return false;
  apply(decision);
  return true;
}

void WorldRole::apply(const DecisionMessage& decision) {
  if (decision.plan.tasks.size() != sim_.states().size())
    throw ArgusError("world: decision of round " + std::to_string(decision.round) + " has " +
                     std::to_string(decision.plan.tasks.size()) + " tasks for " + std::to_string(sim_.states().size()) +
                     " sensors");
  record_.decision_applied(decision, clock_.plans_interval(decision.round));
  plan_ = decision.plan;
  clock_.decided(decision.round);
}

void WorldRole::service(size_t demand) {
  if (!plan_ || plan_->slots.front().demand != static_cast<int>(demand)) {
    // Real time: the decision for this instant did not arrive in time (in lockstep it always
    // has). Nobody was assigned.
    record_.missed(demand, sim_.now(), sim_.states());
    return;
  }
  ReadingsMessage readings = sim_.read(plan_->fusion_subset, object_position(scenario_, sim_.now()),
                                       static_cast<int>(demand), plan_->slots.front().planned);
  record_.serviced(demand, sim_.now(), *plan_, sim_.states(), readings.readings.size());
  if (!readings.readings.empty()) readings_.push_back(std::move(readings));
}

std::optional<ReadingsMessage> WorldRole::take_readings() {
  if (readings_.empty()) return std::nullopt;
  ReadingsMessage next = std::move(readings_.front());
  readings_.pop_front();
  return next;
}

void WorldRole::on_fused(const FusedMessage& fused) {
  record_.fused(fused);
  if (!fused.fix) return;
  // In lockstep every instant's fix is delivered before the next instant is serviced, so one
  // waits at a time. In real time the estimates of two instants can arrive between two ticks;
  // each then goes with a tick of its own, oldest first, and the tracker files a late one in
  // time order. A fix of an instant already waiting is not queued twice.
  const auto later = std::find_if(unsent_fixes_.begin(), unsent_fixes_.end(),
                                  [&](const PointPrediction& f) { return f.time >= fused.fix->time; });
  if (later != unsent_fixes_.end() && later->time == fused.fix->time) return;
  unsent_fixes_.insert(later, *fused.fix);
  // Bounded: a world whose ticks stopped (a stalled run) does not queue every instant's fix.
  if (unsent_fixes_.size() > kMostUnsentFixes) unsent_fixes_.pop_front();
}

void WorldRole::attach_fix(TickMessage& tick) {
  if (unsent_fixes_.empty()) return;
  tick.fix = unsent_fixes_.front();
  unsent_fixes_.pop_front();
}

EpisodeResult WorldRole::result() const { return record_.result(); }

TrackerRole::TrackerRole(const Scenario& scenario)
    : scenario_(scenario), tracker_(scenario.tracker), demand_times_(demand_times(scenario)),
      most_kept_(kKeptFrames * (scenario.sensors.size() + 2)) {
  // The sensors' geometry (rails, heads, models) is the same in every system; their speeds are
  // not the tracker's concern.
  if (scenario.continuous_feedback && !scenario.systems.empty())
    cell_ = std::make_shared<const SensorCell>(make_cell(scenario, scenario.systems.front()));
}

void TrackerRole::observe(double time, const Vec3& position) {
  if (last_observed_ && time <= *last_observed_) return;
  // The kept updates stay in time order: a frame older than a fix already taken (a late frame
  // of a tracker catching up) is not filtered in behind it.
  if (!kept_.empty() && time <= kept_.back().time) return;
  const VecN z = head(position, scenario_.dimension);
  track_ = track_ ? tracker_.update(tracker_.predict(*track_, time), z) : tracker_.initialize(z, time);
  last_observed_ = time;
  if (!scenario_.fused_feedback && !scenario_.continuous_feedback) return;  // nothing is ever filtered again
  keep({time, Kind::kFrame, z, std::nullopt, std::nullopt, *track_});
}

void TrackerRole::keep(Update u) {
  if (u.kind == Kind::kFrame) ++kept_frames_;
  kept_.push_back(std::move(u));
  // Bounded in frames, so that the time a late fix may be late by does not shrink with the
  // sensors that see the object, and in all, so that a flood of anything else cannot grow it.
  while (kept_frames_ > kKeptFrames || kept_.size() > most_kept_) drop_oldest_frame();
}

// The oldest update and what follows it up to the next frame: a sighting or a fix is never kept
// without the frame it was filtered after.
void TrackerRole::drop_oldest_frame() {
  do {
    if (kept_.front().kind == Kind::kFrame) --kept_frames_;
    kept_.pop_front();
  } while (!kept_.empty() && kept_.front().kind != Kind::kFrame);
}

MixtureTrack TrackerRole::updated(const MixtureTrack& before, const Update& u) const {
  MixtureTrack ahead = tracker_.predict(before, u.time);
  switch (u.kind) {
    case Kind::kFrame:
      return tracker_.update(ahead, u.position);
    case Kind::kFix:
      return tracker_.update(ahead, u.position, *u.covariance);
    case Kind::kSighting: {
      // Read again at this prediction, as it would have been read had the fix come in time; one
      // the gate now turns away leaves the track as it was.
      MixtureTrack after;
      return sighted(ahead, *u.sighting, after) ? ahead : after;
    }
  }
  return ahead;
}

std::optional<std::string> TrackerRole::fix_refusal(const PointPrediction& fix, const MixtureTrack& before) const {
  const int d = scenario_.dimension;
  const Eigen::SelfAdjointEigenSolver<Covariance> eigen(fix.covariance);
  const double camera = scenario_.tracker.measurement_sigma * scenario_.tracker.measurement_sigma;
  if (eigen.eigenvalues().maxCoeff() >= camera)
    return "no more accurate than the overhead camera on every axis (largest sigma " +
           std::to_string(1e3 * std::sqrt(eigen.eigenvalues().maxCoeff())) + " mm)";
  const PointPrediction predicted = tracker_.predict_point(before, fix.time);
  const double distance = nees(fix.mean, predicted.mean, predicted.covariance + fix.covariance);
  if (distance > chi_square_quantile(0.999, d))
    return "inconsistent with the track (NEES " + std::to_string(distance) + ")";
  return std::nullopt;
}

std::optional<std::string> TrackerRole::take_fix(const PointPrediction& fix) {
  const int d = scenario_.dimension;
  if (!scenario_.fused_feedback) return "the scenario's tracker takes no feedback";
  if (!track_) return "no track yet";
  if (fix.mean.size() != d || fix.covariance.rows() != d || fix.covariance.cols() != d || !fix.mean.allFinite() ||
      !fix.covariance.allFinite() || !std::isfinite(fix.time))
    return "not a finite " + std::to_string(d) + "-dimensional distribution";
  if (Eigen::LLT<Covariance>(fix.covariance).info() != Eigen::Success ||
      !fix.covariance.isApprox(fix.covariance.transpose()))
    return "its covariance is not symmetric positive definite";
  // The fix goes after every update up to its time; the later ones are filtered again.
  const auto later =
      std::upper_bound(kept_.begin(), kept_.end(), fix.time, [](double t, const Update& u) { return t < u.time; });
  if (later == kept_.begin()) return "older than the updates the tracker keeps";
  for (auto at = later; at != kept_.begin() && std::prev(at)->time == fix.time; --at)
    if (std::prev(at)->kind == Kind::kFix) return "a fix of that instant is taken already";
  const MixtureTrack& before = std::prev(later)->after;
  if (auto why = fix_refusal(fix, before)) return why;
  Update u{fix.time, Kind::kFix, fix.mean, fix.covariance, std::nullopt, {}};
  u.after = updated(before, u);
  auto at = kept_.insert(later, std::move(u));
  for (auto next = std::next(at); next != kept_.end(); at = next++) next->after = updated(at->after, *next);
  track_ = kept_.back().after;
  while (kept_.size() > most_kept_) drop_oldest_frame();
  return std::nullopt;
}

std::optional<std::string> TrackerRole::take_sighting(const Reading& reading) {
  if (!cell_) return "the scenario's tracker takes no sightings";
  if (!track_ || kept_.empty()) return "no track yet";
  if (reading.sensor >= cell_->size()) return "no sensor " + std::to_string(reading.sensor);
  if (!last_observed_ || reading.time != *last_observed_) return "not of the latest frame's time";
  for (auto u = kept_.rbegin(); u != kept_.rend() && u->time == reading.time; ++u)
    if (u->kind == Kind::kSighting && u->sighting->sensor == reading.sensor)
      return "a reading of that sensor at that time is taken already";
  MixtureTrack after;
  if (auto why = sighted(*track_, reading, after)) return why;
  track_ = after;
  keep({reading.time, Kind::kSighting, {}, std::nullopt, reading, std::move(after)});
  return std::nullopt;
}

std::optional<std::string> TrackerRole::sighted(const MixtureTrack& track, const Reading& reading,
                                                MixtureTrack& after) const {
  Measurement m;
  try {
    m = to_world(cell_->sensors[reading.sensor], scenario_.dimension, reading);
  } catch (const ArgusError& e) {
    return e.what();
  }
  if (!m.sighting) return "not a planar range-and-bearing reading";
  const SensorModel& model = *cell_->sensors[reading.sensor].model;
  const PointPrediction predicted = tracker_.predict_point(track, reading.time);
  const auto pseudo = sighting_as_position(m, model, predicted);
  if (!pseudo) return "its sensor could not have seen the predicted position";
  const double distance = nees(pseudo->mean, predicted.mean, predicted.covariance + pseudo->covariance);
  if (distance > chi_square_quantile(0.999, scenario_.dimension))
    return "inconsistent with the track (NEES " + std::to_string(distance) + ")";
  after = tracker_.update(track, pseudo->mean, pseudo->covariance);
  return std::nullopt;
}

ForecastMessage TrackerRole::on_tick(const TickMessage& tick) {
  // The frame first: a fix is never newer than the tick that carries it, and take_fix places it
  // among the frames by its time.
  if (tick.observation) observe(tick.time, *tick.observation);
  for (const Reading& r : tick.sightings)
    sightings_.count(tick.observation ? take_sighting(r) : std::optional<std::string>("not with a frame"));
  if (tick.fix) {
    // A refused fix leaves the track as it was. One newer than its tick would put the track ahead
    // of the frames still to come, which it would then turn away.
    fixes_.count(tick.fix->time > tick.time ? std::optional<std::string>("newer than the tick that carries it")
                                            : take_fix(*tick.fix));
  }
  if (!track_)
    throw ArgusError("tracker: round " + std::to_string(tick.round) + " asks for a forecast before any observation");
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
  DispatcherSettings settings{options, system.multi_agent, system.learned, std::move(positioning), nullptr};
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

CoordinatorRole::CoordinatorRole(const Scenario& scenario, const SystemSpec& system, PositioningService positioning)
    : cell_(make_cell(scenario, system)),
      dispatcher_(make_dispatcher(system, cell_, scenario.dispatch, std::move(positioning))) {}

DecisionMessage CoordinatorRole::on_round(const TickMessage& tick, const ForecastMessage& forecast) {
  if (forecast.round != tick.round)
    throw ArgusError("coordinator: forecast of round " + std::to_string(forecast.round) + " for tick " +
                     std::to_string(tick.round));
  if (tick.states.size() != cell_.size())
    throw ArgusError("coordinator: tick of round " + std::to_string(tick.round) + " carries " +
                     std::to_string(tick.states.size()) + " sensor states for " + std::to_string(cell_.size()) +
                     " sensors");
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

FusedMessage measure_and_fuse(const SensorMeasuring& sensors, FusionRole& fusion, const ReadingsMessage& readings) {
  fusion.expect(readings);
  // An unusable measurement is turned away with its reason, which the fused message carries.
  for (const Reading& r : readings.readings) fusion.offer(sensors.measure(r));
  return fusion.fuse(readings.demand);
}

void fuse_pending_readings(WorldRole& world, const SensorMeasuring& sensors, FusionRole& fusion) {
  while (const auto readings = world.take_readings()) world.on_fused(measure_and_fuse(sensors, fusion, *readings));
}

EpisodeResult run_in_process(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed) {
  WorldRole world(scenario, system, seed);
  TrackerRole tracker(scenario);
  CoordinatorRole coordinator(scenario, system);
  const SensorMeasuring sensors(world.cell(), scenario.measurement, seed);
  FusionRole fusion(scenario);
  for (;;) {
    auto tick = world.next_tick();
    fuse_pending_readings(world, sensors, fusion);
    if (!tick) break;
    world.attach_fix(*tick);
    world.on_decision(coordinator.on_round(*tick, tracker.on_tick(*tick)));
  }
  return world.result();
}

}  // namespace argus
