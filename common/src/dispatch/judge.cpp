#include "argus/dispatch/judge.hpp"

#include "combination_search.hpp"

#include <algorithm>

namespace argus {

std::string to_string(JudgeKind kind) { return kind == JudgeKind::kIddfs ? "iddfs" : "branch-and-bound"; }

std::string to_string(JudgeObjective objective) {
  return objective == JudgeObjective::kSumOfVisibilities ? "sum" : "fused";
}

std::string to_string(JudgeStatus status) {
  switch (status) {
    case JudgeStatus::kNoConflict: return "no-conflict";
    case JudgeStatus::kResolved: return "resolved";
    case JudgeStatus::kBestFound: return "best-found";
    case JudgeStatus::kRepaired: return "repaired";
    case JudgeStatus::kFallbackTimeout: return "fallback-timeout";
    case JudgeStatus::kFallbackNoSolution: return "fallback-no-solution";
  }
  return "unknown";
}

bool keeps_rules(JudgeStatus status) {
  return status != JudgeStatus::kFallbackTimeout && status != JudgeStatus::kFallbackNoSolution;
}

size_t ranks_needed(const JudgeOptions& options) {
  return options.kind == JudgeKind::kIddfs ? options.max_depth : options.ranks;
}

ProposalSet proposals_of(const JudgeInput& input, const std::vector<size_t>& ranks) {
  ProposalSet set(input.sensors, nullptr);
  for (size_t j = 0; j < input.sensors; ++j)
    if (ranks[j] != kStandBy) set[j] = (*input.ranks)(j, ranks[j]);
  return set;
}

double judge_objective(const JudgeInput& input, JudgeObjective objective, const std::vector<size_t>& ranks) {
  JudgeOptions options;
  options.objective = objective;
  options.ranks = *std::max_element(ranks.begin(), ranks.end());
  const detail::CombinationProblem problem(input, options);
  std::vector<size_t> choice(input.sensors);
  for (size_t j = 0; j < input.sensors; ++j) {
    const auto& opts = problem.options(j);
    const auto it = std::find_if(opts.begin(), opts.end(), [&](const detail::Option& o) { return o.rank == ranks[j]; });
    choice[j] = it == opts.end() ? problem.standby(j) : static_cast<size_t>(it - opts.begin());
  }
  return problem.objective(choice);
}

namespace {

double value(const ServicePlan* p) { return p ? p->combined : 0.0; }

class RankSearch {
 public:
  RankSearch(size_t n, const RankProvider& ranks, const Referee& referee, const RuleContext& context,
             const StopPredicate& should_stop)
      : n_(n), ranks_(ranks), referee_(referee), context_(context), should_stop_(should_stop), cache_(n),
        chosen_(n, 1), proposals_(n) {}

  const ServicePlan* at(size_t sensor, size_t rank) {
    auto& cached = cache_[sensor];
    while (cached.size() < rank && (cached.empty() || cached.back())) cached.push_back(ranks_(sensor, cached.size() + 1));
    return rank <= cached.size() ? cached[rank - 1] : nullptr;
  }

  // Searches every combination of ranks <= depth that uses rank `depth` at least once (the
  // rest were searched at shallower depths). Returns false when told to stop.
  bool search_depth(size_t depth) {
    depth_ = depth;
    deepest_.assign(n_, 1);
    for (size_t j = 0; j < n_; ++j)
      for (size_t r = 2; r <= depth && at(j, r); ++r) deepest_[j] = r;
    // Upper bound of what sensors j.. can still add: their first-ranked values.
    tail_bound_.assign(n_ + 1, 0.0);
    for (size_t j = n_; j-- > 0;) tail_bound_[j] = tail_bound_[j + 1] + value(at(j, 1));
    return descend(0, 0.0, false);
  }

  bool exhausted(size_t depth) {
    for (size_t j = 0; j < n_; ++j)
      if (at(j, depth)) return false;
    return true;
  }

  bool found() const { return best_total_ >= 0.0; }
  double best_total() const { return best_total_; }
  const std::vector<size_t>& best_ranks() const { return best_ranks_; }
  size_t evaluated() const { return evaluated_; }

 private:
  bool descend(size_t j, double total, bool uses_depth) {
    if (should_stop_()) return false;
    if (found() && total + tail_bound_[j] <= best_total_) return true;  // cannot beat the best
    if (j == n_) {
      if (uses_depth) evaluate(total);
      return true;
    }
    for (size_t r = 1; r <= deepest_[j]; ++r) {
      chosen_[j] = r;
      proposals_[j] = at(j, r);
      if (!descend(j + 1, total + value(proposals_[j]), uses_depth || r == depth_)) return false;
    }
    return true;
  }

