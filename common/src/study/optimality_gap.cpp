#include "argus/study/optimality_gap.hpp"

#include "argus/models/proximity_sensor.hpp"
#include "argus/core/random.hpp"

#include <algorithm>
#include <limits>
#include <random>

namespace argus {

namespace {

// Every acceptable plan of one sensor on the discretisation, best first.
class PlanEnumerator {
 public:
  PlanEnumerator(const SensorCell& cell, size_t sensor, const HorizonInput& horizon, int positions)
      : cell_(cell), sensor_(sensor), horizon_(horizon), positions_(positions) {
    const size_t m = horizon.times.size();
    current_.sensor = sensor;
    current_.serviced.assign(m, false);
    current_.poses.assign(m, RailState{});
    current_.visibilities.assign(m, 0.0);
  }

  std::vector<ServicePlan> run(const RailState& start) {
    walk(0, start, horizon_.now, 0.0);
    std::vector<ServicePlan> out = std::move(plans_);
    if (out.empty()) out.push_back(idle_);  // internal rule 2: [0..0] only when nothing else
    std::stable_sort(out.begin(), out.end(), [](const ServicePlan& a, const ServicePlan& b) { return a.combined > b.combined; });
    return out;
  }

 private:
  void walk(size_t i, const RailState& from, double since, double combined) {
    if (i == horizon_.times.size()) {
      ServicePlan p = current_;
      p.combined = combined;
      (p.first_serviced() < 0 ? idle_ : plans_.emplace_back()) = std::move(p);
      return;
    }
    const FeasibleRegion region = feasible_region(cell_, sensor_, from, horizon_.times[i] - since);
    const int samples = region.positions.width() > 0.0 ? positions_ : 1;
    for (int s = 0; s < samples; ++s) {
      const double u = samples > 1 ? region.positions.lo + region.positions.width() * s / (samples - 1) : region.positions.lo;
      const RailState pose = aimed_state(cell_.sensors[sensor_], u, region.angles, horizon_.demands[i]);
      const double v = sensor_visibility(cell_, sensor_, pose, horizon_.demands[i]);
      if (v <= 0.0) continue;  // internal rule 1
      current_.serviced[i] = true;
      current_.poses[i] = pose;
      current_.visibilities[i] = v;
      walk(i + 1, pose, horizon_.times[i], combined + horizon_.weights[i] * v);
    }
    current_.serviced[i] = false;
    current_.visibilities[i] = 0.0;
    current_.poses[i] = from;
    walk(i + 1, from, since, combined);
  }

