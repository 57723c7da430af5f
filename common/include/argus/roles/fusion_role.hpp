#pragma once
// The data-fusion agent's role (bakhtari2008 §4.1): per demand instant it waits for the measurements
// of the sensors the world read, turns away bad ones with a reason, and fuses the rest by
// both methods. Transport-independent; argus-fusion runs it over DDS, run_in_process directly.

#include "argus/roles/messages.hpp"
#include "argus/scenario/scenario.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>

namespace argus {

class FusionRole {
 public:
  explicit FusionRole(const Scenario& scenario);

  // The world read these sensors at this demand instant: wait for their measurements.
  // Throws ArgusError for an instant already fused or opened, or a prior that is not a
  // positive-definite distribution of the scenario's dimension.
  void expect(const ReadingsMessage& readings);
  // Takes a measurement in, or says why not: a value that is not finite, a covariance that is
  // not positive definite, an instant that is already fused (stale) or not opened, a sensor
  // that did not read at that instant, a second measurement of one sensor.
  std::optional<std::string> offer(const Measurement& measurement);
  // Every sensor read at the instant has answered.
  bool complete(int demand) const;
  // Sensors of an open instant whose measurement has not arrived.
  std::vector<size_t> missing(int demand) const;
  // Fuses what arrived for an open instant and closes it; the sensors still missing are
  // reported as rejected with `missing_reason`. Information fusion takes the readings' prior
  // when the scenario's fusion says so; every estimate is kept in the workspace.
  FusedMessage fuse(int demand, const std::string& missing_reason = "no measurement arrived");

 private:
  struct Open {
    std::set<size_t> expected;
    std::map<size_t, Measurement> arrived;
    std::vector<std::pair<size_t, std::string>> rejected;
    std::optional<PointPrediction> prior;
    double time = 0.0;  // the instant's, as the world read it: the time of its measurements and fix
  };

  // The information method's estimate: by range and bearing where the scenario says so.
  Estimate information_estimate(const std::vector<Measurement>& measurements,
                                const std::optional<PointPrediction>& prior) const;

  const Scenario& scenario_;
  std::map<int, Open> open_;
  int fused_up_to_ = -1;  // highest instant closed
};

}  // namespace argus
