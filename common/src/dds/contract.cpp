// The wire contract (argus/dds/contract.hpp): the one table of topics.

#include "argus/dds/contract.hpp"

#include "argus.h"

#include <algorithm>
#include <sstream>

namespace argus::dds {

std::uint32_t protocol_version() { return msg::PROTOCOL_VERSION; }

namespace {

constexpr unsigned kCoordinated = kHeuristic | kNonDispatching;

// One topic a paragraph: name, type, durability and depth on its first line (clang-format would
// put each on a line of its own and make the table three times as long).
// clang-format off
const std::vector<TopicContract> kContract = {
    {TopicId::kTick, "argus/tick", "argus::msg::Tick", Durability::kRecentHistory, 8,
     {{AgentRole::kWorld}},
     {{AgentRole::kTracker}, {AgentRole::kCoordinator, kCoordinated}, {AgentRole::kJudge, kMultiAgent}, {AgentRole::kView}},
     "the lockstep clock: one per round, with the overhead frame (once), the sensors' states and, with "
     "tracker.feedback: fused, one of the sensors' fixes not yet delivered, oldest first (each once), and with "
     "continuous the frame's sightings; a lost tick would stall or desynchronise the run"},
    {TopicId::kPlanTick, "argus/tick/plan", "argus::msg::Tick", Durability::kRecentHistory, 8,
     {{AgentRole::kWorld}},
     {{AgentRole::kSensor, kMultiAgent}, {AgentRole::kReferee, kMultiAgent}},
     "the same ticks for PLAN and FINISH rounds only: the agents that act on planning rounds alone are not "
     "woken by the replanning rounds (one per overhead frame)"},
    {TopicId::kForecast, "argus/forecast", "argus::msg::Forecast", Durability::kRecentHistory, 8,
     {{AgentRole::kTracker}},
     {{AgentRole::kCoordinator, kCoordinated}, {AgentRole::kJudge, kMultiAgent}, {AgentRole::kView}},
     "the rolling horizon's predicted demand points with covariances, for the round of the tick it answers"},
    {TopicId::kPlanForecast, "argus/forecast/plan", "argus::msg::Forecast", Durability::kRecentHistory, 8,
     {{AgentRole::kTracker}},
     {{AgentRole::kSensor, kMultiAgent}, {AgentRole::kReferee, kMultiAgent}},
     "the forecasts of the planning rounds alone, for the same agents as `argus/tick/plan`"},
    {TopicId::kDecision, "argus/decision", "argus::msg::Decision", Durability::kRecentHistory, 8,
     {{AgentRole::kCoordinator, kCoordinated}, {AgentRole::kJudge, kMultiAgent}},
     {{AgentRole::kWorld}, {AgentRole::kSensor}},
     "the round's plan: tasks (role, slot, goal pose), fusion subset, planned demand points, coordination "
     "outcome, replanned slots, sensors left out and why; the world applies it, each sensor agent times its "
     "arrival (the decision-round benchmark)"},
    {TopicId::kInForce, "argus/decision/in_force", "argus::msg::Decision", Durability::kTransientLocal, 1,
     {{AgentRole::kWorld, kMultiAgent}},
     {{AgentRole::kJudge, kMultiAgent}},
     "the decision the world applied last, republished as it applies it: a judge that joins mid-run takes up "
     "that plan and replans it (a dead judge's own history would have died with it, so the world, which "
     "outlives it, keeps the copy)"},
    {TopicId::kAgentStatus, "argus/status", "argus::msg::AgentStatus", Durability::kTransientLocal, 1,
     {{AgentRole::kTracker}, {AgentRole::kCoordinator, kCoordinated}, {AgentRole::kSensor}, {AgentRole::kReferee, kMultiAgent},
      {AgentRole::kJudge, kMultiAgent}, {AgentRole::kFusion}},
     {{AgentRole::kWorld}},
     "start-up and end, and the protocol each agent speaks: an agent says `ready` once its own endpoints "
     "have matched their peers, and `finished` (with the decision latencies it measured) when it ends; "
     "transient-local lets a world that starts last still see who is ready"},
    {TopicId::kWorldStatus, "argus/status/world", "argus::msg::AgentStatus", Durability::kTransientLocal, 1,
     {{AgentRole::kWorld}},
     {{AgentRole::kSensor}, {AgentRole::kFusion}, {AgentRole::kView}},
     "the world's `starting`, `ending` and `finished`, and its protocol: the agents that take no ticks end on "
     "it, and one that joins late learns whether the run is over. Apart from `argus/status` so that n agents "
     "do not match n² status endpoints (4422 pairs at 64 sensors instead of 132)"},
    {TopicId::kObservation, "argus/observation", "argus::msg::ObservedPosition", Durability::kDurableHistory, 0,
     {{AgentRole::kWorld}},
     {{AgentRole::kTracker}},
     "every overhead observation a tick has carried, kept for the run: a tracker that joins late rebuilds "
     "its track from them"},
    {TopicId::kProposal, "argus/proposal", "argus::msg::Proposal", Durability::kRecentHistory, 64,
     {{AgentRole::kSensor, kMultiAgent}},
     {{AgentRole::kReferee, kMultiAgent}, {AgentRole::kJudge, kMultiAgent}},
     "a sensor agent's r-th ranked service plan for a PLAN round: ranks 1 to `unasked_ranks` (scenario "
     "`agents:`, default 4) come unasked, at once, deeper ones on request; `exhausted` when it has no such rank"},
    {TopicId::kRankRequest, "argus/rank_request", "argus::msg::RankRequest", Durability::kRecentHistory, 64,
     {{AgentRole::kJudge, kMultiAgent}},
     {{AgentRole::kSensor, kMultiAgent}},
     "the judge asks one sensor agent for one rank deeper than those sent unasked: as the IDDFS reaches it, "
     "or where our judge needs a deeper rank to cover an instant"},
    {TopicId::kVerdict, "argus/verdict", "argus::msg::Verdict", Durability::kRecentHistory, 8,
     {{AgentRole::kReferee, kMultiAgent}},
     {{AgentRole::kJudge, kMultiAgent}},
     "the referee's check of the first-ranked proposals: satisfied, or which rules break at which instants; "
     "a violation starts the IDDFS's search (our judge searches in every planning round)"},
    {TopicId::kPoseRequest, "argus/pose_request", "argus::msg::PoseRequest", Durability::kRecentHistory, 64,
     {{AgentRole::kCoordinator, kHeuristic}},
     {{AgentRole::kSensor, kHeuristic}},
     "naish2001a's positioning: one step of a round's questions, each to one sensor: its best-achievable pose "
     "for a demand point from a given state in a given time (or, learned, the goal its policy leads to)"},
    {TopicId::kPoseOffer, "argus/pose_offer", "argus::msg::PoseOffer", Durability::kRecentHistory, 64,
     {{AgentRole::kSensor, kHeuristic}},
     {{AgentRole::kCoordinator, kHeuristic}},
     "a sensor agent's answers to its questions of a step (pose and v_s), in the order asked"},
    {TopicId::kReadings, "argus/readings", "argus::msg::ReadingSet", Durability::kRecentHistory, 8,
     {{AgentRole::kWorld}},
     {{AgentRole::kSensor}, {AgentRole::kFusion}},
     "what each member of the fusion subset that sees the object reports in its own head frame at a serviced "
     "demand instant, with its encoders (with measurement: image, a camera's scene to render instead); each "
     "sensor agent takes its own, the fusion agent learns whose measurements to wait for"},
    {TopicId::kMeasurement, "argus/measurement", "argus::msg::Measurement", Durability::kRecentHistory, 8,
     {{AgentRole::kSensor}},
     {{AgentRole::kFusion}},
     "a reading in world coordinates (rotation-centre offset applied) with the covariance and normal "
     "variance its sensor states for it, or a camera's answer that no whole marker was in its image"},
    {TopicId::kFused, "argus/fused", "argus::msg::FusedEstimate", Durability::kRecentHistory, 8,
     {{AgentRole::kFusion}},
     {{AgentRole::kWorld}, {AgentRole::kView}},
     "the instant's estimates by both methods (inverse covariance, Optimal Region with its guarantee and the "
     "sensors it found inconsistent) and the measurements it turned away; the world records the errors "
     "(eqs 20-21) and, with tracker.feedback: fused, hands the fix it carries to the tracker with a tick"},
    {TopicId::kMonitor, "argus/monitor", "argus::msg::Monitor", Durability::kRecentHistory, 64,
     {{AgentRole::kWorld}},
     {{AgentRole::kView}},
     "what only the world knows, for watchers: the object's true position at each tick, the latest demand "
     "instant's v_f, v_p and v_n, the latest round's latency (tick to decision). The last 64 samples go to a "
     "watcher that joins late; KEEP_LAST never holds the world up for a slow watcher (no agent reads it, so "
     "it leaves the protocol version as it was)"},
};
// clang-format on

unsigned kind_bit(DispatcherKind kind) {
  switch (kind) {
    case DispatcherKind::kHeuristic: return kHeuristic;
    case DispatcherKind::kNonDispatching: return kNonDispatching;
    case DispatcherKind::kMultiAgent:
      return kMultiAgent;
  }
  return 0;
}

int count(const std::vector<Party>& parties, const ClusterShape& shape) {
  int n = 0;
  for (const Party& p : parties) {
    if (p.role == AgentRole::kView || !(p.systems & kind_bit(shape.dispatcher)))
      continue;  // nothing waits for a watcher
    n += p.role == AgentRole::kSensor ? static_cast<int>(shape.sensors) : 1;
  }
  return n;
}

bool among(AgentRole role, const std::vector<Party>& parties, const ClusterShape& shape) {
  for (const Party& p : parties)
    if (p.role == role && (p.systems & kind_bit(shape.dispatcher))) return true;
  return false;
}

// "argus-coordinator (heuristic, non-dispatching)", "every argus-sensor", ...
std::string describe(const Party& p) {
  if (p.role == AgentRole::kView) return "argus-view (watching: nothing waits for it)";
  std::string who = p.role == AgentRole::kSensor ? "every argus-sensor" : "argus-" + to_string(p.role);
  if (p.systems == kAnySystem) return who;
  std::vector<std::string> kinds;
  if (p.systems & kHeuristic) kinds.push_back("heuristic");
  if (p.systems & kNonDispatching) kinds.push_back("non-dispatching");
  if (p.systems & kMultiAgent) kinds.push_back("multi-agent");
  std::string list;
  for (const std::string& k : kinds) list += (list.empty() ? "" : ", ") + k;
  return who + " (" + list + ")";
}

std::string describe(const std::vector<Party>& parties) {
  std::string out;
  for (const Party& p : parties) out += (out.empty() ? "" : "; ") + describe(p);
  return out;
}

std::string history_of(const TopicContract& c) {
  const bool keyed = c.topic == TopicId::kAgentStatus || c.topic == TopicId::kProposal ||
                     c.topic == TopicId::kRankRequest || c.topic == TopicId::kPoseOffer || c.topic == TopicId::kMeasurement;
  const std::string per = c.topic == TopicId::kAgentStatus ? " per agent" : " per sensor";
  if (c.durability == Durability::kDurableHistory) return "KEEP_ALL";
  return "KEEP_LAST " + std::to_string(c.depth) + (keyed ? per : "");
}

}  // namespace

const std::vector<TopicContract>& wire_contract() { return kContract; }

const TopicContract& contract_of(TopicId topic) {
  for (const TopicContract& c : kContract)
    if (c.topic == topic) return c;
  throw ArgusError("wire contract: a topic without an entry");
}

ClusterShape shape_of(const Scenario& scenario, const SystemSpec& system) {
  return {system.dispatcher, scenario.sensors.size()};
}

int writers_of(TopicId topic, const ClusterShape& shape) { return count(contract_of(topic).writers, shape); }
int readers_of(TopicId topic, const ClusterShape& shape) { return count(contract_of(topic).readers, shape); }
bool read_by_an_agent(const TopicContract& topic) {
  return std::any_of(topic.readers.begin(), topic.readers.end(),
                     [](const Party& p) { return p.role != AgentRole::kView; });
}
bool writes(AgentRole role, TopicId topic, const ClusterShape& shape) { return among(role, contract_of(topic).writers, shape); }
bool reads(AgentRole role, TopicId topic, const ClusterShape& shape) { return among(role, contract_of(topic).readers, shape); }

std::string to_string(AgentRole role) {
  switch (role) {
    case AgentRole::kWorld: return "world";
    case AgentRole::kTracker: return "tracker";
    case AgentRole::kCoordinator: return "coordinator";
    case AgentRole::kSensor: return "sensor";
    case AgentRole::kReferee: return "referee";
    case AgentRole::kJudge: return "judge";
    case AgentRole::kFusion: return "fusion";
    case AgentRole::kView:
      return "view";
  }
  return "unknown";
}

std::string to_string(Durability durability) {
  switch (durability) {
    case Durability::kVolatile: return "VOLATILE";
    // Three kinds of history, one DDS durability: they differ in the writer's depth.
    case Durability::kTransientLocal:
    case Durability::kDurableHistory:
    case Durability::kRecentHistory: return "TRANSIENT_LOCAL";
  }
  return "unknown";
}

std::string contract_markdown() {
  std::ostringstream out;
  out << "| topic | type | writers | readers | reliability | durability | history | why |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const TopicContract& c : kContract) {
    std::string type = c.type;
    type = type.substr(type.rfind(':') + 1);
    out << "| `" << c.name << "` | `" << type << "` | " << describe(c.writers) << " | " << describe(c.readers)
        << " | RELIABLE | " << to_string(c.durability) << " | " << history_of(c) << " | " << c.why << " |\n";
  }
  return out.str();
}

std::string run_partition(const std::string& run_id) { return "argus/" + run_id; }

}  // namespace argus::dds
