#pragma once
// The roles of a run: what each agent does, as objects that know no transport. An agent is an
// executable (argus-world, argus-tracker, ...); its role is the library object it wraps. Here
// the world's (object and obstacle motion, overhead observations, execution of sensor motion,
// the clock and the record of each demand instant), the tracker/predictor's, and the
// coordinator's (the dispatcher a system names). `run_in_process` wires the roles directly;
// the DDS executables wire the very same objects over topics, so both give the same numbers.
//
// A round: the world emits a tick (time, action, observation, sensor states); the tracker
// answers with a forecast of the horizon; the coordinator answers both with a decision; the
// world applies it and moves on. The world advances simulated time only between rounds.

#include "argus/roles/fusion_role.hpp"
#include "argus/roles/messages.hpp"
#include "argus/scenario/scenario.hpp"
#include "argus/core/random.hpp"
#include "argus/roles/records.hpp"
#include "argus/roles/cell_simulation.hpp"
#include "argus/roles/round_scheduler.hpp"
#include "argus/roles/run_record.hpp"
#include "argus/tracker/interacting.hpp"

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace argus {

// No run of `scenario` ticks more rounds than this, its FINISH tick included: a round per
// observation up to the last demand instant (replanning) and one per demand instant (planning),
// plus the first plan and the end. A bound, not the count: what a tick or a message from the
// network may claim, whichever round the run is in.
std::uint32_t max_rounds(const Scenario& scenario);

// The most sensors one demand instant may fuse: naish2001a's k under the heuristic, every sensor
// without dispatching, the referee's at-most rule (or every sensor) under bakhtari2008's agents.
size_t fusion_limit(const SystemSpec& system, size_t k, size_t sensors);

class WorldRole {
 public:
  WorldRole(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed);

  // Advances simulated time to the next round and returns its tick, or nothing once every
  // demand instant is serviced. Throws ArgusError if called again before on_decision().
  std::optional<TickMessage> next_tick();
  // Applies the decision of the round last ticked; throws on a decision for another round.
  void on_decision(const DecisionMessage& decision);

  // Real time: the simulated time of the next event (frame or demand instant), to sleep
  // until; `tick_without_waiting` is next_tick() without the lockstep wait for a decision,
  // and `offer_decision` applies a decision that arrives whenever it arrives, unless a newer
  // plan has superseded its round (then it returns false).
  double next_event_time() const;
  std::optional<TickMessage> tick_without_waiting();
  bool offer_decision(const DecisionMessage& decision);

  // Why the world must not act on `decision`, or nothing. It answers a round not ticked yet
  // (no genuine dispatcher can answer a tick it never got: acting on it would make every
  // later decision look late), names a sensor twice in its fusion subset, or assigns more
  // sensors than the system may fuse (the heuristic's k, the agents' at-most rule). A decision
  // that is well-formed and within those limits but forged cannot be told apart here: that
  // takes DDS-Security (docs/security.md).
  std::optional<std::string> refusal(const DecisionMessage& decision) const { return refusal(decision, round()); }
  // The same against `latest_round` in place of the world's own (thread-safe: reads no state
  // that changes, for a DDS listener that screens decisions as they come).
  std::optional<std::string> refusal(const DecisionMessage& decision, std::uint32_t latest_round) const;
  // The round of the latest tick.
  std::uint32_t round() const { return clock_.round(); }

  // Readings the world took at a demand instant it serviced since last asked (the fusion
  // subset's members that see the object). In lockstep the caller hands them to the sensor
  // agents and gives the fused estimates back through on_fused() before the next tick.
  std::optional<ReadingsMessage> take_readings();
  // Records the errors of the fused estimates of a serviced instant (the post-process
  // evaluation of bakhtari2008 §4.2). Throws ArgusError for an instant the world has no record of.
  void on_fused(const FusedMessage& fused);
  // tracker.feedback: fused. Gives `tick` the oldest fix not yet delivered. The tick that
  // serviced an instant is taken before its readings are fused, so run_in_process and the
  // lockstep world over DDS hand the fix over with that very tick, in time for the next
  // instant's plan; later ticks carry the fixes still undelivered, one each (real time; at most
  // kMostUnsentFixes wait, the oldest dropped first).
  void attach_fix(TickMessage& tick);

  // The record of the run so far (complete once next_tick() returned nothing and every
  // reading's estimate is in).
  EpisodeResult result() const;
  // The demand instants serviced so far, in order (no copy, no summary).
  const std::vector<DemandRecord>& demands() const { return record_.demands(); }
  const SensorCell& cell() const { return sim_.cell(); }

 private:
  void apply(const DecisionMessage& decision);
  void step_to_next_instant();
  void service(size_t demand);

  const Scenario& scenario_;
  CellSimulation sim_;
  RoundScheduler clock_;
  RunRecord record_;
  std::deque<ReadingsMessage> readings_;
  std::optional<Vec3> unsent_observation_;
  std::vector<Reading> unsent_sightings_;  // continuous feedback: with the frame
  static constexpr size_t kMostUnsentFixes = 8;  // demand instants' worth: 4.8 s at naish2001a's spacing
  std::deque<PointPrediction> unsent_fixes_;  // in time order
  std::optional<DispatchPlan> plan_;
  size_t fusion_limit_ = 0;  // most sensors one instant may fuse under the system
};

class TrackerRole {
 public:
  explicit TrackerRole(const Scenario& scenario);
  // Takes the tick's observation (if any), its sightings and its fix (if any) into the track and
  // forecasts the tick's window.
  ForecastMessage on_tick(const TickMessage& tick);
  // Takes an observation into the track unless it is not newer than the last one taken (a
  // tracker that joins mid-run catches up on the run's observations this way; in a run it has
  // followed from the start they are all old).
  void observe(double time, const Vec3& position);
  // tracker.feedback: fused. Takes the sensors' fix of a demand instant into the track, in time
  // order with the observations (the ones after it are filtered again), or says why not: the
  // feedback is off, no track yet, not a distribution of the cell's dimension, no more accurate
  // than the overhead camera on every axis, older than the updates kept, or inconsistent with
  // the track (a faulty sensor's, say: NEES above the 99.9 % chi-square quantile).
  std::optional<std::string> take_fix(const PointPrediction& fix);

  // The fixes the ticks carried: how many were taken and refused, and why the latest refusal.
  struct FixTally {
    size_t taken = 0;
    size_t refused = 0;
    std::string latest_refusal;
    // Counts one: taken when there is no refusal.
    void count(std::optional<std::string> refusal) {
      if (!refusal) {
        ++taken;
        return;
      }
      ++refused;
      latest_refusal = std::move(*refusal);
    }
  };
  const FixTally& fixes() const { return fixes_; }
  // tracker.feedback: continuous. Takes a sensor's reading of the latest frame's instant into
  // the track, linearised at the track's prediction (sighting_as_position), or says why not: no
  // such sensor, not of that frame's instant, that sensor's reading of it taken already, not a
  // planar range and bearing, not finite, unseeable from where the sensor is, or inconsistent
  // with the track (NEES above the 99.9 % chi-square quantile).
  std::optional<std::string> take_sighting(const Reading& reading);
  const FixTally& sightings() const { return sightings_; }

 private:
  // An update of the track: an overhead frame (the camera's noise), a sensor's sighting (read
  // again at the prediction when a late fix goes before it) or a demand instant's fix.
  enum class Kind { kFrame, kSighting, kFix };
  struct Update {
    double time = 0.0;
    Kind kind = Kind::kFrame;
    VecN position;  // a frame's or a fix's
    std::optional<Covariance> covariance;  // a fix's
    std::optional<Reading> sighting;  // a sighting's
    MixtureTrack after;
  };
  // The updates kept for a late fix: the latest 256 frames (12.8 s at 20 Hz) with the sightings
  // and fixes among them; in all at most most_kept_, room for a sighting of every sensor and a
  // fix with each of those frames.
  static constexpr size_t kKeptFrames = 256;

  MixtureTrack updated(const MixtureTrack& before, const Update& u) const;
  // The track after `reading` at the track's time, or why the reading is refused.
  std::optional<std::string> sighted(const MixtureTrack& track, const Reading& reading, MixtureTrack& after) const;
  std::optional<std::string> fix_refusal(const PointPrediction& fix, const MixtureTrack& before) const;
  void keep(Update u);  // appends, then drops the oldest beyond the bounds
  void drop_oldest_frame();

  const Scenario& scenario_;
  InteractingTracker tracker_;
  std::vector<double> demand_times_;
  std::optional<MixtureTrack> track_;
  std::optional<double> last_observed_;
  std::deque<Update> kept_;  // the latest updates, oldest first
  size_t kept_frames_ = 0;
  size_t most_kept_ = 0;
  FixTally fixes_;
  FixTally sightings_;
  std::shared_ptr<const SensorCell> cell_;  // continuous feedback: where the sensors are
};

// The dispatcher `system` names (its registry entry: `dispatcher:` with `positioning:`,
// argus/dispatch/dispatcher_registry.hpp), over `cell` (which must outlive it). `positioning`
// answers its pose queries (the sensor agents over DDS); empty, the dispatcher answers them
// itself, and a learned system's policy is read here, from `system.policy` (throws
// PolicyError).
std::unique_ptr<Dispatcher> make_dispatcher(const SystemSpec& system, const SensorCell& cell,
                                            const DispatchOptions& options, PositioningService positioning = {});
// The registry entry of `system`: its `dispatcher:` with its `positioning:`.
const DispatcherEntry& dispatcher_entry(const SystemSpec& system);

class CoordinatorRole {
 public:
  // `positioning` answers the heuristic's pose queries: the sensor agents over DDS; empty, the
  // coordinator answers them itself.
  CoordinatorRole(const Scenario& scenario, const SystemSpec& system, PositioningService positioning = {});
  // Plans or replans for the round; `forecast` must be the tick's round.
  DecisionMessage on_round(const TickMessage& tick, const ForecastMessage& forecast);

 private:
  SensorCell cell_;
  std::unique_ptr<Dispatcher> dispatcher_;
  std::optional<DispatchPlan> plan_;
};

// A round's decision by `dispatcher`: a new plan on a PLAN tick (or when there is none yet),
// else a replan of `plan`, which it keeps up to date.
DecisionMessage decide_round(const Dispatcher& dispatcher, std::optional<DispatchPlan>& plan, const TickMessage& tick,
                             const ForecastMessage& forecast);

// What a dispatcher sees of a round: its time, the sensors' states and the forecast. Points
// into `tick` and `forecast`, which must outlive it.
DispatchRequest request_of(const TickMessage& tick, const ForecastMessage& forecast);

class SensorMeasuring;  // argus/vision/camera_view.hpp

// The sensor agents' and the data-fusion agent's part of a demand instant, wired directly:
// every reading measured by its sensor (SensorMeasuring), then fused.
FusedMessage measure_and_fuse(const SensorMeasuring& sensors, FusionRole& fusion, const ReadingsMessage& readings);
// Hands every reading the world has taken to measure_and_fuse and the estimates back.
void fuse_pending_readings(WorldRole& world, const SensorMeasuring& sensors, FusionRole& fusion);

// The agents wired directly, in one thread: argus-sim's path.
EpisodeResult run_in_process(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed);

}  // namespace argus
