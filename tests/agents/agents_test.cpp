#include "argus/agents/agents.hpp"

#include <gtest/gtest.h>

namespace argus {
namespace {

Scenario shipped(const std::string& name) {
  return load_scenario(std::string(ARGUS_SOURCE_DIR "/deploy/scenarios/") + name + ".yaml");
}

TEST(Agents, WorldRefusesOutOfOrderDecisions) {
  const Scenario s = shipped("naish2001-straight");
  WorldAgent world(s, s.system("slow"), 1);
  TrackerAgent tracker(s);
  CoordinatorAgent coordinator(s, s.system("slow"));
  const auto tick = world.next_tick();
  ASSERT_TRUE(tick.has_value());
  EXPECT_EQ(tick->action, RoundAction::kPlan);
  ASSERT_TRUE(tick->observation.has_value());
  EXPECT_THROW(world.next_tick(), ArgusError);  // the round has no decision yet
  DecisionMessage decision = coordinator.on_round(*tick, tracker.on_tick(*tick));
  decision.round += 1;
  EXPECT_THROW(world.on_decision(decision), ArgusError);
  decision.round -= 1;
  decision.plan.tasks.pop_back();
  EXPECT_THROW(world.on_decision(decision), ArgusError);
}

TEST(Agents, TrackerNeedsAnObservationFirst) {
  const Scenario s = shipped("naish2001-straight");
  TrackerAgent tracker(s);
  TickMessage tick;
  tick.round = 1;
  EXPECT_THROW(tracker.on_tick(tick), ArgusError);
}

}  // namespace
}  // namespace argus
