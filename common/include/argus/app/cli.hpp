#pragma once
// Every Argus executable's command line: `--version`, defaults shown in `--help`, the exit
// statuses in its footer, and a command-line error as exit status 2 (bad input) with CLI11's
// message, as docs/design.md promises. Header-only, like exit_status.hpp: it is executable
// plumbing on CLI11, which argus_core does not link.
//
//   CLI::App app{"argus-x: what it does"};
//   argus::standard_cli(app);            // before the options, so that their defaults show
//   app.add_option(...);
//   if (const auto status = argus::parse_cli(app, argc, argv)) return *status;

#include "argus/app/exit_status.hpp"
#include "argus/core/version.hpp"
#include "argus/scenario/scenario.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>
#include <unistd.h>

namespace argus {

inline void standard_cli(CLI::App& app) {
  app.set_version_flag("--version", version_line(), "Print the Argus version and commit, and exit");
  app.option_defaults()->always_capture_default();
  app.footer("Exit status: 0 done; 1 failure; 2 bad input (scenario, flags, files); 3 finished, but an agent was "
             "lost (argus-launch in real time); 130 stopped by a signal.");
}

// Parses the command line. Nothing: go on. Otherwise the status to exit with: 0 after --help
// or --version, 2 after a command-line error (printed by CLI11).
inline std::optional<int> parse_cli(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  return std::nullopt;
}

// The flags every executable that has them spells, checks and describes alike.
inline CLI::Option* add_log_level_flag(CLI::App& app, std::string& level) {
  return app.add_option("--log-level", level, "Log level: trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
}

// A seed is a decimal integer in 0..2^64-1: CLI11 alone would wrap "-1" to 2^64-1.
inline const CLI::Validator& seed_number() {
  static const CLI::Validator check(
      [](const std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || (text.size() == 20 && text > "18446744073709551615"))
          return "a seed is an integer from 0 to 18446744073709551615 (got '" + text + "')";
        return {};
      },
      "SEED");
  return check;
}

template <typename Seed>
CLI::Option* add_seed_flag(CLI::App& app, Seed& seed, const std::string& what) {
  return app.add_option("--seed", seed, what)->check(seed_number());
}

inline CLI::Option* add_domain_flag(CLI::App& app, int& domain, const std::string& what) {
  return app.add_option("--domain", domain, "DDS domain id, 0..232; " + what)->check(CLI::Range(0, 232));
}

inline CLI::Option* add_profile_flag(CLI::App& app, std::string& profile) {
  return app
      .add_option("--profile", profile, "Fast DDS XML profile file (deploy/dds/*.xml) with participant profile 'argus'")
      ->check(CLI::ExistingFile);
}

// --limits-scale: the work limits of a scenario (docs/scenarios.md, "Limits") times S.
inline CLI::Option* add_limits_flag(CLI::App& app, ScenarioLimits& limits) {
  return app
      .add_option("--limits-scale", limits.scale,
                  "Multiply every work limit of a scenario (docs/scenarios.md, Limits) by this, for runs known "
                  "to be that large")
      ->check(CLI::Range(1e-3, 1e6));
}

inline CLI::Option* add_scenario_flag(CLI::App& app, std::string& scenario,
                                      const std::string& what = "Scenario YAML file (docs/scenarios.md)") {
  return app.add_option("--scenario", scenario, what)->required()->check(CLI::ExistingFile);
}

// Progress lines that rewrite themselves ('\r') on a terminal, and plain lines, one per call,
// where stderr is a file or a pipe (CI logs, make-results), so that logs stay readable.
inline bool progress_on_terminal() { return ::isatty(STDERR_FILENO) == 1; }
inline const char* progress_start() { return progress_on_terminal() ? "\r" : ""; }
inline const char* progress_end() { return progress_on_terminal() ? "" : "\n"; }

}  // namespace argus
