#include "argus/dispatch/agent_dispatcher.hpp"
#include "argus/dispatch/judge.hpp"
#include "argus/dispatch/referee.hpp"
#include "argus/dispatch/sensor_search.hpp"

#include "test_cell.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>

namespace argus {
namespace {

using testing::cell_of;

// A random horizon of m demand points along a random line through the workspace.
HorizonInput random_horizon(std::mt19937_64& engine, const SensorCell& cell, size_t m) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Vec3 a(0.1 + 0.8 * unit(engine), 0.1 + 0.675 * unit(engine), 0.0);
  const Vec3 step(0.2 * (unit(engine) - 0.5), 0.2 * (unit(engine) - 0.5), 0.0);
  HorizonInput h;
  h.now = 0.0;
  for (size_t i = 0; i < m; ++i) {
    h.times.push_back(0.6 * static_cast<double>(i + 1));
    h.demands.push_back(cell.demand_at(a + static_cast<double>(i) * step, h.times.back()));
  }
  h.weights = horizon_weights(m);
  return h;
}

// Random start states within each sensor's limits.
std::vector<RailState> random_states(std::mt19937_64& engine, const SensorCell& cell) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<RailState> states;
  for (const RailSensor& s : cell.sensors)
    states.push_back({unit(engine) * s.rail.length(), 0.0, s.pan.lo + unit(engine) * (s.pan.hi - s.pan.lo)});
  return states;
}

TEST(SensorSearch, PruningNeverDiscardsTheFirstRanked) {
  const SensorCell cell = cell_of("slow");
  std::mt19937_64 engine(31);
  SensorSearchOptions pruned, full;
  full.prune = false;
  size_t cut = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const size_t m = 1 + trial % 5;
    const HorizonInput h = random_horizon(engine, cell, m);
    const auto states = random_states(engine, cell);
    const size_t sensor = trial % cell.size();
    const SearchOutcome a = search_service_combinations(cell, sensor, states[sensor], h, pruned, never_stop());
    const SearchOutcome b = search_service_combinations(cell, sensor, states[sensor], h, full, never_stop());
    ASSERT_FALSE(a.ranked.empty());
    ASSERT_FALSE(b.ranked.empty());
    EXPECT_EQ(a.ranked.front().serviced, b.ranked.front().serviced) << "trial " << trial;
    EXPECT_DOUBLE_EQ(a.ranked.front().combined, b.ranked.front().combined) << "trial " << trial;
    EXPECT_LE(a.ranked.size(), b.ranked.size());
    cut += a.pruned;
  }
  EXPECT_GT(cut, 0u) << "the pruning never fired: the test proves nothing";
}

TEST(SensorSearch, RanksByCombinedVisibilityAndEvaluatesEveryServicedInstant) {
  const SensorCell cell = cell_of("slow");
  std::mt19937_64 engine(5);
  const HorizonInput h = random_horizon(engine, cell, 3);
  const SearchOutcome out = search_service_combinations(cell, 0, {0.3, 0.0, kPi / 2}, h, {}, never_stop());
  for (size_t r = 1; r < out.ranked.size(); ++r) EXPECT_GE(out.ranked[r - 1].combined, out.ranked[r].combined);
  for (const ServicePlan& p : out.ranked) {
    double combined = 0.0;
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(p.visibilities[i] > 0.0, bool(p.serviced[i]));
      combined += h.weights[i] * p.visibilities[i];
    }
    EXPECT_NEAR(p.combined, combined, 1e-9 * combined);  // eq 5
  }
  EXPECT_EQ(out.status, SearchStatus::kComplete);
}

TEST(SensorSearch, NeverServicesAnOccludedInstantAndIdlesOnlyWhenAllAre) {
  SensorCell cell = cell_of("slow");
  HorizonInput h;
  h.times = {0.6, 1.2};
  h.weights = horizon_weights(2);
  // A wall of a circle between S1's rail (y = 0) and the second demand point.
  h.demands = {cell.demand_at(Vec3(0.3, 0.3, 0.0), 0.6), cell.demand_at(Vec3(0.5, 0.5, 0.0), 1.2)};
  h.demands[1].obstacles.push_back({ObstacleShape::kRound, Vec3(0.5, 0.3, 0.0), 0.29, 0.0, 0.0});
  const SearchOutcome out = search_service_combinations(cell, 0, {0.3, 0.0, kPi / 2}, h, {}, never_stop());
  ASSERT_FALSE(out.ranked.empty());
  for (const ServicePlan& p : out.ranked) EXPECT_FALSE(p.serviced[1]);
  EXPECT_TRUE(out.ranked.front().serviced[0]);
  for (const ServicePlan& p : out.ranked) EXPECT_GE(p.first_serviced(), 0) << "[0, 0] while instant 1 is visible";

  h.demands[0].obstacles.push_back({ObstacleShape::kRound, Vec3(0.3, 0.15, 0.0), 0.14, 0.0, 0.0});
  const SearchOutcome blind = search_service_combinations(cell, 0, {0.3, 0.0, kPi / 2}, h, {}, never_stop());
  ASSERT_EQ(blind.ranked.size(), 1u);
  EXPECT_EQ(blind.ranked.front().first_serviced(), -1);  // [0, 0]: everything else is occluded
}

