// Built against an installed Argus (find_package(Argus CONFIG), Argus::core): loads a shipped
// scenario from the installed share dir and runs one system, printing what the package test
// checks: the library's version, the scenario's shape and the system's mean v_n, which must
// equal the installed argus-sim's for the same scenario, system and seed.
#include "argus/core/version.hpp"
#include "argus/scenario/scenario.hpp"
#include "argus/sim/episode.hpp"

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: argus-consumer SCENARIO_FILE_NAME SYSTEM (the file in %s)\n", ARGUS_SCENARIOS_DIR);
    return 2;
  }
  try {
    const argus::Scenario scenario = argus::load_scenario(std::string(ARGUS_SCENARIOS_DIR) + "/" + argv[1]);
    const argus::EpisodeResult result = argus::run_episode(scenario, scenario.system(argv[2]), scenario.seed);
    std::printf("version %s\n", argus::version_line().c_str());
    std::printf("scenario %s sensors %zu systems %zu\n", scenario.name.c_str(), scenario.sensors.size(),
                scenario.systems.size());
    std::printf("system %s demands %zu mean_v_n %.17g\n", result.system.c_str(), result.demands.size(),
                result.summary.mean_v_n);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "argus-consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
