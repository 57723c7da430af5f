#include "argus/scenario/scenario.hpp"

#include "argus/core/yaml_field.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <tuple>
#include <unistd.h>
#include <sstream>

namespace argus {
namespace {

const char* kStraight = ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml";

std::string shipped_text() {
  std::ifstream in(kStraight);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped scenario with one piece of text replaced (the piece must exist).
std::string with(const std::string& from, const std::string& to) {
  std::string text = shipped_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test edit not found: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Parses and returns the error message, failing the test when parsing succeeds.
std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "scenario was accepted";
  return "";
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* name : {"naish2001-straight", "naish2001-parabolic"}) {
    const Scenario s = load_scenario(std::string(ARGUS_SOURCE_DIR "/deploy/scenarios/") + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.sensors.size(), 4u);
    EXPECT_EQ(s.systems.size(), 10u);
    EXPECT_EQ(s.dispatch.k, 3u);
    EXPECT_EQ(s.schedule.m, 3u);
    EXPECT_DOUBLE_EQ(s.schedule.delta, 0.6);
    EXPECT_NEAR(s.system("rotate-only").dynamics->max_rot_speed, kPi / 3, 1e-12);
  }
}

TEST(Scenario, MissingKeyNamesFileLineAndKey) {
  const std::string e = error_of(with("  delta: 0.6              # s between demand instants\n", ""));
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("dispatch: missing required key 'delta'"), std::string::npos) << e;
}

// tracker.feedback: continuous reads planar ranges and bearings: a 3-D cell is refused, naming
// the field and why.
TEST(Scenario, ContinuousFeedbackIsForPlanarCells) {
  const Scenario planar = parse_scenario(with("tracker:\n", "tracker:\n  feedback: continuous\n"), "planar.yaml");
  EXPECT_TRUE(planar.continuous_feedback);
  EXPECT_TRUE(planar.fused_feedback);
  std::ifstream in(ARGUS_SOURCE_DIR "/deploy/scenarios/bakhtari2008-sim.yaml");
  std::ostringstream text;
  text << in.rdbuf();
  std::string spatial = text.str();
  spatial.replace(spatial.find("tracker:\n"), 9, "tracker:\n  feedback: continuous\n");
  try {
    parse_scenario(spatial, "spatial.yaml");
    ADD_FAILURE() << "a 3-D cell with continuous feedback was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("tracker.feedback: continuous is for planar cells"), std::string::npos)
        << e.what();
  }
}

TEST(Scenario, WrongTypeIsReported) {
  const std::string e = error_of(with("  k: 3 ", "  k: three "));
  EXPECT_NE(e.find("dispatch.k: must be an integer (got 'three')"), std::string::npos) << e;
}

TEST(Scenario, NegativeSpeedIsReported) {
  const std::string e = error_of(with("dynamics: {max_speed: 0.2, max_rot_speed: pi/2}",
                                      "dynamics: {max_speed: -0.2, max_rot_speed: pi/2}"));
  EXPECT_NE(e.find("systems[1].dynamics.max_speed: must be in [0, 1000] (got -0.2)"), std::string::npos) << e;
}

TEST(Scenario, FusionSubsetLargerThanTheSensorSet) {
  const std::string e = error_of(with("  k: 3 ", "  k: 5 "));
  EXPECT_NE(e.find("dispatch.k: fusion subset size k = 5 exceeds the number of sensors n = 4"), std::string::npos) << e;
}

TEST(Scenario, DegenerateTrajectoryIsReported) {
  const std::string e = error_of(with("to: [1.0, 0.125]", "to: [0.0, 0.75]"));
  EXPECT_NE(e.find("trajectory: trajectory points 0 and 1 coincide"), std::string::npos) << e;
  const std::string empty = error_of(with("  type: straight\n", "  type: polyline\n  waypoints: []\n"));
  EXPECT_NE(empty.find("trajectory.from: unknown key"), std::string::npos) << empty;  // from/to do not belong to a polyline
}

TEST(Scenario, EmptyPolylineIsReported) {
  const std::string e = error_of(with("  type: straight\n  from: [0.0, 0.75]\n  to: [1.0, 0.125]\n",
                                      "  type: polyline\n  waypoints: []\n"));
  EXPECT_NE(e.find("trajectory: trajectory needs at least 2 points"), std::string::npos) << e;
}

TEST(Scenario, NaNIsRejected) {
  const std::string e = error_of(with("noise_sigma: 0.02", "noise_sigma: .nan"));
  EXPECT_NE(e.find("overhead.noise_sigma: must be a number, not NaN"), std::string::npos) << e;
  const std::string inf = error_of(with("b2: 6.25e-5", "b2: .inf"));
  EXPECT_NE(inf.find("sensor_models.proximity.b2: must be finite"), std::string::npos) << inf;
}

TEST(Scenario, DuplicateSensorIdIsReported) {
  const std::string e = error_of(with("- id: S2", "- id: S1"));
  EXPECT_NE(e.find("sensors[1].id: duplicate sensor id 'S1'"), std::string::npos) << e;
}

TEST(Scenario, UnknownKeysAndNamesAreReported) {
  EXPECT_NE(error_of(with("  rate: 20 ", "  rat: 20 ")).find("overhead.rat: unknown key"), std::string::npos);
  EXPECT_NE(error_of(with("model: proximity\n    rail: {from: [0.0, 0.0]", "model: sonar\n    rail: {from: [0.0, 0.0]"))
                .find("sensors[0].model: unknown sensor model 'sonar'"),
            std::string::npos);
  EXPECT_NE(error_of(with("dispatcher: non-dispatching", "dispatcher: random")).find("unknown dispatcher 'random'"),
            std::string::npos);
  const Scenario s = load_scenario(kStraight);
  try {
    s.system("turbo");
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("no system named 'turbo' (known: fast, medium"), std::string::npos);
  }
}