TEST(SensorSearch, StopsWithinItsBudgetAndKeepsTheBestSoFar) {
  const SensorCell cell = cell_of("slow");
  std::mt19937_64 engine(8);
  const HorizonInput h = random_horizon(engine, cell, 6);
  const SearchOutcome full = search_service_combinations(cell, 1, {0.5, 0.0, kPi / 2}, h, {}, never_stop());
  const SearchOutcome cut = search_service_combinations(cell, 1, {0.5, 0.0, kPi / 2}, h, {}, step_budget(20));
  EXPECT_EQ(cut.status, SearchStatus::kStopped);
  EXPECT_LE(cut.nodes, 20u);
  ASSERT_FALSE(cut.ranked.empty());  // depth-first reaches a leaf within m + 1 nodes
  EXPECT_LE(cut.ranked.front().combined, full.ranked.front().combined);
  EXPECT_LT(cut.ranked.size(), full.ranked.size());
}

// Three proposals of two instants each, for rule tests.
struct Proposals {
  std::vector<ServicePlan> plans;
  ProposalSet set() const {
    ProposalSet s;
    for (const ServicePlan& p : plans) s.push_back(&p);
    return s;
  }
};

Proposals proposals(const std::vector<std::vector<bool>>& serviced) {
  Proposals out;
  for (size_t j = 0; j < serviced.size(); ++j) {
    ServicePlan p;
    p.sensor = j;
    p.serviced = serviced[j];
    p.poses.assign(serviced[j].size(), RailState{0.5, 0.0, j < 2 ? kPi / 2 : -kPi / 2});
    p.visibilities.assign(serviced[j].size(), 1.0);
    out.plans.push_back(p);
  }
  return out;
}

TEST(Referee, EachRuleReportsTheInstantsItBreaks) {
  const SensorCell cell = cell_of("slow");
  const std::vector<Demand> demands{cell.demand_at(Vec3(0.5, 0.4, 0.0), 0.6), cell.demand_at(Vec3(0.5, 0.5, 0.0), 1.2)};
  const RuleContext context{&cell, &demands};
  const Proposals p = proposals({{true, false}, {true, false}, {true, false}});
  EXPECT_EQ(AtLeastOnePerInstant().broken_at(p.set(), context), std::vector<size_t>{1});
  EXPECT_EQ(AtMostKPerInstant(2).broken_at(p.set(), context), std::vector<size_t>{0});
  EXPECT_TRUE(AtMostKPerInstant(3).broken_at(p.set(), context).empty());
  // Instant 0 is fused from three sensors aimed at x = 0.5; instant 1 from none.
  const double fused = fused_visibility_at(p.set(), context, 0);
  EXPECT_GT(fused, 0.0);
  EXPECT_EQ(MinFusedVisibility(0.5 * fused).broken_at(p.set(), context), std::vector<size_t>{1});
  EXPECT_EQ(MinFusedVisibility(2.0 * fused).broken_at(p.set(), context), (std::vector<size_t>{0, 1}));

  Referee referee = make_referee({{"at-least-one-per-instant", 0.0}, {"at-most-k-per-instant", 0.0}}, 2);
  const auto violations = referee.violations(p.set(), context);
  ASSERT_EQ(violations.size(), 2u);
  EXPECT_EQ(violations[0].rule, "at-least-one-per-instant");
  EXPECT_EQ(violations[1].rule, "at-most-k-per-instant");
  EXPECT_FALSE(referee.monotone_in_service());
}

