// The contract every registered referee rule keeps (dispatch/referee.hpp), run over the rule
// registry so that a rule added with one entry is tested here without a line of its own
// (docs/extending.md): what it reports is a set of horizon instants; what it promises the
// sensor agents' pruning (monotone_in_service) and the judges (count_limits,
// fused_visibility_floor) holds on random proposal sets of the shipped cell.

#include "argus/dispatch/rule_registry.hpp"

#include "test_cell.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

namespace argus {
namespace {

using testing::cell_of;

constexpr size_t kInstants = 3;
constexpr size_t kFusionSubset = 2;

struct RuleCase {
  std::string name;  // gtest's: '-' replaced
  RuleSpec spec;
};

void PrintTo(const RuleCase& c, std::ostream* out) { *out << c.name; }

std::vector<RuleCase> registered_rule_cases() {
  std::vector<RuleCase> cases;
  for (const RuleEntry& entry : registered_rules()) {
    std::string name(entry.name);
    std::replace(name.begin(), name.end(), '-', '_');
    // A valued rule at a value inside its range that the shipped cell's fused visibilities
    // straddle (they are of the order of 1e4 to 1e6 there).
    const double value = entry.takes_value ? std::clamp(1e5, entry.min_value, entry.max_value) : 0.0;
    cases.push_back({name, {std::string(entry.name), value}});
  }
  return cases;
}

// Four sensors' proposals over the horizon, each instant serviced or not at random, each sensor
// aimed at the instant's demand point from the middle of its rail.
struct RandomProposals {
  std::vector<ServicePlan> plans;

  ProposalSet set() const {
    ProposalSet s;
    for (const ServicePlan& p : plans) s.push_back(&p);
    return s;
  }
};

RandomProposals random_proposals(const SensorCell& cell, const std::vector<Demand>& demands, std::mt19937_64& engine) {
  std::bernoulli_distribution coin(0.5);
  RandomProposals out;
  for (size_t j = 0; j < cell.size(); ++j) {
    ServicePlan p;
    p.sensor = j;
    for (size_t i = 0; i < demands.size(); ++i) {
      const RailSensor& sensor = cell.sensors[j];
      p.serviced.push_back(coin(engine));
      p.poses.push_back(aimed_state(sensor, 0.5 * sensor.rail.length(), {sensor.pan.lo, sensor.pan.hi}, demands[i]));
      p.visibilities.push_back(p.serviced.back() ? sensor_visibility(cell, j, p.poses.back(), demands[i]) : 0.0);
    }
    out.plans.push_back(p);
  }
  return out;
}

size_t serviced_at(const RandomProposals& p, size_t i) {
  return static_cast<size_t>(
      std::count_if(p.plans.begin(), p.plans.end(), [&](const ServicePlan& s) { return s.serviced[i]; }));
}

class RuleContract : public ::testing::TestWithParam<RuleCase> {
 protected:
  RuleContract() : cell_(cell_of("slow")) {
    for (size_t i = 0; i < kInstants; ++i)
      demands_.push_back(cell_.demand_at(Vec3(0.2 + 0.3 * i, 0.6 - 0.15 * i, 0.0), 0.6 * (i + 1)));
  }
  RuleContext context() const { return {&cell_, &demands_}; }

  SensorCell cell_;
  std::vector<Demand> demands_;
};

TEST_P(RuleContract, IsBuiltUnderItsOwnName) {
  const auto rule = make_rule(GetParam().spec, kFusionSubset);
  EXPECT_EQ(rule->name(), GetParam().spec.name);
  EXPECT_NE(registered_rule_names().find(GetParam().spec.name), std::string::npos);
}

TEST_P(RuleContract, ReportsEachBrokenInstantOnceInOrder) {
  const auto rule = make_rule(GetParam().spec, kFusionSubset);
  std::mt19937_64 engine(3);
  for (int trial = 0; trial < 500; ++trial) {
    const RandomProposals p = random_proposals(cell_, demands_, engine);
    const std::vector<size_t> broken = rule->broken_at(p.set(), context());
    EXPECT_TRUE(std::is_sorted(broken.begin(), broken.end()));
    EXPECT_EQ(std::adjacent_find(broken.begin(), broken.end()), broken.end());
    for (size_t i : broken) EXPECT_LT(i, kInstants);
  }
}

// The judges and the agents' pruning rely on what a rule declares: an instant served by a count
// outside its count limits, or fused below its floor, is broken; and under a rule that says
// servicing more never breaks it, serving one more instant never adds a broken one.
TEST_P(RuleContract, KeepsWhatItDeclares) {
  const auto rule = make_rule(GetParam().spec, kFusionSubset);
  const CountLimits limits = rule->count_limits();
  const double floor = rule->fused_visibility_floor();
  std::mt19937_64 engine(9);
  int declared_breaks = 0;
  for (int trial = 0; trial < 500; ++trial) {
    RandomProposals p = random_proposals(cell_, demands_, engine);
    const std::vector<size_t> broken = rule->broken_at(p.set(), context());
    auto is_broken = [&](size_t i) { return std::find(broken.begin(), broken.end(), i) != broken.end(); };
    for (size_t i = 0; i < kInstants; ++i) {
      const size_t count = serviced_at(p, i);
      const bool outside_counts = count < limits.at_least || count > limits.at_most;
      const bool below_floor = floor > 0.0 && fused_visibility_at(p.set(), context(), i) < floor;
      if (outside_counts || below_floor) {
        ++declared_breaks;
        EXPECT_TRUE(is_broken(i)) << "trial " << trial << ", instant " << i;
      }
    }
    if (!rule->monotone_in_service()) continue;
    for (ServicePlan& plan : p.plans) {
      const auto idle = std::find(plan.serviced.begin(), plan.serviced.end(), false);
      if (idle == plan.serviced.end()) continue;
      const size_t i = static_cast<size_t>(idle - plan.serviced.begin());
      *idle = true;
      plan.visibilities[i] = sensor_visibility(cell_, plan.sensor, plan.poses[i], demands_[i]);
      const std::vector<size_t> after = rule->broken_at(p.set(), context());
      for (size_t b : after) EXPECT_TRUE(is_broken(b)) << "serving more broke instant " << b << ", trial " << trial;
      break;
    }
  }
  // The random sets are not vacuous for a rule that declares anything.
  if (limits.at_least > 0 || limits.at_most < CountLimits{}.at_most || floor > 0.0) EXPECT_GT(declared_breaks, 0);
}

INSTANTIATE_TEST_SUITE_P(EveryRule, RuleContract, ::testing::ValuesIn(registered_rule_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace argus
