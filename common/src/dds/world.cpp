// argus-world over DDS: the simulated cell, its clock (lockstep or real time) and its record.

#include "loop_support.hpp"

#include "argus/roles/round_monitor.hpp"
#include "argus/roles/roles.hpp"
#include "argus/sim/output.hpp"
#include "argus/sim/round_timing.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace argus::dds {

namespace {

// For a system whose sensors are told to move: per round, forecast published -> decision received by
// every sensor agent (the slowest of them), from the latencies each reports when it finishes.
RoundLatencies decision_to_every_sensor(Inbox<msg::AgentStatus>& statuses, const Scenario& scenario,
                                        const SystemSpec& system, const AgentConfig& config) {
  RoundLatencies slowest;
  if (system.dispatcher == DispatcherKind::kNonDispatching) return slowest;  // nobody is told to move
  // One deadline for all: a lost sensor agent reports nothing, and 64 of them must not cost 64 waits.
  const auto deadline = Clock::now() + std::chrono::seconds(3);
  for (const SensorSpec& s : scenario.sensors) {
    const std::string agent = "sensor:" + s.sensor.id;
    const auto done = statuses.take(
        [&](const msg::AgentStatus& m) { return m.agent() == agent && m.state() == msg::AGENT_FINISHED; }, deadline,
        config.stop);
    if (!done) continue;  // a lost sensor agent reports nothing
    RoundLatencies reported;
    for (const msg::DecisionLatency& l : done->latencies()) reported[l.round()] = l.microseconds();
    keep_slowest(slowest, reported);
  }
  return slowest;
}

// The world's ticks: every round, the planning rounds again, and each observation a tick carries
// on the durable observation topic.
struct TickWriters {
  DataWriter* every = nullptr;
  DataWriter* plans = nullptr;
  DataWriter* observations = nullptr;
  std::atomic<std::uint32_t>* latest_round = nullptr;  // what decisions may answer, from now on

  void publish_tick(const msg::Tick& wire) const {
    latest_round->store(wire.round());
    if (wire.has_observation()) publish(observations, observation_of(wire));
    publish_round(every, plans, wire, wire.action());
  }
};

// The world's samples for watchers on `argus/monitor` (RoundMonitor composes them), one per
// tick (real time) or per round (lockstep). It never holds the run up: the writer keeps its last
// samples whatever a watcher acknowledges, and a write the middleware refuses is logged, not
// thrown.
class MonitorFeed {
 public:
  MonitorFeed(DataWriter* writer, const Scenario& scenario, spdlog::logger& log)
      : writer_(writer), monitor_(scenario), log_(log) {}

  RoundMonitor& monitor() { return monitor_; }
  void publish(const WorldRole& world) {
    try {
      dds::publish(writer_, to_wire(monitor_.sample(world.demands())));
    } catch (const ArgusError& e) {
      if (failures_++ % 1000 == 0) log_.warn("{} ({} so far; the run goes on)", e.what(), failures_);
    }
  }

 private:
  DataWriter* writer_;
  RoundMonitor monitor_;
  spdlog::logger& log_;
  size_t failures_ = 0;
};

// The world's side of data fusion: it publishes the readings of each serviced demand instant
// and records the data-fusion agent's estimates. In lockstep it waits for each estimate before
// the run goes on, so the errors are part of the deterministic result; in real time it takes
// them as they come, and an instant whose estimate never arrives has no errors recorded.
// Declare it before the Node it attaches to: its inbox must outlive the reader.
struct FusionLink {
  Inbox<msg::FusedEstimate> fused;
  Doorbell& arrivals;  // rung by every estimate (and by whatever else the world waits on)
  DataWriter* readings = nullptr;
  DataReader* fused_reader = nullptr;
  std::set<int> outstanding;  // demand instants published, estimate not yet in

  // Estimates are screened as they come: the data-fusion agent's, well-formed for the cell.
  FusionLink(Doorbell& bell, Gate& gate, const std::vector<std::string>& ids) : arrivals(bell) {
    fused.ring_also(&arrivals);
    gate.guard<msg::FusedEstimate>(
        fused, "a fused estimate",
        [&gate, &ids](const msg::FusedEstimate& f, const eprosima::fastdds::dds::SampleInfo& info) -> std::optional<std::string> {
          if (auto why = gate.not_spoken_by(info, "argus-fusion")) return why;
          return malformed([&] { from_wire(f, ids); });
        });
  }

