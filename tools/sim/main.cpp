// argus-sim: the single-process simulator. Runs the systems of a scenario through the
// dispatching library and writes DIR/<system>/{demands.csv,sensors.csv,summary.json}.

#include "argus/app/cli.hpp"
#include "argus/core/yaml_field.hpp"
#include "argus/sim/episode.hpp"
#include "argus/sim/output.hpp"

#include "argus/app/exit_status.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdint>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

struct SimFlags {
  std::string scenario;
  std::string out;
  std::vector<std::string> systems;
  std::optional<std::uint64_t> seed;
  std::string log_level = "info";
  std::string policy;
  argus::ScenarioLimits limits;
};

void add_flags(CLI::App& app, SimFlags& flags) {
  argus::add_scenario_flag(app, flags.scenario);
  app.add_option("--out", flags.out, "Output directory; one sub-directory per system is (re)written")->required();
  app.add_option("--system", flags.systems, "Run only this system (repeatable); default: every system");
  argus::add_seed_flag(app, flags.seed, "Random seed of the observation noise; default: the scenario's seed");
  argus::add_log_level_flag(app, flags.log_level);
  app.add_option("--policy", flags.policy,
                 "Learned policy file (argus-train) for every system with positioning: rl, instead of the scenario's")
      ->check(CLI::ExistingFile);
  argus::add_limits_flag(app, flags.limits);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-sim: run the dispatching systems of a scenario in one process, in simulated time.\n"
               "Example: argus-sim --scenario deploy/scenarios/naish2001-straight.yaml --out runs/straight"};
  argus::standard_cli(app);
  SimFlags flags;
  add_flags(app, flags);
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;

  auto log = spdlog::stderr_color_mt("argus-sim");
  log->set_level(spdlog::level::from_str(flags.log_level));
  return argus::guarded_main(*log, [&] {
    argus::Scenario scenario = argus::load_scenario(flags.scenario, flags.limits);
    if (!flags.policy.empty()) argus::override_policy(scenario, flags.policy);
    // Every refusal before the run: nothing is written when one comes.
    argus::checked_systems(scenario, flags.systems);
    argus::prepare_output_dir(flags.out);
    const std::uint64_t seed = flags.seed.value_or(scenario.seed);
    log->info("scenario {} ({} sensors, {} systems), seed {}", scenario.name, scenario.sensors.size(),
              scenario.systems.size(), seed);
    const auto results = argus::run_systems(scenario, flags.systems, seed);
    argus::write_results(flags.out, scenario, results, seed);
    log->info("wrote {} system(s) to {}", results.size(), flags.out);
    std::cout << argus::summary_table(results);
    return 0;
  });
}