  void evaluate(double total) {
    ++evaluated_;
    if (total > best_total_ && referee_.satisfied(proposals_, context_)) {
      best_total_ = total;
      best_ranks_ = chosen_;
    }
  }

  size_t n_;
  const RankProvider& ranks_;
  const Referee& referee_;
  const RuleContext& context_;
  const StopPredicate& should_stop_;
  std::vector<std::vector<const ServicePlan*>> cache_;
  std::vector<size_t> chosen_, deepest_, best_ranks_;
  std::vector<double> tail_bound_;
  ProposalSet proposals_;
  size_t depth_ = 1;
  double best_total_ = -1.0;
  size_t evaluated_ = 0;
};

}  // namespace

namespace {

// A combination that keeps the rules when the search found none: the greedy construction
// over every rank the search saw (kRepaired), or, when even that breaks a rule, the
// construction's combination anyway (it never exceeds a count limit) with what it breaks.
void hand_over_to_construction(const JudgeInput& input, JudgeOptions options, size_t ranks_seen, JudgeDecision& decision) {
  options.ranks = std::max<size_t>(ranks_seen, 1);
  const detail::CombinationProblem problem(input, options);
  const detail::Combination c = detail::construct(problem);
  decision.ranks = problem.ranks_of(c.choice);
  decision.total_visibility = c.value;
  if (c.lawful) {
    decision.status = JudgeStatus::kRepaired;
    decision.violations.clear();
  } else {
    decision.violations = problem.violations(c.choice);
  }
}

JudgeDecision iddfs_judge(const JudgeInput& input, const JudgeOptions& options, const StopPredicate& should_stop) {
  const size_t sensors = input.sensors;
  RankSearch search(sensors, *input.ranks, *input.referee, input.context, should_stop);
  ProposalSet first(sensors);
  JudgeDecision decision;
  decision.ranks.assign(sensors, 1);
  for (size_t j = 0; j < sensors; ++j) {
    first[j] = search.at(j, 1);
    decision.total_visibility += value(first[j]);
  }
  decision.evaluated = 1;
  if (input.referee->satisfied(first, input.context)) return decision;

  bool stopped = false;
  size_t depth = 2;
  for (; depth <= options.max_depth && !search.exhausted(depth); ++depth) {
    decision.depth = depth;
    if (!search.search_depth(depth)) {
      stopped = true;
      break;
    }
    if (search.found() && !options.all_depths) break;
  }
  decision.evaluated += search.evaluated();
  if (search.found()) {
    decision.status = JudgeStatus::kResolved;
    decision.ranks = search.best_ranks();
    decision.total_visibility = search.best_total();
    return decision;
  }
  decision.status = stopped ? JudgeStatus::kFallbackTimeout : JudgeStatus::kFallbackNoSolution;
  JudgeOptions sum = options;
  sum.objective = JudgeObjective::kSumOfVisibilities;  // the paper's objective
  hand_over_to_construction(input, sum, std::min(decision.depth, options.max_depth), decision);
  return decision;
}

JudgeDecision branch_and_bound_judge(const JudgeInput& input, const JudgeOptions& options,
                                     const StopPredicate& should_stop) {
  const detail::CombinationProblem problem(input, options);
  const detail::Combination start = detail::construct(problem);
  const detail::SearchResult result =
      detail::branch_and_bound(problem, start.lawful ? std::optional(start) : std::nullopt, should_stop);
  JudgeDecision decision;
  decision.evaluated = result.nodes;
  decision.depth = options.ranks;
  decision.bound = result.bound;
  const detail::Combination& chosen = result.best ? *result.best : start;
  decision.ranks = problem.ranks_of(chosen.choice);
  decision.total_visibility = chosen.value;
  if (result.best) {
    decision.status = result.complete ? JudgeStatus::kResolved : JudgeStatus::kBestFound;
  } else {
    decision.status = result.complete ? JudgeStatus::kFallbackNoSolution : JudgeStatus::kFallbackTimeout;
    decision.violations = problem.violations(chosen.choice);
  }
  return decision;
}

}  // namespace

JudgeDecision judge(const JudgeInput& input, const JudgeOptions& options, const StopPredicate& should_stop) {
  if (!input.ranks || !input.referee || !input.context.cell || !input.context.demands || !input.weights)
    throw ArgusError("judge: incomplete input");
  if (input.weights->size() != input.context.demands->size())
    throw ArgusError("judge: horizon weights and demands differ in length");
  return options.kind == JudgeKind::kIddfs ? iddfs_judge(input, options, should_stop)
                                           : branch_and_bound_judge(input, options, should_stop);
}

}  // namespace argus