  void attach(Node& node) {
    readings = node.writer<msg::ReadingSetPubSubType>(TopicId::kReadings);
    fused_reader = node.reader<msg::FusedEstimatePubSubType>(TopicId::kFused, &fused);
  }
  std::vector<Match> matches(const ClusterShape& shape) const {
    return {match_of(readings, TopicId::kReadings, shape), match_of(fused_reader, TopicId::kFused, shape)};
  }
  void publish_readings(WorldRole& world, const std::vector<std::string>& ids) {
    while (const auto r = world.take_readings()) {
      publish(readings, to_wire(*r, ids));
      outstanding.insert(r->demand);
    }
  }
  // Records every estimate that has arrived; true when one did.
  bool record_arrived(WorldRole& world, const std::vector<std::string>& ids, spdlog::logger& log) {
    bool any = false;
    while (auto f = fused.take([](const msg::FusedEstimate&) { return true; }, Clock::now(), [] { return false; })) {
      const FusedMessage message = from_wire(*f, ids);
      if (!outstanding.erase(message.demand)) {
        log.warn("ignored a fused estimate of demand instant {}, which has none outstanding", message.demand);
        continue;
      }
      for (const auto& [sensor, why] : message.rejected) log.warn("demand {}: {}'s measurement left out: {}", message.demand, ids[sensor], why);
      world.on_fused(message);
      any = true;
    }
    return any;
  }
  // Lockstep: publishes the readings the world took and waits for every estimate.
  void exchange(WorldRole& world, const std::vector<std::string>& ids, const AgentConfig& config, spdlog::logger& log) {
    publish_readings(world, ids);
    if (outstanding.empty()) return;
    const std::string what = "the data-fusion agent's estimate of demand instant " + std::to_string(*outstanding.begin());
    wait_until([&] { record_arrived(world, ids, log); return outstanding.empty(); }, arrivals, config, what);
  }
  // Real time, at the end: waits up to `grace` for the estimates still on their way.
  void drain(WorldRole& world, const std::vector<std::string>& ids, Clock::duration grace, spdlog::logger& log) {
    const auto until = Clock::now() + grace;
    for (;;) {
      const std::uint64_t seen = arrivals.rings();
      record_arrived(world, ids, log);
      if (outstanding.empty() || Clock::now() >= until) break;
      arrivals.wait(seen, until);
    }
    if (!outstanding.empty()) log.warn("{} demand instant(s) got no fused estimate in time", outstanding.size());
  }
};

// Why the world refuses a decision from the network, or nothing: malformed (an unknown sensor,
// a sensor with two tasks or none, ...) or refused by WorldRole::refusal against the latest
// round ticked. Thread-safe: the reader's listener screens every decision with it.
std::optional<std::string> decision_refusal(const msg::Decision& wire, const WorldRole& world,
                                            std::uint32_t latest_round, const std::vector<std::string>& ids,
                                            int dimension) {
  try {
    const auto why = world.refusal(from_wire(wire, ids, dimension), latest_round);
    return why ? std::optional("it " + *why) : std::nullopt;
  } catch (const ArgusError& e) {
    return std::string(e.what());
  }
}

// Lockstep: the decision for `round`, waiting until the agent's timeout from now. Decisions of
// earlier rounds (a dispatcher's resend after a lost peer came back) are dropped without
// moving the deadline; refused ones never got into the inbox (decision_refusal).
std::pair<msg::Decision, DecisionMessage> take_decision(Inbox<msg::Decision>& decisions, std::uint32_t round,
                                                        const std::vector<std::string>& ids, const Scenario& scenario,
                                                        const AgentConfig& config, const std::vector<Match>* peers) {
  const std::string what = std::string(agent_based(scenario, config) ? "the judge's" : "the coordinator's") +
                           " decision for round " + std::to_string(round);
  const auto deadline = Clock::now() + config.timeout;
  for (;;) {
    const msg::Decision wire =
        take_or_throw<msg::Decision>(decisions, [](const msg::Decision&) { return true; }, config, what, peers, deadline);
    if (wire.round() < round) continue;  // a resend of an earlier round's
    return {wire, from_wire(wire, ids, scenario.dimension)};  // screened as it came
  }
}

// Real time: simulated time follows the wall clock from the first event; a tick goes out at
// each event whatever the agents are doing, and decisions are applied when they arrive.
std::uint32_t run_world_in_real_time(WorldRole& world, const TickWriters& ticks, Inbox<msg::Decision>& decisions,
                                     DataWriter* in_force, FusionLink& fusion, MonitorFeed& monitor,
                                     const std::vector<std::string>& ids, const Scenario& scenario,
                                     const AgentConfig& config, spdlog::logger& log) {
  const auto start = Clock::now();
  const double t0 = world.next_event_time();
  std::uint32_t rounds = 0, applied = 0, stale = 0;
  auto apply_arrived = [&] {
    while (auto d = decisions.take([](const msg::Decision&) { return true; }, Clock::now(), config.stop)) {
      const bool taken = world.offer_decision(from_wire(*d, ids, scenario.dimension));  // screened as it came
      monitor.monitor().decided(d->round(), Clock::now());
      if (taken && in_force) publish(in_force, *d);
      (taken ? applied : stale) += 1;
    }
  };
  for (;;) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(world.next_event_time() - t0));
    // Until the event is due, applying decisions and recording estimates as they arrive (each
    // rings the doorbell, and so does the stop request).
    for (;;) {
      const std::uint64_t seen = fusion.arrivals.rings();
      apply_arrived();
      fusion.record_arrived(world, ids, log);
      if (Clock::now() >= due) break;
      if (config.stop()) throw ArgusError("stopped during the run");
      fusion.arrivals.wait(seen, due);
    }
    const auto tick = world.tick_without_waiting();
    // The tick first: the round's decision has a deadline, the readings' estimate does not.
    if (tick) {
      ticks.publish_tick(to_wire(*tick));
      monitor.monitor().ticked(tick->round, tick->time, Clock::now());
      monitor.publish(world);
    }
    fusion.publish_readings(world, ids);
    if (!tick) break;
    rounds = tick->round;
  }
  fusion.drain(world, ids, RoundWait(scenario, config).final_drain_budget(), log);
  log.info("real time: {} rounds, {} decisions applied, {} arrived too late", rounds, applied, stale);
  return rounds;
}

}  // namespace

