#include "argus/dispatch/judge.hpp"

#include <algorithm>

namespace argus {

std::string to_string(JudgeStatus status) {
  switch (status) {
    case JudgeStatus::kNoConflict: return "no-conflict";
    case JudgeStatus::kResolved: return "resolved";
    case JudgeStatus::kFallbackTimeout: return "fallback-timeout";
    case JudgeStatus::kFallbackNoSolution: return "fallback-no-solution";
  }
  return "unknown";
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

JudgeDecision judge(size_t sensors, const RankProvider& ranks, const Referee& referee, const RuleContext& context,
                    const JudgeOptions& options, const StopPredicate& should_stop) {
  RankSearch search(sensors, ranks, referee, context, should_stop);
  ProposalSet first(sensors);
  JudgeDecision decision;
  decision.ranks.assign(sensors, 1);
  for (size_t j = 0; j < sensors; ++j) {
    first[j] = search.at(j, 1);
    decision.total_visibility += value(first[j]);
  }
  decision.evaluated = 1;
  if (referee.satisfied(first, context)) return decision;

  bool stopped = false;
  for (size_t depth = 2; depth <= options.max_depth && !search.exhausted(depth); ++depth) {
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
  // No rule-satisfying combination in time: keep the sensors' own first choices (no deadlock).
  decision.status = stopped ? JudgeStatus::kFallbackTimeout : JudgeStatus::kFallbackNoSolution;
  decision.violations = referee.violations(first, context);
  return decision;
}

}  // namespace argus
