#pragma once
// A scenario: the workspace, the sensors, the object's trajectory, the overhead camera,
// the tracker, the dispatch parameters and the systems to compare. docs/scenarios.md
// documents every key; load_scenario validates all of them before anything runs.

#include "argus/dispatch/multi_agent_dispatcher.hpp"
#include "argus/dispatch/dispatcher.hpp"
#include "argus/dispatch/dispatcher_registry.hpp"
#include "argus/dispatch/sensor_cell.hpp"
#include "argus/fusion/fuse.hpp"
#include "argus/tracker/kalman.hpp"
#include "argus/world/trajectory.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace argus {

// How a heuristic system's sensors position themselves: naish2001a's best-achievable poses, or
// naish2004's learned policy.
enum class Positioning { kHeuristic, kLearned };

struct OverheadCamera {
  double noise_sigma = 0.02;  // per-axis Gaussian noise of observed positions, m
  double rate = 20.0;         // observations per second
  double lead_time = 0.0;     // seconds of observations before the object enters (t < 0)
  // The expected trajectory itself, as naish2001b's simulations in the loop used it: the frames
  // carry the true positions (the tracker still assumes noise_sigma).
  bool noise_free = false;
};

struct DemandSchedule {
  double delta = 0.6;         // spacing of demand instants, s
  double first_demand = 0.0;  // time of the first demand instant, s
  int count = 0;              // number of demand instants; 0: while the object is on its path
  size_t m = 3;               // rolling-horizon size
};

// Weights of the configuration visibility v_c = w1 min v_n + w2 (v_n)_1 (naish2001b eq 10).
struct VisibilityWeights {
  double w1 = 0.8;
  double w2 = 0.0888889;
};

struct SensorSpec {
  RailSensor sensor;
  Dynamics dynamics;
  RailState initial;
};

struct SystemSpec {
  std::string name;
  // `dispatcher:`, a registered name (dispatcher_registry.hpp), and the cluster its entry runs on.
  std::string dispatcher_name = "heuristic";
  DispatcherKind dispatcher = DispatcherKind::kHeuristic;
  std::optional<Dynamics> dynamics;                  // for every sensor; else each sensor's own
  std::map<std::string, RailState> initial;          // per sensor id; else the sensor's own
  // Sensor ids whose carriage stays where it starts (`fixed_carriages:`): the pan stage is still
  // dispatched. An off-line choice (argus-optimize --choose-fixed-carriages): a greedy positioning
  // can spend a slow carriage's travel on the next instant and miss a later one (docs/models.md,
  // "Fixed carriages").
  std::set<std::string> fixed_carriages;
  MultiAgentOptions multi_agent;  // for dispatcher: multi-agent
  Positioning positioning = Positioning::kHeuristic;  // `positioning: rl` (dispatcher: heuristic only)
  std::string policy;  // the learned policy's file (`policy:`, relative to the scenario's directory)
  LearnedOptions learned;  // `joint_positioning:` (positioning: rl); argus-train's for the system it trains
};

