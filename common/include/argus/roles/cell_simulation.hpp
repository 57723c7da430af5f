#pragma once
// A part of the world (WorldRole, roles.hpp, composes the parts): the cell as it is simulated.

#include "argus/roles/messages.hpp"
#include "argus/core/random.hpp"
#include "argus/fusion/measurement.hpp"
#include "argus/scenario/scenario.hpp"

#include <cstdint>
#include <vector>

namespace argus {

// The cell as the world simulates it: the sensors' states as they move toward the goals of the
// plan in force, the overhead camera's frames and the fusion subset's readings.
class CellSimulation {
 public:
  CellSimulation(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed);

  const SensorCell& cell() const { return cell_; }
  const std::vector<RailState>& states() const { return states_; }
  double now() const { return now_; }

  // Starts the clock at `t` (the first frame or demand instant); the sensors are at rest.
  void start_at(double t) { now_ = t; }
  // Moves every sensor toward its goal in `plan` (none: they stay) until `until`.
  void advance_to(double until, const DispatchPlan* plan);
  // The overhead camera's frame now: the object's true position, with the camera's noise
  // unless the scenario is noise-free.
  Vec3 observe();
  // The readings the members of `subset` that see the object at `truth` take now (a sensor
  // that cannot see it, occluded or out of view, has nothing to report), with `prior`.
  ReadingsMessage read(const std::vector<size_t>& subset, const Vec3& truth, int demand, const PointPrediction& prior);
  // tracker.feedback: continuous: the readings every sensor that sees the object at `truth`
  // takes now (demand -1), drawn from a noise stream of their own, so the demand instants'
  // readings are the same with it and without.
  std::vector<Reading> sight(const Vec3& truth);

 private:
  const Scenario& scenario_;
  SensorCell cell_;
  std::vector<RailState> states_;
  GaussianNoise noise_;
  ReadingSimulator readings_;
  ReadingSimulator sightings_;
  double now_ = 0.0;
};

}  // namespace argus
