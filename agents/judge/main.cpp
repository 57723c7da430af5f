// argus-judge: resolves the referee's conflicts by IDDFS over the sensor agents' deeper
// ranks (seed 002 Fig. 1), decides each round and replans between rounds.

#include "../agent_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"argus-judge: decides each round for a system dispatched by agents (seed 002's judge)."};
  argus::agents::AgentFlags flags;
  argus::agents::add_agent_flags(app, flags);
  CLI11_PARSE(app, argc, argv);
  return argus::agents::run_agent("argus-judge", flags, [](const auto& scenario, const auto& config, auto& log) {
    argus::dds::run_judge(scenario, config, log);
  });
}
