#pragma once
// Every registered sensor model in every workspace dimension it supports: what the contract
// tests run over, so that a newly registered model is tested without touching them.

#include "argus/models/registry.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace argus {

struct ModelCase {
  std::string name;  // e.g. "proximity2d", "laser_scanner2d" (gtest names: no '-')
  SensorModelPtr model;
};

inline void PrintTo(const ModelCase& c, std::ostream* out) { *out << c.name; }

inline std::vector<ModelCase> registered_model_cases() {
  std::vector<ModelCase> cases;
  for (const SensorModelEntry& entry : sensor_model_registry()) {
    std::string name = entry.type;
    for (char& c : name)
      if (c == '-') c = '_';
    for (int dimension : entry.dimensions)
      cases.push_back({name + std::to_string(dimension) + "d", entry.example(dimension)});
  }
  return cases;
}

}  // namespace argus
