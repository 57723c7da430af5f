#include "argus/optimize/initial_configuration.hpp"
#include "argus/sim/episode.hpp"

#include <gtest/gtest.h>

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
  const Scenario again = parse_scenario(scenario_with_initial(s, "slow", moved), "written.yaml");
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

}  // namespace
}  // namespace argus
