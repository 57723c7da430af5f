#include "argus/dds/lockstep.hpp"

#include "argus/agents/agents.hpp"
#include "argus/agents/seed002_agents.hpp"
#include "argus/dds/convert.hpp"
#include "argus/dispatch/learned_dispatcher.hpp"
#include "argus/learn/policy.hpp"
#include "argus/dds/node.hpp"
#include "argus/scenario/yaml_field.hpp"
#include "argus/sim/output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <deque>
#include <map>
#include <mutex>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

namespace argus::dds {

namespace {

using Clock = std::chrono::steady_clock;

long long microseconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration_cast<std::chrono::microseconds>(to - from).count();
}

// steady_clock is CLOCK_MONOTONIC on Linux: one clock for every process of a host, so a
// latency measured across two processes there is meaningful (not across hosts).
std::uint64_t monotonic_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count());
}

// Microseconds since `published_ns` (a monotonic_ns() of this host).
long long age_us(std::uint64_t published_ns) {
  const std::uint64_t now = monotonic_ns();
  return static_cast<long long>((now - std::min(now, published_ns)) / 1000);
}

// Per round, the time from the tracker publishing the round's forecast to the round's decision
// arriving at this agent, taken in the listener, not when the agent's loop gets to it.
class DecisionArrivals final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit DecisionArrivals(std::string run) : run_(std::move(run)) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    msg::Decision d;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&d, &info) == ReturnCode_t::RETCODE_OK) {
      const std::uint64_t now = monotonic_ns();
      if (!info.valid_data || d.run() != run_ || d.forecast_published_ns() == 0 || now < d.forecast_published_ns()) continue;
      std::lock_guard lock(mutex_);
      latencies_us_.emplace(d.round(), static_cast<double>(now - d.forecast_published_ns()) / 1000.0);
    }
  }
  nlohmann::json latencies_us() {
    std::lock_guard lock(mutex_);
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [round, us] : latencies_us_) out[std::to_string(round)] = us;
    return out;
  }

 private:
  std::string run_;
  std::mutex mutex_;
  std::map<std::uint32_t, double> latencies_us_;
};
using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::DataWriter;

std::vector<std::string> sensor_ids(const Scenario& scenario) {
  std::vector<std::string> ids;
  for (const SensorSpec& s : scenario.sensors) ids.push_back(s.sensor.id);
  return ids;
}

void announce(DataWriter* status, const std::string& agent, const std::string& run, const std::string& state,
              const std::string& detail = "") {
  msg::AgentStatus s;
  s.agent(agent);
  s.run(run);
  s.state(state);
  s.detail(detail);
  publish(status, s);
}

// Waits until `ready()` holds, polling; throws `what` after the timeout.
void wait_until(const std::function<bool()>& ready, const AgentConfig& config, const std::string& what) {
  const auto deadline = Clock::now() + config.timeout;
  while (!ready()) {
    if (config.stop()) throw ArgusError("stopped while waiting: " + what);
    if (Clock::now() >= deadline)
      throw ArgusError("timed out after " + std::to_string(config.timeout.count()) + " ms waiting: " + what);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

template <typename T>
T take_or_throw(Inbox<T>& inbox, const std::function<bool(const T&)>& accept, const AgentConfig& config,
                const std::string& what) {
  auto sample = inbox.take(accept, Clock::now() + config.timeout, config.stop);
  if (!sample) {
    throw ArgusError((config.stop() ? "stopped while waiting for " : "timed out after " +
                      std::to_string(config.timeout.count()) + " ms waiting for ") + what);
  }
  return *sample;
}

// Drops messages of other runs sharing the domain, saying so once per message.
template <typename T>
void drop_foreign(Inbox<T>& inbox, const std::string& run, spdlog::logger& log, const char* topic) {
  const size_t dropped = inbox.discard([&](const T& m) { return m.run() != run; });
  if (dropped) log.warn("dropped {} {} message(s) of another run", dropped, topic);
}

double quantile(std::vector<double> us, double q) {
  if (us.empty()) return 0.0;
  std::sort(us.begin(), us.end());
  return us[std::min(us.size() - 1, static_cast<size_t>(q * static_cast<double>(us.size())))];
}

// For a system whose sensors are told to move: per round, forecast published -> decision received by
// every sensor agent (the slowest of them), from the latencies each reports when it finishes.
using RoundLatencies = std::map<std::uint32_t, double>;  // round -> microseconds

RoundLatencies decision_to_every_sensor(Inbox<msg::AgentStatus>& statuses, const Scenario& scenario,
                                        const SystemSpec& system, const std::string& run, const AgentConfig& config) {
  RoundLatencies slowest;
  if (system.dispatcher == DispatcherKind::kNonDispatching) return slowest;  // nobody is told to move
  for (const SensorSpec& s : scenario.sensors) {
    const std::string agent = "sensor:" + s.sensor.id;
    const auto done = statuses.take([&](const msg::AgentStatus& m) { return m.run() == run && m.agent() == agent && m.state() == "finished"; },
                                    Clock::now() + std::chrono::seconds(3), config.stop);
    if (!done) continue;  // a lost sensor agent reports nothing
    const nlohmann::json latencies = nlohmann::json::parse(done->detail());
    for (auto it = latencies.begin(); it != latencies.end(); ++it) {
      double& us = slowest[static_cast<std::uint32_t>(std::stoul(it.key()))];
      us = std::max(us, it.value().get<double>());
    }
  }
  return slowest;
}

// Median and p99 of the rounds `keep` says yes to, under `prefix` in `j`.
void add_quantiles(nlohmann::ordered_json& j, const std::string& prefix, const RoundLatencies& rounds,
                   const std::function<bool(std::uint32_t)>& keep) {
  std::vector<double> us;
  for (const auto& [round, value] : rounds)
    if (keep(round)) us.push_back(value);
  j[prefix + "rounds"] = us.size();
  j[prefix + "median_us"] = quantile(us, 0.5);
  j[prefix + "p99_us"] = quantile(us, 0.99);
}

// Wall-clock round latencies, beside (not inside) the result files: they differ from run to
// run, the results do not. Planning rounds, which carry the whole search, also on their own.
void write_round_timing(const std::filesystem::path& path, const RoundLatencies& world, const RoundLatencies& sensors,
                        const std::set<std::uint32_t>& plans) {
  const auto every = [](std::uint32_t) { return true; };
  const auto planning = [&](std::uint32_t round) { return plans.count(round) > 0; };
  nlohmann::ordered_json j;
  add_quantiles(j, "", world, every);
  double max_us = 0.0;
  for (const auto& [round, us] : world) max_us = std::max(max_us, us);
  j["max_us"] = max_us;
  add_quantiles(j, "plan_", world, planning);
  if (!sensors.empty()) {
    add_quantiles(j, "forecast_to_every_sensor_", sensors, every);
    add_quantiles(j, "forecast_to_every_sensor_plan_", sensors, planning);
  }
  std::ofstream(path) << j.dump(2) << "\n";
}

// The rounds as a dispatching agent hears them: the world's ticks and the tracker's forecasts.
// Declare it before the Node it attaches to: its inboxes must outlive the readers.
struct RoundFeed {
  Inbox<msg::Tick> ticks;
  Inbox<msg::Forecast> forecasts;
  DataReader* tick_reader = nullptr;
  DataReader* forecast_reader = nullptr;

  // Every round, or (plans_only) the PLAN and FINISH rounds alone.
  void attach(Node& node, bool plans_only = false) {
    tick_reader = node.reader(node.topic<msg::TickPubSubType>(plans_only ? kPlanTickTopic : kTickTopic),
                              Durability::kVolatile, &ticks);
    forecast_reader = node.reader(node.topic<msg::ForecastPubSubType>(plans_only ? kPlanForecastTopic : kForecastTopic),
                                  Durability::kVolatile, &forecasts);
  }
  bool connected() const { return matched(tick_reader) >= 1 && matched(forecast_reader) >= 1; }
};

// Real-time budgets, as shares of the demand spacing Δ counted from when an agent takes up
// the round: sensor agents deliberate for 10 %, the referee and the judge wait for first
// proposals until 20 %, the judge searches ranks until 40 %, so that a decision is out well
// before the demand instant even when the agents start the round late.
Clock::duration share_of_delta(const Scenario& scenario, double share) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(share * scenario.schedule.delta));
}