// Brute force over every combination of ranks: the best rule-satisfying total among those
// whose deepest rank is the shallowest that admits any (the judge's contract).
double brute_force(const std::vector<std::vector<ServicePlan>>& ranked, const Referee& referee,
                   const RuleContext& context, size_t& depth) {
  const size_t n = ranked.size();
  std::vector<size_t> r(n, 0);
  double best = -1.0;
  depth = 0;
  ProposalSet set(n);
  std::function<void(size_t)> walk = [&](size_t j) {
    if (j == n) {
      size_t deepest = 0;
      double total = 0.0;
      for (size_t i = 0; i < n; ++i) {
        set[i] = &ranked[i][r[i]];
        deepest = std::max(deepest, r[i] + 1);
        total += ranked[i][r[i]].combined;
      }
      if (!referee.satisfied(set, context)) return;
      if (depth == 0 || deepest < depth) {
        depth = deepest;
        best = total;
      } else if (deepest == depth) {
        best = std::max(best, total);
      }
      return;
    }
    for (r[j] = 0; r[j] < ranked[j].size(); ++r[j]) walk(j + 1);
  };
  walk(0);
  return best;
}

JudgeOptions iddfs() {
  JudgeOptions options;
  options.kind = JudgeKind::kIddfs;
  return options;
}

TEST(Judge, IddfsEqualsBruteForceOnSmallCases) {
  const SensorCell cell = cell_of("slow");
  std::mt19937_64 engine(77);
  const Referee referee = make_referee({{"at-least-one-per-instant", 0.0}, {"at-most-k-per-instant", 0.0}}, 2);
  SensorSearchOptions search;
  search.prune = false;
  int resolved = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const size_t m = 2 + trial % 2;
    const HorizonInput h = random_horizon(engine, cell, m);
    const auto states = random_states(engine, cell);
    std::vector<std::vector<ServicePlan>> ranked;
    for (size_t j = 0; j < cell.size(); ++j)
      ranked.push_back(search_service_combinations(cell, j, states[j], h, search, never_stop()).ranked);
    const RankProvider provider = [&](size_t j, size_t r) -> const ServicePlan* {
      return r <= ranked[j].size() ? &ranked[j][r - 1] : nullptr;
    };
    const RuleContext context{&cell, &h.demands};
    const JudgeDecision d = judge({cell.size(), &provider, &referee, context, &h.weights}, iddfs(), never_stop());
    size_t depth = 0;
    const double expected = brute_force(ranked, referee, context, depth);
    if (expected < 0.0) {
      // No combination of ranks keeps the rules; standing by (the construction) may.
      if (d.status == JudgeStatus::kRepaired)
        EXPECT_TRUE(referee.satisfied(
            accepted_proposals({cell.size(), &provider, &referee, context, &h.weights}, d).set, context));
      else
        EXPECT_EQ(d.status, JudgeStatus::kFallbackNoSolution) << "trial " << trial;
      continue;
    }
    ASSERT_NE(d.status, JudgeStatus::kFallbackNoSolution) << "trial " << trial;
    EXPECT_NEAR(d.total_visibility, expected, 1e-9 * expected) << "trial " << trial;
    if (d.status == JudgeStatus::kResolved) {
      ++resolved;
      EXPECT_EQ(d.depth, depth) << "trial " << trial;
    }
  }
  EXPECT_GT(resolved, 10) << "too few conflicts for the comparison to mean much";
}

TEST(Judge, IddfsHandsOverToTheConstructionWhenTimeRunsOut) {
  const SensorCell cell = cell_of("slow");
  std::mt19937_64 engine(3);
  const HorizonInput h = random_horizon(engine, cell, 3);
  SensorSearchOptions search;
  search.prune = false;
  std::vector<std::vector<ServicePlan>> ranked;
  for (size_t j = 0; j < cell.size(); ++j)
    ranked.push_back(search_service_combinations(cell, j, {0.5, 0.0, j < 2 ? kPi / 2 : -kPi / 2}, h, search,
                                                 never_stop()).ranked);
  const RankProvider provider = [&](size_t j, size_t r) -> const ServicePlan* {
    return r <= ranked[j].size() ? &ranked[j][r - 1] : nullptr;
  };
  // At most two sensors per instant, while all four want every instant: a conflict that deeper
  // ranks can resolve (each sensor must still service one of the three instants).
  const Referee strict = make_referee({{"at-most-k-per-instant", 0.0}}, 2);
  const RuleContext context{&cell, &h.demands};
  const JudgeInput input{cell.size(), &provider, &strict, context, &h.weights};
  const JudgeDecision timeout = judge(input, iddfs(), step_budget(3));
  // Out of time at depth 2: the greedy construction keeps the rule instead of the first ranks.
  EXPECT_EQ(timeout.status, JudgeStatus::kRepaired);
  EXPECT_TRUE(timeout.violations.empty());
  EXPECT_TRUE(strict.satisfied(accepted_proposals(input, timeout).set, context));
  EXPECT_NE(timeout.ranks, std::vector<size_t>(cell.size(), 1));
  const JudgeDecision enough = judge(input, iddfs(), never_stop());
  EXPECT_EQ(enough.status, JudgeStatus::kResolved);
  EXPECT_GT(enough.depth, 1u);

  const Referee impossible = make_referee({{"min-fused-visibility", 1e12}}, 1);
  const JudgeDecision none = judge({cell.size(), &provider, &impossible, context, &h.weights}, iddfs(), never_stop());
  EXPECT_EQ(none.status, JudgeStatus::kFallbackNoSolution);
  EXPECT_FALSE(none.violations.empty());
  const Referee easy = make_referee({{"at-least-one-per-instant", 0.0}}, 1);
  EXPECT_EQ(judge({cell.size(), &provider, &easy, context, &h.weights}, iddfs(), never_stop()).status,
            JudgeStatus::kNoConflict);
}