// A run that cannot go on (a peer silent past --timeout, a stop request) keeps the demand
// instants served so far, marked incomplete with the reason, and tells the agents that end on
// the world's status that it is over.
void keep_what_was_recorded(WorldRole& world, DataWriter* status, const std::string& out_dir, const Scenario& scenario,
                            const AgentConfig& config, const std::string& why, spdlog::logger& log) {
  EpisodeResult partial = world.result();
  partial.ended_early = why;
  write_results(out_dir, scenario, {partial}, config.seed);
  log.error("the run ended early ({}); the {} demand instant(s) recorded until then are in {}/{}", why,
            partial.demands.size(), out_dir, config.system);
  announce(status, "world", msg::AGENT_ENDING);
  announce(status, "world", msg::AGENT_FINISHED);
}

// Waits until every agent of the run has said it is ready, refusing one that speaks another
// protocol version.
void wait_for_every_agent(Inbox<msg::AgentStatus>& statuses, const Scenario& scenario, const SystemSpec& system,
                          const std::string& run, const AgentConfig& config, StartupTiming& startup,
                          spdlog::logger& log) {
  std::set<std::string> ready;
  std::vector<std::string> agents = peers_of(scenario, system);
  agents.insert(agents.end(), config.also_wait_for.begin(), config.also_wait_for.end());
  for (const std::string& agent : agents) {
    while (!ready.count(agent)) {
      const msg::AgentStatus s = take_or_throw<msg::AgentStatus>(
          statuses, [](const msg::AgentStatus& m) { return m.state() == msg::AGENT_READY; }, config,
          "the " + agent + " agent to report ready for run " + run);
      check_protocol(s);
      ready.insert(s.agent());
      startup.last_ready = s.agent();
      log.info("{} is ready", s.agent());
    }
  }
}

