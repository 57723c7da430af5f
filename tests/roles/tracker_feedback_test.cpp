// tracker.feedback: fused. The tracker takes a fix of the sensors in time order with the
// overhead frames, refuses what it cannot use, and the world relays each fix once, a tick each.

#include "argus/fusion/fuse.hpp"
#include "argus/roles/roles.hpp"
#include "argus/sim/episode.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <algorithm>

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

// Both trackers forecast the same horizon at `time`, to rounding.
void expect_same_forecasts(TrackerRole& a, TrackerRole& b, double time) {
  const ForecastMessage fa = a.on_tick(tick_at(time)), fb = b.on_tick(tick_at(time));
  ASSERT_EQ(fa.horizon.size(), fb.horizon.size());
  for (size_t p = 0; p < fa.horizon.size(); ++p) {
    EXPECT_NEAR((fa.horizon[p].mean - fb.horizon[p].mean).norm(), 0.0, 1e-12);
    EXPECT_NEAR((fa.horizon[p].covariance - fb.horizon[p].covariance).norm(), 0.0, 1e-15);
  }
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
  expect_same_forecasts(late, in_order, 1.0);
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
  observe_until(tracker, 300);  // more frames than the 256 kept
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

// tracker.feedback: continuous. Every frame, the four sensors of the parabola's cell turned to
// the object read it, and the tracker filters their readings as well as the camera's.
class Sightings : public ::testing::Test {
 protected:
  struct Forecasts {
    double mean_nees = 0.0;  // of the forecast of each demand instant, one frame before it
    double rms_error = 0.0;  // m, per axis
    size_t taken = 0;  // sightings
    size_t refused = 0;
  };

  // The parabola, its tracker taking the sensors' readings with every frame or not.
  static Scenario parabola(bool sighted = true) {
    Scenario s = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-parabolic.yaml");
    s.fused_feedback = s.continuous_feedback = sighted;
    return s;
  }

  // `runs` runs of the parabola; the forecast of each demand instant from the frame 0.05 s
  // before it, over the instants after the first second.
  static Forecasts forecast_errors(bool sighted, int runs) {
    const Scenario s = parabola(sighted);
    const SensorCell cell = make_cell(s, s.systems.front());
    const std::vector<double> demands = demand_times(s);
    Forecasts out;
    size_t samples = 0;
    for (int run = 0; run < runs; ++run) {
      TrackerRole tracker(s);
      GaussianNoise camera(100 + static_cast<std::uint64_t>(run));
      ReadingSimulator sensors(cell, {}, 200 + static_cast<std::uint64_t>(run));
      std::vector<RailState> states = initial_states(s, s.systems.front());
      for (int frame = 0; 0.05 * frame < demands.back(); ++frame) {
        const double t = 0.05 * frame;
        const auto next = std::upper_bound(demands.begin(), demands.end(), t + 1e-9);
        TickMessage tick = tick_at(t);
        tick.window_start = static_cast<std::uint32_t>(next - demands.begin());
        const Vec3 truth = object_position(s, t);
        tick.observation = truth + 0.02 * Vec3(camera.next(), camera.next(), 0.0);
        if (sighted) tick.sightings = readings_of(cell, states, truth, t, sensors);
        const ForecastMessage f = tracker.on_tick(tick);
        if (t < 1.0 || std::abs(*next - t - 0.05) > 1e-9) continue;
        const Eigen::Vector2d e = f.horizon.front().mean - object_position(s, *next).head(2);
        out.mean_nees += e.dot(f.horizon.front().covariance.llt().solve(e));
        out.rms_error += e.squaredNorm() / 2.0;
        ++samples;
      }
      out.taken += tracker.sightings().taken;
      out.refused += tracker.sightings().refused;
    }
    out.mean_nees /= static_cast<double>(samples);
    out.rms_error = std::sqrt(out.rms_error / static_cast<double>(samples));
    return out;
  }

  // Each sensor turned to the object (within its pan range on this cell); those that see it read it.
  static std::vector<Reading> readings_of(const SensorCell& cell, std::vector<RailState>& states, const Vec3& truth,
                                          double t, ReadingSimulator& sensors) {
    const Demand seen = cell.demand_at(truth, t);
    std::vector<Reading> out;
    for (size_t i = 0; i < cell.size(); ++i) {
      const Vec3 d = truth - cell.sensors[i].sensing_pose(states[i]).position;
      states[i].alpha = std::atan2(d.y(), d.x());
      if (sensor_visibility(cell, i, states[i], seen) > 0.0)
        out.push_back(sensors.read(i, states[i], seen.target, -1, t));
    }
    return out;
  }
};

// Measured when written: camera alone, mean NEES 2.05 and 10.6 mm per axis; with the sightings
// 1.80 and 2.9 mm, 7 of 62 400 sightings refused. A little cautious (docs/models.md,
// "Sensors that track"), never overconfident.
TEST_F(Sightings, SharpenTheForecastAndKeepItConsistent) {
  const Forecasts camera = forecast_errors(false, 100), sighted = forecast_errors(true, 100);
  EXPECT_LT(sighted.rms_error, 0.4 * camera.rms_error);
  EXPECT_GT(sighted.mean_nees, 1.5);
  EXPECT_LT(sighted.mean_nees, 2.2);
  EXPECT_GT(sighted.taken, 40000u);
  EXPECT_LT(sighted.refused, sighted.taken / 1000);
}

// A late fix goes before the sightings after its time, which are read again at the prediction the
// fix leaves: the track is the one taken in order. One fix per instant, sightings or not.
TEST_F(Sightings, ALateFixGivesTheTrackOfOneTakenInOrder) {
  const Scenario s = parabola();
  const SensorCell cell = make_cell(s, s.systems.front());
  TrackerRole late(s), in_order(s);
  ReadingSimulator sensors(cell, {}, 11);
  GaussianNoise camera(12);
  std::vector<RailState> states = initial_states(s, s.systems.front());
  const double t_fix = 0.05 * 24;
  const PointPrediction fix = fix_at(t_fix, object_position(s, t_fix) + Vec3(0.003, -0.002, 0.0), 0.004);
  for (int frame = 0; frame <= 40; ++frame) {
    const double t = 0.05 * frame;
    TickMessage tick = tick_at(t);
    tick.observation = object_position(s, t) + 0.02 * Vec3(camera.next(), camera.next(), 0.0);
    tick.sightings = readings_of(cell, states, object_position(s, t), t, sensors);
    late.on_tick(tick);
    if (frame == 24) tick.fix = fix;
    in_order.on_tick(tick);
  }
  ASSERT_EQ(in_order.fixes().taken, 1u);
  ASSERT_EQ(late.take_fix(fix), std::nullopt);  // 16 frames late
  EXPECT_EQ(late.take_fix(fix), "a fix of that instant is taken already");
  expect_same_forecasts(late, in_order, 2.0);
}

// What the tracker turns away, each with its reason, counted; the track is left as it was.
TEST_F(Sightings, AreRefusedWhenTheyCannotBeTheLatestFramesOrAreFarOff) {
  const Scenario s = parabola();
  const SensorCell cell = make_cell(s, s.systems.front());
  TrackerRole tracker(s);
  ReadingSimulator sensors(cell, {}, 7);
  std::vector<RailState> states = initial_states(s, s.systems.front());
  Reading early = readings_of(cell, states, object_position(s, 0.0), 0.0, sensors).front();
  EXPECT_EQ(tracker.take_sighting(early), "no track yet");
  for (int frame = 0; frame <= 20; ++frame) tracker.observe(0.05 * frame, object_position(s, 0.05 * frame));
  const std::vector<Reading> all = readings_of(cell, states, object_position(s, 1.0), 1.0, sensors);
  ASSERT_GE(all.size(), 3u);
  const Reading& now = all[0];
  EXPECT_EQ(tracker.take_sighting(now), std::nullopt);
  EXPECT_EQ(tracker.take_sighting(early), "not of the latest frame's time");
  EXPECT_EQ(tracker.take_sighting(now), "a reading of that sensor at that time is taken already");
  Reading stranger = now;
  stranger.sensor = 9;
  EXPECT_EQ(tracker.take_sighting(stranger), "no sensor 9");
  Reading far = all[1];
  far.values.x() += 0.2;  // 20 cm long: a stuck or faulty sensor
  EXPECT_NE(tracker.take_sighting(far)->find("inconsistent with the track"), std::string::npos);
  Reading broken = all[2];
  broken.values.y() = std::nan("");
  EXPECT_NE(tracker.take_sighting(broken)->find("not a finite number"), std::string::npos);
  TickMessage frameless = tick_at(1.0);  // sightings on a tick without a frame
  frameless.sightings = {all[2]};
  frameless.sightings[0].values.y() = 0.0;
  tracker.on_tick(frameless);
  EXPECT_EQ(tracker.sightings().refused, 1u);
  EXPECT_EQ(tracker.sightings().latest_refusal, "not with a frame");
  Scenario camera_only = s;
  camera_only.continuous_feedback = false;
  TrackerRole off(camera_only);
  EXPECT_EQ(off.take_sighting(now), "the scenario's tracker takes no sightings");
}

}  // namespace
}  // namespace argus
