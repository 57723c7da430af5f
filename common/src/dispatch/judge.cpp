#include "argus/dispatch/judge.hpp"

#include "combination_search.hpp"

#include <algorithm>
#include <numeric>
#include <limits>
#include <optional>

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

JudgeDecision whole_proposals(const JudgeInput& input, const std::vector<size_t>& ranks) {
  JudgeDecision d;
  d.ranks = ranks;
  d.services.resize(input.sensors);
  for (size_t j = 0; j < input.sensors; ++j) {
    const ServicePlan* plan = ranks[j] == kStandBy ? nullptr : (*input.ranks)(j, ranks[j]);
    if (plan) d.services[j] = plan->serviced;
  }
  return d;
}

AcceptedProposals accepted_proposals(const JudgeInput& input, const JudgeDecision& decision) {
  AcceptedProposals out;
  out.plans.resize(input.sensors);  // one per sensor; `set` points into it
  out.set.assign(input.sensors, nullptr);
  for (size_t j = 0; j < input.sensors; ++j) {
    const ServicePlan* plan = decision.ranks[j] == kStandBy ? nullptr : (*input.ranks)(j, decision.ranks[j]);
    if (!plan) continue;
    ServicePlan& accepted = out.plans[j] = *plan;
    for (size_t i = 0; i < accepted.serviced.size(); ++i) {
      if (!accepted.serviced[i] || (i < decision.services[j].size() && decision.services[j][i])) continue;
      accepted.serviced[i] = false;  // released from instant i
      accepted.combined -= (*input.weights)[i] * accepted.visibilities[i];
      accepted.visibilities[i] = 0.0;
    }
    if (accepted.first_serviced() >= 0) out.set[j] = &accepted;
  }
  return out;
}

namespace {

detail::Contribution contribution_of(const JudgeInput& input, JudgeObjective objective, const ServicePlan& plan,
                                     size_t i) {
  detail::Contribution c = detail::Contribution::Zero();
  if (objective == JudgeObjective::kSumOfVisibilities) {
    c(0, 0) = plan.visibilities[i];
    return c;
  }
  const SensorCell& cell = *input.context.cell;
  const auto info = sensor_information(cell, plan.sensor, plan.poses[i], (*input.context.demands)[i]);
  if (info) c.topLeftCorner(cell.dimension, cell.dimension) = *info;
  return c;
}

detail::InstantValue instant_value(const JudgeInput& input, JudgeObjective objective) {
  return {objective, input.context.cell->norm, input.context.cell->dimension};
}

}  // namespace

