#pragma once
// Termination predicates for time-limited searches. A search takes one as an argument and
// calls it at each step; it never reads a clock itself (OMPL's PlannerTerminationCondition,
// nav2's cancel_checker). The simulator passes step budgets, so runs are deterministic; a
// real-time agent passes a deadline.

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>

namespace argus {

// Returns true when the search must stop and return the best it has.
using StopPredicate = std::function<bool()>;

inline StopPredicate never_stop() {
  return [] { return false; };
}

// Allows `steps` calls that return false, then returns true. Copies share the count.
inline StopPredicate step_budget(std::size_t steps) {
  auto used = std::make_shared<std::size_t>(0);
  return [used, steps] { return (*used)++ >= steps; };
}

// Stops once the steady clock passes now + budget.
inline StopPredicate deadline_after(std::chrono::steady_clock::duration budget) {
  const auto deadline = std::chrono::steady_clock::now() + budget;
  return [deadline] { return std::chrono::steady_clock::now() >= deadline; };
}

}  // namespace argus
