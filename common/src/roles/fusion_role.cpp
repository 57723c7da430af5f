#include "argus/roles/fusion_role.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace argus {

FusionRole::FusionRole(const Scenario& scenario) : scenario_(scenario) {}

void FusionRole::expect(const ReadingsMessage& readings) {
  if (readings.demand <= fused_up_to_ || open_.count(readings.demand))
    throw ArgusError("fusion: readings of demand instant " + std::to_string(readings.demand) + " arrived twice");
  if (const auto& p = readings.prior;
      p && (p->mean.size() != scenario_.dimension || p->covariance.rows() != scenario_.dimension ||
            p->covariance.cols() != scenario_.dimension || p->covariance.llt().info() != Eigen::Success))
    throw ArgusError("fusion: readings of demand instant " + std::to_string(readings.demand) + ": the prior is not a " +
                     std::to_string(scenario_.dimension) + "-dimensional positive-definite distribution");
  if (!std::isfinite(readings.time))
    throw ArgusError("fusion: readings of demand instant " + std::to_string(readings.demand) +
                     ": the time is not a finite number");
  Open& open = open_[readings.demand];
  open.time = readings.time;
  for (const Reading& r : readings.readings) open.expected.insert(r.sensor);
  if (scenario_.fusion.tracker_prior) open.prior = readings.prior;
}

namespace {

std::optional<std::string> unusable(const Measurement& m, int dimension) {
  if (!m.position.allFinite() || !m.covariance.allFinite() || (m.normal && !m.normal->allFinite()) ||
      !std::isfinite(m.normal_variance))
    return "a value is not a finite number";
  if (m.covariance.rows() != dimension || m.covariance.cols() != dimension)
    return "covariance is not " + std::to_string(dimension) + " x " + std::to_string(dimension);
  if (m.covariance.llt().info() != Eigen::Success) return "covariance is not positive definite";
  if (m.normal && !(m.normal_variance > 0.0)) return "normal variance is not > 0";
  if (const auto& s = m.sighting; s && (!s->origin.allFinite() || !std::isfinite(s->axis) || !std::isfinite(s->range) ||
                                        !std::isfinite(s->bearing)))
    return "a value of its sighting is not a finite number";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> FusionRole::offer(const Measurement& m) {
  if (m.demand <= fused_up_to_ && !open_.count(m.demand))
    return "stale demand instant " + std::to_string(m.demand) + " (already fused)";
  const auto it = open_.find(m.demand);
  if (it == open_.end()) return "demand instant " + std::to_string(m.demand) + " has no readings";
  Open& open = it->second;
  const std::string who =
      m.sensor < scenario_.sensors.size() ? scenario_.sensors[m.sensor].sensor.id : std::to_string(m.sensor);
  if (!open.expected.count(m.sensor))
    return "sensor " + who + " did not read at demand instant " + std::to_string(m.demand);
  if (open.arrived.count(m.sensor)) return "second measurement of sensor " + who;
  if (m.nothing_in_view) {
    // An answer, not a fault: the camera measured its frame and found no whole marker.
    open.rejected.emplace_back(m.sensor, "no whole marker in its image");
    open.expected.erase(m.sensor);
    return std::nullopt;
  }
  auto why = unusable(m, scenario_.dimension);
  // The fix fed back to the tracker carries the instant's time, which no sensor may move.
  if (!why && m.time != open.time)
    why = "taken at t = " + std::to_string(m.time) + " s, not at the instant's t = " + std::to_string(open.time) + " s";
  if (why) {
    open.rejected.emplace_back(m.sensor, *why);
    open.expected.erase(m.sensor);  // it answered, unusably: do not wait for it
    return why;
  }
  open.arrived.emplace(m.sensor, m);
  return std::nullopt;
}

std::vector<size_t> FusionRole::missing(int demand) const {
  std::vector<size_t> out;
  const auto it = open_.find(demand);
  if (it == open_.end()) return out;
  for (size_t s : it->second.expected)
    if (!it->second.arrived.count(s)) out.push_back(s);
  return out;
}

bool FusionRole::complete(int demand) const { return open_.count(demand) && missing(demand).empty(); }

Estimate FusionRole::information_estimate(const std::vector<Measurement>& measurements,
                                          const std::optional<PointPrediction>& prior) const {
  const bool sighted = std::any_of(measurements.begin(), measurements.end(),
                                   [](const Measurement& m) { return m.sighting.has_value(); });
  if (scenario_.dimension != 2 || !scenario_.fusion.range_bearing || !sighted)
    return information_fusion(measurements, scenario_.dimension, prior);
  std::vector<const SensorModel*> models;
  for (const Measurement& m : measurements) models.push_back(scenario_.sensors[m.sensor].sensor.model.get());
  return range_bearing_fusion(measurements, models, prior);
}

FusedMessage FusionRole::fuse(int demand, const std::string& missing_reason) {
  const auto it = open_.find(demand);
  if (it == open_.end()) throw ArgusError("fusion: demand instant " + std::to_string(demand) + " is not open");
  FusedMessage out;
  out.demand = demand;
  for (size_t s : missing(demand)) it->second.rejected.emplace_back(s, missing_reason);
  out.rejected = it->second.rejected;
  std::vector<Measurement> measurements;
  for (const auto& [sensor, m] : it->second.arrived) measurements.push_back(m);
  if (!measurements.empty()) {
    out.estimates.push_back(information_estimate(measurements, it->second.prior));
    out.estimates.push_back(optimal_region_fusion(measurements, scenario_.dimension, scenario_.fusion.interval_sigmas));
    for (Estimate& e : out.estimates)
      keep_in_workspace(e, scenario_.workspace_min, scenario_.workspace_max, scenario_.dimension);
    if (scenario_.fused_feedback) out.fix = measured_fix(measurements, scenario_.dimension, it->second.time);
  }
  open_.erase(it);
  fused_up_to_ = std::max(fused_up_to_, demand);
  return out;
}

}  // namespace argus
