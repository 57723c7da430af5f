// tracker.feedback: fused. The tracker takes a fix of the sensors in time order with the
// overhead frames, refuses what it cannot use, and the world relays each fix once, a tick each.

#include "argus/fusion/fuse.hpp"
#include "argus/roles/roles.hpp"
#include "argus/sim/episode.hpp"

#include <gtest/gtest.h>

namespace argus {
namespace {

Scenario with_feedback() {
  Scenario s = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml");
  s.fused_feedback = true;
  return s;
}

// The overhead camera's frames of the straight line, noise-free, every 0.05 s.
Vec3 on_line(double t) { return Vec3(0.2 * t, 0.75 - 0.125 * t, 0.0); }

TickMessage tick_at(double time) {
  TickMessage t;
  t.time = time;
  t.action = RoundAction::kReplan;
  return t;
}

PointPrediction fix_at(double time, const Vec3& where, double sigma) {
  return {where.head(2), sigma * sigma * Covariance::Identity(2, 2), time};
}

void observe_until(TrackerRole& tracker, int frames) {
  for (int k = 0; k < frames; ++k) tracker.observe(0.05 * k, on_line(0.05 * k));
}

TEST(TrackerFeedback, AFixMoreAccurateThanTheCameraTightensTheForecast) {
  const Scenario s = with_feedback();
  TrackerRole plain(s), fed(s);
  observe_until(plain, 13);
  observe_until(fed, 13);
  EXPECT_EQ(fed.take_fix(fix_at(0.6, on_line(0.6), 0.002)), std::nullopt);
  const ForecastMessage a = plain.on_tick(tick_at(0.6)), b = fed.on_tick(tick_at(0.6));
  EXPECT_LT(b.horizon.front().covariance.trace(), 0.5 * a.horizon.front().covariance.trace());
}

// What a tick carries is counted: the agent over DDS logs each refusal and the totals.
TEST(TrackerFeedback, TheFixesTicksCarryAreCountedTakenOrRefused) {
  const Scenario s = with_feedback();
  TrackerRole tracker(s);
  observe_until(tracker, 12);
  TickMessage tick = tick_at(0.6);
  tick.observation = on_line(0.6);
  tick.fix = fix_at(0.6, on_line(0.6), 0.002);
  tracker.on_tick(tick);
  tick = tick_at(0.65);
  tick.fix = fix_at(0.65, on_line(0.65), 0.05);  // worse than the overhead camera
  tracker.on_tick(tick);
  EXPECT_EQ(tracker.fixes().taken, 1u);
  EXPECT_EQ(tracker.fixes().refused, 1u);
  EXPECT_NE(tracker.fixes().latest_refusal.find("no more accurate than the overhead camera"), std::string::npos);
  // A fix newer than its tick is refused, and the frames after it are still taken.
  tick = tick_at(0.7);
  tick.observation = on_line(0.7);
  tick.fix = fix_at(1e9, on_line(0.7), 0.002);
  const ForecastMessage before = tracker.on_tick(tick);
  EXPECT_EQ(tracker.fixes().refused, 2u);
  EXPECT_NE(tracker.fixes().latest_refusal.find("newer than the tick that carries it"), std::string::npos);
  tick = tick_at(0.75);
  tick.observation = on_line(0.75) + Vec3(0.01, 0.0, 0.0);
  EXPECT_NE(tracker.on_tick(tick).horizon.front().mean, before.horizon.front().mean) << "the frame was taken";
}

TEST(TrackerFeedback, AFixInThePastIsFilteredInTimeOrder) {
  const Scenario s = with_feedback();
  TrackerRole late(s), in_order(s);
  const double t = 0.05 * 6;  // a frame's time: the fix goes after the frame of its instant
  const PointPrediction fix = fix_at(t, on_line(t) + Vec3(0.004, -0.003, 0.0), 0.003);
  for (int k = 0; k < 20; ++k) {
    in_order.observe(0.05 * k, on_line(0.05 * k));
    if (k == 6) ASSERT_EQ(in_order.take_fix(fix), std::nullopt);
    late.observe(0.05 * k, on_line(0.05 * k));
  }
  ASSERT_EQ(late.take_fix(fix), std::nullopt);  // arrives 13 frames after its time
  const ForecastMessage a = late.on_tick(tick_at(1.0)), b = in_order.on_tick(tick_at(1.0));
  ASSERT_EQ(a.horizon.size(), b.horizon.size());
  for (size_t p = 0; p < a.horizon.size(); ++p) {
    EXPECT_NEAR((a.horizon[p].mean - b.horizon[p].mean).norm(), 0.0, 1e-12);
    EXPECT_NEAR((a.horizon[p].covariance - b.horizon[p].covariance).norm(), 0.0, 1e-15);
  }
}

TEST(TrackerFeedback, WhatCannotHelpIsRefusedWithItsReason) {
  const Scenario s = with_feedback();
  TrackerRole tracker(s);
  EXPECT_NE(tracker.take_fix(fix_at(0.0, on_line(0.0), 0.002))->find("no track yet"), std::string::npos);
  observe_until(tracker, 13);
  const auto refusal = [&](const PointPrediction& fix) { return tracker.take_fix(fix).value_or("taken"); };
  EXPECT_NE(refusal(fix_at(0.6, on_line(0.6), 0.03)).find("no more accurate than the overhead camera"),
            std::string::npos);
  EXPECT_NE(refusal(fix_at(0.6, on_line(0.6) + Vec3(0.3, 0.0, 0.0), 0.002)).find("inconsistent with the track"),
            std::string::npos);
  EXPECT_NE(refusal(fix_at(-1.0, on_line(0.0), 0.002)).find("older than the updates"), std::string::npos);
  PointPrediction one_axis = fix_at(0.6, on_line(0.6), 0.002);
  one_axis.covariance(1, 1) = 0.03 * 0.03;  // better than the camera across x, worse along y
  EXPECT_NE(refusal(one_axis).find("no more accurate than the overhead camera on every axis"), std::string::npos);
  ASSERT_EQ(refusal(fix_at(0.6, on_line(0.6), 0.002)), "taken");
  EXPECT_NE(refusal(fix_at(0.6, on_line(0.6), 0.002)).find("taken already"), std::string::npos) << "not twice";
  PointPrediction nan = fix_at(0.6, on_line(0.6), 0.002);
  nan.mean(0) = std::nan("");
  EXPECT_NE(refusal(nan).find("not a finite 2-dimensional distribution"), std::string::npos);
  PointPrediction flat = fix_at(0.6, on_line(0.6), 0.002);
  flat.covariance(1, 1) = -1e-6;
  EXPECT_NE(refusal(flat).find("not symmetric positive definite"), std::string::npos);
  PointPrediction skew = fix_at(0.6, on_line(0.6), 0.002);
  skew.covariance(0, 1) = 1e-6;  // the lower triangle alone is positive definite
  EXPECT_NE(refusal(skew).find("not symmetric positive definite"), std::string::npos);
  PointPrediction three = fix_at(0.6, on_line(0.6), 0.002);
  three.mean = on_line(0.6);
  EXPECT_NE(refusal(three).find("2-dimensional"), std::string::npos);
  const Scenario plain = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml");
  TrackerRole off(plain);  // a role keeps a reference to its scenario
  EXPECT_NE(off.take_fix(fix_at(0.6, on_line(0.6), 0.002))->find("takes no feedback"), std::string::npos);
}

// The tracker keeps a bounded window of updates: a fix older than it is refused, one inside it
// is taken.
TEST(TrackerFeedback, OnlyTheLatestUpdatesAreKept) {
  const Scenario s = with_feedback();
  TrackerRole tracker(s);
  observe_until(tracker, 300);
  EXPECT_NE(tracker.take_fix(fix_at(0.05 * 10, on_line(0.05 * 10), 0.002)).value_or("taken").find("older than"),
            std::string::npos);
  EXPECT_EQ(tracker.take_fix(fix_at(0.05 * 250, on_line(0.05 * 250), 0.002)), std::nullopt);
}

// Two crossing readings fix the point; two near-parallel ones leave a direction unmeasured.
TEST(TrackerFeedback, TheMeasuredFixIsTheMeasurementsAloneWithTheirCovariance) {
  Measurement a, b;
  a.position = Vec3(0.5, 0.5, 0.0);
  a.covariance = Covariance::Zero(2, 2);
  a.covariance.diagonal() << 1e-6, 1e-2;
  b = a;
  b.covariance.diagonal() << 1e-2, 1e-6;
  b.position = Vec3(0.502, 0.498, 0.0);
  const std::vector<Measurement> crossing{a, b};
  const auto fix = measured_fix(crossing, 2, 0.6);
  ASSERT_TRUE(fix.has_value());
  EXPECT_NEAR(fix->mean(0), 0.5, 1e-3);
  EXPECT_NEAR(fix->mean(1), 0.498, 1e-3);
  EXPECT_LT(fix->covariance.maxCoeff(), 2e-6);
  EXPECT_DOUBLE_EQ(fix->time, 0.6);
  Measurement nothing = a;
  nothing.nothing_in_view = true;
  const std::vector<Measurement> none{nothing};
  EXPECT_FALSE(measured_fix(none, 2, 0.6).has_value());
}

// The world, the tracker and the heuristic coordinator of a run with feedback, in lockstep, the
// estimates handed to the world by hand.
struct FedRun {
  Scenario scenario = with_feedback();
  WorldRole world{scenario, scenario.system("fast"), 1};
  TrackerRole tracker{scenario};
  CoordinatorRole coordinator{scenario, scenario.system("fast")};

