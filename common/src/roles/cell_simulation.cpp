#include "argus/roles/cell_simulation.hpp"

#include "argus/kinematics/rail.hpp"

namespace argus {

CellSimulation::CellSimulation(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed)
    : scenario_(scenario), cell_(make_cell(scenario, system)), states_(initial_states(scenario, system)), noise_(seed),
      readings_(cell_, scenario.faults, seed, scenario.measurement),
      sightings_(cell_, scenario.faults, seed ^ 0x5157u, MeasurementOptions{}) {}

void CellSimulation::advance_to(double until, const DispatchPlan* plan) {
  const double h = until - now_;
  if (plan && h > 0.0) {
    for (size_t i = 0; i < states_.size(); ++i) {
      const RailState& goal = plan->tasks[i].goal;
      states_[i] = advance(states_[i], goal.u, goal.alpha, cell_.dynamics[i], h);
    }
  }
  now_ = until;
}

Vec3 CellSimulation::observe() {
  Vec3 z = object_position(scenario_, now_);
  if (!scenario_.overhead.noise_free)
    for (int i = 0; i < scenario_.dimension; ++i) z(i) += scenario_.overhead.noise_sigma * noise_.next();
  return z;
}

ReadingsMessage CellSimulation::read(const std::vector<size_t>& subset, const Vec3& truth, int demand,
                                     const PointPrediction& prior) {
  const Demand seen = cell_.demand_at(truth, now_);
  ReadingsMessage message;
  message.demand = demand;
  message.time = now_;
  message.prior = prior;
  for (size_t i : subset) {
    if (sensor_visibility(cell_, i, states_[i], seen) <= 0.0) continue;
    message.readings.push_back(readings_.read(i, states_[i], seen.target, demand, now_));
  }
  return message;
}

std::vector<Reading> CellSimulation::sight(const Vec3& truth) {
  const Demand seen = cell_.demand_at(truth, now_);
  std::vector<Reading> out;
  for (size_t i = 0; i < cell_.size(); ++i) {
    if (!cell_.sensors[i].model->polar_variances(1.0, 0.0)) continue;  // not a polar sensor
    if (sensor_visibility(cell_, i, states_[i], seen) <= 0.0) continue;
    out.push_back(sightings_.read(i, states_[i], seen.target, -1, now_));
  }
  return out;
}

}  // namespace argus
