#include "test_cell.hpp"

namespace argus::testing {

const Scenario& straight_scenario() {
  static const Scenario s = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml");
  return s;
}

SensorCell cell_of(const std::string& system) {
  const Scenario& s = straight_scenario();
  return make_cell(s, s.system(system));
}

}  // namespace argus::testing