  const SensorCell& cell_;
  size_t sensor_;
  const HorizonInput& horizon_;
  int positions_;
  ServicePlan current_;
  ServicePlan idle_;
  std::vector<ServicePlan> plans_;
};

}  // namespace

OracleResult exhaustive_oracle(const SensorCell& cell, const std::vector<RailState>& states,
                               const HorizonInput& horizon, const Referee& referee, int positions) {
  const size_t n = cell.size();
  std::vector<std::vector<ServicePlan>> options;
  for (size_t j = 0; j < n; ++j) options.push_back(PlanEnumerator(cell, j, horizon, positions).run(states[j]));
  std::vector<double> tail(n + 1, 0.0);  // best total sensors j.. can add
  for (size_t j = n; j-- > 0;) tail[j] = tail[j + 1] + options[j].front().combined;

  OracleResult result;
  result.total = -1.0;
  const RuleContext context{&cell, &horizon.demands};
  ProposalSet set(n);
  std::vector<size_t> chosen(n, 0), best(n, 0);
  auto descend = [&](auto&& self, size_t j, double total) -> void {
    if (result.satisfiable && total + tail[j] <= result.total) return;
    if (j == n) {
      ++result.evaluated;
      if (referee.satisfied(set, context)) {
        result.satisfiable = true;
        result.total = total;
        best = chosen;
      }
      return;
    }
    for (size_t o = 0; o < options[j].size(); ++o) {
      chosen[j] = o;
      set[j] = &options[j][o];
      self(self, j + 1, total + options[j][o].combined);
    }
  };
  descend(descend, 0, 0.0);
  if (result.satisfiable) {
    for (size_t j = 0; j < n; ++j) result.plans.push_back(options[j][best[j]]);
  } else {
    result.total = 0.0;
  }
  return result;
}

GapInstance random_gap_instance(std::uint64_t seed, size_t sensors, size_t instants) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double width = 1.0, height = 0.875;
  GapInstance g;
  g.cell.dimension = 2;
  const auto model = std::make_shared<ProximityModel>(ProximityParams{}, 2);
  for (size_t j = 0; j < sensors; ++j) {
    RailSensor s;
    s.id = "S";  // appended, not "S" + ...: GCC 12 warns -Wrestrict on that operator+ (a false positive)
    s.id += std::to_string(j + 1);
    s.model = model;
    const int edge = static_cast<int>(unit(engine) * 4.0) % 4;  // bottom, right, top, left
    const double a = 0.6 * unit(engine), b = a + 0.2 + 0.2 * unit(engine);
    switch (edge) {
      case 0: s.rail = {Vec3(a, 0.0, 0.0), Vec3(b, 0.0, 0.0)}; s.pan = {0.0, kPi}; break;
      case 1: s.rail = {Vec3(width, a * height, 0.0), Vec3(width, b * height, 0.0)}; s.pan = {kPi / 2, 3 * kPi / 2}; break;
      case 2: s.rail = {Vec3(b, height, 0.0), Vec3(a, height, 0.0)}; s.pan = {-kPi, 0.0}; break;
      default: s.rail = {Vec3(0.0, b * height, 0.0), Vec3(0.0, a * height, 0.0)}; s.pan = {-kPi / 2, kPi / 2}; break;
    }
    g.cell.sensors.push_back(s);
    g.cell.dynamics.push_back({0.05 + 0.25 * unit(engine), std::numeric_limits<double>::infinity(),
                               kPi / 4 + 0.75 * kPi * unit(engine)});
    g.states.push_back({unit(engine) * s.rail.length(), 0.0, s.pan.lo + unit(engine) * (s.pan.hi - s.pan.lo)});
  }
  const int obstacles = static_cast<int>(unit(engine) * 3.0);
  for (int o = 0; o < obstacles; ++o) {
    Obstacle shape{ObstacleShape::kRound, Vec3(0.2 + 0.6 * unit(engine), 0.2 + 0.475 * unit(engine), 0.0),
                   0.03 + 0.05 * unit(engine), 0.0, 0.0};
    g.cell.obstacles.push_back({shape, std::nullopt});
  }
  const Vec3 start(0.15 + 0.7 * unit(engine), 0.15 + 0.575 * unit(engine), 0.0);
  const double heading = 2.0 * kPi * unit(engine);
  const Vec3 step(0.12 * std::cos(heading), 0.12 * std::sin(heading), 0.0);  // 0.2 m/s over 0.6 s
  for (size_t i = 0; i < instants; ++i) {
    g.horizon.times.push_back(0.6 * static_cast<double>(i + 1));
    g.horizon.demands.push_back(g.cell.demand_at(start + static_cast<double>(i) * step, g.horizon.times.back()));
  }
  g.horizon.weights = horizon_weights(instants);
  g.k = std::max<size_t>(1, sensors - 1);
  g.rules = {{"at-least-one-per-instant", 0.0}, {"at-most-k-per-instant", 0.0}};
  return g;
}

GapSample measure_gap(const GapInstance& g, int positions) {
  const Referee referee = make_referee(g.rules, g.k);
  SensorSearchOptions search;
  search.prune = false;  // "at most k" is not monotone in service
  search.positioning.positions = positions;
  search.positioning.refinements = 0;  // the oracle's discretisation
  std::vector<std::vector<ServicePlan>> ranked;
  for (size_t j = 0; j < g.cell.size(); ++j)
    ranked.push_back(search_service_combinations(g.cell, j, g.states[j], g.horizon, search, never_stop()).ranked);
  const RankProvider provider = [&](size_t j, size_t r) -> const ServicePlan* {
    return r <= ranked[j].size() ? &ranked[j][r - 1] : nullptr;
  };
  JudgeOptions iddfs;
  iddfs.kind = JudgeKind::kIddfs;
  const JudgeInput input{g.cell.size(), &provider, &referee, {&g.cell, &g.horizon.demands}, &g.horizon.weights};
  const JudgeDecision decision = judge(input, iddfs, never_stop());
  const OracleResult oracle = exhaustive_oracle(g.cell, g.states, g.horizon, referee, positions);

  GapSample sample;
  sample.status = decision.status;
  sample.oracle_satisfiable = oracle.satisfiable;
  sample.judge_satisfied = keeps_rules(decision.status);
  if (oracle.satisfiable && oracle.total > 0.0) {
    sample.ratio = sample.judge_satisfied ? decision.total_visibility / oracle.total : 0.0;
  }
  return sample;
}

GapSummary summarize_gaps(const std::vector<GapSample>& samples) {
  GapSummary s;
  s.instances = samples.size();
  double sum = 0.0;
  for (const GapSample& g : samples) {
    s.judge_satisfied += g.judge_satisfied;
    if (!g.oracle_satisfiable) continue;
    ++s.oracle_satisfiable;
    sum += g.ratio;
    s.worst_ratio = std::min(s.worst_ratio, g.ratio);
  }
  s.mean_ratio = s.oracle_satisfiable ? sum / static_cast<double>(s.oracle_satisfiable) : 0.0;
  return s;
}

}  // namespace argus
