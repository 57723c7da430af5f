// argus-oracle-gap: how close the agents and judge of seed 002 come to the exhaustive
// optimum, over seeded random small instances (n = 2..3 sensors, m = 2..3 instants).

#include "argus/study/optimality_gap.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"argus-oracle-gap: the judge's total visibility against an exhaustive oracle on random small instances.\n"
               "Example: argus-oracle-gap --instances 200 --seed 1"};
  size_t instances = 200;
  std::uint64_t seed = 1;
  int positions = 6;
  std::string log_level = "info";
  app.add_option("--instances", instances, "Number of random instances (cycling n = 2, 3 and m = 2, 3)")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "Seed of the first instance; instance i uses seed + i");
  app.add_option("--positions", positions, "Rail positions per feasible region, for agents and oracle alike")
      ->check(CLI::Range(2, 16));
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  CLI11_PARSE(app, argc, argv);
  auto log = spdlog::stderr_color_mt("argus-oracle-gap");
  log->set_level(spdlog::level::from_str(log_level));

  std::map<std::string, std::vector<argus::GapSample>> by_size;
  std::vector<argus::GapSample> all;
  for (size_t i = 0; i < instances; ++i) {
    const size_t n = 2 + i % 2, m = 2 + (i / 2) % 2;
    const argus::GapSample sample = argus::measure_gap(argus::random_gap_instance(seed + i, n, m), positions);
    by_size["n=" + std::to_string(n) + " m=" + std::to_string(m)].push_back(sample);
    all.push_back(sample);
    if ((i + 1) % 50 == 0) log->info("{} / {} instances", i + 1, instances);
  }
  std::printf("%-10s %9s %12s %14s %11s %12s\n", "instances", "count", "rules met", "oracle feasible", "mean ratio", "worst ratio");
  auto row = [](const std::string& name, const std::vector<argus::GapSample>& samples) {
    const argus::GapSummary s = argus::summarize_gaps(samples);
    std::printf("%-10s %9zu %12zu %14zu %11.4f %12.4f\n", name.c_str(), s.instances, s.judge_satisfied,
                s.oracle_satisfiable, s.mean_ratio, s.worst_ratio);
  };
  for (const auto& [name, samples] : by_size) row(name, samples);
  row("all", all);
  return 0;
}