TEST(Scenario, FixedCarriagesStopOnlyTheirCarriages) {
  const std::string slow =
      "  - name: slow\n    dispatcher: heuristic\n    dynamics: {max_speed: 0.1, max_rot_speed: pi/3}\n";
  const Scenario s = parse_scenario(with(slow, slow + "    fixed_carriages: [S3, S1]\n"), "fixed.yaml");
  const SensorCell cell = make_cell(s, s.system("slow"));
  EXPECT_EQ(cell.dynamics[0].max_speed, 0.0);
  EXPECT_EQ(cell.dynamics[1].max_speed, 0.1);
  EXPECT_EQ(cell.dynamics[2].max_speed, 0.0);
  EXPECT_EQ(cell.dynamics[3].max_speed, 0.1);
  EXPECT_DOUBLE_EQ(cell.dynamics[0].max_rot_speed, kPi / 3) << "the pan stage still turns";
  EXPECT_EQ(make_cell(s, s.system("medium")).dynamics[0].max_speed, 0.2) << "other systems untouched";
  EXPECT_NE(error_of(with(slow, slow + "    fixed_carriages: [S1, S9]\n"))
                .find("systems[2].fixed_carriages[1]: unknown sensor id 'S9'"),
            std::string::npos);
  EXPECT_NE(error_of(with(slow, slow + "    fixed_carriages: [S2, S2]\n")).find("duplicate sensor id 'S2'"),
            std::string::npos);
  EXPECT_NE(error_of(with(slow, slow + "    fixed_carriages: S1\n")).find("fixed_carriages"), std::string::npos);
}

TEST(Scenario, GeometryOutsideTheWorkspaceIsReported) {
  EXPECT_NE(error_of(with("from: [0.0, 0.75]", "from: [-0.5, 0.75]")).find("trajectory.from: lies outside the workspace"),
            std::string::npos);
  EXPECT_NE(error_of(with("initial: {position: 0.25, alpha: 1.8925469}", "initial: {position: 1.25, alpha: 1.8925469}"))
                .find("sensors[0].initial.position: must lie on the rail"),
            std::string::npos);
  EXPECT_NE(error_of(with("initial: {position: 0.25, alpha: 1.8925469}", "initial: {position: 0.25, alpha: -1}"))
                .find("sensors[0].initial.alpha: must lie within the sensor's pan limits"),
            std::string::npos);
}

TEST(Scenario, MalformedYamlAndMissingFile) {
  EXPECT_NE(error_of("name: [unclosed").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(error_of("- a list").find("must be a mapping"), std::string::npos);
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), ScenarioError);
}

