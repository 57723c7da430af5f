// argus-world: the simulated world of a run (object and obstacle motion, overhead
// observations, sensor motion under the limits, the lockstep clock) and its record.

#include "../agent_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"argus-world: the simulated world and clock of one run; writes OUT/<system>/ result files.\n"
               "Start argus-tracker and argus-coordinator with the same --scenario, --system, --seed and --domain."};
  argus::standard_cli(app);
  argus::agents::AgentFlags flags;
  std::string out;
  argus::agents::add_agent_flags(app, flags);
  app.add_option("--out", out, "Output directory for OUT/<system>/{demands.csv,sensors.csv,summary.json}")->required();
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;
  return argus::agents::run_agent("argus-world", flags, [&](const auto& scenario, const auto& config, auto& log) {
    argus::dds::run_world(scenario, config, out, log);
  });
}