// Every choice of servers at every instant among the sensors whose first-ranked plans service
// it, within the count limits: the best objective the referee accepts, or -1 when it accepts
// none. (Each instant is on its own: the sensors' plans are fixed.)
double brute_force_best(const JudgeInput& input, JudgeObjective objective) {
  const size_t n = input.sensors, m = input.weights->size();
  JudgeDecision d = whole_proposals(input, std::vector<size_t>(n, 1));
  for (size_t j = 0; j < n; ++j)
    if (!(*input.ranks)(j, 1) || (*input.ranks)(j, 1)->first_serviced() < 0) d.ranks[j] = kStandBy, d.services[j].clear();
  for (size_t j = 0; j < n; ++j)
    if (d.ranks[j] != kStandBy) d.services[j].assign(m, false);
  std::vector<std::vector<bool>> plan_serves(n, std::vector<bool>(m, false));
  for (size_t j = 0; j < n; ++j)
    if (d.ranks[j] != kStandBy) plan_serves[j] = (*input.ranks)(j, 1)->serviced;
  double best = -1.0;
  // Every combination of masks, instant by instant (n <= 4, m <= 3: at most 2^12).
  std::function<void(size_t, size_t)> walk = [&](size_t i, size_t j) {
    if (i == m) {
      if (!input.referee->satisfied(accepted_proposals(input, d).set, input.context)) return;
      best = std::max(best, judge_objective(input, objective, d));
      return;
    }
    if (j == n) return walk(i + 1, 0);
    walk(i, j + 1);
    if (!plan_serves[j][i]) return;
    d.services[j][i] = true;
    walk(i, j + 1);
    d.services[j][i] = false;
  };
  walk(0, 0);
  return best;
}

TEST(Judge, BranchAndBoundEqualsBruteForceOnSmallCases) {
  std::mt19937_64 engine(91);
  int compared = 0, short_of_candidates = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const SensorCell cell = cell_of(trial % 2 ? "slow" : "fast");
    const size_t m = 1 + trial % 3;
    const HorizonInput h = random_horizon(engine, cell, m);
    const auto states = random_states(engine, cell);
    std::vector<RuleSpec> rules{{"at-least-one-per-instant", 0.0}, {"at-most-k-per-instant", 0.0}};
    if (trial % 5 == 0) rules.push_back({"min-fused-visibility", 1e4 * static_cast<double>(1 + trial % 7)});
    const Referee referee = make_referee(rules, 1 + trial % 3);
    SensorSearchOptions search;
    search.prune = false;
    std::vector<std::vector<ServicePlan>> ranked;
    for (size_t j = 0; j < cell.size(); ++j)
      ranked.push_back(search_service_combinations(cell, j, states[j], h, search, never_stop()).ranked);
    const RankProvider provider = [&](size_t j, size_t r) -> const ServicePlan* {
      return r <= ranked[j].size() ? &ranked[j][r - 1] : nullptr;
    };
    const JudgeInput input{cell.size(), &provider, &referee, {&cell, &h.demands}, &h.weights};
    JudgeOptions options;
    options.objective = trial % 4 == 3 ? JudgeObjective::kSumOfVisibilities : JudgeObjective::kFusedVisibility;
    const JudgeDecision d = judge(input, options, never_stop());
    bool every_instant_has_a_candidate = true;
    for (size_t i = 0; i < m; ++i) {
      bool any = false;
      for (size_t j = 0; j < cell.size(); ++j) any = any || ranked[j].front().serviced[i];
      every_instant_has_a_candidate = every_instant_has_a_candidate && any;
    }
    if (!every_instant_has_a_candidate) {  // the judge asks for deeper ranks: not this comparison
      ++short_of_candidates;
      continue;
    }
    const double expected = brute_force_best(input, options.objective);
    if (expected < 0.0) {
      EXPECT_EQ(d.status, JudgeStatus::kFallbackNoSolution) << "trial " << trial;
      EXPECT_FALSE(d.violations.empty());
      continue;
    }
    ++compared;
    ASSERT_EQ(d.status, JudgeStatus::kResolved) << "trial " << trial;
    EXPECT_NEAR(d.total_visibility, expected, 1e-9 * expected) << "trial " << trial;
    EXPECT_NEAR(judge_objective(input, options.objective, d), d.total_visibility, 1e-9 * expected);
    EXPECT_TRUE(referee.satisfied(accepted_proposals(input, d).set, input.context)) << "trial " << trial;
  }
  EXPECT_GT(compared, 80);
}