// The agents' real-time budgets over DDS (`realtime:`, docs/scenarios.md and docs/protocol.md,
// "Real time"), each a share of the demand spacing Delta counted from when an agent takes up the
// round, so that a decision is out well before the demand instant even when the agents start
// the round late. Lockstep waits for everything, but for `resume` (a rejoining judge's wait).
struct RealtimeBudgets {
  double pose_answers = 0.1;  // the coordinator waits for the sensor agents' pose answers
  double deliberation = 0.1;  // a sensor agent searches its service combinations
  double first_proposals = 0.2;  // the referee and the judge wait for the first-ranked proposals
  double judge_search = 0.4;  // the judge searches deeper ranks (and waits for the verdict)
  double resume = 0.1;  // a judge started mid-run waits for the decision in force
  double fusion_wait = 0.3;  // the fusion agent waits for an instant's readings
  double final_drain = 1.0;  // at the end, the world waits for the last fused estimates
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  // file it was read from
  std::string text;    // the YAML as read, copied beside the results for provenance
  std::uint64_t seed = 1;
  int dimension = 2;
  Vec3 workspace_min = Vec3::Zero();
  Vec3 workspace_max = Vec3::Ones();
  Trajectory trajectory = Trajectory::straight(Vec3::Zero(), Vec3::UnitX(), 1.0);
  OverheadCamera overhead;
  TrackerOptions tracker;
  // `tracker.feedback: fused`: each demand instant's measurements, fused without the tracker's
  // prior, go back to the tracker (docs/models.md, "Feeding the sensors' fix back").
  bool fused_feedback = false;
  // `tracker.feedback: continuous`: the fix as with `fused`, and with every overhead frame the
  // reading of every sensor that sees the object (docs/models.md, "Sensors that track").
  bool continuous_feedback = false;
  DemandSchedule schedule;
  DispatchOptions dispatch;
  MatrixNorm norm = MatrixNorm::kSpectral;
  DemandObjective objective = DemandObjective::kPoint;  // dispatch.objective
  std::vector<double> horizon_weights;  // a_i of bakhtari2008 eq 5; empty: linearly decreasing
  VisibilityWeights weights;
  std::vector<SensorSpec> sensors;
  std::vector<MovingObstacle> obstacles;
  Vec3 target_normal = Vec3::UnitZ();  // unit normal of the object's marker
  FusionOptions fusion;
  MeasurementOptions measurement;       // how the cameras' readings are made
  std::vector<SensorFault> faults;     // at most one per sensor
  RealtimeBudgets realtime;
  std::vector<SystemSpec> systems;

  const SystemSpec& system(const std::string& name) const;  // throws naming the known systems
};

// The work a scenario may ask for before it is refused, checked before anything runs (docs/
// scenarios.md, "Limits"): each keeps a mistyped value (a rate of 1e6, a speed of 1e-6, 32
// sensors with k = 16) from running for hours or filling the memory. `scale` (the tools'
// --limits-scale) multiplies every limit, for runs known to be that large.
struct ScenarioLimits {
  double scale = 1.0;
  static constexpr double kFileBytes = 4.0 * 1024 * 1024;  // a 64-sensor cell is ~20 kB
  static constexpr double kFrames = 1e6;  // overhead frames: 14 h at 20 Hz
  // 20 minutes at naish2001a's 0.6 s; a 16-sensor multi-agent cell takes ~12 ms per instant.
  static constexpr double kDemandInstants = 2e3;
  static constexpr double kSensors = 1024;
  // Subsets v_p may position jointly per demand instant (best_possible_search_size).
  static constexpr double kSubsetsPerInstant = 2e4;
  // Poses the positioning searches may evaluate in a run: instants x m x sensors x positions x
  // (1 + refinements).
  static constexpr double kPoseEvaluations = 2e9;
};

// Reads and validates a scenario; throws ScenarioError "file:line: key.path: reason". Only a
// regular file is read (a FIFO or /dev/zero would block or never end).
Scenario load_scenario(const std::string& path, const ScenarioLimits& limits = {});
Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const ScenarioLimits& limits = {});

// Points every system with `positioning: rl` at `policy` (the --policy flag of the tools).
void override_policy(Scenario& scenario, const std::string& policy);

// Demand instants of the scenario: `count` if set, else every t_j on the object's path.
// Throws ScenarioError when the first comes after the object has left its path.
std::vector<double> demand_times(const Scenario& scenario);

// Where the object is at t: on its path, coming in on the path's first tangent before t = 0
// (the overhead camera's lead time), and stopped at the path's end after it: demand instants
// past the end never take the object out of the cell (docs/scenarios.md).
Vec3 object_position(const Scenario& scenario, double t);

// The cell and initial states of one system of a scenario.
SensorCell make_cell(const Scenario& scenario, const SystemSpec& system);
std::vector<RailState> initial_states(const Scenario& scenario, const SystemSpec& system);

}  // namespace argus
