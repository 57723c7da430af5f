#pragma once
// The judge (seed 002 §2.2.3, Fig. 1): when the referee finds the sensors' first-ranked
// proposals break a rule, it asks for deeper-ranked ones and runs an iterative-deepening
// depth-first search over the combinations of ranks: depth d lets every sensor use any of
// its ranks 1..d. At the first depth holding a rule-satisfying combination it takes the one
// with the highest total visibility (sum of the sensors' v_j). If the time limit passes, or
// the ranks run out, it falls back to the first-ranked proposals. Outcomes are values.

#include "argus/core/budget.hpp"
#include "argus/dispatch/referee.hpp"

#include <functional>
#include <string>
#include <vector>

namespace argus {

// The r-th ranked proposal of a sensor (r >= 1), or nullptr when it has fewer.
using RankProvider = std::function<const ServicePlan*(size_t sensor, size_t rank)>;

enum class JudgeStatus {
  kNoConflict,          // the first-ranked proposals satisfied every rule
  kResolved,            // a rule-satisfying combination was found
  kFallbackTimeout,     // time ran out first: first-ranked proposals
  kFallbackNoSolution,  // every rank was searched and none satisfies the rules
};
std::string to_string(JudgeStatus status);

struct JudgeOptions {
  size_t max_depth = 16;   // deepest rank ever requested
  bool all_depths = false;  // keep deepening after a solution, keeping the best (for studies)
};

struct JudgeDecision {
  JudgeStatus status = JudgeStatus::kNoConflict;
  std::vector<size_t> ranks;  // chosen rank per sensor (1-based)
  double total_visibility = 0.0;
  size_t depth = 1;
  size_t evaluated = 0;  // rank combinations checked against the rules
  std::vector<Violation> violations;  // of the chosen combination (empty unless a fallback)
};

JudgeDecision judge(size_t sensors, const RankProvider& ranks, const Referee& referee, const RuleContext& context,
                    const JudgeOptions& options, const StopPredicate& should_stop);

}  // namespace argus