// Sixteen sensors on the two rails of seed 000's cell, every one wanting every instant.
SensorCell sixteen_sensor_cell(const std::string& system) {
  SensorCell cell = cell_of(system);
  const RailSensor bottom = cell.sensors[0], top = cell.sensors[2];
  const Dynamics dynamics = cell.dynamics[0];
  cell.sensors.clear();
  cell.dynamics.clear();
  for (size_t j = 0; j < 16; ++j) {
    cell.sensors.push_back(j % 2 ? top : bottom);
    cell.sensors.back().id = "S" + std::to_string(j + 1);
    cell.dynamics.push_back(dynamics);
  }
  return cell;
}

TEST(Judge, KeepsTheRulesUnderATinyBudget) {
  std::mt19937_64 engine(12);
  for (int trial = 0; trial < 10; ++trial) {
    const SensorCell cell = sixteen_sensor_cell(trial % 2 ? "slow" : "fast");
    const HorizonInput h = random_horizon(engine, cell, 3);
    const auto states = random_states(engine, cell);
    const Referee referee = make_referee({{"at-least-one-per-instant", 0.0}, {"at-most-k-per-instant", 0.0}}, 3);
    AgentOptions agents;
    const SensorSearchOptions search = search_options(agents, referee);
    std::vector<std::vector<ServicePlan>> ranked;
    for (size_t j = 0; j < cell.size(); ++j)
      ranked.push_back(search_service_combinations(cell, j, states[j], h, search, never_stop()).ranked);
    const RankProvider provider = [&](size_t j, size_t r) -> const ServicePlan* {
      return r <= ranked[j].size() ? &ranked[j][r - 1] : nullptr;
    };
    const JudgeInput input{cell.size(), &provider, &referee, {&cell, &h.demands}, &h.weights};
    // The first ranks break "at most 3": every sensor wants every instant.
    ASSERT_FALSE(referee.satisfied(accepted_proposals(input, whole_proposals(input, std::vector<size_t>(cell.size(), 1))).set,
                                   input.context));
    for (const JudgeKind kind : {JudgeKind::kBranchAndBound, JudgeKind::kIddfs}) {
      JudgeOptions options;
      options.kind = kind;
      const JudgeDecision d = judge(input, options, step_budget(0));  // no time at all
      EXPECT_TRUE(keeps_rules(d.status)) << to_string(kind) << " trial " << trial << ": " << to_string(d.status);
      EXPECT_TRUE(referee.satisfied(accepted_proposals(input, d).set, input.context)) << to_string(kind) << " trial " << trial;
      EXPECT_TRUE(d.violations.empty());
    }
    JudgeOptions options;
    const JudgeDecision rushed = judge(input, options, step_budget(0));
    const JudgeDecision exact = judge(input, options, never_stop());
    EXPECT_EQ(rushed.status, JudgeStatus::kBestFound);
    EXPECT_EQ(exact.status, JudgeStatus::kResolved);
    EXPECT_LE(rushed.total_visibility, exact.total_visibility * (1 + 1e-12));
    EXPECT_GE(rushed.total_visibility, 0.8 * exact.total_visibility) << "the construction alone is far from the optimum";
  }
}

// Ranks a hand-made judge sees: a list of plans per sensor (empty: no proposal).
struct HandRanks {
  std::vector<std::vector<ServicePlan>> ranked;
  RankProvider provider() const {
    return [this](size_t j, size_t r) -> const ServicePlan* { return r <= ranked[j].size() ? &ranked[j][r - 1] : nullptr; };
  }
};

