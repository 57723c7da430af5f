#pragma once
// What every agent executable shares: its flags, its logger, the signal watcher that only asks
// the loop to stop, and guarded_main's mapping of failures to exit statuses.

#include "argus/app/cli.hpp"
#include "argus/dds/cluster.hpp"
#include "argus/dds/node.hpp"
#include "argus/dds/stop_signals.hpp"
#include "argus/core/yaml_field.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <string>

namespace argus::agents {

struct AgentFlags {
  std::string scenario;
  std::string system;
  std::uint64_t seed = 1;
  bool seed_given = false;
  int domain = 0;
  std::string profile;
  std::string log_level = "info";
  double timeout_s = 60.0;
  std::string clock = "lockstep";
  std::string policy;  // overrides the scenario's policy of systems with positioning: rl
  std::string security;  // DDS-Security directory (deploy/security/make-keys.sh), or empty
  ScenarioLimits limits;
};

inline void add_agent_flags(CLI::App& app, AgentFlags& f) {
  argus::add_scenario_flag(app, f.scenario);
  app.add_option("--system", f.system, "System of the scenario to run")->required();
  argus::add_seed_flag(app, f.seed, "Random seed of the run; default: the scenario's")->each([&](const std::string&) {
    f.seed_given = true;
  });
  argus::add_domain_flag(app, f.domain, "every agent of a run uses the same");
  argus::add_profile_flag(app, f.profile);
  argus::add_log_level_flag(app, f.log_level);
  app.add_option("--timeout", f.timeout_s, "Seconds to wait for a peer, at start-up and for each round")
      ->check(CLI::PositiveNumber);
  app.add_option("--clock", f.clock,
                 "lockstep (simulated time, every round waits for its decision) or realtime (wall clock; late "
                 "proposals are left out); every agent of a run uses the same")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--policy", f.policy, "Learned policy file (argus-train) for a system with positioning: rl, instead of "
                                       "the scenario's")
      ->check(CLI::ExistingFile);
  app.add_option("--security", f.security,
                 "DDS-Security directory written by deploy/security/make-keys.sh: the agent authenticates with its "
                 "own certificate there and may publish only what its permissions grant (docs/security.md); every "
                 "agent of a run needs it, or none")
      ->check(CLI::ExistingDirectory);
  add_limits_flag(app, f.limits);
}

// SIGINT and SIGTERM ask the agent to stop (dds/stop_signals.hpp). Call it before any thread
// starts.
inline void watch_signals() { dds::watch_stop_signals(); }

inline dds::AgentConfig config_from(const AgentFlags& f, const Scenario& scenario) {
  dds::AgentConfig c;
  c.system = f.system;
  c.seed = f.seed_given ? f.seed : scenario.seed;
  c.domain = f.domain;
  c.profile = f.profile;
  c.security = f.security;
  c.timeout = std::chrono::milliseconds(static_cast<long>(f.timeout_s * 1000.0));
  c.clock = f.clock == "realtime" ? dds::ClockMode::kRealtime : dds::ClockMode::kLockstep;
  c.stop = [] { return dds::stop_requested(); };
  return c;
}

// Loads the scenario, checks the system, runs `body`, maps failures to exit codes.
template <typename Body>
int run_agent(const std::string& name, const AgentFlags& flags, Body body) {
  auto log = spdlog::stderr_color_mt(name);
  log->set_level(spdlog::level::from_str(flags.log_level));
  spdlog::set_default_logger(log);  // the library's own lines (a peer lost, found again) under the agent's name
  watch_signals();
  return guarded_main(
      *log,
      [&] {
        Scenario scenario = load_scenario(flags.scenario, flags.limits);
        if (!flags.policy.empty()) override_policy(scenario, flags.policy);
        scenario.system(flags.system);
        body(scenario, config_from(flags, scenario), *log);
        return kExitOk;
      },
      [] { return dds::stop_requested(); });
}

}  // namespace argus::agents