DataWriter* status_writer(Node& node) {
  return node.writer(node.topic<msg::AgentStatusPubSubType>(kStatusTopic), Durability::kTransientLocal);
}

// The run's next tick. Real time: an agent that has fallen behind skips replanning rounds a
// newer tick has overtaken (their decisions would arrive too late to matter); planning rounds
// it skips only when their forecast never comes (next_round).
msg::Tick next_tick(RoundFeed& feed, const std::string& run, const AgentConfig& config) {
  const auto ours = [&](const msg::Tick& m) { return m.run() == run; };
  msg::Tick wire = take_or_throw<msg::Tick>(feed.ticks, ours, config, "the world's next tick");
  while (config.clock == ClockMode::kRealtime && wire.action() == msg::REPLAN && feed.ticks.has(ours)) {
    const std::uint32_t skipped = wire.round();
    feed.forecasts.discard([&](const msg::Forecast& m) { return m.round() == skipped; });
    wire = take_or_throw<msg::Tick>(feed.ticks, ours, config, "the world's next tick");
  }
  return wire;
}

// Real time: the round's forecast, or nothing once a newer tick is there first (a tracker that
// was down and is catching up: the round will not matter any more).
std::optional<msg::Forecast> forecast_unless_overtaken(RoundFeed& feed, std::uint32_t round, const std::string& run,
                                                       const AgentConfig& config) {
  const auto its = [&](const msg::Forecast& m) { return m.run() == run && m.round() == round; };
  const auto newer_tick = [&](const msg::Tick& m) { return m.run() == run; };
  const auto deadline = Clock::now() + config.timeout;
  while (Clock::now() < deadline && !config.stop()) {
    if (auto f = feed.forecasts.take(its, Clock::now() + std::chrono::milliseconds(2), config.stop)) return f;
    if (feed.ticks.has(newer_tick)) return std::nullopt;
  }
  throw ArgusError((config.stop() ? "stopped while waiting for " : "timed out after " +
                    std::to_string(config.timeout.count()) + " ms waiting for ") +
                   std::string("the tracker's forecast for round ") + std::to_string(round));
}

// Waits for the tick of the next round and the tracker's forecast for it; nothing at the end.
std::optional<std::pair<TickMessage, ForecastMessage>> next_round(RoundFeed& feed, const Scenario& scenario,
                                                                  const std::string& run, const AgentConfig& config,
                                                                  spdlog::logger& log) {
  drop_foreign(feed.ticks, run, log, "tick");
  drop_foreign(feed.forecasts, run, log, "forecast");
  for (;;) {
    const TickMessage tick = from_wire(next_tick(feed, run, config), scenario.sensors.size());
    if (tick.action == RoundAction::kFinish) return std::nullopt;
    if (config.clock == ClockMode::kLockstep) {
      const msg::Forecast f = take_or_throw<msg::Forecast>(
          feed.forecasts, [&](const msg::Forecast& m) { return m.run() == run && m.round() == tick.round; }, config,
          "the tracker's forecast for round " + std::to_string(tick.round));
      return std::make_pair(tick, from_wire(f, scenario.dimension));
    }
    if (const auto f = forecast_unless_overtaken(feed, tick.round, run, config))
      return std::make_pair(tick, from_wire(*f, scenario.dimension));
    log.warn("round {}: no forecast before the next tick; round skipped", tick.round);
  }
}

}  // namespace

std::vector<std::string> peers_of(const Scenario& scenario, const SystemSpec& system) {
  std::vector<std::string> peers{"tracker"};
  const bool by_agents = system.dispatcher == DispatcherKind::kAgents;
  if (!by_agents) peers.push_back("coordinator");
  for (const SensorSpec& s : scenario.sensors) peers.push_back("sensor:" + s.sensor.id);
  if (by_agents) {
    peers.push_back("referee");
    peers.push_back("judge");
  }
  peers.push_back("fusion");
  return peers;
}

namespace {

// The end of the run as the world's status says it ("ending", then "finished"): the agents that
// take no ticks (the data-fusion agent, the sensor agents of a system not dispatched by
// agents) end on it.
bool world_finished(Inbox<msg::AgentStatus>& statuses, const std::string& run) {
  return statuses.has([&](const msg::AgentStatus& m) {
    return m.run() == run && m.agent() == "world" && (m.state() == "ending" || m.state() == "finished");
  });
}

bool agent_based(const Scenario& scenario, const AgentConfig& config) {
  return scenario.system(config.system).dispatcher == DispatcherKind::kAgents;
}

// Readers of every forecast: the coordinator or the judge.
int forecast_readers(const Scenario&, const AgentConfig&) { return 1; }
// Readers of the planning rounds' forecasts and ticks: seed 002's sensor agents and referee.
int plan_readers(const Scenario& scenario, const AgentConfig& config) {
  return agent_based(scenario, config) ? static_cast<int>(scenario.sensors.size()) + 1 : 0;
}

// Readers of every tick: the tracker and the coordinator or judge. The data-fusion agent and
// the sensor agents of a system not dispatched by agents take none: fewer processes to wake.
int tick_readers(const Scenario& scenario, const AgentConfig& config) { return forecast_readers(scenario, config) + 1; }

// A round's message on its topic, and on the planning rounds' topic too when it plans or ends
// the run.
template <typename Message>
void publish_round(DataWriter* every, DataWriter* plans, const Message& wire, msg::Action action) {
  publish(every, wire);
  if (action != msg::REPLAN) publish(plans, wire);
}

// The world's ticks: every round, the planning rounds again, and each observation a tick carries
// on the durable observation topic.
struct TickWriters {
  DataWriter* every = nullptr;
  DataWriter* plans = nullptr;
  DataWriter* observations = nullptr;

  void publish_tick(const msg::Tick& wire) const {
    if (wire.has_observation()) publish(observations, observation_of(wire));
    publish_round(every, plans, wire, wire.action());
  }
};

// Readers of the world's readings: every sensor agent and the data-fusion agent.
int readings_readers(const Scenario& scenario) { return static_cast<int>(scenario.sensors.size()) + 1; }

}  // namespace

namespace {

// The world's side of data fusion: it publishes the readings of each serviced demand instant
// and records the data-fusion agent's estimates. In lockstep it waits for each estimate before
// the run goes on, so the errors are part of the deterministic result; in real time it takes
// them as they come, and an instant whose estimate never arrives has no errors recorded.
// Declare it before the Node it attaches to: its inbox must outlive the reader.
struct FusionLink {
  Inbox<msg::FusedEstimate> fused;
  DataWriter* readings = nullptr;
  DataReader* fused_reader = nullptr;
  std::set<int> outstanding;  // demand instants published, estimate not yet in