ServicePlan hand_plan(size_t sensor, std::vector<bool> serviced) {
  ServicePlan p;
  p.sensor = sensor;
  p.visibilities.assign(serviced.size(), 0.0);
  p.poses.assign(serviced.size(), RailState{0.5, 0.0, sensor < 2 ? kPi / 2 : -kPi / 2});
  for (size_t i = 0; i < serviced.size(); ++i) p.visibilities[i] = serviced[i] ? 1.0 : 0.0;
  p.serviced = std::move(serviced);
  return p;
}

TEST(Judge, ChangesABusySensorsRankWhenThatIsTheOnlyWayToCoverAnInstant) {
  // S1 offers [1, 0] then [0, 1]; S2 only [1, 0]; S3 and S4 nothing. Every instant needs a
  // sensor: S1 must take its second rank, which leaves instant 0 to S2.
  const SensorCell cell = cell_of("slow");
  const std::vector<Demand> demands{cell.demand_at(Vec3(0.5, 0.4, 0.0), 0.6), cell.demand_at(Vec3(0.5, 0.5, 0.0), 1.2)};
  const std::vector<double> weights = horizon_weights(2);
  HandRanks h{{{hand_plan(0, {true, false}), hand_plan(0, {false, true})}, {hand_plan(1, {true, false})}, {}, {}}};
  const RankProvider ranks = h.provider();
  const Referee referee = make_referee({{"at-least-one-per-instant", 0.0}}, 4);
  const JudgeInput input{cell.size(), &ranks, &referee, {&cell, &demands}, &weights};
  const JudgeDecision d = judge(input, {}, never_stop());
  EXPECT_EQ(d.status, JudgeStatus::kResolved);
  EXPECT_EQ(d.ranks, (std::vector<size_t>{2, 1, kStandBy, kStandBy}));
  EXPECT_TRUE(referee.satisfied(accepted_proposals(input, d).set, input.context));

  // Nobody offers instant 1 at all: no choice keeps the rule, and the decision says so.
  HandRanks none{{{hand_plan(0, {true, false})}, {hand_plan(1, {true, false})}, {}, {}}};
  const RankProvider none_ranks = none.provider();
  const JudgeInput impossible{cell.size(), &none_ranks, &referee, {&cell, &demands}, &weights};
  const JudgeDecision n = judge(impossible, {}, never_stop());
  EXPECT_EQ(n.status, JudgeStatus::kFallbackNoSolution);
  ASSERT_EQ(n.violations.size(), 1u);
  EXPECT_EQ(n.violations[0].instants, std::vector<size_t>{1});
}

TEST(Judge, ContradictoryCountsEndAtOnce) {
  // At least one and at most none per instant: no choice can keep both; the judge must say so
  // and not search for ever.
  const SensorCell cell = cell_of("slow");
  const std::vector<Demand> demands{cell.demand_at(Vec3(0.5, 0.4, 0.0), 0.6), cell.demand_at(Vec3(0.5, 0.5, 0.0), 1.2)};
  const std::vector<double> weights = horizon_weights(2);
  HandRanks h{{{hand_plan(0, {true, false}), hand_plan(0, {false, true})}, {hand_plan(1, {false, true})}, {}, {}}};
  const RankProvider ranks = h.provider();
  Referee referee;
  referee.add(std::make_unique<AtLeastOnePerInstant>());
  referee.add(std::make_unique<AtMostKPerInstant>(0));
  const JudgeInput input{cell.size(), &ranks, &referee, {&cell, &demands}, &weights};
  EXPECT_FALSE(keeps_rules(judge(input, {}, step_budget(10)).status));
  EXPECT_FALSE(keeps_rules(judge(input, iddfs(), step_budget(10)).status));
}

TEST(Judge, ASensorWithoutProposalsIsStandingBy) {
  // Real time: a sensor whose proposals did not come has no rank 1; the IDDFS still decides,
  // and its decision can be read back.
  const SensorCell cell = cell_of("slow");
  const std::vector<Demand> demands{cell.demand_at(Vec3(0.5, 0.4, 0.0), 0.6)};
  const std::vector<double> weights = horizon_weights(1);
  HandRanks h{{{hand_plan(0, {true})}, {}, {hand_plan(2, {true})}, {}}};
  const RankProvider ranks = h.provider();
  const Referee referee = make_referee({{"at-least-one-per-instant", 0.0}}, 4);
  const JudgeInput input{cell.size(), &ranks, &referee, {&cell, &demands}, &weights};
  for (const JudgeOptions& options : {JudgeOptions{}, iddfs()}) {
    const JudgeDecision d = judge(input, options, never_stop());
    EXPECT_TRUE(keeps_rules(d.status));
    EXPECT_GT(judge_objective(input, JudgeObjective::kFusedVisibility, d), 0.0);
    EXPECT_EQ(accepted_proposals(input, d).set[1], nullptr);
  }
}