TEST(YamlField, AnglesAcceptPiExpressions) {
  auto angle = [](const std::string& text) { return YamlField(YAML::Load(text), "a", "f").angle(); };
  EXPECT_NEAR(angle("pi/2"), kPi / 2, 1e-15);
  EXPECT_NEAR(angle("-pi/4"), -kPi / 4, 1e-15);
  EXPECT_NEAR(angle("2*pi"), 2 * kPi, 1e-15);
  EXPECT_NEAR(angle("1.5pi"), 1.5 * kPi, 1e-15);
  EXPECT_NEAR(angle("0.25"), 0.25, 1e-15);
  EXPECT_THROW(angle("pie"), ScenarioError);
  EXPECT_THROW(angle("pi/0"), ScenarioError);
}

}  // namespace
}  // namespace argus

namespace argus {
namespace {

std::string bakhtari_text() {
  std::ifstream in(ARGUS_SOURCE_DIR "/deploy/scenarios/bakhtari2008-sim.yaml");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string bakhtari_with(const std::string& from, const std::string& to) {
  std::string text = bakhtari_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test edit not found: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(Scenario, Bakhtari2008ScenarioLoadsWithCamerasObstaclesAndMultiAgentSystems) {
  const Scenario s = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/bakhtari2008-sim.yaml");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.sensors.size(), 4u);
  EXPECT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].shape.shape, ObstacleShape::kVerticalCylinder);
  ASSERT_TRUE(s.obstacles[0].path.has_value());
  EXPECT_NEAR(s.obstacles[0].path->speed(), 0.007, 1e-12);
  EXPECT_EQ(s.system("fast").dispatcher, DispatcherKind::kMultiAgent);
  EXPECT_EQ(s.system("fast").multi_agent.unasked_ranks, 4u);  // the default
  const Scenario eight = parse_scenario(bakhtari_with("rules: [at-least-one-per-instant]}\n  - name: slow",
                                                      "rules: [at-least-one-per-instant], unasked_ranks: 8}\n  - name: slow"),
                                        "eight.yaml");
  EXPECT_EQ(eight.system("static").multi_agent.unasked_ranks, 8u);  // the system the edit is in
  EXPECT_EQ(s.horizon_weights, (std::vector<double>{0.5, 0.3, 0.2}));
  EXPECT_TRUE(s.target_normal.isApprox(Vec3::UnitZ()));
}

// realtime: the agents' budgets, each a share of Delta: the defaults when absent, the values
// given, and shares out of range or out of the round's order refused naming the key.
TEST(Scenario, RealtimeBudgetsAreReadAndValidated) {
  const RealtimeBudgets defaults = parse_scenario(shipped_text(), "s.yaml").realtime;
  EXPECT_DOUBLE_EQ(defaults.pose_answers, 0.1);
  EXPECT_DOUBLE_EQ(defaults.deliberation, 0.1);
  EXPECT_DOUBLE_EQ(defaults.first_proposals, 0.2);
  EXPECT_DOUBLE_EQ(defaults.judge_search, 0.4);
  EXPECT_DOUBLE_EQ(defaults.resume, 0.1);
  EXPECT_DOUBLE_EQ(defaults.fusion_wait, 0.3);
  EXPECT_DOUBLE_EQ(defaults.final_drain, 1.0);
  const Scenario s = parse_scenario(
      with("systems:", "realtime: {deliberation: 0.05, judge_search: 0.6, fusion_wait: 0.5}\n\nsystems:"), "s.yaml");
  EXPECT_DOUBLE_EQ(s.realtime.deliberation, 0.05);
  EXPECT_DOUBLE_EQ(s.realtime.judge_search, 0.6);
  EXPECT_DOUBLE_EQ(s.realtime.fusion_wait, 0.5);
  EXPECT_DOUBLE_EQ(s.realtime.first_proposals, 0.2);
  EXPECT_NE(error_of(with("systems:", "realtime: {fusion_wait: 0}\n\nsystems:"))
                .find("realtime.fusion_wait: must be in [0.001, 10]"),
            std::string::npos);
  EXPECT_NE(error_of(with("systems:", "realtime: {judge_search: 0.1}\n\nsystems:"))
                .find("first_proposals (0.2) must not exceed judge_search (0.1)"),
            std::string::npos);
  EXPECT_NE(error_of(with("systems:", "realtime: {deliberation: 0.3}\n\nsystems:"))
                .find("realtime: deliberation (0.3) must not exceed"),
            std::string::npos);
  EXPECT_NE(error_of(with("systems:", "realtime: {judge_serch: 0.5}\n\nsystems:")).find("judge_serch"),
            std::string::npos);
}

// measurement: image and a camera's pinhole: read when given, the defaults otherwise, and bad
// values named with their key.
TEST(Scenario, ImageMeasurementAndPinholesAreRead) {
  const std::string images = "measurement:\n  source: image\n  marker_radius: 0.01\n\nsystems:";
  const std::string pinhole = "    tilt: -0.9\n    pinhole: {width: 800, height: 600, fx: 700, distortion: [-0.1, 0.01, 0, 0, 0]}\n"
                              "    initial: {position: 0.4, alpha: 2.245537}";
  std::string text = bakhtari_with("systems:", images);
  const std::string c1_tail = "    tilt: -0.9\n    initial: {position: 0.4, alpha: 2.245537}";  // C1's last lines
  text.replace(text.find(c1_tail), c1_tail.size(), pinhole);
  const Scenario s = parse_scenario(text, "images.yaml");
  EXPECT_EQ(s.measurement.source, MeasurementSource::kImage);
  EXPECT_DOUBLE_EQ(s.measurement.marker_radius, 0.01);
  const PinholeCamera& c1 = s.sensors[0].sensor.pinhole;
  EXPECT_EQ(c1.width, 800);
  EXPECT_DOUBLE_EQ(c1.fx, 700.0);
  EXPECT_DOUBLE_EQ(c1.fy, 600.0);  // not given: the default
  EXPECT_DOUBLE_EQ(c1.cx, 399.5);  // not given: the image's centre
  EXPECT_DOUBLE_EQ(c1.distortion[0], -0.1);
  EXPECT_EQ(s.sensors[1].sensor.pinhole, PinholeCamera{});
  EXPECT_EQ(load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/bakhtari2008-sim.yaml").measurement.source,
            MeasurementSource::kModel);

  EXPECT_NE(error_of(bakhtari_with("systems:", "measurement: {source: photo}\nsystems:"))
                .find("measurement.source: unknown measurement source 'photo' (expected model or image)"),
            std::string::npos);
  EXPECT_NE(error_of(bakhtari_with("systems:", "measurement: {marker_radius: 0}\nsystems:"))
                .find("measurement.marker_radius: must be"),
            std::string::npos);
  EXPECT_NE(error_of(bakhtari_with("    tilt: -0.9\n    initial: {position: 0.4, alpha: 2.245537}",
                                   "    tilt: -0.9\n    pinhole: {distortion: [0.1, 0.2]}\n    initial: {position: 0.4, alpha: 2.245537}"))
                .find("sensors[0].pinhole.distortion: must list five coefficients"),
            std::string::npos);
  EXPECT_NE(error_of(bakhtari_with("    tilt: -0.9\n    initial: {position: 0.4, alpha: 2.245537}",
                                   "    tilt: -0.9\n    pinhole: {fx: .nan}\n    initial: {position: 0.4, alpha: 2.245537}"))
                .find("sensors[0].pinhole.fx"),
            std::string::npos);
  EXPECT_NE(error_of(shipped_text() + "measurement: {source: image}\n")
                .find("image needs a 3-D workspace with at least one camera sensor"),
            std::string::npos);
  EXPECT_NE(error_of(with("    model: proximity\n", "    model: proximity\n    pinhole: {fx: 500}\n"))
                .find("pinhole: only a sensor that measures from images (a camera) has a pinhole"),
            std::string::npos);
}

TEST(Scenario, Bakhtari2008KeysAreValidated) {
  auto error = [](const std::string& yaml) { return error_of(yaml); };
  EXPECT_NE(error(bakhtari_with("horizon_weights: [0.5, 0.3, 0.2]", "horizon_weights: [0.5, 0.3, 0.3]"))
                .find("dispatch.horizon_weights: must sum to 1"),
            std::string::npos);
  EXPECT_NE(error(bakhtari_with("horizon_weights: [0.5, 0.3, 0.2]", "horizon_weights: [0.5, 0.5]"))
                .find("must list m = 3 weights"),
            std::string::npos);
  EXPECT_NE(error(bakhtari_with("rules: [at-least-one-per-instant]}\n  - name: slow",
                                "rules: [at-least-two]}\n  - name: slow"))
                .find("unknown referee rule 'at-least-two'"),
            std::string::npos);
  EXPECT_NE(error(bakhtari_with("reference_distance: 0.4", "reference_distance: -0.4"))
                .find("sensor_models.camera.reference_distance: must be in [0.001, 1000]"),
            std::string::npos);
  EXPECT_NE(error(bakhtari_with("z_range: [0.0, 0.15]\n    path: {type: straight, from: [0.45",
                                "z_range: [0.15, 0.0]\n    path: {type: straight, from: [0.45"))
                .find("obstacles[0].z_range: needs z_min < z_max"),
            std::string::npos);
  EXPECT_NE(error(bakhtari_with("rules: [at-least-one-per-instant]}\n  - name: slow",
                                "rules: [at-least-one-per-instant], unasked_ranks: 0}\n  - name: slow"))
                .find("multi_agent.unasked_ranks: must be in [1, 1024] (got 0)"),
            std::string::npos);
  EXPECT_NE(error(bakhtari_with("dispatcher: heuristic\n", "dispatcher: heuristic\n    multi_agent: {max_depth: 3}\n"))
                .find("only a system with dispatcher: multi-agent takes multi_agent options"),
            std::string::npos);
  EXPECT_NE(error(with("  - id: S1\n    model: proximity\n    rail: {from: [0.0, 0.0], to: [1.0, 0.0]}",
                       "  - id: S1\n    model: proximity\n    rail: {from: [0.0, 0.0], to: [1.0, 0.0]}").replace(0, 0, "") +
                  "obstacles:\n  - {shape: cylinder, radius: 0.1, centre: [0.5, 0.5], z_range: [0, 1]}\n")
                .find("obstacles[0].shape: vertical cylinders need a 3-D workspace"),
            std::string::npos);
}

TEST(Scenario, TrackerModesAndReplanRuleAreReadAndValidated) {
  const std::string tracker = "  replan_confidence: 0.95\n";
  const Scenario s = parse_scenario(
      with(tracker, tracker + "  manoeuvre_noise: 0.03\n  mode_sojourn: 1.5\n  replan_rule: new-outside-planned\n"), "imm.yaml");
  EXPECT_DOUBLE_EQ(s.tracker.manoeuvre_noise, 0.03);
  EXPECT_DOUBLE_EQ(s.tracker.mode_sojourn, 1.5);
  EXPECT_EQ(s.dispatch.replan_rule, ReplanRule::kNewOutsidePlanned);
  EXPECT_EQ(parse_scenario(shipped_text(), "default.yaml").dispatch.replan_rule, ReplanRule::kEitherOutside);
  EXPECT_EQ(parse_scenario(with(tracker, tracker + "  replan_rule: every-prediction\n"), "e.yaml").dispatch.replan_rule,
            ReplanRule::kEveryPrediction);
  EXPECT_NE(error_of(with(tracker, tracker + "  manoeuvre_noise: 1.0e-9\n")).find("tracker.manoeuvre_noise: must exceed process_noise"),
            std::string::npos);
  EXPECT_NE(error_of(with(tracker, tracker + "  mode_sojourn: 0\n")).find("tracker.mode_sojourn"), std::string::npos);
  EXPECT_EQ(parse_scenario(shipped_text(), "default.yaml").objective, DemandObjective::kPoint);
  EXPECT_FALSE(parse_scenario(shipped_text(), "default.yaml").overhead.noise_free);
  EXPECT_TRUE(parse_scenario(with("overhead:\n", "overhead:\n  noise_free: true\n"), "clean.yaml").overhead.noise_free);
  EXPECT_NE(error_of(with("overhead:\n", "overhead:\n  noise_free: maybe\n")).find("overhead.noise_free: must be true or false"),
            std::string::npos);
  EXPECT_EQ(parse_scenario(with("  k: 3 ", "  objective: expected\n  k: 3 "), "expected.yaml").objective,
            DemandObjective::kExpected);
  EXPECT_NE(error_of(with("  k: 3 ", "  objective: best\n  k: 3 ")).find("dispatch.objective: unknown objective 'best'"),
            std::string::npos);
  EXPECT_NE(error_of(with(tracker, tracker + "  replan_rule: sometimes\n")).find("tracker.replan_rule: unknown replan rule 'sometimes'"),
            std::string::npos);
}

TEST(Scenario, FusionAndFaultsAreReadAndValidated) {
  const std::string faults =
      "fusion: {method: information, interval_sigmas: 2.5}\n"
      "faults:\n"
      "  - {sensor: S2, kind: bias, from: 1.5, offset: [0.05, 0.0]}\n"
      "  - {sensor: S3, kind: outliers, from: 0, probability: 0.3, sigma: 0.1}\n"
      "  - {sensor: S4, kind: stuck, from: 2}\n";
  const Scenario s = parse_scenario(shipped_text() + faults, "faults.yaml");
  EXPECT_EQ(s.fusion.method, FusionMethod::kInformation);
  EXPECT_DOUBLE_EQ(s.fusion.interval_sigmas, 2.5);
  ASSERT_EQ(s.faults.size(), 3u);
  EXPECT_EQ(s.faults[0].sensor, 1u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kBias);
  EXPECT_DOUBLE_EQ(s.faults[0].offset.x(), 0.05);
  EXPECT_DOUBLE_EQ(s.faults[1].probability, 0.3);
  EXPECT_EQ(s.faults[2].kind, FaultKind::kStuck);

  const auto fault = [](const std::string& line) { return error_of(shipped_text() + "faults:\n  - " + line + "\n"); };
  EXPECT_NE(fault("{sensor: S9, kind: stuck, from: 0}").find("faults[0].sensor: unknown sensor id 'S9'"), std::string::npos);
  EXPECT_NE(fault("{sensor: S1, kind: melted, from: 0}").find("unknown fault kind 'melted'"), std::string::npos);
  EXPECT_NE(fault("{sensor: S1, kind: outliers, from: 0, probability: 1.5, sigma: 0.1}").find("faults[0].probability"),
            std::string::npos);
  EXPECT_NE(fault("{sensor: S1, kind: bias, from: .nan, offset: [0, 0]}").find("faults[0].from"), std::string::npos);
  EXPECT_NE(fault("{sensor: S1, kind: stuck, from: 0, offset: [0, 0]}").find("faults[0].offset: unknown key"), std::string::npos);
  EXPECT_NE(error_of(shipped_text() + "faults:\n  - {sensor: S1, kind: stuck, from: 0}\n  - {sensor: S1, kind: stuck, from: 1}\n")
                .find("faults[1].sensor: sensor 'S1' already has a fault"),
            std::string::npos);
  EXPECT_NE(error_of(shipped_text() + "fusion: {method: median}\n").find("fusion.method: unknown fusion method 'median'"),
            std::string::npos);
  EXPECT_NE(error_of(shipped_text() + "fusion: {interval_sigmas: 0}\n").find("fusion.interval_sigmas"), std::string::npos);
  EXPECT_TRUE(parse_scenario(shipped_text(), "default.yaml").fusion.tracker_prior);
  EXPECT_FALSE(parse_scenario(shipped_text() + "fusion: {prior: none}\n", "none.yaml").fusion.tracker_prior);
  EXPECT_NE(error_of(shipped_text() + "fusion: {prior: oracle}\n").find("fusion.prior: unknown fusion prior 'oracle'"),
            std::string::npos);
  EXPECT_TRUE(parse_scenario(shipped_text(), "default.yaml").fusion.range_bearing);
  EXPECT_FALSE(parse_scenario(shipped_text() + "fusion: {measurements: cartesian}\n", "c.yaml").fusion.range_bearing);
  EXPECT_NE(error_of(shipped_text() + "fusion: {measurements: polar}\n").find("fusion.measurements: unknown way"),
            std::string::npos);
}

// Issue 18's list of scenarios that hung or ran with NaN: each is refused before it runs, with
// the key that asks for too much.
TEST(ScenarioLimitsTest, WorkBeyondTheLimitsIsRefusedBeforeItRuns) {
  const auto refused = [](const std::string& yaml, const std::string& key) {
    const std::string e = error_of(yaml);
    EXPECT_NE(e.find(key), std::string::npos) << e;
    EXPECT_NE(e.find("--limits-scale"), std::string::npos) << "says how to raise it: " << e;
  };
  refused(with("  lead_time: 0.0", "  lead_time: 1e6"), "overhead.rate, overhead.lead_time");
  refused(with("  speed: 0.2 ", "  speed: 1e-6 "), "dispatch.demands, dispatch.delta");
  refused(with("  delta: 0.6 ", "  delta: 1e-4 "), "dispatch.demands, dispatch.delta");
  refused(with("  first_demand: 0.6 ", "  first_demand: 0.6\n  demands: 100000\n "), "dispatch.demands");
  refused(with("  positions: 32 ", "  positions: 100000\n  refinements: 200\n "), "dispatch.positions");
  // k = 16 of 32 sensors on 32 different rails: C(32, 16) = 6e8 subsets per instant for v_p;
  // on one rail they are interchangeable, and v_p has one subset to position.
  const auto cell_of_32 = [](bool different_rails) {
    std::string sensors = "sensors:\n";
    for (int i = 0; i < 32; ++i)
      sensors += "  - {id: T" + std::to_string(i) + ", model: proximity, rail: {from: [0.0, 0.0], to: [1.0, " +
                 std::to_string(different_rails ? i / 100.0 : 0.0) +
                 "]}, pan: [0, pi], initial: {position: 0.5, "
                 "alpha: 1.5}, dynamics: {max_speed: 0.1, max_rot_speed: 1}}\n";
    std::string text = with("  k: 3 ", "  k: 16 ");
    const size_t from = text.find("sensors:\n"), to = text.find("# naish2001b Table 1");
    return text.replace(from, to - from, sensors + "\n");
  };
  refused(cell_of_32(true), "dispatch.k, sensors");
  EXPECT_NO_THROW(parse_scenario(cell_of_32(false), "alike.yaml"));
}

TEST(ScenarioLimitsTest, LimitsScaleRaisesTheLimits) {
  const std::string big = with("  speed: 0.2 ", "  speed: 0.001 ");  // 1180 s of path: 23 600 frames, 1 965 instants
  EXPECT_NO_THROW(parse_scenario(big, "big.yaml"));
  std::string both = with("  rate: 20 ", "  rate: 1000 ");
  both.replace(both.find("  speed: 0.2 "), 13, "  speed: 0.001 ");
  EXPECT_THROW(parse_scenario(both, "both.yaml"), ScenarioError);  // 1.2e6 frames
  ScenarioLimits raised;
  raised.scale = 10.0;
  EXPECT_NO_THROW(parse_scenario(both, "both.yaml", raised));
}

TEST(ScenarioLimitsTest, HugeAndTinyValuesAreRefused) {
  for (const auto& [from, to, key] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"  noise_sigma: 0.02 ", "  noise_sigma: 1e308 ", "overhead.noise_sigma"},
           {"  initial_velocity_sigma: 0.5", "  initial_velocity_sigma: 1e308", "tracker.initial_velocity_sigma"},
           {"    c: 8.0e-5", "    c: 1e308", "sensor_models.proximity.c"},
           {"    d: 50", "    d: 1e308", "sensor_models.proximity.d"},
           {"    a: 2.5e-5", "    a: 1e-300", "sensor_models.proximity.a"},
           {"  rate: 20 ", "  rate: 1e6 ", "overhead.rate"},
           {"  max: [1.0, 0.875]", "  max: [1e300, 0.875]", "workspace.max"},
       }) {
    const std::string e = error_of(with(from, to));
    EXPECT_NE(e.find(key), std::string::npos) << from << " -> " << e;
  }
  const auto sensor = with("    initial: {position: 0.25, alpha: 1.8925469}",
                           "    rotation_offset: [1e6, 0]\n    initial: {position: 0.25, alpha: 1.8925469}");
  EXPECT_NE(error_of(sensor).find("sensors[0].rotation_offset: longer than the workspace's diagonal"),
            std::string::npos);
  EXPECT_NE(error_of(shipped_text() + "faults:\n  - {sensor: S1, kind: bias, from: 0, offset: [1e5, 0]}\n")
                .find("faults[0].offset"),
            std::string::npos);
  EXPECT_NE(error_of(shipped_text() + "fusion: {interval_sigmas: 1e300}\n").find("fusion.interval_sigmas"),
            std::string::npos);
  const std::string camera =
      with("sensor_models:\n", "sensor_models:\n  cam:\n    type: camera\n    reference_distance: 1e308\n");
  EXPECT_NE(error_of(camera).find("sensor_models.cam.reference_distance"), std::string::npos);
}

