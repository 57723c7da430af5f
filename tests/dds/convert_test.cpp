// The DDS boundary checks what arrives: a message that does not fit the run is refused with
// the round and the reason, never half-applied.

#include "argus/dds/convert.hpp"
#include "argus/dds/contract.hpp"
#include "argus/dispatch/judge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace argus::dds {
namespace {

const std::vector<std::string> kIds{"S1", "S2"};

DecisionMessage two_sensor_decision() {
  DecisionMessage d;
  d.round = 7;
  PointPrediction p;
  p.mean = VecN::Zero(2);
  p.covariance = Covariance::Identity(2, 2);
  p.time = 0.6;
  d.plan.slots.push_back({0, p});
  d.plan.tasks = {{Role::kAssigned, 0, {0.1, 0.0, 1.0}}, {Role::kIdle, -1, {0.2, 0.0, 2.0}}};
  d.plan.fusion_subset = {0};
  d.plan.coordination = "resolved";
  d.left_out = {{1, "no proposal by the deadline"}};
  return d;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ArgusError& e) {
    return e.what();
  }
  return "";
}

TEST(Convert, DecisionRoundTrips) {
  const DecisionMessage d = from_wire(to_wire(two_sensor_decision(), kIds), kIds, 2);
  EXPECT_EQ(d.round, 7u);
  EXPECT_EQ(d.plan.fusion_subset, std::vector<size_t>{0});
  EXPECT_EQ(d.plan.tasks[0].role, Role::kAssigned);
  EXPECT_DOUBLE_EQ(d.plan.tasks[1].goal.alpha, 2.0);
  EXPECT_EQ(d.left_out, two_sensor_decision().left_out);
  EXPECT_EQ(d.plan.coordination, "resolved");
}

TEST(Convert, BadDecisionsAreRefusedWithRoundAndReason) {
  msg::Decision w = to_wire(two_sensor_decision(), kIds);
  auto tasks = w.tasks();
  tasks[1].sensor("S9");
  w.tasks(tasks);
  EXPECT_NE(error_of([&] { from_wire(w, kIds, 2); }).find("decision of round 7: names unknown sensor 'S9'"), std::string::npos);
  tasks[1].sensor("S1");
  w.tasks(tasks);
  EXPECT_NE(error_of([&] { from_wire(w, kIds, 2); }).find("gives sensor 'S1' two tasks"), std::string::npos);
  tasks.pop_back();
  w.tasks(tasks);
  EXPECT_NE(error_of([&] { from_wire(w, kIds, 2); }).find("leaves a sensor without a task"), std::string::npos);
  w = to_wire(two_sensor_decision(), kIds);
  tasks = w.tasks();
  tasks[0].role(static_cast<msg::TaskRole>(7));  // a value the contract does not name
  w.tasks(tasks);
  EXPECT_NE(error_of([&] { from_wire(w, kIds, 2); }).find("an unknown task role"), std::string::npos);
  w = to_wire(two_sensor_decision(), kIds);
  w.coordination(static_cast<msg::Coordination>(42));
  EXPECT_NE(error_of([&] { from_wire(w, kIds, 2); }).find("an unknown coordination outcome"), std::string::npos);
  DecisionMessage odd = two_sensor_decision();
  odd.plan.coordination = "improvised";
  EXPECT_NE(error_of([&] { to_wire(odd, kIds); }).find("coordination 'improvised' is not in the wire contract"),
            std::string::npos);
}

TEST(Convert, BadTicksForecastsAndProposalsAreRefused) {
  TickMessage tick;
  tick.round = 3;
  tick.states = {RailState{}, RailState{}};
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 3); }).find("tick of round 3: carries 2 sensor states for 3 sensors"),
            std::string::npos);
  tick.states.push_back(RailState{std::nan(""), 0.0, 0.0});
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 3); }).find("tick of round 3: a sensor state holds a non-finite number"),
            std::string::npos);
  tick.states.pop_back();
  tick.time = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 2); }).find("its time is not a finite number"), std::string::npos);
  tick.time = 1.0;
  tick.observation = Vec3(0.1, std::nan(""), 0.0);
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 2); }).find("its observation holds a non-finite number"), std::string::npos);
  msg::Forecast empty;
  empty.round(4);
  EXPECT_NE(error_of([&] { from_wire(empty, 2); }).find("forecast of round 4: has an empty horizon"), std::string::npos);

  ServicePlan plan;
  plan.serviced = {true, false};
  plan.poses = {RailState{0.1, 0.0, 1.0}, RailState{0.1, 0.0, 1.0}};
  plan.visibilities = {5.0, 0.0};
  plan.combined = 2.5;
  msg::Proposal p = to_wire(&plan, "S1", 5, 1);
  EXPECT_TRUE(from_wire(p, 0, 2).has_value());
  EXPECT_NE(error_of([&] { from_wire(p, 0, 3); }).find("does not cover the 3 instants"), std::string::npos);
  p.visibilities({std::nan(""), 0.0});
  EXPECT_NE(error_of([&] { from_wire(p, 0, 2); }).find("non-finite or negative"), std::string::npos);
  EXPECT_FALSE(from_wire(to_wire(nullptr, "S1", 5, 9), 0, 2).has_value());  // exhausted
}