TEST(SensorSearch, KeepingTheBestHoldsForAMovingStartWithLimitedAcceleration) {
  // The feasible region lets a sensor that cannot stop in time be at rest at its stopping
  // point at once; from there a path reaches past the region of the start, and the bound
  // must allow for it (a moving start, an early first instant, 0.2 m/s^2).
  SensorCell cell = cell_of("slow");
  for (Dynamics& d : cell.dynamics) d = Dynamics{0.3, 0.2, kPi};
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    HorizonInput h;
    const size_t m = 2 + trial % 3;
    const Vec3 a(0.1 + 0.8 * unit(engine), 0.1 + 0.675 * unit(engine), 0.0);
    const Vec3 step(0.4 * (unit(engine) - 0.5), 0.4 * (unit(engine) - 0.5), 0.0);
    double t = 0.02 + 0.2 * unit(engine);
    for (size_t i = 0; i < m; ++i, t += 0.3 + 1.2 * unit(engine)) {
      h.times.push_back(t);
      h.demands.push_back(cell.demand_at(a + static_cast<double>(i) * step, t));
    }
    h.weights = horizon_weights(m);
    const size_t j = trial % cell.size();
    const RailSensor& s = cell.sensors[j];
    const RailState start{unit(engine) * s.rail.length(), 0.3 * (2 * unit(engine) - 1), s.pan.lo + unit(engine) * (s.pan.hi - s.pan.lo)};
    SensorSearchOptions full, kept;
    full.prune = kept.prune = false;
    kept.keep = 1 + trial % 3;
    const SearchOutcome x = search_service_combinations(cell, j, start, h, full, never_stop());
    const SearchOutcome y = search_service_combinations(cell, j, start, h, kept, never_stop());
    ASSERT_EQ(y.ranked.size(), std::min(kept.keep, x.ranked.size()));
    for (size_t r = 0; r < y.ranked.size(); ++r)
      ASSERT_EQ(y.ranked[r].serviced, x.ranked[r].serviced) << "trial " << trial << " rank " << r + 1;
  }
}

TEST(SensorSearch, TheIddfsReachesStandingByWithinItsDeepestRank) {
  const SensorCell cell = cell_of("slow");
  std::mt19937_64 engine(4);
  const HorizonInput h = random_horizon(engine, cell, 6);  // 2^6 combinations: more than 16
  AgentOptions agents;
  agents.judge.kind = JudgeKind::kIddfs;
  const Referee referee = make_referee({{"at-most-k-per-instant", 0.0}}, 3);
  const SearchOutcome out =
      search_service_combinations(cell, 0, {0.3, 0.0, kPi / 2}, h, search_options(agents, referee), never_stop());
  ASSERT_EQ(out.ranked.size(), agents.judge.max_depth);
  EXPECT_EQ(out.ranked.back().first_serviced(), -1);
}

TEST(SensorSearch, KeepingTheBestEqualsTheHeadOfTheFullRanking) {
  std::mt19937_64 engine(44);
  size_t bounded = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const SensorCell cell = cell_of(trial % 3 == 0 ? "fast" : "slow");
    const size_t m = 1 + trial % 6;
    const HorizonInput h = random_horizon(engine, cell, m);
    const auto states = random_states(engine, cell);
    const size_t sensor = trial % cell.size();
    SensorSearchOptions full, kept;
    full.prune = kept.prune = trial % 2 == 0;
    kept.keep = 1 + trial % 5;
    const SearchOutcome a = search_service_combinations(cell, sensor, states[sensor], h, full, never_stop());
    const SearchOutcome b = search_service_combinations(cell, sensor, states[sensor], h, kept, never_stop());
    ASSERT_EQ(b.ranked.size(), std::min(kept.keep, a.ranked.size())) << "trial " << trial;
    for (size_t r = 0; r < b.ranked.size(); ++r) {
      EXPECT_EQ(b.ranked[r].serviced, a.ranked[r].serviced) << "trial " << trial << " rank " << r + 1;
      EXPECT_EQ(b.ranked[r].combined, a.ranked[r].combined) << "trial " << trial << " rank " << r + 1;
      for (size_t i = 0; i < m; ++i) EXPECT_EQ(b.ranked[r].poses[i].u, a.ranked[r].poses[i].u);
    }
    EXPECT_LE(b.pose_searches, a.pose_searches);
    bounded += b.bounded;
  }
  EXPECT_GT(bounded, 0u) << "the bound never cut a subtree: the test proves nothing";
}

