// argus-tracker over DDS: the Kalman predictor's forecast for every round.

#include "loop_support.hpp"

#include "argus/roles/roles.hpp"

namespace argus::dds {

void run_tracker(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log) {
  const std::string run = run_id(scenario, config);
  const ClusterShape shape = shape_of(scenario, config);
  Gate gate(log);
  std::atomic<std::uint32_t> newest_tick{0};
  Inbox<msg::Tick> ticks;
  gate.guard<msg::Tick>(ticks, "a tick", tick_screen(gate, scenario, newest_tick));
  Inbox<msg::ObservedPosition> history;
  gate.guard<msg::ObservedPosition>(
      history, "an observation",
      [&](const msg::ObservedPosition& o, const eprosima::fastdds::dds::SampleInfo& info) -> std::optional<std::string> {
        if (auto why = gate.not_spoken_by(info, "argus-world")) return why;
        return malformed([&] { from_wire(o); });
      });
  Node node(config.domain, "argus-tracker", config.profile, run_partition(run), config.security);
  gate.attach(node);
  DataWriter* forecasts = node.writer<msg::ForecastPubSubType>(TopicId::kForecast);
  DataWriter* plan_forecasts = node.writer<msg::ForecastPubSubType>(TopicId::kPlanForecast);
  DataWriter* status = status_writer(node);
  DataReader* tick_reader = node.reader<msg::TickPubSubType>(TopicId::kTick, &ticks);
  node.reader<msg::ObservedPositionPubSubType>(TopicId::kObservation, &history);
  wait_for_matches({match_of(forecasts, TopicId::kForecast, shape), match_of(plan_forecasts, TopicId::kPlanForecast, shape),
                    match_of(tick_reader, TopicId::kTick, shape)},
                   config, "the dispatching agents and the world to match the forecast and tick topics");
  announce(status, "tracker", msg::AGENT_READY);

  TrackerRole tracker(scenario);
  const auto any = [](const auto&) { return true; };
  for (;;) {
    const msg::Tick wire = take_or_throw<msg::Tick>(ticks, any, config, "the world's next tick");
    const TickMessage tick = from_wire(wire, scenario.sensors.size());
    if (tick.action == RoundAction::kFinish) break;
    // Catch up on the observations of the run before this tick (a tracker that joined late);
    // from the start of a run they are the ticks' own, already taken.
    while (const auto o = history.take(any, Clock::now(), config.stop)) {
      try {
        const auto [time, position] = from_wire(*o);
        if (time < tick.time) tracker.observe(time, position);
      } catch (const ArgusError& e) {
        log.warn("{}: left out", e.what());
      }
    }
    const size_t refused_before = tracker.fixes().refused;
    const size_t sightings_refused_before = tracker.sightings().refused;
    ForecastMessage forecast = tracker.on_tick(tick);
    if (tracker.fixes().refused > refused_before)
      log.warn("round {}: refused the sensors' fix of t = {:.3f} s that argus-world's tick carried: {}", tick.round,
               tick.fix->time, tracker.fixes().latest_refusal);
    // A sighting turned away is common (an outlier, a sensor turning away): debug, not warn.
    if (tracker.sightings().refused > sightings_refused_before)
      log.debug("round {}: refused {} of argus-world's sightings, the latest: {}", tick.round,
                tracker.sightings().refused - sightings_refused_before, tracker.sightings().latest_refusal);
    forecast.published_ns = monotonic_ns();
    publish_round(forecasts, plan_forecasts, to_wire(forecast), wire.action());
  }
  announce(status, "tracker", msg::AGENT_FINISHED);
  if (scenario.fused_feedback)
    log.info("the sensors' fixes: {} taken, {} refused", tracker.fixes().taken, tracker.fixes().refused);
  if (scenario.continuous_feedback)
    log.info("the sensors' sightings: {} taken, {} refused (the latest: {})", tracker.sightings().taken,
             tracker.sightings().refused, tracker.sightings().latest_refusal);
  log.info("run {} done", run);
  forecasts->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  plan_forecasts->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

}  // namespace argus::dds
