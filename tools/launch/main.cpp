// argus-launch: the whole local cluster of a run as separate processes (argus-world,
// argus-tracker, argus-coordinator over DDS), one system after another; writes the same
// result files as argus-sim and prints the same table.

#include "process_group.hpp"

#include "argus/scenario/yaml_field.hpp"
#include "argus/sim/episode.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
std::atomic<bool> g_stop{false};

struct LaunchFlags {
  std::string scenario;
  std::string out;
  std::vector<std::string> systems;
  std::optional<std::uint64_t> seed;
  std::string clock = "lockstep";
  int domain = 0;
  std::string profile;
  std::string log_level = "info";
  double timeout_s = 60.0;
  std::string bin_dir;
};

// The agents sit in ../agents beside this executable's tools/ directory in a build tree.
std::string default_bin_dir() {
  return (fs::canonical("/proc/self/exe").parent_path().parent_path() / "agents").string();
}

std::vector<std::string> agent_args(const std::string& exe, const LaunchFlags& f, const std::string& system,
                                    std::uint64_t seed) {
  std::vector<std::string> a{exe, "--scenario", f.scenario, "--system", system, "--seed", std::to_string(seed),
                             "--domain", std::to_string(f.domain), "--log-level", f.log_level,
                             "--timeout", std::to_string(f.timeout_s)};
  if (!f.profile.empty()) {
    a.push_back("--profile");
    a.push_back(f.profile);
  }
  return a;
}

void print_table(const fs::path& out, const std::vector<std::string>& systems) {
  std::printf("%-18s %8s %9s %9s %9s %12s\n", "system", "demands", "mean v_n", "min v_n", "v_c", "mean v_n(true)");
  for (const std::string& s : systems) {
    std::ifstream in(out / s / "summary.json");
    const auto j = nlohmann::json::parse(in);
    std::printf("%-18s %8d %9.4f %9.4f %9.4f %12.4f\n", s.c_str(), j["demands"].get<int>(), j["mean_v_n"].get<double>(),
                j["min_v_n"].get<double>(), j["v_c"].get<double>(), j["mean_v_n_true"].get<double>());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-launch: run the systems of a scenario as a local cluster of DDS agents (one process each).\n"
               "Example: argus-launch --scenario deploy/scenarios/naish2001-straight.yaml --out runs/cluster --domain 7"};
  LaunchFlags f;
  app.add_option("--scenario", f.scenario, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  app.add_option("--out", f.out, "Output directory; one sub-directory per system")->required();
  app.add_option("--system", f.systems, "Run only this system (repeatable); default: every system");
  app.add_option("--seed", f.seed, "Random seed; default: the scenario's");
  app.add_option("--clock", f.clock, "lockstep: simulated time, each round waits for its decision")
      ->check(CLI::IsMember({"lockstep"}));
  app.add_option("--domain", f.domain, "DDS domain id, 0..232; use a different one per concurrent run")->check(CLI::Range(0, 232));
  app.add_option("--profile", f.profile, "Fast DDS XML profile file for every agent (deploy/dds/)")->check(CLI::ExistingFile);
  app.add_option("--log-level", f.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.add_option("--timeout", f.timeout_s, "Seconds an agent waits for a peer, at start-up and per round")->check(CLI::PositiveNumber);
  app.add_option("--bin-dir", f.bin_dir, "Directory holding argus-world, argus-tracker, argus-coordinator");
  CLI11_PARSE(app, argc, argv);

  auto log = spdlog::stderr_color_mt("argus-launch");
  log->set_level(spdlog::level::from_str(f.log_level));
  std::signal(SIGINT, [](int) { g_stop = true; });
  std::signal(SIGTERM, [](int) { g_stop = true; });
  try {
    const argus::Scenario scenario = argus::load_scenario(f.scenario);
    std::vector<std::string> systems = f.systems;
    if (systems.empty())
      for (const auto& s : scenario.systems) systems.push_back(s.name);
    for (const auto& s : systems) scenario.system(s);  // every name must exist before anything starts
    const std::uint64_t seed = f.seed.value_or(scenario.seed);
    const std::string bin = f.bin_dir.empty() ? default_bin_dir() : f.bin_dir;
    for (const std::string& system : systems) {
      log->info("{}: starting argus-world, argus-tracker, argus-coordinator on domain {}", system, f.domain);
      argus::launch::ProcessGroup group;
      std::vector<std::string> world = agent_args(bin + "/argus-world", f, system, seed);
      world.insert(world.end(), {"--out", f.out});
      group.start("argus-world", world);
      group.start("argus-tracker", agent_args(bin + "/argus-tracker", f, system, seed));
      group.start("argus-coordinator", agent_args(bin + "/argus-coordinator", f, system, seed));
      const auto outcome = group.wait([] { return g_stop.load(); });
      if (outcome.interrupted) {
        log->error("{}: stopped by a signal; every agent was terminated", system);
        return 130;
      }
      if (!outcome.ok) {
        log->error("{}: {}; the other agents were terminated", system, outcome.failure);
        return 1;
      }
    }
    print_table(f.out, systems);
    return 0;
  } catch (const argus::ScenarioError& e) {
    log->error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}