TEST(Convert, ReadingsCarryThePriorTheDecisionPlannedFor) {
  const std::vector<std::string> ids{"S1", "S2"};
  ReadingsMessage r;
  r.demand = 4;
  r.time = 2.4;
  r.readings.push_back({1, 4, 2.4, RailState{0.3, 0.0, 1.0}, Vec3(0.2, 0.01, 0.0), std::nullopt});
  EXPECT_FALSE(from_wire(to_wire(r, ids), ids, 2).prior.has_value());
  PointPrediction p;
  p.mean = VecN::Constant(2, 0.4);
  p.covariance = Covariance::Identity(2, 2) * 4e-4;
  p.time = 2.4;
  r.prior = p;
  const ReadingsMessage back = from_wire(to_wire(r, ids), ids, 2);
  ASSERT_TRUE(back.prior.has_value());
  EXPECT_EQ(back.prior->mean, p.mean);
  EXPECT_EQ(back.prior->covariance, p.covariance);
  msg::ReadingSet w = to_wire(r, ids);
  w.prior().mean().x(std::nan(""));
  EXPECT_NE(error_of([&] { from_wire(w, ids, 2); }).find("non-finite"), std::string::npos);
}

TEST(Convert, AMeasurementCarriesItsSighting) {
  const std::vector<std::string> ids{"S1", "S2"};
  Measurement m;
  m.sensor = 1;
  m.demand = 2;
  m.position = Vec3(0.4, 0.5, 0.0);
  m.covariance = Covariance::Identity(2, 2) * 1e-4;
  EXPECT_FALSE(from_wire(to_wire(m, ids), ids, 2).sighting.has_value());
  m.sighting = Sighting{Vec3(0.3, 0.0, 0.0), 1.2, 0.51, -0.07};
  const Measurement back = from_wire(to_wire(m, ids), ids, 2);
  ASSERT_TRUE(back.sighting.has_value());
  EXPECT_EQ(back.sighting->origin, m.sighting->origin);
  EXPECT_EQ(back.sighting->axis, 1.2);
  EXPECT_EQ(back.sighting->range, 0.51);
  EXPECT_EQ(back.sighting->bearing, -0.07);
}

// measurement: image over the wire: a camera's reading carries the scene its agent renders (a
// finite point with a unit normal, refused otherwise), and a camera that found no marker answers
// with a measurement that says so.
TEST(Convert, AReadingCarriesTheSceneAndAMeasurementThatNothingWasInView) {
  const std::vector<std::string> ids{"C1", "C2"};
  ReadingsMessage r;
  r.demand = 3;
  r.time = 15.0;
  Reading scene;
  scene.sensor = 1;
  scene.scene = Target(Vec3(0.2, 0.3, 0.0), Vec3::UnitZ());
  r.readings.push_back(scene);
  const ReadingsMessage back = from_wire(to_wire(r, ids), ids, 3);
  ASSERT_TRUE(back.readings.at(0).scene.has_value());
  EXPECT_EQ(back.readings[0].scene->position, scene.scene->position);
  EXPECT_EQ(back.readings[0].scene->normal, scene.scene->normal);
  r.readings[0].scene.reset();
  EXPECT_FALSE(from_wire(to_wire(r, ids), ids, 3).readings[0].scene.has_value());
  msg::ReadingSet w = to_wire(r, ids);
  w.readings()[0].has_scene(true);
  w.readings()[0].scene_normal().z(2.0);
  EXPECT_NE(error_of([&] { from_wire(w, ids, 3); }).find("the scene of C2 is not a finite point with a unit normal"),
            std::string::npos);

  Measurement nothing;
  nothing.sensor = 0;
  nothing.demand = 3;
  nothing.nothing_in_view = true;
  const Measurement answer = from_wire(to_wire(nothing, ids), ids, 3);
  EXPECT_TRUE(answer.nothing_in_view);
  EXPECT_EQ(answer.sensor, 0u);
  EXPECT_EQ(answer.demand, 3);
}

