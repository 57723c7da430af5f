#pragma once
// The agents of a cluster over DDS, in lockstep or in real time: each run_* function runs one
// agent's loop (the library object of argus/agents behind its topics; common/src/dds/<agent>.cpp)
// until the run ends, and throws ArgusError with a message naming what failed: a peer that
// never became ready, a round that got no answer within the timeout, a malformed message.
// Messages of other runs are dropped and logged.

#include "argus/scenario/scenario.hpp"

#include <spdlog/logger.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace argus::dds {

enum class ClockMode {
  kLockstep,  // simulated time; the world waits for every round's decision
  kRealtime,  // wall clock; rounds that miss their deadlines are left out, the run goes on
};

struct AgentConfig {
  ClockMode clock = ClockMode::kLockstep;
  std::string system;
  std::uint64_t seed = 1;
  int domain = 0;
  std::string profile;                   // Fast DDS XML profile file, or empty
  std::chrono::milliseconds timeout{60000};  // longest wait for a peer, at start or per round
  std::function<bool()> stop = [] { return false; };  // set by a signal handler
};

// Topic names (docs/protocol.md).
inline constexpr const char* kTickTopic = "argus.tick";
inline constexpr const char* kForecastTopic = "argus.forecast";
// The PLAN and FINISH rounds only, for the agents that act on planning rounds alone (seed 002's
// sensor agents and referee): a replanning round does not wake them.
inline constexpr const char* kPlanTickTopic = "argus.tick.plan";
inline constexpr const char* kPlanForecastTopic = "argus.forecast.plan";
inline constexpr const char* kDecisionTopic = "argus.decision";
// The decision the world applied last, kept for a judge that restarts mid-run.
inline constexpr const char* kInForceTopic = "argus.decision.in_force";
// Start-up and end. Each agent's own state (ready, finished with its figures, failed) goes to
// the world alone on kAgentStatusTopic; the world's (starting, ending, finished) goes to the
// agents that take no ticks on kWorldStatusTopic. One shared topic would match every agent's
// writer with every agent's reader: n² endpoint pairs to discover (4422 at n = 64, against 132).
inline constexpr const char* kAgentStatusTopic = "argus.status";
inline constexpr const char* kWorldStatusTopic = "argus.status.world";
inline constexpr const char* kObservationTopic = "argus.observation";
inline constexpr const char* kProposalTopic = "argus.proposal";
inline constexpr const char* kRankRequestTopic = "argus.rank_request";
inline constexpr const char* kVerdictTopic = "argus.verdict";
inline constexpr const char* kPoseRequestTopic = "argus.pose_request";
inline constexpr const char* kPoseOfferTopic = "argus.pose_offer";
inline constexpr const char* kReadingsTopic = "argus.readings";
inline constexpr const char* kMeasurementTopic = "argus.measurement";
inline constexpr const char* kFusedTopic = "argus.fused";

// The agents a run needs besides the world: the tracker, the coordinator (unless agents
// dispatch the system), one sensor agent per sensor ("sensor:ID"), the referee and the judge
// (when agents dispatch it), and the data-fusion agent.
std::vector<std::string> peers_of(const Scenario& scenario, const SystemSpec& system);

// Identifies one run on the wire: scenario, system and seed.
std::string run_id(const Scenario& scenario, const AgentConfig& config);

// The scenario's sensor ids, in order: the wire names sensors by id, the library by index.
std::vector<std::string> sensor_ids(const Scenario& scenario);

// The world: waits for the tracker and coordinator, drives every round, writes
// OUT/<system>/{demands.csv, sensors.csv, summary.json}.
void run_world(const Scenario& scenario, const AgentConfig& config, const std::string& out_dir, spdlog::logger& log);
void run_tracker(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log);
void run_coordinator(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log);
// Seed 002's agents as separate processes (systems with dispatcher: agents).
void run_sensor(const Scenario& scenario, const AgentConfig& config, const std::string& sensor_id, spdlog::logger& log);
void run_referee(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log);
void run_judge(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log);
// The data-fusion agent: fuses each demand instant's measurements (every system).
void run_fusion(const Scenario& scenario, const AgentConfig& config, spdlog::logger& log);

}  // namespace argus::dds
