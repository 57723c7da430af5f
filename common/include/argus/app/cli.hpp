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

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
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

// Progress lines that rewrite themselves ('\r') on a terminal, and plain lines, one per call,
// where stderr is a file or a pipe (CI logs, make-results), so that logs stay readable.
inline bool progress_on_terminal() { return ::isatty(STDERR_FILENO) == 1; }
inline const char* progress_start() { return progress_on_terminal() ? "\r" : ""; }
inline const char* progress_end() { return progress_on_terminal() ? "" : "\n"; }

}  // namespace argus
