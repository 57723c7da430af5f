#include "argus/optimize/initial_configuration.hpp"
#include "argus/core/yaml_field.hpp"
#include "argus/sim/episode.hpp"

#include <gtest/gtest.h>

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
  const Scenario again = parse_scenario(scenario_with_initial(s, "slow", moved, "written.yaml"), "written.yaml");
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

}  // namespace
}  // namespace argus
