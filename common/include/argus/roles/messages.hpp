#pragma once
// The messages the agents exchange, as library value types. The DDS binding (common/dds)
// converts them to and from the IDL types of idl/argus.idl; the algorithms never see those.

#include "argus/dispatch/dispatcher.hpp"
#include "argus/fusion/fuse.hpp"
#include "argus/fusion/measurement.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace argus {

enum class RoundAction { kPlan, kReplan, kFinish };

// The world's clock tick for one lockstep round.
struct TickMessage {
  std::uint32_t round = 0;
  double time = 0.0;
  RoundAction action = RoundAction::kPlan;
  std::optional<Vec3> observation;  // the overhead frame of this instant, delivered once
  std::uint32_t window_start = 0;  // demand index of the horizon's first instant
  std::vector<RailState> states;  // every sensor's state at `time`
  // tracker.feedback: fused: the oldest fix of the sensors (FusedMessage::fix) not yet delivered,
  // each delivered once (WorldRole::attach_fix).
  std::optional<PointPrediction> fix;
  // tracker.feedback: continuous: with the frame, the reading of every sensor that sees the
  // object (demand -1), for the tracker to filter (TrackerRole::take_sighting).
  std::vector<Reading> sightings;
};

// The tracker's forecast of the rolling horizon for a round.
struct ForecastMessage {
  std::uint32_t round = 0;
  std::uint32_t window_start = 0;
  std::vector<PointPrediction> horizon;
  std::vector<int> demands;  // demand index of each prediction
  std::uint64_t published_ns = 0;  // monotonic clock when the tracker published it; timing only
};

// The decision of a round: the whole plan, and how many slots replanning replaced.
struct DecisionMessage {
  std::uint32_t round = 0;
  DispatchPlan plan;
  int replanned = 0;
  std::vector<std::pair<size_t, std::string>> left_out;  // sensor index, why (real time)
  std::uint64_t forecast_published_ns = 0;  // the round's forecast's publication time; timing only
};

// The world's readings at a demand instant: one per member of the fusion subset that sees
// the object, in the subset's order. Each sensor agent turns its own into a measurement; the
// data-fusion agent learns from it whose measurements to wait for.
struct ReadingsMessage {
  int demand = 0;
  double time = 0.0;
  std::vector<Reading> readings;
  // The tracker's prediction of the instant that the decision in force planned for: what the
  // data-fusion agent knew of the object before any sensor measured it (FusionOptions).
  std::optional<PointPrediction> prior;
};

// The data-fusion agent's estimates of a demand instant, one per method (information first),
// and the measurements it turned away. No estimate when no usable measurement arrived.
struct FusedMessage {
  int demand = 0;
  std::vector<Estimate> estimates;
  std::vector<std::pair<size_t, std::string>> rejected;  // sensor index, why
  // tracker.feedback: fused: what the measurements alone say of the point at the instant, with
  // its covariance (measured_fix), for the tracker.
  std::optional<PointPrediction> fix;
};

// What only the world knows, for watchers (argus-view over `argus/monitor`): the object's
// true position at the latest tick, the latest demand instant recorded and the latency of the
// latest round's decision. Each sample carries the latest of each, so a missed one costs
// resolution only.
struct MonitorMessage {
  std::uint32_t round = 0;
  double time = 0.0;
  Vec3 truth = Vec3::Zero();
  struct DemandFigures {
    int demand = 0;
    double time = 0.0;
    double v_f = 0.0;
    double v_p = 0.0;
    double v_n = 0.0;  // naish2001b eq 8, in [0, 1]
    bool missed = false;
  };
  std::optional<DemandFigures> latest_demand;
  struct RoundLatency {
    std::uint32_t round = 0;
    double microseconds = 0.0;  // tick published -> decision taken by the world
  };
  std::optional<RoundLatency> latest_latency;
};

}  // namespace argus