  void decide(const TickMessage& tick) { world.on_decision(coordinator.on_round(tick, tracker.on_tick(tick))); }
  // Runs until `demands` instants are serviced, deciding the tick that serviced the last one.
  bool run_until(size_t demands) {
    std::optional<TickMessage> tick;
    while ((tick = world.next_tick()) && world.demands().size() < demands) decide(*tick);
    if (!tick) return false;
    decide(*tick);
    return true;
  }
  // The data-fusion agent's estimate of the i-th serviced instant, with a fix at the truth.
  FusedMessage fused(size_t i) const {
    FusedMessage f;
    f.demand = world.demands()[i].demand;
    f.fix = fix_at(world.demands()[i].time, world.demands()[i].truth, 0.002);
    return f;
  }
};

// The world hands the fused fix to the tracker in the next tick, once; a run with feedback
// differs from one without, and argus-sim's path is deterministic with it.
TEST(TrackerFeedback, TheWorldRelaysTheFixOnceAndTheRunUsesIt) {
  const Scenario s = with_feedback();
  const EpisodeResult fed = run_episode(s, s.system("fast"), 3);
  const EpisodeResult again = run_episode(s, s.system("fast"), 3);
  const Scenario plain = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml");
  const EpisodeResult without = run_episode(plain, plain.system("fast"), 3);
  EXPECT_EQ(fed.summary.mean_v_n_true, again.summary.mean_v_n_true);
  EXPECT_NE(fed.summary.mean_v_n_true, without.summary.mean_v_n_true);
  FedRun run;
  ASSERT_TRUE(run.run_until(1)) << "the first demand instant is serviced";
  const FusedMessage fused = run.fused(0);
  run.world.on_fused(fused);
  const auto next = run.world.next_tick();
  ASSERT_TRUE(next && next->fix);
  EXPECT_DOUBLE_EQ(next->fix->time, fused.fix->time);
  run.decide(*next);
  const auto after = run.world.next_tick();
  ASSERT_TRUE(after.has_value());
  EXPECT_FALSE(after->fix.has_value()) << "delivered once";
}

// Real time: the estimates of two instants arrive between two ticks (the data-fusion agent was
// late). Each fix goes with a tick of its own, the older first, and the tracker takes both.
TEST(TrackerFeedback, FixesThatArriveTogetherGoWithATickEach) {
  FedRun run;
  ASSERT_TRUE(run.run_until(2)) << "two demand instants are serviced";
  run.world.on_fused(run.fused(1));  // the later instant's estimate first
  run.world.on_fused(run.fused(0));
  run.world.on_fused(run.fused(1));  // the same instant's fix twice: once is enough
  std::vector<double> delivered;
  std::optional<TickMessage> tick;
  for (int k = 0; k < 3 && (tick = run.world.next_tick()); ++k) {
    if (tick->fix) delivered.push_back(tick->fix->time);
    run.decide(*tick);
  }
  ASSERT_EQ(delivered.size(), 2u);
  EXPECT_DOUBLE_EQ(delivered[0], run.world.demands()[0].time);
  EXPECT_DOUBLE_EQ(delivered[1], run.world.demands()[1].time);
  EXPECT_EQ(run.tracker.fixes().taken, 2u) << run.tracker.fixes().latest_refusal;
}

}  // namespace
}  // namespace argus
