#include "argus/optimize/initial_configuration.hpp"
#include "argus/core/yaml_field.hpp"
#include "argus/sim/episode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace argus {
namespace {

Scenario straight() { return load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml"); }

TEST(InitialConfiguration, VectorBoundsAndTheWrittenScenarioAgree) {
  const Scenario s = straight();
  const Eigen::VectorXd x = initial_vector(s, s.system("slow"));
  ASSERT_EQ(x.size(), 8);
  EXPECT_DOUBLE_EQ(x(0), 0.25);  // S1 position
  EXPECT_TRUE((lower_bounds(s).array() <= x.array()).all());
  EXPECT_TRUE((x.array() <= upper_bounds(s).array()).all());
  Eigen::VectorXd moved = x;
  moved(2) = 0.6;   // S2 position
  moved(7) = -1.0;  // S4 pan
  const Scenario again = parse_scenario(scenario_with_initial(s, "slow", moved, {}, "written.yaml"), "written.yaml");
  EXPECT_EQ(initial_vector(again, again.system("slow")), moved);
  EXPECT_EQ(initial_vector(again, again.system("fast")), initial_vector(s, s.system("fast"))) << "other systems untouched";
}

TEST(InitialConfiguration, ObjectiveIsTheSimulatedConfigurationVisibility) {
  const Scenario s = straight();
  InitialConfigurationProblem p{&s, "slow", {}, 1};
  const Eigen::VectorXd x = initial_vector(s, s.system("slow"));
  EXPECT_DOUBLE_EQ(configuration_visibility(p, x), run_episode(s, s.system("slow"), 1).summary.v_c);
  // Two trajectories, P = 0.5 each: the weighted sum of eq 9.
  const Scenario parabola = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-parabolic.yaml");
  p.trajectories = {{s.trajectory, 0.5, "straight"}, {parabola.trajectory, 0.5, "parabola"}};
  Scenario on_parabola = s;
  on_parabola.trajectory = parabola.trajectory;
  const double expected = 0.5 * run_episode(s, s.system("slow"), 1).summary.v_c +
                          0.5 * run_episode(on_parabola, on_parabola.system("slow"), 1).summary.v_c;
  EXPECT_NEAR(configuration_visibility(p, x), expected, 1e-12);
}

TEST(InitialConfiguration, RefusesBadProblems) {
  const Scenario s = straight();
  InitialConfigurationProblem p{&s, "slow", {{s.trajectory, 0.7, "a"}, {s.trajectory, 0.2, "b"}}, 1};
  EXPECT_NE(p.violation().find("sum to 0.9"), std::string::npos);
  p.trajectories.clear();
  p.system = "turbo";
  EXPECT_NE(p.violation().find("no system named 'turbo'"), std::string::npos);
  EXPECT_THROW(optimize_initial_configuration(p, {}), ArgusError);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(InitialConfiguration, StartsComeFromAnotherScenariosSystem) {
  const Scenario s = straight();
  const std::string file = ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-parabolic.yaml";
  const Scenario parabola = load_scenario(file);
  EXPECT_EQ(start_from(file, s, "slow"), initial_vector(parabola, parabola.system("slow")));
  EXPECT_EQ(start_from(file + ":fast", s, "slow"), initial_vector(parabola, parabola.system("fast")));
  // A start must have the scenario's sensors, in order.
  Scenario three = s;
  three.sensors.pop_back();
  EXPECT_NE(message_of([&] { start_from(file, three, "slow"); }).find("has 4 sensors, the scenario 3"), std::string::npos);
  Scenario renamed = s;
  renamed.sensors[1].sensor.id = "T2";
  EXPECT_NE(message_of([&] { start_from(file, renamed, "slow"); }).find("sensor 2 is S2, the scenario's is T2"),
            std::string::npos);
  EXPECT_THROW(start_from(file + ":turbo", s, "slow"), ArgusError);
}

TEST(InitialConfiguration, WeightedTrajectorySpecsAreChecked) {
  const std::string file = ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-parabolic.yaml";
  const WeightedTrajectory t = weighted_trajectory(file + ":0.25");
  EXPECT_DOUBLE_EQ(t.probability, 0.25);
  EXPECT_EQ(t.source, file);
  EXPECT_NE(message_of([&] { weighted_trajectory(file); }).find("expected FILE:PROBABILITY"), std::string::npos);
  EXPECT_NE(message_of([&] { weighted_trajectory(file + ":half"); }).find("the probability is not a number"),
            std::string::npos);
}

// The straight line's expected trajectory with every system started from the configuration
// argus-optimize found for rotate-only there (tools/make-results.sh, Table 1 like for like).
Scenario expected_straight_from_rotate_only_optimum() {
  Scenario s = straight();
  s.overhead.noise_free = true;
  const std::vector<RailState> poses = {{0.6738979, 0.0, 2.3684195},
                                        {0.9987775, 0.0, 2.0940994},
                                        {0.0000631, 0.0, -1.1887316},
                                        {0.3263469, 0.0, -2.5295329}};
  for (SystemSpec& system : s.systems)
    for (size_t i = 0; i < poses.size(); ++i) system.initial[s.sensors[i].sensor.id] = poses[i];
  return s;
}

TEST(InitialConfiguration, EveryCarriageFixedIsTheRotateOnlySystem) {
  const Scenario s = expected_straight_from_rotate_only_optimum();
  SystemSpec slow = s.system("slow");
  slow.fixed_carriages = {"S1", "S2", "S3", "S4"};
  const EpisodeResult held = run_episode(s, slow, 1), rotate_only = run_episode(s, s.system("rotate-only"), 1);
  EXPECT_DOUBLE_EQ(held.summary.v_c, rotate_only.summary.v_c);
  EXPECT_DOUBLE_EQ(held.summary.mean_v_n, rotate_only.summary.mean_v_n);
}

// A fixed carriage stays where it starts at every demand instant while its pan stage turns, under
// the heuristic and the agents alike; the free carriages still travel.
TEST(InitialConfiguration, AFixedCarriageNeverLeavesItsStart) {
  const Scenario s = expected_straight_from_rotate_only_optimum();
  for (const char* name : {"slow", "slow-agents"}) {
    SystemSpec system = s.system(name);
    system.fixed_carriages = {"S1"};
    const EpisodeResult run = run_episode(s, system, 1);
    const Vec3 start = s.sensors[0].sensor.rail.point(system.initial.at("S1").u);
    double s1_turned = 0.0, others_moved = 0.0;
    for (const SensorRecord& r : run.sensors) {
      if (r.sensor == 0) {
        EXPECT_NEAR((r.position - start).norm(), 0.0, 1e-12) << name << ", demand " << r.demand;
        s1_turned = std::max(s1_turned, std::abs(r.alpha - system.initial.at("S1").alpha));
      } else {
        const Vec3 own = s.sensors[r.sensor].sensor.rail.point(system.initial.at(s.sensors[r.sensor].sensor.id).u);
        others_moved = std::max(others_moved, (r.position - own).norm());
      }
    }
    EXPECT_GT(s1_turned, 0.1) << name << ": the fixed sensor's pan stage is still dispatched";
    EXPECT_GT(others_moved, 0.05) << name << ": the free carriages travel";
  }
}

// From rotate-only's optimum the greedy slow system, every carriage free, scores below
// rotate-only (its min v_n comes late, after a carriage left to serve earlier instants); the
// search over fixed carriages finds one worth fixing and ends above rotate-only, and writes it.
TEST(InitialConfiguration, ChoosingFixedCarriagesNeverEndsBelowFixingThemAll) {
  const Scenario s = expected_straight_from_rotate_only_optimum();
  InitialConfigurationProblem p{&s, "slow", {}, 1, true};
  const Eigen::VectorXd x = initial_vector(s, s.system("slow"));
  const double all_free = configuration_visibility(p, x);
  const double all_fixed = configuration_visibility(p, x, {"S1", "S2", "S3", "S4"});
  ASSERT_LT(all_free, all_fixed) << "the case this test is about";
  FtmOptions options;
  options.initial_size = 0.1;
  options.max_evaluations = 15;
  const InitialConfiguration found = optimize_initial_configuration(p, options, {}, 1);
  EXPECT_GT(found.search.value, all_fixed);
  EXPECT_FALSE(found.fixed_carriages.empty());
  EXPECT_LT(found.fixed_carriages.size(), 4u);
  EXPECT_DOUBLE_EQ(configuration_visibility(p, found.search.x, found.fixed_carriages), found.search.value);
  const Scenario written =
      parse_scenario(scenario_with_initial(s, "slow", found.search.x, found.fixed_carriages, "w.yaml"), "w.yaml");
  EXPECT_EQ(written.system("slow").fixed_carriages, found.fixed_carriages);
  EXPECT_TRUE(written.system("medium").fixed_carriages.empty());
  // Without the choice the search keeps the system's own (none) and stays below rotate-only here,
  // spending fewer simulations: the one FTM search's.
  p.choose_fixed_carriages = false;
  const InitialConfiguration kept = optimize_initial_configuration(p, options, {}, 1);
  EXPECT_TRUE(kept.fixed_carriages.empty());
  EXPECT_LT(kept.search.value, all_fixed);
  EXPECT_LT(kept.search.evaluations, found.search.evaluations);
  EXPECT_NE(kept.search.message.find("(best of 1 starts)"), std::string::npos);
  // A scenario written with no fixed carriages has none, whatever it had.
  const Scenario had = parse_scenario(scenario_with_initial(s, "slow", x, {"S2"}, "w.yaml"), "w.yaml");
  ASSERT_EQ(had.system("slow").fixed_carriages, std::set<std::string>{"S2"});
  const std::string text = scenario_with_initial(had, "slow", x, {}, "w.yaml");
  EXPECT_EQ(text.find("fixed_carriages"), std::string::npos) << text;
}

}  // namespace
}  // namespace argus