PointPrediction planar_fix() {
  PointPrediction fix;
  fix.time = 1.2;
  fix.mean = VecN(2);
  fix.mean << 0.4, 0.5;
  fix.covariance = Covariance(2, 2);
  fix.covariance << 4e-6, 1e-6, 1e-6, 9e-6;
  return fix;
}

void expect_same_fix(const std::optional<PointPrediction>& got, const PointPrediction& sent) {
  ASSERT_TRUE(got.has_value());
  EXPECT_DOUBLE_EQ(got->time, sent.time);
  EXPECT_EQ(got->mean, sent.mean);
  EXPECT_EQ(got->covariance, sent.covariance);
}

// tracker.feedback: fused (protocol 6): the fusion agent's fix reaches the world, and the
// world's tick takes it to the tracker, in the sensors' dimension; a fix that no tracker could
// read is refused at the boundary with the message it came in.
TEST(Convert, TheSensorsFixTravelsInFusedEstimatesAndTicks) {
  FusedMessage fused;
  fused.demand = 2;
  EXPECT_FALSE(from_wire(to_wire(fused, kIds), kIds).fix.has_value());
  fused.fix = planar_fix();
  expect_same_fix(from_wire(to_wire(fused, kIds), kIds).fix, planar_fix());

  TickMessage tick;
  tick.round = 9;
  tick.states = {RailState{}, RailState{}};
  EXPECT_FALSE(from_wire(to_wire(tick), 2).fix.has_value());
  tick.fix = planar_fix();
  expect_same_fix(from_wire(to_wire(tick), 2).fix, planar_fix());

  msg::Tick wire = to_wire(tick);
  msg::SensorFix bad = wire.fix();
  bad.dimension(4);
  wire.fix(bad);
  EXPECT_NE(error_of([&] { from_wire(wire, 2); }).find("tick of round 9: its fix has dimension 4, not 2 or 3"),
            std::string::npos);
  tick.fix->covariance(1, 1) = std::nan("");
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 2); }).find("tick of round 9: its fix holds a non-finite number"),
            std::string::npos);
  fused.fix->time = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of([&] {
              from_wire(to_wire(fused, kIds), kIds);
            }).find("fused estimate of demand instant 2: its fix holds a non-finite number"),
            std::string::npos);
}

// tracker.feedback: continuous (protocol 7): a tick's sightings travel as the sensor's index and
// its head-frame values, and come back as readings of the tick's time from the tick's state of
// that sensor; a sighting of a sensor the tick has no state of, a second one of a sensor, or a
// non-finite value is refused at the boundary.
TEST(Convert, ATicksSightingsComeBackAsReadingsOfItsTimeAndStates) {
  TickMessage tick;
  tick.round = 4;
  tick.time = 1.25;
  tick.states = {RailState{0.1, 0.0, 0.5}, RailState{0.7, 0.0, 2.0}};
  tick.observation = Vec3(0.4, 0.3, 0.0);
  Reading r;
  r.sensor = 1;
  r.demand = -1;
  r.time = 1.25;
  r.state = tick.states[1];
  r.values = Vec3(0.31, -0.02, 0.0);
  tick.sightings = {r};
  const TickMessage back = from_wire(to_wire(tick), 2);
  ASSERT_EQ(back.sightings.size(), 1u);
  EXPECT_EQ(back.sightings[0].sensor, 1u);
  EXPECT_EQ(back.sightings[0].demand, -1);
  EXPECT_EQ(back.sightings[0].time, 1.25);
  EXPECT_EQ(back.sightings[0].state.alpha, 2.0);
  EXPECT_EQ(back.sightings[0].values, r.values);

  tick.sightings = {r, r};
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 2); }).find("tick of round 4: has two sightings of sensor 1"),
            std::string::npos);
  tick.sightings[1].sensor = 2;
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 2); }).find("sighting of sensor 2, which it has no state of"),
            std::string::npos);
  TickMessage finish = tick;  // a FINISH tick's states are not counted: the cell's size bounds the sightings
  finish.action = RoundAction::kFinish;
  finish.sightings = {r};
  EXPECT_NE(error_of([&] { from_wire(to_wire(finish), 1); }).find("sighting of sensor 1, which it has no state of"),
            std::string::npos);
  tick.sightings = {r};
  tick.sightings[0].values.x() = std::nan("");
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 2); }).find("a sighting holds a non-finite number"),
            std::string::npos);
  tick.sightings = {r};
  tick.observation.reset();
  EXPECT_NE(error_of([&] { from_wire(to_wire(tick), 2); }).find("has sightings but no frame"), std::string::npos);
}

