// argus-sensor: one sensor agent of seed 002 (its 2^m service-combination search, its ranked
// proposals, answers to the judge's rank requests). One process per sensor.

#include "../agent_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"argus-sensor: the agent of one sensor (seed 002); run one per sensor of a system dispatched by agents."};
  argus::agents::AgentFlags flags;
  std::string id;
  argus::agents::add_agent_flags(app, flags);
  app.add_option("--id", id, "Sensor id, as in the scenario's sensors list")->required();
  CLI11_PARSE(app, argc, argv);
  return argus::agents::run_agent("argus-sensor-" + id, flags, [&](const auto& scenario, const auto& config, auto& log) {
    argus::dds::run_sensor(scenario, config, id, log);
  });
}