  void attach(Node& node) {
    readings = node.writer(node.topic<msg::ReadingsPubSubType>(kReadingsTopic), Durability::kVolatile);
    fused_reader = node.reader(node.topic<msg::FusedEstimatePubSubType>(kFusedTopic), Durability::kVolatile, &fused);
  }
  bool connected(const Scenario& scenario) const {
    return matched(readings) >= readings_readers(scenario) && matched(fused_reader) >= 1;
  }
  void publish_readings(WorldAgent& world, const std::string& run, const std::vector<std::string>& ids) {
    while (const auto r = world.take_readings()) {
      publish(readings, to_wire(*r, run, ids));
      outstanding.insert(r->demand);
    }
  }
  // Records every estimate that has arrived; true when one did.
  bool record_arrived(WorldAgent& world, const std::string& run, const std::vector<std::string>& ids, spdlog::logger& log) {
    bool any = false;
    while (auto f = fused.take([&](const msg::FusedEstimate& m) { return m.run() == run; }, Clock::now(), [] { return false; })) {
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
  void exchange(WorldAgent& world, const std::string& run, const std::vector<std::string>& ids, const AgentConfig& config,
                spdlog::logger& log) {
    publish_readings(world, run, ids);
    if (outstanding.empty()) return;
    const std::string what = "the data-fusion agent's estimate of demand instant " + std::to_string(*outstanding.begin());
    wait_until([&] { record_arrived(world, run, ids, log); return outstanding.empty(); }, config, what);
  }
  // Real time, at the end: waits up to `grace` for the estimates still on their way.
  void drain(WorldAgent& world, const std::string& run, const std::vector<std::string>& ids, Clock::duration grace,
             spdlog::logger& log) {
    const auto until = Clock::now() + grace;
    while (!outstanding.empty() && Clock::now() < until) {
      fused.take([](const msg::FusedEstimate&) { return false; }, std::min(until, Clock::now() + std::chrono::milliseconds(2)),
                 [] { return false; });
      record_arrived(world, run, ids, log);
    }
    if (!outstanding.empty()) log.warn("{} demand instant(s) got no fused estimate in time", outstanding.size());
  }
};

// Real time: simulated time follows the wall clock from the first event; a tick goes out at
// each event whatever the agents are doing, and decisions are applied when they arrive.
std::uint32_t run_world_in_real_time(WorldAgent& world, const TickWriters& ticks, Inbox<msg::Decision>& decisions,
                                     DataWriter* in_force, FusionLink& fusion, const std::string& run,
                                     const std::vector<std::string>& ids, const Scenario& scenario, const AgentConfig& config,
                                     spdlog::logger& log) {
  const auto start = Clock::now();
  const double t0 = world.next_event_time();
  std::uint32_t rounds = 0, applied = 0, stale = 0;
  auto apply_arrived = [&] {
    while (auto d = decisions.take([&](const msg::Decision& m) { return m.run() == run; }, Clock::now(), config.stop)) {
      const bool taken = world.offer_decision(from_wire(*d, ids, scenario.dimension));
      if (taken) publish(in_force, *d);
      (taken ? applied : stale) += 1;
    }
  };
  for (;;) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(world.next_event_time() - t0));
    while (Clock::now() < due) {
      if (config.stop()) throw ArgusError("stopped during the run");
      decisions.take([](const msg::Decision&) { return false; }, std::min(due, Clock::now() + std::chrono::milliseconds(1)),
                     config.stop);  // sleep, waking for arrivals
      apply_arrived();
    }
    apply_arrived();
    fusion.record_arrived(world, run, ids, log);
    const auto tick = world.tick_without_waiting();
    fusion.publish_readings(world, run, ids);
    if (!tick) break;
    ticks.publish_tick(to_wire(*tick, run));
    rounds = tick->round;
  }
  fusion.drain(world, run, ids, share_of_delta(scenario, 1.0), log);
  log.info("real time: {} rounds, {} decisions applied, {} arrived too late", rounds, applied, stale);
  return rounds;
}

}  // namespace

std::string run_id(const Scenario& scenario, const AgentConfig& config) {
  return scenario.name + "/" + config.system + "/" + std::to_string(config.seed);
}

void run_world(const Scenario& scenario, const AgentConfig& config, const std::string& out_dir, spdlog::logger& log) {
  const SystemSpec& system = scenario.system(config.system);
  const std::string run = run_id(scenario, config);
  const std::vector<std::string> ids = sensor_ids(scenario);
  Inbox<msg::Decision> decisions;
  Inbox<msg::AgentStatus> statuses;
  FusionLink fusion;
  Node node(config.domain, "argus-world", config.profile);
  DataWriter* ticks = node.writer(node.topic<msg::TickPubSubType>(kTickTopic), Durability::kVolatile);
  DataWriter* plan_ticks = node.writer(node.topic<msg::TickPubSubType>(kPlanTickTopic), Durability::kVolatile);
  // Every observation a tick carries, kept for the run: a tracker that joins late catches up.
  DataWriter* observations = node.writer(node.topic<msg::ObservedPositionPubSubType>(kObservationTopic), Durability::kDurableHistory);
  DataWriter* status = status_writer(node);
  DataReader* decision_reader = node.reader(node.topic<msg::DecisionPubSubType>(kDecisionTopic), Durability::kVolatile, &decisions);
  DataWriter* in_force = node.writer(node.topic<msg::DecisionPubSubType>(kInForceTopic), Durability::kTransientLocal);
  node.reader(node.topic<msg::AgentStatusPubSubType>(kStatusTopic), Durability::kTransientLocal, &statuses);
  fusion.attach(node);
  announce(status, "world", run, "starting");

  std::set<std::string> ready;
  for (const std::string& agent : peers_of(scenario, system)) {
    while (!ready.count(agent)) {
      const msg::AgentStatus s = take_or_throw<msg::AgentStatus>(
          statuses, [&](const msg::AgentStatus& m) { return m.run() == run && m.state() == "ready"; }, config,
          "the " + agent + " agent to report ready for run " + run);
      ready.insert(s.agent());
      log.info("{} is ready", s.agent());
    }
  }
  const int readers = tick_readers(scenario, config);
  const int planners = plan_readers(scenario, config);
  wait_until([&] {
    return matched(ticks) >= readers && matched(plan_ticks) >= planners && matched(decision_reader) >= 1 &&
           fusion.connected(scenario);
  }, config,
             "every agent to match the tick, decision, readings and fused-estimate topics");

  const TickWriters tick_writers{ticks, plan_ticks, observations};
  WorldAgent world(scenario, system, config.seed);
  std::uint32_t rounds = 0;
  RoundLatencies latencies_us;  // tick published -> decision taken
  std::set<std::uint32_t> plan_rounds;
  if (config.clock == ClockMode::kRealtime) {
    rounds = run_world_in_real_time(world, tick_writers, decisions, in_force, fusion, run, ids, scenario, config, log);
  }
  while (config.clock == ClockMode::kLockstep) {
    const auto tick = world.next_tick();
    fusion.exchange(world, run, ids, config, log);
    if (!tick) break;
    const auto sent = Clock::now();
    tick_writers.publish_tick(to_wire(*tick, run));
    drop_foreign(decisions, run, log, "decision");
    const msg::Decision d = take_or_throw<msg::Decision>(
        decisions, [&](const msg::Decision& m) { return m.run() == run && m.round() == tick->round; }, config,
        std::string(agent_based(scenario, config) ? "the judge's" : "the coordinator's") + " decision for round " +
            std::to_string(tick->round));
    latencies_us[tick->round] = std::chrono::duration<double, std::micro>(Clock::now() - sent).count();
    if (tick->action == RoundAction::kPlan) plan_rounds.insert(tick->round);
    world.on_decision(from_wire(d, ids, scenario.dimension));
    publish(in_force, d);
    rounds = tick->round;
  }
  TickMessage finish;
  finish.round = rounds + 1;
  finish.action = RoundAction::kFinish;
  publish_round(ticks, plan_ticks, to_wire(finish, run), msg::FINISH);
  announce(status, "world", run, "ending");
  write_results(out_dir, scenario, {world.result()}, config.seed);
  write_round_timing(std::filesystem::path(out_dir) / config.system / "timing.json", latencies_us,
                     decision_to_every_sensor(statuses, scenario, system, run, config), plan_rounds);
  log.info("run {} done: {} rounds, results in {}", run, rounds, out_dir);
  announce(status, "world", run, "finished");
  // Let the FINISH tick reach both agents before the participant goes away.
  const auto acknowledged = [](DataWriter* w) {
    return w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 10000000)) == ReturnCode_t::RETCODE_OK;
  };
  wait_until([&] { return acknowledged(ticks) && acknowledged(plan_ticks); },
             config, "the agents to acknowledge the end of the run");
}