TEST(ScenarioLimitsTest, DuplicateKeysAndSecondDocumentsAreRefused) {
  const std::string twice = error_of(with("seed: 1\n", "seed: 1\nseed: 2\n"));
  EXPECT_NE(twice.find("bad.yaml:7: seed: duplicate key"), std::string::npos) << twice;
  const std::string nested = error_of(with("  k: 3 ", "  k: 3\n  k: 2\n "));
  EXPECT_NE(nested.find("dispatch.k: duplicate key"), std::string::npos) << nested;
  const std::string second = error_of(shipped_text() + "---\nname: other\n");
  EXPECT_NE(second.find("a second YAML document"), std::string::npos) << second;
}

TEST(ScenarioLimitsTest, PathsThatLeaveTheWorkspaceAreRefused) {
  // Three points inside a 1 x 0.875 cell, the arc through them reaching y = 2.
  const std::string arc = with("  type: straight\n  from: [0.0, 0.75]\n  to: [1.0, 0.125]",
                               "  type: parabola\n  from: [0.0, 0.1]\n  through: [0.1, 0.8]\n  to: [1.0, 0.1]");
  const std::string e = error_of(arc);
  EXPECT_NE(e.find("trajectory: the path leaves the workspace"), std::string::npos) << e;
}

TEST(ScenarioLimitsTest, NamesThatCannotBeFileNamesAreRefused) {
  EXPECT_NE(error_of(with("  - name: fast\n", "  - name: scenario.yaml\n")).find("system name 'scenario.yaml'"),
            std::string::npos);
  EXPECT_NE(error_of(with("  - name: fast\n", "  - name: " + std::string(300, 'x') + "\n")).find("300 characters"),
            std::string::npos);
  EXPECT_NE(
      error_of(with("policy: ../policies/naish2001-slow.json", "policy: ''")).find("policy: must name a policy file"),
      std::string::npos);
}

