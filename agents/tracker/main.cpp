// argus-tracker: the tracking/prediction agent (Kalman filter over the overhead camera).

#include "../agent_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"argus-tracker: tracks the object from the world's overhead frames and forecasts the rolling horizon."};
  argus::standard_cli(app);
  argus::agents::AgentFlags flags;
  argus::agents::add_agent_flags(app, flags);
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;
  return argus::agents::run_agent("argus-tracker", flags, [](const auto& scenario, const auto& config, auto& log) {
    argus::dds::run_tracker(scenario, config, log);
  });
}