void run_world(const Scenario& scenario, const AgentConfig& config, const std::string& out_dir, spdlog::logger& log) {
  const SystemSpec& system = scenario.system(config.system);
  const std::string run = run_id(scenario, config);
  const ClusterShape shape = shape_of(scenario, system);
  const std::vector<std::string> ids = sensor_ids(scenario);
  Doorbell arrivals;  // a decision or a fused estimate came
  WorldRole world(scenario, system, config.seed);
  // Decisions are screened as they come, against the latest round ticked: a bad one is refused
  // there with its sender named, and never queued (a flood of them cannot grow the world).
  Gate gate(log);
  std::atomic<std::uint32_t> latest_round{0};
  const std::string dispatcher = dispatcher_participant(scenario, config);
  Inbox<msg::Decision> decisions;
  decisions.ring_also(&arrivals);
  gate.guard<msg::Decision>(decisions, "a decision",
                            [&](const msg::Decision& wire, const eprosima::fastdds::dds::SampleInfo& info) -> std::optional<std::string> {
                              if (auto why = gate.not_spoken_by(info, dispatcher)) return why;
                              const auto why = decision_refusal(wire, world, latest_round.load(), ids, scenario.dimension);
                              if (why) return "round " + std::to_string(wire.round()) + ": " + *why;
                              return std::nullopt;
                            });
  Inbox<msg::AgentStatus> statuses;
  guard_statuses(gate, statuses);
  FusionLink fusion(arrivals, gate, ids);
  Node node(config.domain, "argus-world", config.profile, run_partition(run), config.security);
  gate.attach(node);
  DataWriter* ticks = node.writer<msg::TickPubSubType>(TopicId::kTick);
  DataWriter* plan_ticks = node.writer<msg::TickPubSubType>(TopicId::kPlanTick);
  // Every observation a tick carries, kept for the run: a tracker that joins late catches up.
  DataWriter* observations = node.writer<msg::ObservedPositionPubSubType>(TopicId::kObservation);
  DataWriter* status = world_status_writer(node);
  DataReader* decision_reader = node.reader<msg::DecisionPubSubType>(TopicId::kDecision, &decisions);
  // The decision in force, for a judge that joins mid-run (no judge, no copy).
  DataWriter* in_force = writes(AgentRole::kWorld, TopicId::kInForce, shape) ? node.writer<msg::DecisionPubSubType>(TopicId::kInForce) : nullptr;
  node.reader<msg::AgentStatusPubSubType>(TopicId::kAgentStatus, &statuses);
  fusion.attach(node);
  MonitorFeed monitor(node.writer<msg::MonitorPubSubType>(TopicId::kMonitor), scenario, log);
  announce(status, "world", msg::AGENT_STARTING);

  StartupTiming startup;
  wait_for_every_agent(statuses, scenario, system, run, config, startup, log);
  startup.all_ready_s = seconds_since_process_start();
  std::vector<Match> needed = fusion.matches(shape);
  needed.insert(needed.end(), {match_of(ticks, TopicId::kTick, shape), match_of(plan_ticks, TopicId::kPlanTick, shape),
                               match_of(decision_reader, TopicId::kDecision, shape)});
  wait_for_matches(needed, config, "every agent to match the tick, decision, readings and fused-estimate topics");
  startup.matched_s = seconds_since_process_start();
  log.info("every agent ready {:.2f} s and matched {:.2f} s after the world started (last ready: {})", startup.all_ready_s,
           startup.matched_s, startup.last_ready);

  const TickWriters tick_writers{ticks, plan_ticks, observations, &latest_round};
  std::uint32_t rounds = 0;
  RoundLatencies latencies_us;  // tick published -> decision taken
  std::set<std::uint32_t> plan_rounds;
  try {
    if (config.clock == ClockMode::kRealtime) {
      rounds =
          run_world_in_real_time(world, tick_writers, decisions, in_force, fusion, monitor, ids, scenario, config, log);
    }
    while (config.clock == ClockMode::kLockstep) {
      auto tick = world.next_tick();
      fusion.exchange(world, ids, config, log);
      if (!tick) break;
      // As in one process: the fix of the instant this tick serviced goes with it.
      world.attach_fix(*tick);
      const auto sent = Clock::now();
      tick_writers.publish_tick(to_wire(*tick));
      const auto [wire, decision] = take_decision(decisions, tick->round, ids, scenario, config, &needed);
      latencies_us[tick->round] = std::chrono::duration<double, std::micro>(Clock::now() - sent).count();
      if (tick->action == RoundAction::kPlan) plan_rounds.insert(tick->round);
      world.on_decision(decision);
      if (in_force) publish(in_force, wire);
      monitor.monitor().ticked(tick->round, tick->time, sent);
      monitor.monitor().decided(tick->round, latencies_us[tick->round]);
      monitor.publish(world);
      rounds = tick->round;
    }
  } catch (const ArgusError& e) {
    keep_what_was_recorded(world, status, out_dir, scenario, config, e.what(), log);
    throw;
  }
  TickMessage finish;
  finish.round = rounds + 1;
  finish.action = RoundAction::kFinish;
  publish_round(ticks, plan_ticks, to_wire(finish), msg::ROUND_FINISH);
  announce(status, "world", msg::AGENT_ENDING);
  write_results(out_dir, scenario, {world.result()}, config.seed);
  try {
    write_round_timing(std::filesystem::path(out_dir) / config.system / "timing.json", latencies_us,
                       decision_to_every_sensor(statuses, scenario, system, config), plan_rounds, startup);
  } catch (const ArgusError& e) {
    // Wall-clock figures beside the results: without them the run is still whole.
    log.warn("{}", e.what());
  }
  log.info("run {} done: {} rounds, results in {}", run, rounds, out_dir);
  announce(status, "world", msg::AGENT_FINISHED);
  // Let the FINISH tick reach both agents before the participant goes away.
  const eprosima::fastrtps::Duration_t timeout(static_cast<double>(config.timeout.count()) / 1000.0);
  for (DataWriter* w : {ticks, plan_ticks})
    if (w->wait_for_acknowledgments(timeout) != ReturnCode_t::RETCODE_OK)
      throw ArgusError("timed out after " + std::to_string(config.timeout.count()) + " ms waiting for the agents to acknowledge the end of the run");
}

}  // namespace argus::dds
