#include "argus/study/optimality_gap.hpp"

#include <gtest/gtest.h>

namespace argus {
namespace {

// The agents' plans use the oracle's own discretisation, so the judge can never beat it; with
// counting rules and unlimited time it meets the rules whenever the oracle can.
TEST(OptimalityGap, JudgeNeverBeatsTheOracleAndMeetsTheRulesWhenItCan) {
  size_t conflicts = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const size_t n = 2 + seed % 2, m = 2;
    const GapInstance g = random_gap_instance(seed, n, m);
    const GapSample s = measure_gap(g, 5);
    EXPECT_EQ(s.judge_satisfied, s.oracle_satisfiable) << "seed " << seed;
    if (s.oracle_satisfiable) {
      EXPECT_LE(s.ratio, 1.0 + 1e-12) << "seed " << seed;
      EXPECT_GT(s.ratio, 0.0) << "seed " << seed;
    }
    conflicts += s.status == JudgeStatus::kResolved;
  }
  EXPECT_GT(conflicts, 3u) << "too few conflicts to exercise the judge";
}

TEST(OptimalityGap, OracleFindsTheBestJointChoiceOnAHandCase) {
  GapInstance g = random_gap_instance(5, 2, 2);
  // With "at most 1 per instant" over 2 sensors and 2 instants, each sensor takes one instant.
  g.k = 1;
  const Referee referee = make_referee(g.rules, g.k);
  const OracleResult o = exhaustive_oracle(g.cell, g.states, g.horizon, referee, 4);
  ASSERT_TRUE(o.satisfiable);
  ASSERT_EQ(o.plans.size(), 2u);
  for (size_t i = 0; i < 2; ++i) EXPECT_EQ(o.plans[0].serviced[i] + o.plans[1].serviced[i], 1) << i;
  EXPECT_NEAR(o.total, o.plans[0].combined + o.plans[1].combined, 1e-9 * o.total);
  const GapSummary summary = summarize_gaps({{true, true, 0.5, JudgeStatus::kResolved}, {true, true, 1.0, JudgeStatus::kNoConflict},
                                             {false, false, 1.0, JudgeStatus::kFallbackNoSolution}});
  EXPECT_EQ(summary.oracle_satisfiable, 2u);
  EXPECT_DOUBLE_EQ(summary.mean_ratio, 0.75);
  EXPECT_DOUBLE_EQ(summary.worst_ratio, 0.5);
}

}  // namespace
}  // namespace argus
