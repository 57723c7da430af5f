#pragma once
// The cell of the shipped naish2001-straight scenario, for dispatch tests.

#include "argus/scenario/scenario.hpp"

namespace argus::testing {

const Scenario& straight_scenario();
SensorCell cell_of(const std::string& system);

}  // namespace argus::testing