void run_tracker(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log) {
  const std::string run = run_id(scenario, config);
  Inbox<msg::Tick> ticks;
  Inbox<msg::ObservedPosition> history;
  Node node(config.domain, "argus-tracker", config.profile);
  DataWriter* forecasts = node.writer(node.topic<msg::ForecastPubSubType>(kForecastTopic), Durability::kVolatile);
  DataWriter* plan_forecasts = node.writer(node.topic<msg::ForecastPubSubType>(kPlanForecastTopic), Durability::kVolatile);
  DataWriter* status = status_writer(node);
  DataReader* tick_reader = node.reader(node.topic<msg::TickPubSubType>(kTickTopic), Durability::kVolatile, &ticks);
  node.reader(node.topic<msg::ObservedPositionPubSubType>(kObservationTopic), Durability::kDurableHistory, &history);
  const int readers = forecast_readers(scenario, config), planners = plan_readers(scenario, config);
  wait_until([&] { return matched(forecasts) >= readers && matched(plan_forecasts) >= planners && matched(tick_reader) >= 1; }, config,
             "the dispatching agents and the world to match the forecast and tick topics");
  announce(status, "tracker", run, "ready");

  TrackerAgent tracker(scenario);
  for (;;) {
    drop_foreign(ticks, run, log, "tick");
    const msg::Tick wire = take_or_throw<msg::Tick>(ticks, [&](const msg::Tick& m) { return m.run() == run; }, config,
                                                    "the world's next tick");
    const TickMessage tick = from_wire(wire, scenario.sensors.size());
    if (tick.action == RoundAction::kFinish) break;
    // Catch up on the observations of the run before this tick (a tracker that joined late);
    // from the start of a run they are the ticks' own, already taken.
    while (const auto o = history.take([&](const msg::ObservedPosition& m) { return m.run() == run; }, Clock::now(), config.stop)) {
      try {
        const auto [time, position] = from_wire(*o);
        if (time < tick.time) tracker.observe(time, position);
      } catch (const ArgusError& e) {
        log.warn("{}: left out", e.what());
      }
    }
    ForecastMessage forecast = tracker.on_tick(tick);
    forecast.published_ns = monotonic_ns();
    publish_round(forecasts, plan_forecasts, to_wire(forecast, run), wire.action());
  }
  announce(status, "tracker", run, "finished");
  log.info("run {} done", run);
  forecasts->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  plan_forecasts->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

namespace {

// The heuristic's positioning over DDS (seed 000: the sensors position themselves, the
// coordinator supervises). Each batch of pose queries goes out as one PoseRequest; every sensor
// queried answers its own in one PoseOffer. Lockstep waits for every answer (within the
// timeout). Real time takes what has come by a tenth of the demand spacing: a sensor that has
// not answered keeps its pose with visibility 0, so it ranks last, and the decision names it.
class RemotePositioning {
 public:
  RemotePositioning(DataWriter* requests, Inbox<msg::PoseOffer>& offers, const Scenario& scenario,
                    const AgentConfig& config, std::string run)
      : requests_(requests), offers_(offers), scenario_(scenario), config_(config), ids_(sensor_ids(scenario)),
        run_(std::move(run)) {}

  void start_round(std::uint32_t round) {
    round_ = round;
    step_ = 0;
    left_out_.clear();
    offers_.discard([&](const msg::PoseOffer& m) { return m.run() != run_ || m.round() < round; });
  }
  const std::vector<std::pair<size_t, std::string>>& left_out() const { return left_out_; }

  std::vector<PoseChoice> ask(const std::vector<PoseQuery>& queries) {
    const std::uint32_t step = ++step_;
    publish(requests_, to_wire(queries, run_, round_, step, ids_));
    std::map<size_t, std::vector<size_t>> asked;  // sensor -> indices of its queries
    for (size_t q = 0; q < queries.size(); ++q) asked[queries[q].sensor].push_back(q);
    std::vector<PoseChoice> answers(queries.size());
    const auto deadline = Clock::now() + share_of_delta(scenario_, 0.1);
    for (const auto& [sensor, indices] : asked) {
      const auto theirs = [&](const msg::PoseOffer& m) {
        return m.run() == run_ && m.round() == round_ && m.step() == step && m.sensor() == ids_[sensor];
      };
      // Lockstep never drops a live agent's answer: a silent one fails the run after the timeout.
      const auto offer = config_.clock == ClockMode::kRealtime
                             ? offers_.take(theirs, deadline, config_.stop)
                             : take_or_throw<msg::PoseOffer>(offers_, theirs, config_, "sensor " + ids_[sensor] +
                                                                 "'s pose offer for round " + std::to_string(round_));
      std::vector<PoseChoice> got;
      std::string why = offer ? "" : "no pose offer by the deadline";
      if (offer) {
        try {
          got = from_wire(*offer, indices.size());
        } catch (const ArgusError& e) {
          why = std::string("malformed pose offer: ") + e.what();
        }
      }
      for (size_t k = 0; k < indices.size(); ++k) {
        const PoseQuery& q = queries[indices[k]];
        answers[indices[k]] = got.empty() ? PoseChoice{{q.from.u, 0.0, q.from.alpha}, 0.0} : got[k];
      }
      const bool named = std::any_of(left_out_.begin(), left_out_.end(), [&](const auto& l) { return l.first == sensor; });
      if (!why.empty() && !named) left_out_.emplace_back(sensor, why);  // once per round
    }
    return answers;
  }

 private:
  DataWriter* requests_;
  Inbox<msg::PoseOffer>& offers_;
  const Scenario& scenario_;
  const AgentConfig& config_;
  std::vector<std::string> ids_;
  std::string run_;
  std::uint32_t round_ = 0;
  std::uint32_t step_ = 0;
  std::vector<std::pair<size_t, std::string>> left_out_;
};

}  // namespace

void run_coordinator(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log) {
  const SystemSpec& system = scenario.system(config.system);
  const std::string run = run_id(scenario, config);
  const std::vector<std::string> ids = sensor_ids(scenario);
  RoundFeed feed;
  Inbox<msg::PoseOffer> offers;
  Node node(config.domain, "argus-coordinator", config.profile);
  DataWriter* decisions = node.writer(node.topic<msg::DecisionPubSubType>(kDecisionTopic), Durability::kVolatile);
  DataWriter* status = status_writer(node);
  feed.attach(node);
  DataWriter* requests = node.writer(node.topic<msg::PoseRequestPubSubType>(kPoseRequestTopic), Durability::kVolatile);
  DataReader* offer_reader = node.reader(node.topic<msg::PoseOfferPubSubType>(kPoseOfferTopic), Durability::kVolatile, &offers);
  // Only the heuristic positions through the sensor agents; the non-dispatching baseline asks nothing.
  const int sensors = system.dispatcher == DispatcherKind::kHeuristic ? static_cast<int>(ids.size()) : 0;
  wait_until([&] {
    return matched(decisions) >= 1 && feed.connected() && matched(requests) >= sensors && matched(offer_reader) >= sensors;
  }, config, "the world, tracker and every sensor agent to match the coordinator's topics");
  announce(status, "coordinator", run, "ready");

  RemotePositioning positioning(requests, offers, scenario, config, run);
  CoordinatorAgent coordinator(scenario, system, [&](const std::vector<PoseQuery>& q) { return positioning.ask(q); });
  while (const auto round = next_round(feed, scenario, run, config, log)) {
    positioning.start_round(round->first.round);
    DecisionMessage decision = coordinator.on_round(round->first, round->second);
    for (const auto& [sensor, why] : positioning.left_out()) log.warn("round {}: {} left out: {}", decision.round, ids[sensor], why);
    decision.left_out = positioning.left_out();
    decision.forecast_published_ns = round->second.published_ns;
    publish(decisions, to_wire(decision, run, ids));
  }
  announce(status, "coordinator", run, "finished");
  log.info("run {} done", run);
  decisions->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

namespace {

size_t sensor_index(const Scenario& scenario, const std::string& id) {
  for (size_t j = 0; j < scenario.sensors.size(); ++j)
    if (scenario.sensors[j].sensor.id == id) return j;
  throw ScenarioError(scenario.source + ": sensors: no sensor with id '" + id + "'");
}

}  // namespace

namespace {

// A sensor agent's measurement duty, on a thread of its own so that it answers whatever the
// round loop is doing: each reading of this sensor, turned into the world frame from the
// sensor's pose, goes to the data-fusion agent. Declare it after the Node: it publishes
// through the node's writer until it is destroyed.
class MeasurementRelay {
 public:
  MeasurementRelay(Inbox<msg::Readings>& readings, DataWriter* out, const Scenario& scenario, const AgentConfig& config,
                   size_t me, std::string run, spdlog::logger& log)
      : readings_(readings), out_(out), sensor_(scenario.sensors[me].sensor), dimension_(scenario.dimension), me_(me),
        ids_(sensor_ids(scenario)), run_(std::move(run)), config_(config), log_(log), thread_([this] { loop(); }) {}
  ~MeasurementRelay() {
    done_ = true;
    thread_.join();
  }
  // When the world's readings last arrived (steady-clock ticks).
  Clock::time_point last_readings() const { return Clock::time_point(Clock::duration(last_.load())); }

 private:
  void loop() {
    const auto stop = [this] { return done_.load() || config_.stop(); };
    while (!stop()) {
      const auto r = readings_.take([&](const msg::Readings& m) { return m.run() == run_; },
                                    Clock::now() + std::chrono::milliseconds(20), stop);
      if (!r) continue;
      last_ = Clock::now().time_since_epoch().count();
      relay(*r);
    }
  }
  void relay(const msg::Readings& wire) {
    try {
      for (const Reading& reading : from_wire(wire, ids_).readings)
        if (reading.sensor == me_) publish(out_, to_wire(to_world(sensor_, dimension_, reading), run_, ids_));
    } catch (const ArgusError& e) {
      log_.error("readings of demand instant {} left unanswered: {}", wire.demand(), e.what());
    }
  }

  Inbox<msg::Readings>& readings_;
  DataWriter* out_;
  RailSensor sensor_;
  int dimension_;
  size_t me_;
  std::vector<std::string> ids_;
  std::string run_;
  const AgentConfig& config_;
  spdlog::logger& log_;
  std::atomic<bool> done_{false};
  std::atomic<Clock::rep> last_{Clock::now().time_since_epoch().count()};
  std::thread thread_;
};

// Ranks 1..`count` of the agent's last deliberation, or up to its last rank, whose `exhausted`
// message tells the judge there is no more.
void publish_unasked_ranks(const SensorAgent& agent, DataWriter* proposals, size_t count, const std::string& sensor_id,
                           const std::string& run, std::uint32_t round) {
  for (size_t rank = 1; rank <= count; ++rank) {
    const ServicePlan* plan = agent.ranked(rank);
    publish(proposals, to_wire(plan, sensor_id, run, round, static_cast<std::uint32_t>(rank)));
    if (!plan) return;
  }
}

// Seed 002's sensor agent between its proposals and the next tick: the endpoints it serves
// the judge through, and the doorbell its rank-request and tick inboxes both ring.
struct ProposerLink {
  RoundFeed& feed;
  Inbox<msg::RankRequest>& requests;
  Doorbell& request_or_tick;
  DataWriter* proposals;
};

// Answers the judge's requests for deeper ranks of `round` until the world's next tick is there.
void serve_rank_requests(const SensorAgent& agent, ProposerLink& link, std::uint32_t round, const AgentConfig& config,
                         const std::string& sensor_id, const std::string& run, spdlog::logger& log) {
  const auto mine = [&](const msg::RankRequest& r) { return r.run() == run && r.sensor() == sensor_id; };
  const auto next_tick_queued = [&](const msg::Tick& m) { return m.run() == run; };
  const auto deadline = Clock::now() + config.timeout;
  for (;;) {
    const std::uint64_t seen = link.request_or_tick.rings();
    if (link.feed.ticks.has(next_tick_queued)) return;
    if (Clock::now() >= deadline) throw ArgusError("timed out after the proposals of round " + std::to_string(round));
    if (config.stop()) throw ArgusError("stopped while serving round " + std::to_string(round));
    const auto request = link.requests.take(mine, Clock::now(), config.stop);
    if (!request) {
      link.request_or_tick.wait(seen, std::min(deadline, Clock::now() + std::chrono::milliseconds(50)));
      continue;
    }
    if (request->round() != round) {
      log.warn("ignored a rank request for round {} during round {}", request->round(), round);
      continue;
    }
    publish(link.proposals, to_wire(agent.ranked(request->rank()), sensor_id, run, round, request->rank()));
  }
}

// Seed 002's part of a sensor agent: deliberates on each planning round, offers its first-ranked
// plans and answers the judge's requests for deeper ranks until the world moves on.
void propose_until_finished(SensorAgent& agent, ProposerLink& link, const Scenario& scenario, const AgentConfig& config,
                            const std::string& sensor_id, const std::string& run, spdlog::logger& log) {
  const size_t unasked_ranks = scenario.system(config.system).agents.unasked_ranks;
  while (const auto round = next_round(link.feed, scenario, run, config, log)) {
    const auto& [tick, forecast] = *round;
    if (tick.action != RoundAction::kPlan) continue;
    const auto taken_up = Clock::now();
    const long long forecast_age_us = age_us(forecast.published_ns);
    if (config.clock == ClockMode::kRealtime) agent.deliberate(tick, forecast, deadline_after(share_of_delta(scenario, 0.1)));
    else agent.deliberate(tick, forecast);
    const auto deliberated = Clock::now();
    publish_unasked_ranks(agent, link.proposals, unasked_ranks, sensor_id, run, tick.round);
    log.debug("round {}: forecast {} us old when taken up, deliberated in {} us, proposals out in {} us", tick.round,
              forecast_age_us, microseconds(taken_up, deliberated), microseconds(deliberated, Clock::now()));
    serve_rank_requests(agent, link, tick.round, config, sensor_id, run, log);
  }
}

// A sensor agent of a system not dispatched by agents takes no ticks and no forecasts: it
// answers the heuristic coordinator's pose queries about its sensor (seed 000's positioning;
// none under the non-dispatching baseline) and measures (MeasurementRelay) until the world
// says the run is over. It gives up after `--timeout` without a word from the coordinator or
// the world.
void position_until_finished(const SensorCell& cell, const PoseSearchOptions& search, Inbox<msg::AgentStatus>& statuses,
                             Inbox<msg::PoseRequest>& requests, DataWriter* offers, const MeasurementRelay& relay,
                             size_t me, ActionChooser* policy, const Scenario& scenario, const AgentConfig& config,
                             const std::string& run, spdlog::logger& log) {
  const std::vector<std::string> ids = sensor_ids(scenario);
  auto last_request = Clock::now();
  while (!world_finished(statuses, run)) {
    if (Clock::now() - std::max(last_request, relay.last_readings()) > config.timeout)
      throw ArgusError("timed out after " + std::to_string(config.timeout.count()) +
                       " ms without a pose request or a reading from the world");
    const auto request = requests.take([&](const msg::PoseRequest& m) { return m.run() == run; },
                                       Clock::now() + std::chrono::milliseconds(5), config.stop);
    if (config.stop()) throw ArgusError("stopped while serving pose requests");
    if (!request) continue;
    last_request = Clock::now();
    std::vector<PoseChoice> answers;
    try {
      for (const PoseQuery& q : from_wire(*request, ids)) {
        if (q.sensor != me) continue;
        if (q.learned && !policy) throw ArgusError("a learned query, and this system has no learned policy");
        answers.push_back(q.learned ? answer_learned_query(cell, *policy, q) : answer_pose_query(cell, search, q));
      }
    } catch (const ArgusError& e) {
      log.warn("pose request of round {} turned away: {}", request->round(), e.what());
      continue;
    }
    if (!answers.empty()) publish(offers, to_wire(answers, ids[me], run, request->round(), request->step()));
  }
}

}  // namespace

void run_sensor(const Scenario& scenario, const AgentConfig& config, const std::string& sensor_id, spdlog::logger& log) {
  const size_t me = sensor_index(scenario, sensor_id);
  const SystemSpec& system = scenario.system(config.system);
  const bool by_agents = system.dispatcher == DispatcherKind::kAgents;
  const bool heuristic = system.dispatcher == DispatcherKind::kHeuristic;
  std::optional<SensorAgent> agent;
  if (by_agents) agent.emplace(scenario, system, me);
  const std::string run = run_id(scenario, config);
  const std::string name = "sensor:" + sensor_id;
  RoundFeed feed;
  Inbox<msg::RankRequest> requests;
  Doorbell request_or_tick;  // between rounds a sensor agent waits for either
  requests.ring_also(&request_or_tick);
  feed.ticks.ring_also(&request_or_tick);
  Inbox<msg::PoseRequest> pose_requests;
  Inbox<msg::Readings> readings;
  Inbox<msg::AgentStatus> statuses;
  DecisionArrivals arrivals(run);
  Node node(config.domain, "argus-sensor-" + sensor_id, config.profile);
  DataWriter* measurements = node.writer(node.topic<msg::MeasurementPubSubType>(kMeasurementTopic), Durability::kVolatile);
  DataWriter* status = status_writer(node);
  node.reader(node.topic<msg::AgentStatusPubSubType>(kStatusTopic), Durability::kTransientLocal, &statuses);
  DataReader* readings_reader = node.reader(node.topic<msg::ReadingsPubSubType>(kReadingsTopic), Durability::kVolatile, &readings);
  // When each round's decision reaches this sensor agent (the decision-round benchmark).
  node.reader(node.topic<msg::DecisionPubSubType>(kDecisionTopic), Durability::kVolatile, &arrivals);
  DataWriter* proposals = nullptr;
  DataReader* request_reader = nullptr;
  DataWriter* pose_offers = nullptr;
  DataReader* pose_request_reader = nullptr;
  if (by_agents) {
    // Seed 002's sensor agent deliberates on the planning rounds itself: it takes their ticks and forecasts.
    feed.attach(node, /*plans_only=*/true);
    proposals = node.writer(node.topic<msg::ProposalPubSubType>(kProposalTopic), Durability::kVolatile);
    request_reader = node.reader(node.topic<msg::RankRequestPubSubType>(kRankRequestTopic), Durability::kVolatile, &requests);
  }
  if (heuristic) {
    pose_offers = node.writer(node.topic<msg::PoseOfferPubSubType>(kPoseOfferTopic), Durability::kVolatile);
    pose_request_reader =
        node.reader(node.topic<msg::PoseRequestPubSubType>(kPoseRequestTopic), Durability::kVolatile, &pose_requests);
  }
  wait_until([&] {
    const bool fusion_ok = matched(measurements) >= 1 && matched(readings_reader) >= 1;
    const bool coordinator_ok = !heuristic || (matched(pose_offers) >= 1 && matched(pose_request_reader) >= 1);
    const bool agents_ok = !by_agents || (feed.connected() && matched(proposals) >= 2 && matched(request_reader) >= 1);
    return fusion_ok && coordinator_ok && agents_ok;
  }, config, "the world, data-fusion agent" + std::string(by_agents ? ", tracker, referee and judge" : heuristic ? " and coordinator" : "") +
             " to match " + name + "'s topics");
  MeasurementRelay relay(readings, measurements, scenario, config, me, run, log);
  announce(status, name, run, "ready");

  if (by_agents) {
    ProposerLink link{feed, requests, request_or_tick, proposals};
    propose_until_finished(*agent, link, scenario, config, sensor_id, run, log);
  } else {
    const SensorCell cell = make_cell(scenario, system);
    // Seed 003: this sensor's own copy of the learned policy picks its actions.
    std::unique_ptr<GreedyChooser> policy;
    if (system.positioning == Positioning::kLearned)
      policy = std::make_unique<GreedyChooser>(std::make_shared<const QFunction>(load_rail_policy(system.policy).q));
    position_until_finished(cell, scenario.dispatch.search, statuses, pose_requests, pose_offers, relay, me, policy.get(),
                            scenario, config, run, log);
  }
  // Forecast published -> decision received here, per round, for the world's timing file.
  announce(status, name, run, "finished", arrivals.latencies_us().dump());
  log.info("run {} done", run);
  measurements->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  if (proposals) proposals->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  if (pose_offers) pose_offers->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

namespace {

struct FirstProposals {
  std::vector<std::optional<ServicePlan>> plans;           // one per sensor
  std::vector<std::pair<size_t, std::string>> left_out;    // real time: who missed the deadline
};

// The first-ranked proposal of every sensor for `round`. In lockstep every sensor must answer
// (within the timeout); in real time whoever has not answered by `deadline` is left out.
FirstProposals first_proposals(Inbox<msg::Proposal>& inbox, const Scenario& scenario, const std::string& run,
                               std::uint32_t round, size_t instants, const AgentConfig& config,
                               Clock::time_point deadline) {
  FirstProposals first;
  first.plans.resize(scenario.sensors.size());
  for (size_t j = 0; j < first.plans.size(); ++j) {
    const std::string& id = scenario.sensors[j].sensor.id;
    const auto mine = [&](const msg::Proposal& m) { return m.run() == run && m.round() == round && m.sensor() == id && m.rank() == 1; };
    std::optional<msg::Proposal> p;
    if (config.clock == ClockMode::kRealtime) {
      p = inbox.take(mine, deadline, config.stop);
      if (!p) {
        first.left_out.emplace_back(j, "no proposal by the deadline");
        continue;
      }
    } else {
      // Lockstep never drops a live agent's answer: a silent one fails the run after the timeout.
      p = take_or_throw<msg::Proposal>(inbox, mine, config, "sensor " + id + "'s first-ranked proposal for round " +
                                                               std::to_string(round));
    }
    try {
      first.plans[j] = from_wire(*p, j, instants);
    } catch (const ArgusError& e) {
      first.left_out.emplace_back(j, std::string("malformed proposal: ") + e.what());
    }
  }
  return first;
}

// A judge started mid-run (its first round is not the run's first) takes up the decision the
// world has in force, so that it replans what the judge before it planned. The durable sample
// follows the match by a moment: it waits for it up to `patience`; without it, it lets
// replanning rounds pass (the world keeps its plan) until it plans.
void resume_from_in_force(JudgeAgent& judge, Latest<msg::Decision>& in_force, const std::vector<std::string>& ids,
                          int dimension, std::uint32_t round, Clock::duration patience, spdlog::logger& log) {
  if (round <= 1) return;  // the run's start: nothing is in force
  const auto wire = in_force.get(Clock::now() + patience);
  if (!wire) return;
  try {
    judge.resume(from_wire(*wire, ids, dimension).plan);
    log.info("round {}: joined mid-run, took up the decision of round {} in force", round, wire->round());
  } catch (const ArgusError& e) {
    log.warn("round {}: the decision in force is unusable: {}", round, e.what());
  }
}

ProposalSet pointers(const std::vector<std::optional<ServicePlan>>& plans) {
  ProposalSet set;
  for (const auto& p : plans) set.push_back(p ? &*p : nullptr);
  return set;
}

// What the judge's loop works through: its inboxes and writers, and the run it serves.
struct JudgeLink {
  Inbox<msg::Proposal>& proposals;
  Inbox<msg::Verdict>& verdicts;
  DataWriter* requests;
  const Scenario& scenario;
  const AgentConfig& config;
  std::vector<std::string> ids;
  std::string run;
  size_t unasked_ranks;
};

// The ranked plans of one planning round as the judge's IDDFS reaches them (a RankProvider):
// the first `unasked_ranks` come unasked, deeper ones after a RankRequest, one at a time
// (seed 002 Fig. 1). A deque per sensor: the judge keeps pointers to plans while more arrive.
// In real time a rank that has not come by `deadline` counts as none.
class RankFetcher {
 public:
  RankFetcher(JudgeLink& link, std::uint32_t round, size_t instants, std::vector<std::optional<ServicePlan>> first,
              std::optional<Clock::time_point> deadline)
      : link_(link), round_(round), instants_(instants), deadline_(deadline), known_(first.size()) {
    for (size_t j = 0; j < first.size(); ++j) known_[j].push_back(std::move(first[j]));
  }
  const ServicePlan* operator()(size_t sensor, size_t rank) {
    auto& known = known_[sensor];
    while (known.size() < rank) {
      if (!known.empty() && !known.back()) return nullptr;  // that sensor has no more
      known.push_back(fetch(sensor, static_cast<std::uint32_t>(known.size() + 1)));
    }
    return known[rank - 1] ? &*known[rank - 1] : nullptr;
  }
  int requested() const { return requested_; }

 private:
  std::optional<ServicePlan> fetch(size_t sensor, std::uint32_t rank) {
    const std::string& id = link_.ids[sensor];
    if (rank > link_.unasked_ranks) {
      msg::RankRequest request;
      request.sensor(id);
      request.run(link_.run);
      request.round(round_);
      request.rank(rank);
      publish(link_.requests, request);
      ++requested_;
    }
    const auto match = [&](const msg::Proposal& m) {
      return m.run() == link_.run && m.round() == round_ && m.sensor() == id && m.rank() == rank;
    };
    if (deadline_) {
      const auto p = link_.proposals.take(match, *deadline_, link_.config.stop);
      return p ? std::optional(from_wire(*p, sensor, instants_)) : std::nullopt;
    }
    return from_wire(take_or_throw<msg::Proposal>(link_.proposals, match, link_.config,
                                                  "sensor " + id + "'s proposal of rank " + std::to_string(rank)),
                     sensor, instants_);
  }

  JudgeLink& link_;
  std::uint32_t round_;
  size_t instants_;
  std::optional<Clock::time_point> deadline_;
  std::vector<std::deque<std::optional<ServicePlan>>> known_;
  int requested_ = 0;
};

// The referee's verdict on the round; in real time none if it has not come by `deadline`.
std::optional<msg::Verdict> verdict_of(JudgeLink& link, std::uint32_t round, std::optional<Clock::time_point> deadline) {
  const auto matches = [&](const msg::Verdict& m) { return m.run() == link.run && m.round() == round; };
  if (deadline) return link.verdicts.take(matches, *deadline, link.config.stop);
  return take_or_throw<msg::Verdict>(link.verdicts, matches, link.config,
                                     "the referee's verdict for round " + std::to_string(round));
}

// A planning round at the judge: first-ranked proposals (screened for feasibility), the
// referee's verdict, then the IDDFS when there is a conflict; real time within its budgets.
DecisionMessage judge_planning_round(JudgeAgent& judge, JudgeLink& link, const TickMessage& tick,
                                     const ForecastMessage& forecast, spdlog::logger& log) {
  const Scenario& scenario = link.scenario;
  const bool realtime = link.config.clock == ClockMode::kRealtime;
  const auto round_start = Clock::now();
  const long long forecast_age_us = age_us(forecast.published_ns);
  auto first = first_proposals(link.proposals, scenario, link.run, tick.round, forecast.horizon.size(), link.config,
                               round_start + share_of_delta(scenario, 0.2));
  const auto first_in = Clock::now();
  judge.screen(tick, forecast, first.plans, first.left_out);
  for (const auto& [j, why] : first.left_out) log.warn("round {}: {} left out: {}", tick.round, link.ids[j], why);
  const auto search_deadline = round_start + share_of_delta(scenario, 0.4);
  const std::optional<Clock::time_point> deadline = realtime ? std::optional(search_deadline) : std::nullopt;
  const auto verdict = verdict_of(link, tick.round, deadline);
  if (!verdict) log.warn("round {}: no verdict from the referee in time; the judge searches anyway", tick.round);
  const bool conflict = !verdict || !verdict->satisfied();
  const auto verdict_in = Clock::now();
  RankFetcher fetcher(link, tick.round, forecast.horizon.size(), std::move(first.plans), deadline);
  const RankProvider ranks = [&](size_t j, size_t r) { return fetcher(j, r); };
  DecisionMessage decision =
      realtime ? judge.decide(tick, forecast, ranks, conflict, [&] { return Clock::now() >= search_deadline; }, first.left_out)
               : judge.decide(tick, forecast, ranks, conflict, first.left_out);
  // Where a real-time round spends its Δ: the forecast's journey, then each wait of the judge.
  log.debug("round {}: forecast {} us old at the start; first proposals in after {} us, verdict after {} us, decision after {} us, {} ranks asked for",
            tick.round, forecast_age_us, microseconds(round_start, first_in), microseconds(round_start, verdict_in),
            microseconds(round_start, Clock::now()), fetcher.requested());
  return decision;
}

}  // namespace

void run_referee(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log) {
  const RefereeAgent referee(scenario, scenario.system(config.system));
  const std::string run = run_id(scenario, config);
  RoundFeed feed;
  Inbox<msg::Proposal> proposals;
  Node node(config.domain, "argus-referee", config.profile);
  DataWriter* verdicts = node.writer(node.topic<msg::VerdictPubSubType>(kVerdictTopic), Durability::kVolatile);
  DataWriter* status = status_writer(node);
  feed.attach(node, /*plans_only=*/true);  // it checks planning rounds only
  DataReader* proposal_reader =
      node.reader(node.topic<msg::ProposalPubSubType>(kProposalTopic), Durability::kVolatile, &proposals);
  const int sensors = static_cast<int>(scenario.sensors.size());
  wait_until([&] { return matched(verdicts) >= 1 && feed.connected() && matched(proposal_reader) >= sensors; }, config,
             "the judge, world, tracker and every sensor agent to match the referee's topics");
  announce(status, "referee", run, "ready");

  while (const auto round = next_round(feed, scenario, run, config, log)) {
    const auto& [tick, forecast] = *round;
    // Deeper ranks go to the judge; the referee watches first choices only.
    proposals.discard([&](const msg::Proposal& m) { return m.run() != run || m.round() < tick.round || m.rank() > 1; });
    if (tick.action != RoundAction::kPlan) continue;
    const auto first = first_proposals(proposals, scenario, run, tick.round, forecast.horizon.size(), config,
                                       Clock::now() + share_of_delta(scenario, 0.2));
    const std::vector<Violation> violations = referee.check(tick, forecast, pointers(first.plans));
    for (const Violation& v : violations) log.debug("round {}: rule {} broken", tick.round, v.rule);
    publish(verdicts, to_wire(violations, run, tick.round));
  }
  announce(status, "referee", run, "finished");
  log.info("run {} done", run);
  verdicts->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

void run_judge(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log) {
  JudgeAgent judge(scenario, scenario.system(config.system));
  const std::string run = run_id(scenario, config);
  const std::vector<std::string> ids = sensor_ids(scenario);
  RoundFeed feed;
  Inbox<msg::Proposal> proposals;
  Inbox<msg::Verdict> verdicts;
  Latest<msg::Decision> in_force([&](const msg::Decision& d) { return d.run() == run; });
  Node node(config.domain, "argus-judge", config.profile);
  DataWriter* decisions = node.writer(node.topic<msg::DecisionPubSubType>(kDecisionTopic), Durability::kVolatile);
  DataWriter* requests = node.writer(node.topic<msg::RankRequestPubSubType>(kRankRequestTopic), Durability::kVolatile);
  DataWriter* status = status_writer(node);
  feed.attach(node);
  DataReader* proposal_reader =
      node.reader(node.topic<msg::ProposalPubSubType>(kProposalTopic), Durability::kVolatile, &proposals);
  DataReader* verdict_reader = node.reader(node.topic<msg::VerdictPubSubType>(kVerdictTopic), Durability::kVolatile, &verdicts);
  DataReader* in_force_reader =
      node.reader(node.topic<msg::DecisionPubSubType>(kInForceTopic), Durability::kTransientLocal, &in_force);
  const int sensors = static_cast<int>(ids.size());
  wait_until([&] {
    return matched(decisions) >= 1 && matched(in_force_reader) >= 1 && matched(requests) >= sensors &&
           feed.connected() && matched(proposal_reader) >= sensors && matched(verdict_reader) >= 1;
  }, config, "the world, tracker, referee and every sensor agent to match the judge's topics");
  announce(status, "judge", run, "ready");

  JudgeLink link{proposals, verdicts, requests, scenario, config, ids, run,
                 scenario.system(config.system).agents.unasked_ranks};
  while (const auto round = next_round(feed, scenario, run, config, log)) {
    const auto& [tick, forecast] = *round;
    proposals.discard([&](const msg::Proposal& m) { return m.run() != run || m.round() < tick.round; });
    verdicts.discard([&](const msg::Verdict& m) { return m.run() != run || m.round() < tick.round; });
    if (!judge.has_plan())
      resume_from_in_force(judge, in_force, ids, scenario.dimension, tick.round, share_of_delta(scenario, 0.1), log);
    if (tick.action != RoundAction::kPlan && !judge.has_plan()) {
      log.warn("round {}: no plan to replan yet (joined mid-run, nothing in force); round let pass", tick.round);
      continue;
    }
    DecisionMessage decision = tick.action == RoundAction::kPlan ? judge_planning_round(judge, link, tick, forecast, log)
                                                                 : judge.replan(tick, forecast);
    decision.forecast_published_ns = forecast.published_ns;
    publish(decisions, to_wire(decision, run, ids));
  }
  announce(status, "judge", run, "finished");
  log.info("run {} done", run);
  decisions->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

}  // namespace argus::dds

namespace argus::dds {

namespace {

// Takes the measurements of an opened demand instant into the agent until every sensor read
// there has answered or `deadline` passes. Measurements of later instants wait in the inbox;
// older ones are offered too, so that they are turned away as stale with a logged reason.
void collect_measurements(FusionAgent& fusion, Inbox<msg::Measurement>& inbox, int demand, const std::string& run,
                          const std::vector<std::string>& ids, int dimension, Clock::time_point deadline,
                          const AgentConfig& config, spdlog::logger& log) {
  const auto due = [&](const msg::Measurement& m) { return m.run() == run && static_cast<int>(m.demand()) <= demand; };
  const auto offer = [&](const msg::Measurement& wire) {
    try {
      if (const auto why = fusion.offer(from_wire(wire, ids, dimension)))
        log.warn("measurement of {} for demand instant {} turned away: {}", wire.sensor(), wire.demand(), *why);
    } catch (const ArgusError& e) {
      log.warn("malformed measurement turned away: {}", e.what());
    }
  };
  while (!fusion.complete(demand)) {
    const auto wire = inbox.take(due, deadline, config.stop);
    if (!wire) return;
    offer(*wire);
  }
  // Whatever else is queued for this instant or older is turned away now, with its reason.
  while (const auto wire = inbox.take(due, Clock::now(), config.stop)) offer(*wire);
}

}  // namespace

void run_fusion(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log) {
  const std::string run = run_id(scenario, config);
  const std::vector<std::string> ids = sensor_ids(scenario);
  FusionAgent fusion(scenario);
  Inbox<msg::AgentStatus> statuses;
  Inbox<msg::Readings> readings;
  Inbox<msg::Measurement> measurements;
  Node node(config.domain, "argus-fusion", config.profile);
  DataWriter* fused = node.writer(node.topic<msg::FusedEstimatePubSubType>(kFusedTopic), Durability::kVolatile);
  DataWriter* status = status_writer(node);
  node.reader(node.topic<msg::AgentStatusPubSubType>(kStatusTopic), Durability::kTransientLocal, &statuses);
  DataReader* readings_reader = node.reader(node.topic<msg::ReadingsPubSubType>(kReadingsTopic), Durability::kVolatile, &readings);
  DataReader* measurement_reader =
      node.reader(node.topic<msg::MeasurementPubSubType>(kMeasurementTopic), Durability::kVolatile, &measurements);
  const int sensors = static_cast<int>(ids.size());
  wait_until([&] {
    return matched(fused) >= 1 && matched(readings_reader) >= 1 && matched(measurement_reader) >= sensors;
  }, config, "the world and every sensor agent to match the data-fusion agent's topics");
  announce(status, "fusion", run, "ready");

  const auto ours = [&](const msg::Readings& m) { return m.run() == run; };
  const auto deadline = [&] { return Clock::now() + config.timeout; };
  auto heard_from_world = Clock::now();
  while (!world_finished(statuses, run) || readings.has(ours)) {
    const auto wire = readings.take(ours, Clock::now() + std::chrono::milliseconds(5), config.stop);
    if (config.stop()) throw ArgusError("stopped while waiting for readings");
    if (!wire) {
      if (Clock::now() - heard_from_world > config.timeout)
        throw ArgusError("timed out after " + std::to_string(config.timeout.count()) + " ms waiting for the world's readings or the end of the run");
      continue;
    }
    heard_from_world = Clock::now();
    ReadingsMessage expected;
    try {
      expected = from_wire(*wire, ids);
      fusion.expect(expected);
    } catch (const ArgusError& e) {
      log.warn("readings turned away: {}", e.what());
      continue;
    }
    const bool realtime = config.clock == ClockMode::kRealtime;
    // Real time: fuse what has come by a third of the demand spacing; lockstep waits for all.
    collect_measurements(fusion, measurements, expected.demand, run, ids, scenario.dimension,
                         realtime ? Clock::now() + share_of_delta(scenario, 0.3) : deadline(), config, log);
    if (!realtime && !fusion.complete(expected.demand)) {
      std::string who;
      for (size_t s : fusion.missing(expected.demand)) who += (who.empty() ? "" : ", ") + ids[s];
      throw ArgusError("timed out waiting for the measurements of demand instant " + std::to_string(expected.demand) +
                       " from " + who);
    }
    publish(fused, to_wire(fusion.fuse(expected.demand, "no measurement by the deadline"), run, ids));
  }
  announce(status, "fusion", run, "finished");
  log.info("run {} done", run);
  fused->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

}  // namespace argus::dds