double judge_objective(const JudgeInput& input, JudgeObjective objective, const JudgeDecision& decision) {
  const detail::InstantValue value = instant_value(input, objective);
  double total = 0.0;
  for (size_t i = 0; i < input.weights->size(); ++i) {
    detail::Contribution sum = detail::Contribution::Zero();
    for (size_t j = 0; j < input.sensors; ++j) {
      if (decision.ranks[j] == kStandBy || decision.services[j].size() <= i || !decision.services[j][i]) continue;
      const ServicePlan* plan = (*input.ranks)(j, decision.ranks[j]);
      if (plan && plan->serviced[i]) sum += contribution_of(input, objective, *plan, i);
    }
    total += (*input.weights)[i] * value(sum);
  }
  return total;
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

// The branch-and-bound judge's choice (see judge.hpp): each sensor's plan, who services
// every instant, and how it went.
class ServiceChoice {
 public:
  ServiceChoice(const JudgeInput& input, JudgeObjective objective, size_t ranks)
      : input_(input), objective_(objective), value_(instant_value(input, objective)), deepest_(ranks),
        limits_(input.referee->count_limits()), floor_(input.referee->fused_visibility_floor()),
        plans_(first_ranks()), choices_(input.weights->size()) {}

  JudgeDecision decide(const StopPredicate& should_stop) {
    cover_every_instant();
    // Each instant in order of its weight, proved best while the budget lasts.
    std::vector<size_t> order(choices_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return weight(a) > weight(b); });
    for (size_t i : order) choices_[i] = detail::best_servers(candidates(i), value_, limits_, floor_, should_stop);
    return decision();
  }

 private:
  double weight(size_t i) const { return (*input_.weights)[i]; }
  size_t instants() const { return choices_.size(); }
  const ServicePlan* plan(size_t j, size_t rank) const { return rank == kStandBy ? nullptr : (*input_.ranks)(j, rank); }
  static bool services_something(const ServicePlan* p) { return p && p->first_serviced() >= 0; }

  std::vector<size_t> first_ranks() const {
    std::vector<size_t> plans(input_.sensors, kStandBy);
    for (size_t j = 0; j < input_.sensors; ++j)
      if (services_something(plan(j, 1))) plans[j] = 1;
    return plans;
  }

  std::vector<detail::Candidate> candidates(size_t i) const {
    std::vector<detail::Candidate> out;
    for (size_t j = 0; j < input_.sensors; ++j) {
      const ServicePlan* p = plan(j, plans_[j]);
      if (p && p->serviced[i]) out.push_back({j, contribution_of(input_, objective_, *p, i)});
    }
    return out;
  }

  // How many candidates every instant has, each capped at the lower limit, as one number in
  // base (at_least + 1): the state of the dynamic program below.
  size_t with(size_t state, const ServicePlan* p) const {
    const size_t base = limits_.at_least + 1;
    size_t out = 0, scale = 1;
    for (size_t i = 0; i < instants(); ++i, state /= base, scale *= base) {
      const size_t count = std::min(state % base + (p && p->serviced[i] ? 1 : 0), limits_.at_least);
      out += count * scale;
    }
    return out;
  }

  // When the first ranks leave an instant short of the lower limit, the fewest sensors change
  // to a deeper rank (<= deepest_) so that every instant has enough candidates: a dynamic
  // program over the sensors and the capped counts, exact while the states stay few (else
  // the first ranks stand, and the instants short of candidates break the rule).
  void cover_every_instant() {
    if (limits_.at_least == 0) return;
    size_t states = 1;
    for (size_t i = 0; i < instants() && states <= kMostStates; ++i) states *= limits_.at_least + 1;
    if (states > kMostStates) return;
    const size_t full = states - 1;  // every count at the lower limit
    constexpr size_t kNever = std::numeric_limits<size_t>::max();
    std::vector<size_t> changes(states, kNever);
    changes[0] = 0;
    // through[j][state]: (the state before sensor j, its rank) on a cheapest way to `state`.
    std::vector<std::vector<std::pair<size_t, size_t>>> through(input_.sensors);
    for (size_t j = 0; j < input_.sensors; ++j) {
      std::vector<size_t> next(states, kNever);
      through[j].assign(states, {0, kStandBy});
      for (size_t state = 0; state < states; ++state) {
        if (changes[state] == kNever) continue;
        for (size_t rank = 0; rank <= deepest_; ++rank) {
          const ServicePlan* p = plan(j, rank);
          if (rank != plans_[j] && !services_something(p)) continue;
          if (rank > 0 && !p) break;
          const size_t to = with(state, p);
          const size_t cost = changes[state] + (rank == plans_[j] ? 0 : 1);
          if (cost < next[to]) next[to] = cost, through[j][to] = {state, rank};
        }
      }
      changes = std::move(next);
    }
    if (changes[full] == kNever) {
      covered_impossible_ = true;  // no choice of ranks gives every instant enough candidates
      return;
    }
    for (size_t j = input_.sensors, state = full; j-- > 0;) {
      plans_[j] = through[j][state].second;
      state = through[j][state].first;
    }
  }

  JudgeDecision decision() const {
    JudgeDecision d;
    d.ranks = plans_;
    d.services.assign(input_.sensors, std::vector<bool>(instants(), false));
    bool proved = true;
    for (size_t i = 0; i < instants(); ++i) {
      const auto c = candidates(i);
      for (size_t s : choices_[i].servers) d.services[c[s].sensor][i] = true;
      d.total_visibility += weight(i) * choices_[i].value;
      proved = proved && choices_[i].complete;
      d.evaluated += choices_[i].complete;
    }
    for (size_t j = 0; j < input_.sensors; ++j)
      if (std::find(d.services[j].begin(), d.services[j].end(), true) == d.services[j].end()) {
        d.ranks[j] = kStandBy;  // asked for nothing
        d.services[j].clear();
      }
    const AcceptedProposals accepted = accepted_proposals(input_, d);
    d.violations = input_.referee->violations(accepted.set, input_.context);
    if (d.violations.empty()) d.status = proved ? JudgeStatus::kResolved : JudgeStatus::kBestFound;
    else d.status = proved || covered_impossible_ ? JudgeStatus::kFallbackNoSolution : JudgeStatus::kFallbackTimeout;
    return d;
  }

  static constexpr size_t kMostStates = size_t{1} << 14;

  const JudgeInput& input_;
  JudgeObjective objective_;
  detail::InstantValue value_;
  size_t deepest_;
  CountLimits limits_;
  double floor_;
  std::vector<size_t> plans_;
  std::vector<detail::InstantChoice> choices_;
  bool covered_impossible_ = false;
};

// The branch-and-bound judge's choice when the IDDFS found none: kRepaired when it keeps the
// rules. Under the IDDFS's own objective, the sum of visibilities, unless a rule asks for a
// fused visibility, which only the fused objective can tell.
void hand_over(const JudgeInput& input, size_t ranks_seen, const StopPredicate& should_stop, JudgeDecision& decision) {
  const JudgeObjective objective = input.referee->fused_visibility_floor() > 0.0 ? JudgeObjective::kFusedVisibility
                                                                                : JudgeObjective::kSumOfVisibilities;
  JudgeDecision choice = ServiceChoice(input, objective, std::max<size_t>(ranks_seen, 1)).decide(should_stop);
  if (!keeps_rules(choice.status)) {
    decision.violations = choice.violations;
    return;
  }
  choice.status = JudgeStatus::kRepaired;
  choice.depth = decision.depth;
  choice.evaluated = decision.evaluated;
  decision = std::move(choice);
}

// Every proposal taken whole (the IDDFS's decisions).
JudgeDecision with_services(const JudgeInput& input, JudgeDecision decision) {
  decision.services = whole_proposals(input, decision.ranks).services;
  return decision;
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
  if (input.referee->satisfied(first, input.context)) return with_services(input, decision);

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
    return with_services(input, decision);
  }
  decision.status = stopped ? JudgeStatus::kFallbackTimeout : JudgeStatus::kFallbackNoSolution;
  decision = with_services(input, decision);
  decision.violations = input.referee->violations(first, input.context);
  hand_over(input, std::min(decision.depth, options.max_depth), stopped ? StopPredicate([] { return true; }) : should_stop,
            decision);
  return decision;
}

JudgeDecision branch_and_bound_judge(const JudgeInput& input, const JudgeOptions& options,
                                     const StopPredicate& should_stop) {
  JudgeDecision d = ServiceChoice(input, options.objective, options.ranks).decide(should_stop);
  d.depth = options.ranks;
  return d;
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
