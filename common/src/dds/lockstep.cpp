#include "argus/dds/lockstep.hpp"

#include "argus/agents/agents.hpp"
#include "argus/dds/convert.hpp"
#include "argus/dds/node.hpp"
#include "argus/sim/output.hpp"

#include <set>
#include <thread>

namespace argus::dds {

namespace {

using Clock = std::chrono::steady_clock;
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
  Node node(config.domain, "argus-world", config.profile);
  DataWriter* ticks = node.writer(node.topic<msg::TickPubSubType>(kTickTopic), Durability::kVolatile);
  DataWriter* status = node.writer(node.topic<msg::AgentStatusPubSubType>(kStatusTopic), Durability::kTransientLocal);
  DataReader* decision_reader = node.reader(node.topic<msg::DecisionPubSubType>(kDecisionTopic), Durability::kVolatile, &decisions);
  node.reader(node.topic<msg::AgentStatusPubSubType>(kStatusTopic), Durability::kTransientLocal, &statuses);
  announce(status, "world", run, "starting");

  std::set<std::string> ready;
  for (const char* agent : {"tracker", "coordinator"}) {
    while (!ready.count(agent)) {
      const msg::AgentStatus s = take_or_throw<msg::AgentStatus>(
          statuses, [&](const msg::AgentStatus& m) { return m.run() == run && m.state() == "ready"; }, config,
          std::string("the ") + agent + " to report ready for run " + run);
      ready.insert(s.agent());
      log.info("{} is ready", s.agent());
    }
  }
  wait_until([&] { return matched(ticks) >= 2 && matched(decision_reader) >= 1; }, config,
             "the tracker and coordinator to match the tick and decision topics");

  WorldAgent world(scenario, system, config.seed);
  std::uint32_t rounds = 0;
  while (const auto tick = world.next_tick()) {
    publish(ticks, to_wire(*tick, run));
    drop_foreign(decisions, run, log, "decision");
    const msg::Decision d = take_or_throw<msg::Decision>(
        decisions, [&](const msg::Decision& m) { return m.run() == run && m.round() == tick->round; }, config,
        "the coordinator's decision for round " + std::to_string(tick->round));
    world.on_decision(from_wire(d, ids, scenario.dimension));
    rounds = tick->round;
  }
  TickMessage finish;
  finish.round = rounds + 1;
  finish.action = RoundAction::kFinish;
  publish(ticks, to_wire(finish, run));
  write_results(out_dir, scenario, {world.result()}, config.seed);
  log.info("run {} done: {} rounds, results in {}", run, rounds, out_dir);
  announce(status, "world", run, "finished");
  // Let the FINISH tick reach both agents before the participant goes away.
  wait_until([&] { return ticks->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 10000000)) == ReturnCode_t::RETCODE_OK; },
             config, "the agents to acknowledge the end of the run");
}

void run_tracker(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log) {
  const std::string run = run_id(scenario, config);
  Inbox<msg::Tick> ticks;
  Node node(config.domain, "argus-tracker", config.profile);
  DataWriter* forecasts = node.writer(node.topic<msg::ForecastPubSubType>(kForecastTopic), Durability::kVolatile);
  DataWriter* status = node.writer(node.topic<msg::AgentStatusPubSubType>(kStatusTopic), Durability::kTransientLocal);
  DataReader* tick_reader = node.reader(node.topic<msg::TickPubSubType>(kTickTopic), Durability::kVolatile, &ticks);
  wait_until([&] { return matched(forecasts) >= 1 && matched(tick_reader) >= 1; }, config,
             "the coordinator and world to match the forecast and tick topics");
  announce(status, "tracker", run, "ready");

  TrackerAgent tracker(scenario);
  for (;;) {
    drop_foreign(ticks, run, log, "tick");
    const msg::Tick wire = take_or_throw<msg::Tick>(ticks, [&](const msg::Tick& m) { return m.run() == run; }, config,
                                                    "the world's next tick");
    const TickMessage tick = from_wire(wire, scenario.sensors.size());
    if (tick.action == RoundAction::kFinish) break;
    publish(forecasts, to_wire(tracker.on_tick(tick), run));
  }
  announce(status, "tracker", run, "finished");
  log.info("run {} done", run);
  forecasts->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

void run_coordinator(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log) {
  const SystemSpec& system = scenario.system(config.system);
  const std::string run = run_id(scenario, config);
  const std::vector<std::string> ids = sensor_ids(scenario);
  Inbox<msg::Tick> ticks;
  Inbox<msg::Forecast> forecasts;
  Node node(config.domain, "argus-coordinator", config.profile);
  DataWriter* decisions = node.writer(node.topic<msg::DecisionPubSubType>(kDecisionTopic), Durability::kVolatile);
  DataWriter* status = node.writer(node.topic<msg::AgentStatusPubSubType>(kStatusTopic), Durability::kTransientLocal);
  DataReader* tick_reader = node.reader(node.topic<msg::TickPubSubType>(kTickTopic), Durability::kVolatile, &ticks);
  DataReader* forecast_reader =
      node.reader(node.topic<msg::ForecastPubSubType>(kForecastTopic), Durability::kVolatile, &forecasts);
  wait_until([&] { return matched(decisions) >= 1 && matched(tick_reader) >= 1 && matched(forecast_reader) >= 1; }, config,
             "the world and tracker to match the decision, tick and forecast topics");
  announce(status, "coordinator", run, "ready");

  CoordinatorAgent coordinator(scenario, system);
  for (;;) {
    drop_foreign(ticks, run, log, "tick");
    drop_foreign(forecasts, run, log, "forecast");
    const msg::Tick wire = take_or_throw<msg::Tick>(ticks, [&](const msg::Tick& m) { return m.run() == run; }, config,
                                                    "the world's next tick");
    const TickMessage tick = from_wire(wire, scenario.sensors.size());
    if (tick.action == RoundAction::kFinish) break;
    const msg::Forecast f = take_or_throw<msg::Forecast>(
        forecasts, [&](const msg::Forecast& m) { return m.run() == run && m.round() == tick.round; }, config,
        "the tracker's forecast for round " + std::to_string(tick.round));
    publish(decisions, to_wire(coordinator.on_round(tick, from_wire(f, scenario.dimension)), run, ids));
  }
  announce(status, "coordinator", run, "finished");
  log.info("run {} done", run);
  decisions->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

}  // namespace argus::dds