TEST(SensorSearch, AFastSensorSearchesEachInstantOnce) {
  const SensorCell cell = cell_of("fast");  // 2.5 m/s: the whole rail within any interval
  std::mt19937_64 engine(2);
  const HorizonInput h = random_horizon(engine, cell, 6);
  SensorSearchOptions full;
  full.prune = false;
  const SearchOutcome out = search_service_combinations(cell, 0, {0.5, 0.0, kPi / 2}, h, full, never_stop());
  EXPECT_EQ(out.pose_searches, 6u);
  EXPECT_EQ(out.nodes, 127u);  // 2^7 - 1 nodes, 2^6 leaves
}

TEST(SensorSearch, OffersStandingByLastWhenTheRulesMayNeedIt) {
  const SensorCell cell = cell_of("slow");
  std::mt19937_64 engine(6);
  for (const size_t m : {1u, 3u}) {
    const HorizonInput h = random_horizon(engine, cell, m);
    const Referee at_most = make_referee({{"at-most-k-per-instant", 0.0}}, 3);
    const Referee at_least = make_referee({{"at-least-one-per-instant", 0.0}}, 3);
    AgentOptions agents;
    const SensorSearchOptions needs = search_options(agents, at_most);
    const SensorSearchOptions paper = search_options(agents, at_least);
    EXPECT_TRUE(needs.offer_standby);
    EXPECT_FALSE(needs.prune);
    EXPECT_FALSE(paper.offer_standby);
    const SearchOutcome offered = search_service_combinations(cell, 0, {0.3, 0.0, kPi / 2}, h, needs, never_stop());
    const SearchOutcome own = search_service_combinations(cell, 0, {0.3, 0.0, kPi / 2}, h, paper, never_stop());
    ASSERT_GE(offered.ranked.size(), 2u);
    EXPECT_EQ(offered.ranked.back().first_serviced(), -1) << "m = " << m;
    EXPECT_EQ(offered.ranked.back().combined, 0.0);
    for (const ServicePlan& p : own.ranked) EXPECT_GE(p.first_serviced(), 0) << "m = " << m;
  }
}

TEST(AgentDispatcher, TheLastInstantKeepsAtMostK) {
  // One instant left, four sensors that all see it, at most three of them: only standing by
  // lets a combination keep the rule (the run's final instant, which once assigned all four).
  const SensorCell cell = cell_of("fast");
  HorizonInput h;
  h.times = {0.6};
  h.weights = horizon_weights(1);
  h.demands = {cell.demand_at(Vec3(0.5, 0.4, 0.0), 0.6)};
  const Referee referee = make_referee({{"at-least-one-per-instant", 0.0}, {"at-most-k-per-instant", 0.0}}, 3);
  for (const JudgeKind kind : {JudgeKind::kBranchAndBound, JudgeKind::kIddfs}) {
    AgentOptions agents;
    agents.judge.kind = kind;
    const SensorSearchOptions search = search_options(agents, referee);
    std::vector<std::vector<ServicePlan>> ranked;
    for (size_t j = 0; j < cell.size(); ++j)
      ranked.push_back(search_service_combinations(cell, j, {0.5, 0.0, j < 2 ? kPi / 2 : -kPi / 2}, h, search,
                                                   never_stop()).ranked);
    const RankProvider provider = [&](size_t j, size_t r) -> const ServicePlan* {
      return r <= ranked[j].size() ? &ranked[j][r - 1] : nullptr;
    };
    const JudgeInput input{cell.size(), &provider, &referee, {&cell, &h.demands}, &h.weights};
    const JudgeDecision d = judge(input, agents.judge, never_stop());
    EXPECT_EQ(d.status, JudgeStatus::kResolved) << to_string(kind);
    size_t serving = 0;
    for (const ServicePlan* p : accepted_proposals(input, d).set) serving += p && p->serviced[0];
    EXPECT_EQ(serving, 3u) << to_string(kind);
  }
}

}  // namespace
}  // namespace argus