TEST(ScenarioLimitsTest, AFileLargerThanTheLimitIsRefusedUnread) {
  // A 5 MB waypoint list (a comment will do: the size is checked before YAML is read).
  const std::string big = shipped_text() + "# " + std::string(size_t{5} * 1024 * 1024, 'x') + "\n";
  EXPECT_NE(error_of(big).find("more than a scenario may (4194304; --limits-scale raises it)"), std::string::npos);
  const auto path = std::filesystem::temp_directory_path() / ("argus-big-" + std::to_string(::getpid()) + ".yaml");
  { std::ofstream(path) << big; }
  try {
    load_scenario(path.string());
    ADD_FAILURE() << "a 5 MB scenario was read";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than a scenario may be"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(ScenarioLimitsTest, OnlyARegularFileIsRead) {
  for (const char* special : {"/dev/zero", "/dev/null", "/tmp"}) {
    try {
      load_scenario(special);
      ADD_FAILURE() << special << " was read";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
}

TEST(ScenarioLimitsTest, DemandInstantsPastThePathFindTheObjectStoppedAtItsEnd) {
  const Scenario s = parse_scenario(with("  first_demand: 0.6 ", "  first_demand: 0.6\n  demands: 50\n "), "long.yaml");
  const std::vector<double> times = demand_times(s);
  ASSERT_EQ(times.size(), 50u);
  EXPECT_GT(times.back(), s.trajectory.duration());
  for (double t : times) {
    const Vec3 p = object_position(s, t);
    EXPECT_TRUE(p.x() >= -1e-9 && p.x() <= 1.0 + 1e-9 && p.y() >= -1e-9 && p.y() <= 0.875 + 1e-9) << t;
  }
  EXPECT_TRUE(object_position(s, times.back()).isApprox(Vec3(1.0, 0.125, 0.0)));
}

}  // namespace
}  // namespace argus
