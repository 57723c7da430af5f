// argus-tracker: the tracking/prediction agent (Kalman filter over the overhead camera).

#include "../agent_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"argus-tracker: tracks the object from the world's overhead frames and forecasts the rolling horizon."};
  argus::agents::AgentFlags flags;
  argus::agents::add_agent_flags(app, flags);
  CLI11_PARSE(app, argc, argv);
  return argus::agents::run_agent("argus-tracker", flags, [](const auto& scenario, const auto& config, auto& log) {
    argus::dds::run_tracker(scenario, config, log);
  });
}