TEST(Convert, EveryCoordinationOutcomeOfTheLibraryIsInTheContract) {
  for (const std::string c : {"heuristic", "heuristic+rl", "all-sensors", "no-conflict", "resolved", "best-found",
                              "repaired", "fallback-timeout", "fallback-no-solution"})
    EXPECT_EQ(coordination_from_wire(coordination_to_wire(c)), c);
  for (const JudgeStatus s : {JudgeStatus::kNoConflict, JudgeStatus::kResolved, JudgeStatus::kBestFound,
                              JudgeStatus::kRepaired, JudgeStatus::kFallbackTimeout, JudgeStatus::kFallbackNoSolution})
    EXPECT_NO_THROW(coordination_to_wire(to_string(s))) << to_string(s);
}

TEST(Convert, APoseQueryCarriesItsPointsSpreadAndABadSpreadIsRefused) {
  PoseQuery q;
  q.sensor = 1;
  q.from = {0.2, 0.0, 0.5};
  q.dt = 0.6;
  q.point = Vec3(0.3, 0.4, 0.0);
  q.time = 1.2;
  q.spread = Covariance(2, 2);
  q.spread << 4e-4, 1e-4, 1e-4, 9e-4;
  const auto back = from_wire(to_wire({q}, 5, 0, kIds), kIds, 2);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].spread, q.spread);
  q.spread = Covariance();
  EXPECT_EQ(from_wire(to_wire({q}, 5, 0, kIds), kIds, 2)[0].spread.size(), 0) << "no spread: the point alone";

  auto refused = [&](const Covariance& spread) {
    PoseQuery bad = q;
    bad.spread = spread;
    return error_of([&] { from_wire(to_wire({bad}, 5, 0, kIds), kIds, 2); });
  };
  Covariance skew(2, 2), negative(2, 2), nan(2, 2);
  skew << 4e-4, 1e-4, 2e-4, 9e-4;
  negative << 4e-4, 0.0, 0.0, -1e-4;
  nan << 4e-4, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refused(skew).find("pose request of round 5: a query's spread is not symmetric"), std::string::npos);
  EXPECT_NE(refused(negative).find("not a covariance"), std::string::npos);
  EXPECT_NE(refused(nan).find("non-finite"), std::string::npos);
}

TEST(Convert, AStatusCarriesThisBuildsProtocolVersion) {
  const msg::AgentStatus s = status_of("judge", msg::AGENT_READY, {{3, 120.5}});
  EXPECT_EQ(s.protocol(), protocol_version());
  EXPECT_EQ(protocol_version(), msg::PROTOCOL_VERSION);
  ASSERT_EQ(s.latencies().size(), 1u);
  EXPECT_EQ(s.latencies()[0].round(), 3u);
  EXPECT_EQ(to_string(s.state()), "ready");
}

TEST(Convert, AMonitorSampleRoundTripsAndBadFiguresAreRefused) {
  MonitorMessage m;
  m.round = 12;
  m.time = 0.6;
  m.truth = Vec3(0.12, 0.675, 0.0);
  m.latest_demand = MonitorMessage::DemandFigures{0, 0.6, 0.02, 0.025, 0.8, false};
  m.latest_latency = MonitorMessage::RoundLatency{11, 2100.0};
  const MonitorMessage back = from_wire(to_wire(m), 9);
  EXPECT_EQ(back.round, 12u);
  EXPECT_TRUE(back.truth.isApprox(m.truth));
  ASSERT_TRUE(back.latest_demand && back.latest_latency);
  EXPECT_DOUBLE_EQ(back.latest_demand->v_n, 0.8);
  EXPECT_EQ(back.latest_latency->round, 11u);
  // Before the first demand instant and the first decision: neither figure.
  const MonitorMessage early = from_wire(to_wire(MonitorMessage{}), 9);
  EXPECT_FALSE(early.latest_demand);
  EXPECT_FALSE(early.latest_latency);

  auto refused = [](msg::Monitor w) { return error_of([&] { from_wire(w, 9); }); };
  msg::Monitor w = to_wire(m);
  w.demand(9);  // the run has instants 0..8
  EXPECT_NE(refused(w).find("monitor of round 12: demand instant 9 is not one of the run's 9"), std::string::npos);
  w = to_wire(m);
  w.v_n(1.5);
  EXPECT_NE(refused(w).find("v_n above 1"), std::string::npos);
  w = to_wire(m);
  w.latency_us(-1.0);
  EXPECT_NE(refused(w).find("latency of round 11"), std::string::npos);
  w = to_wire(m);
  w.truth().x(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(refused(w).find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace argus::dds
