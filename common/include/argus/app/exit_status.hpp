#pragma once
// Exit statuses of every Argus executable, and the one place a failure becomes one: the
// library throws with a message, an executable's main runs its body through guarded_main.
//   0 done; 1 failure; 2 bad input (scenario, flags, system); 3 finished but an agent was
//   lost (argus-launch in real time); 130 stopped by a signal.
// Header-only: it is executable plumbing, and argus_core does not link spdlog.

#include "argus/core/types.hpp"

#include <spdlog/logger.h>

#include <exception>
#include <functional>

namespace argus {

enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,
  kExitBadInput = 2,
  kExitAgentLost = 3,
  kExitInterrupted = 130,
};

// Runs `body` (returning an exit status) and maps what escapes it: an InputError (a scenario,
// a policy, an output path) is bad input, anything else a failure, or an interruption when
// `interrupted()` says so.
template <typename Body>
int guarded_main(spdlog::logger& log, Body body, const std::function<bool()>& interrupted = [] { return false; }) {
  try {
    return body();
  } catch (const InputError& e) {
    log.error("{}", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    log.error("{}", e.what());
    return interrupted() ? kExitInterrupted : kExitFailure;
  }
}

}  // namespace argus
