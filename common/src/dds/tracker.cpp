// argus-tracker over DDS: the Kalman predictor's forecast for every round.

#include "loop_support.hpp"

#include "argus/agents/agents.hpp"

namespace argus::dds {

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
  wait_for_matches({match_of(forecasts, readers), match_of(plan_forecasts, planners), match_of(tick_reader, 1)}, config,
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

}  // namespace argus::dds
