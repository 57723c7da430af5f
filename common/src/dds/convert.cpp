#include "argus/dds/convert.hpp"

#include "argus/dds/contract.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace argus::dds {

namespace {

msg::Vec3 wire(const Vec3& v) {
  msg::Vec3 w;
  w.x(v.x());
  w.y(v.y());
  w.z(v.z());
  return w;
}

Vec3 local(const msg::Vec3& w) { return {w.x(), w.y(), w.z()}; }

msg::RailState wire(const RailState& s) {
  msg::RailState w;
  w.u(s.u);
  w.u_dot(s.u_dot);
  w.alpha(s.alpha);
  return w;
}

RailState local(const msg::RailState& w) { return {w.u(), w.u_dot(), w.alpha()}; }

// A dimension x dimension matrix as the contract's `double m[9]`: row-major, 3 x 3, the
// entries beyond the dimension 0.
std::array<double, 9> wire(const Covariance& m) {
  std::array<double, 9> c{};
  for (int r = 0; r < m.rows(); ++r)
    for (int k = 0; k < m.cols(); ++k) c[3 * static_cast<size_t>(r) + static_cast<size_t>(k)] = m(r, k);
  return c;
}

Covariance local(const std::array<double, 9>& c, int dimension) {
  Covariance m(dimension, dimension);
  for (int r = 0; r < dimension; ++r)
    for (int k = 0; k < dimension; ++k) m(r, k) = c[3 * static_cast<size_t>(r) + static_cast<size_t>(k)];
  return m;
}

[[noreturn]] void bad(const std::string& what, std::uint32_t round, const std::string& why) {
  throw ArgusError(what + " of round " + std::to_string(round) + ": " + why);
}

msg::DemandPrediction wire(const PointPrediction& p, int demand) {
  msg::DemandPrediction w;
  w.demand(static_cast<std::uint32_t>(demand));
  w.time(p.time);
  w.mean(wire(to_point(p.mean)));
  w.covariance(wire(p.covariance));
  return w;
}

PointPrediction local(const msg::DemandPrediction& w, int dimension, const std::string& what, std::uint32_t round) {
  PointPrediction p;
  p.time = w.time();
  p.mean = local(w.mean()).head(dimension);
  p.covariance = local(w.covariance(), dimension);
  if (!p.mean.allFinite() || !p.covariance.allFinite() || !std::isfinite(p.time))
    bad(what, round, "a demand prediction holds a non-finite number");
  return p;
}

msg::SensorFix wire_fix(const std::optional<PointPrediction>& fix) {
  msg::SensorFix w;
  if (!fix) return w;
  w.time(fix->time);
  w.dimension(static_cast<std::uint16_t>(fix->mean.size()));
  w.mean(wire(to_point(fix->mean)));
  w.covariance(wire(fix->covariance));
  return w;
}

// The fix as sent; whether the tracker takes it (its dimension against the cell's, a positive
// definite covariance, its consistency) is TrackerRole::take_fix's to say.
PointPrediction local(const msg::SensorFix& w, const std::string& what) {
  if (w.dimension() != 2 && w.dimension() != 3)
    throw ArgusError(what + ": its fix has dimension " + std::to_string(w.dimension()) + ", not 2 or 3");
  PointPrediction p;
  p.time = w.time();
  p.mean = local(w.mean()).head(w.dimension());
  p.covariance = local(w.covariance(), w.dimension());
  if (!p.mean.allFinite() || !p.covariance.allFinite() || !std::isfinite(p.time))
    throw ArgusError(what + ": its fix holds a non-finite number");
  return p;
}

argus::Role role_of(msg::TaskRole role, std::uint32_t round) {
  switch (role) {
    case msg::TASK_ASSIGNED: return argus::Role::kAssigned;
    case msg::TASK_PREASSIGNED: return argus::Role::kPreassigned;
    case msg::TASK_IDLE: return argus::Role::kIdle;
  }
  bad("decision", round, "an unknown task role");
}

msg::TaskRole wire(argus::Role role) {
  switch (role) {
    case argus::Role::kAssigned: return msg::TASK_ASSIGNED;
    case argus::Role::kPreassigned: return msg::TASK_PREASSIGNED;
    case argus::Role::kIdle: break;
  }
  return msg::TASK_IDLE;
}

// The coordination outcomes of the library's plans (DispatchPlan::coordination) and the wire's.
const std::vector<std::pair<const char*, msg::Coordination>>& coordinations() {
  static const std::vector<std::pair<const char*, msg::Coordination>> table = {
      {"heuristic", msg::COORDINATION_HEURISTIC},
      {"heuristic+rl", msg::COORDINATION_HEURISTIC_LEARNED},
      {"all-sensors", msg::COORDINATION_ALL_SENSORS},
      {"no-conflict", msg::COORDINATION_NO_CONFLICT},
      {"resolved", msg::COORDINATION_RESOLVED},
      {"best-found", msg::COORDINATION_BEST_FOUND},
      {"repaired", msg::COORDINATION_REPAIRED},
      {"fallback-timeout", msg::COORDINATION_FALLBACK_TIMEOUT},
      {"fallback-no-solution", msg::COORDINATION_FALLBACK_NO_SOLUTION},
  };
  return table;
}

size_t index_of(const std::vector<std::string>& ids, const std::string& id, std::uint32_t round) {
  const auto it = std::find(ids.begin(), ids.end(), id);
  if (it == ids.end()) bad("decision", round, "names unknown sensor '" + id + "'");
  return static_cast<size_t>(it - ids.begin());
}

}  // namespace

msg::Tick to_wire(const TickMessage& tick) {
  msg::Tick w;
  w.round(tick.round);
  w.time(tick.time);
  w.action(tick.action == RoundAction::kPlan     ? msg::ROUND_PLAN
           : tick.action == RoundAction::kReplan ? msg::ROUND_REPLAN
                                                 : msg::ROUND_FINISH);
  w.has_observation(tick.observation.has_value());
  w.observation(wire(tick.observation.value_or(Vec3::Zero())));
  w.window_start(tick.window_start);
  std::vector<msg::RailState> states;
  for (const RailState& s : tick.states) states.push_back(wire(s));
  w.states(states);
  w.has_fix(tick.fix.has_value());
  w.fix(wire_fix(tick.fix));
  std::vector<msg::FrameSighting> sightings;
  for (const Reading& r : tick.sightings) {
    msg::FrameSighting x;
    x.sensor(static_cast<std::uint32_t>(r.sensor));
    x.values(wire(r.values));
    sightings.push_back(x);
  }
  w.sightings(sightings);
  return w;
}

namespace {

// The tick's sightings as readings of its time, each from the tick's state of its sensor: only
// with a frame, one per sensor at most, of a sensor of the cell the tick has a state of, with
// finite values.
std::vector<Reading> sightings_of(const msg::Tick& w, const TickMessage& t, size_t sensors) {
  std::vector<Reading> out;
  if (w.sightings().empty()) return out;
  if (!t.observation) bad("tick", t.round, "has sightings but no frame");
  std::vector<bool> seen(sensors, false);
  for (const msg::FrameSighting& x : w.sightings()) {
    if (x.sensor() >= sensors || x.sensor() >= t.states.size())
      bad("tick", t.round, "has a sighting of sensor " + std::to_string(x.sensor()) + ", which it has no state of");
    if (seen[x.sensor()]) bad("tick", t.round, "has two sightings of sensor " + std::to_string(x.sensor()));
    seen[x.sensor()] = true;
    Reading r;
    r.sensor = x.sensor();
    r.demand = -1;
    r.time = t.time;
    r.state = t.states[r.sensor];
    r.values = local(x.values());
    if (!r.values.allFinite()) bad("tick", t.round, "a sighting holds a non-finite number");
    out.push_back(r);
  }
  return out;
}

}  // namespace

TickMessage from_wire(const msg::Tick& w, size_t sensors) {
  TickMessage t;
  t.round = w.round();
  t.time = w.time();
  switch (w.action()) {
    case msg::ROUND_PLAN: t.action = RoundAction::kPlan; break;
    case msg::ROUND_REPLAN: t.action = RoundAction::kReplan; break;
    case msg::ROUND_FINISH: t.action = RoundAction::kFinish; break;
    default: bad("tick", t.round, "an unknown round action");
  }
  if (!std::isfinite(t.time)) bad("tick", t.round, "its time is not a finite number");
  if (w.has_observation()) t.observation = local(w.observation());
  if (t.observation && !t.observation->allFinite()) bad("tick", t.round, "its observation holds a non-finite number");
  t.window_start = w.window_start();
  if (t.action != RoundAction::kFinish && w.states().size() != sensors)
    bad("tick", t.round, "carries " + std::to_string(w.states().size()) + " sensor states for " + std::to_string(sensors) + " sensors");
  for (const msg::RailState& r : w.states()) {
    t.states.push_back(local(r));
    if (!std::isfinite(r.u()) || !std::isfinite(r.u_dot()) || !std::isfinite(r.alpha()))
      bad("tick", t.round, "a sensor state holds a non-finite number");
  }
  if (w.has_fix()) t.fix = local(w.fix(), "tick of round " + std::to_string(t.round));
  t.sightings = sightings_of(w, t, sensors);
  return t;
}

msg::Monitor to_wire(const MonitorMessage& m) {
  msg::Monitor w;
  w.round(m.round);
  w.time(m.time);
  w.truth(wire(m.truth));
  w.demand(m.latest_demand ? m.latest_demand->demand : -1);
  if (m.latest_demand) {
    w.demand_time(m.latest_demand->time);
    w.v_f(m.latest_demand->v_f);
    w.v_p(m.latest_demand->v_p);
    w.v_n(m.latest_demand->v_n);
    w.missed(m.latest_demand->missed);
  }
  w.latency_round(m.latest_latency ? static_cast<std::int32_t>(m.latest_latency->round) : -1);
  if (m.latest_latency) w.latency_us(m.latest_latency->microseconds);
  return w;
}

MonitorMessage from_wire(const msg::Monitor& w, size_t demands) {
  MonitorMessage m;
  m.round = w.round();
  m.time = w.time();
  m.truth = local(w.truth());
  if (!std::isfinite(m.time) || !m.truth.allFinite())
    bad("monitor", m.round, "its time or true position is not finite");
  if (w.demand() >= 0) {
    if (static_cast<size_t>(w.demand()) >= demands)
      bad("monitor", m.round,
          "demand instant " + std::to_string(w.demand()) + " is not one of the run's " + std::to_string(demands));
    // v_n is a ratio of a search's result to a better search's: at most 1, up to rounding.
    constexpr double kRounding = 1e-6;
    const bool finite =
        std::isfinite(w.demand_time()) && std::isfinite(w.v_f()) && std::isfinite(w.v_p()) && std::isfinite(w.v_n());
    if (!finite || w.v_f() < 0.0 || w.v_p() < 0.0 || w.v_n() < 0.0 || w.v_n() > 1.0 + kRounding)
      bad("monitor", m.round,
          "demand instant " + std::to_string(w.demand()) +
              ": a visibility that is not finite, negative, or a v_n above 1");
    m.latest_demand = MonitorMessage::DemandFigures{w.demand(), w.demand_time(), w.v_f(), w.v_p(), w.v_n(), w.missed()};
  }
  if (w.latency_round() >= 0) {
    if (!std::isfinite(w.latency_us()) || w.latency_us() < 0.0)
      bad("monitor", m.round,
          "the latency of round " + std::to_string(w.latency_round()) + " is not a finite, non-negative number");
    m.latest_latency = MonitorMessage::RoundLatency{static_cast<std::uint32_t>(w.latency_round()), w.latency_us()};
  }
  return m;
}

msg::Forecast to_wire(const ForecastMessage& f) {
  msg::Forecast w;
  w.round(f.round);
  w.window_start(f.window_start);
  std::vector<msg::DemandPrediction> horizon;
  for (size_t i = 0; i < f.horizon.size(); ++i) horizon.push_back(wire(f.horizon[i], f.demands[i]));
  w.horizon(horizon);
  w.published_ns(f.published_ns);
  return w;
}

ForecastMessage from_wire(const msg::Forecast& w, int dimension) {
  ForecastMessage f;
  f.round = w.round();
  f.published_ns = w.published_ns();
  f.window_start = w.window_start();
  if (w.horizon().empty()) bad("forecast", f.round, "has an empty horizon");
  for (const msg::DemandPrediction& p : w.horizon()) {
    f.horizon.push_back(local(p, dimension, "forecast", f.round));
    f.demands.push_back(static_cast<int>(p.demand()));
  }
  return f;
}

msg::Decision to_wire(const DecisionMessage& d, const std::vector<std::string>& ids) {
  msg::Decision w;
  w.round(d.round);
  w.coordination(coordination_to_wire(d.plan.coordination));
  std::vector<std::string> subset;
  for (size_t i : d.plan.fusion_subset) subset.push_back(ids[i]);
  w.fusion_subset(subset);
  std::vector<msg::DemandPrediction> planned;
  for (const HorizonSlot& slot : d.plan.slots) planned.push_back(wire(slot.planned, slot.demand));
  w.planned(planned);
  std::vector<msg::Task> tasks;
  for (size_t i = 0; i < d.plan.tasks.size(); ++i) {
    msg::Task t;
    t.sensor(ids[i]);
    t.role(wire(d.plan.tasks[i].role));
    t.slot(d.plan.tasks[i].slot);
    msg::Pose goal;
    goal.u(d.plan.tasks[i].goal.u);
    goal.alpha(d.plan.tasks[i].goal.alpha);
    t.goal(goal);
    tasks.push_back(t);
  }
  w.tasks(tasks);
  w.replanned(d.replanned);
  w.forecast_published_ns(d.forecast_published_ns);
  std::vector<msg::LeftOut> left_out;
  for (const auto& [sensor, why] : d.left_out) {
    msg::LeftOut l;
    l.sensor(ids[sensor]);
    l.reason(why);
    left_out.push_back(l);
  }
  w.left_out(left_out);
  return w;
}

DecisionMessage from_wire(const msg::Decision& w, const std::vector<std::string>& ids, int dimension) {
  DecisionMessage d;
  d.round = w.round();
  d.replanned = w.replanned();
  d.forecast_published_ns = w.forecast_published_ns();
  d.plan.coordination = coordination_from_wire(w.coordination());
  for (const msg::DemandPrediction& p : w.planned())
    d.plan.slots.push_back({static_cast<int>(p.demand()), local(p, dimension, "decision", d.round)});
  if (d.plan.slots.empty()) bad("decision", d.round, "plans no horizon slot");
  d.plan.tasks.resize(ids.size());
  std::vector<bool> seen(ids.size(), false);
  for (const msg::Task& t : w.tasks()) {
    const size_t i = index_of(ids, t.sensor(), d.round);
    if (seen[i]) bad("decision", d.round, "gives sensor '" + t.sensor() + "' two tasks");
    seen[i] = true;
    SensorTask& task = d.plan.tasks[i];
    task.role = role_of(t.role(), d.round);
    task.slot = t.slot();
    task.goal = {t.goal().u(), 0.0, t.goal().alpha()};
    if (!std::isfinite(task.goal.u) || !std::isfinite(task.goal.alpha)) bad("decision", d.round, "a goal is not finite");
    if (task.slot >= static_cast<int>(d.plan.slots.size())) bad("decision", d.round, "a task names a slot past the horizon");
  }
  if (std::find(seen.begin(), seen.end(), false) != seen.end()) bad("decision", d.round, "leaves a sensor without a task");
  for (const std::string& id : w.fusion_subset()) d.plan.fusion_subset.push_back(index_of(ids, id, d.round));
  for (const msg::LeftOut& l : w.left_out()) d.left_out.emplace_back(index_of(ids, l.sensor(), d.round), l.reason());
  return d;
}

msg::Proposal to_wire(const ServicePlan* plan, const std::string& sensor, std::uint32_t round,
                      std::uint32_t rank) {
  msg::Proposal w;
  w.sensor(sensor);
  w.round(round);
  w.rank(rank);
  w.exhausted(plan == nullptr);
  if (!plan) return w;
  std::vector<bool> serviced(plan->serviced.begin(), plan->serviced.end());
  w.serviced(serviced);
  std::vector<msg::Pose> poses;
  for (const RailState& p : plan->poses) {
    msg::Pose pose;
    pose.u(p.u);
    pose.alpha(p.alpha);
    poses.push_back(pose);
  }
  w.poses(poses);
  w.visibilities(plan->visibilities);
  w.combined(plan->combined);
  return w;
}

std::optional<ServicePlan> from_wire(const msg::Proposal& w, size_t sensor, size_t instants) {
  if (w.exhausted()) return std::nullopt;
  const std::string what = "proposal of sensor " + w.sensor() + " rank " + std::to_string(w.rank());
  if (w.serviced().size() != instants || w.poses().size() != instants || w.visibilities().size() != instants)
    bad(what, w.round(), "does not cover the " + std::to_string(instants) + " instants of the horizon");
  ServicePlan p;
  p.sensor = sensor;
  p.serviced.assign(w.serviced().begin(), w.serviced().end());
  for (const msg::Pose& pose : w.poses()) p.poses.push_back({pose.u(), 0.0, pose.alpha()});
  p.visibilities = w.visibilities();
  p.combined = w.combined();
  for (size_t i = 0; i < instants; ++i) {
    if (!std::isfinite(p.poses[i].u) || !std::isfinite(p.poses[i].alpha) || !std::isfinite(p.visibilities[i]) ||
        p.visibilities[i] < 0.0)
      bad(what, w.round(), "holds a non-finite or negative number");
  }
  if (!std::isfinite(p.combined)) bad(what, w.round(), "has a non-finite combined visibility");
  return p;
}

msg::Verdict to_wire(const std::vector<Violation>& violations, std::uint32_t round) {
  msg::Verdict w;
  w.round(round);
  w.satisfied(violations.empty());
  std::vector<msg::RuleViolation> out;
  for (const Violation& v : violations) {
    msg::RuleViolation r;
    r.rule(v.rule);
    std::vector<std::uint32_t> at(v.instants.begin(), v.instants.end());
    r.instants(at);
    out.push_back(r);
  }
  w.violations(out);
  return w;
}

namespace {

size_t sensor_of(const std::vector<std::string>& ids, const std::string& id, const std::string& what) {
  const auto it = std::find(ids.begin(), ids.end(), id);
  if (it == ids.end()) throw ArgusError(what + ": unknown sensor '" + id + "'");
  return static_cast<size_t>(it - ids.begin());
}

const std::string& id_of(const std::vector<std::string>& ids, size_t sensor) {
  if (sensor >= ids.size()) throw ArgusError("no sensor with index " + std::to_string(sensor));
  return ids[sensor];
}

std::string instant(const char* what, std::uint32_t demand) {
  return std::string(what) + " of demand instant " + std::to_string(demand);
}

}  // namespace

msg::ReadingSet to_wire(const ReadingsMessage& readings, const std::vector<std::string>& ids) {
  msg::ReadingSet w;
  w.demand(static_cast<std::uint32_t>(readings.demand));
  w.time(readings.time);
  w.has_prior(readings.prior.has_value());
  if (readings.prior) w.prior(wire(*readings.prior, readings.demand));
  std::vector<msg::SensorReading> out;
  for (const Reading& r : readings.readings) {
    msg::SensorReading x;
    x.sensor(id_of(ids, r.sensor));
    x.state(wire(r.state));
    x.values(wire(r.values));
    x.has_normal(r.normal.has_value());
    x.normal(wire(r.normal.value_or(Vec3::Zero())));
    x.has_scene(r.scene.has_value());
    if (r.scene) {
      x.scene_position(wire(r.scene->position));
      x.scene_normal(wire(r.scene->normal));
    }
    out.push_back(x);
  }
  w.readings(out);
  return w;
}

namespace {

// A reading's scene: finite, with a unit normal (to 1e-9, what a double round trip keeps).
Target scene_of(const msg::SensorReading& x, const std::string& what) {
  const Vec3 position = local(x.scene_position()), normal = local(x.scene_normal());
  if (!position.allFinite() || !normal.allFinite() || std::abs(normal.norm() - 1.0) > 1e-9)
    throw ArgusError(what + ": the scene of " + x.sensor() + " is not a finite point with a unit normal");
  return Target(position, normal);
}

}  // namespace

ReadingsMessage from_wire(const msg::ReadingSet& w, const std::vector<std::string>& ids, int dimension) {
  const std::string what = instant("readings", w.demand());
  ReadingsMessage m;
  m.demand = static_cast<int>(w.demand());
  m.time = w.time();
  if (!std::isfinite(m.time)) throw ArgusError(what + ": time is not a finite number");
  if (w.has_prior()) m.prior = local(w.prior(), dimension, what, w.demand());
  for (const msg::SensorReading& x : w.readings()) {
    Reading r;
    r.sensor = sensor_of(ids, x.sensor(), what);
    r.demand = m.demand;
    r.time = m.time;
    r.state = local(x.state());
    r.values = local(x.values());
    if (x.has_normal()) r.normal = local(x.normal());
    if (x.has_scene()) r.scene = scene_of(x, what);
    m.readings.push_back(r);
  }
  return m;
}

msg::Measurement to_wire(const Measurement& m, const std::vector<std::string>& ids) {
  msg::Measurement w;
  w.sensor(id_of(ids, m.sensor));
  w.demand(static_cast<std::uint32_t>(m.demand));
  w.time(m.time);
  w.position(wire(m.position));
  w.covariance(wire(m.covariance));
  w.has_normal(m.normal.has_value());
  w.normal(wire(m.normal.value_or(Vec3::Zero())));
  w.normal_variance(m.normal_variance);
  w.nothing_in_view(m.nothing_in_view);
  w.has_sighting(m.sighting.has_value());
  if (m.sighting) {
    w.origin(wire(m.sighting->origin));
    w.axis(m.sighting->axis);
    w.range(m.sighting->range);
    w.bearing(m.sighting->bearing);
  }
  return w;
}

Measurement from_wire(const msg::Measurement& w, const std::vector<std::string>& ids, int dimension) {
  Measurement m;
  m.sensor = sensor_of(ids, w.sensor(), instant("measurement", w.demand()));
  m.demand = static_cast<int>(w.demand());
  m.time = w.time();
  m.nothing_in_view = w.nothing_in_view();
  if (m.nothing_in_view) return m;
  m.position = local(w.position());
  m.covariance = local(w.covariance(), dimension);
  if (w.has_normal()) m.normal = local(w.normal());
  m.normal_variance = w.normal_variance();
  if (w.has_sighting()) m.sighting = Sighting{local(w.origin()), w.axis(), w.range(), w.bearing()};
  return m;
}

msg::FusedEstimate to_wire(const FusedMessage& fused, const std::vector<std::string>& ids) {
  msg::FusedEstimate w;
  w.demand(static_cast<std::uint32_t>(fused.demand));
  std::vector<msg::MethodEstimate> estimates;
  for (const Estimate& e : fused.estimates) {
    msg::MethodEstimate x;
    x.method(e.method == FusionMethod::kInformation ? msg::FUSION_INFORMATION : msg::FUSION_OPTIMAL_REGION);
    x.position(wire(e.position));
    x.has_normal(e.normal.has_value());
    x.normal(wire(e.normal.value_or(Vec3::Zero())));
    x.guaranteed(e.guaranteed);
    std::vector<std::string> inconsistent;
    for (size_t s : e.inconsistent) inconsistent.push_back(id_of(ids, s));
    x.inconsistent(inconsistent);
    estimates.push_back(x);
  }
  w.estimates(estimates);
  std::vector<msg::Rejection> rejected;
  for (const auto& [s, why] : fused.rejected) {
    msg::Rejection r;
    r.sensor(id_of(ids, s));
    r.reason(why);
    rejected.push_back(r);
  }
  w.rejected(rejected);
  w.has_fix(fused.fix.has_value());
  w.fix(wire_fix(fused.fix));
  return w;
}

FusedMessage from_wire(const msg::FusedEstimate& w, const std::vector<std::string>& ids) {
  const std::string what = instant("fused estimate", w.demand());
  FusedMessage f;
  f.demand = static_cast<int>(w.demand());
  for (const msg::MethodEstimate& x : w.estimates()) {
    Estimate e;
    if (x.method() == msg::FUSION_INFORMATION) e.method = FusionMethod::kInformation;
    else if (x.method() == msg::FUSION_OPTIMAL_REGION) e.method = FusionMethod::kOptimalRegion;
    else throw ArgusError(what + ": an unknown fusion method");
    e.position = local(x.position());
    if (x.has_normal()) e.normal = local(x.normal());
    if (!e.position.allFinite() || (e.normal && !e.normal->allFinite()))
      throw ArgusError(what + ": an estimate holds a non-finite number");
    e.guaranteed = x.guaranteed();
    for (const std::string& id : x.inconsistent()) e.inconsistent.push_back(sensor_of(ids, id, what));
    f.estimates.push_back(e);
  }
  for (const msg::Rejection& r : w.rejected()) f.rejected.emplace_back(sensor_of(ids, r.sensor(), what), r.reason());
  if (w.has_fix()) f.fix = local(w.fix(), what);
  return f;
}

msg::PoseRequest to_wire(const std::vector<PoseQuery>& queries, std::uint32_t round,
                         std::uint32_t step, const std::vector<std::string>& ids) {
  msg::PoseRequest w;
  w.round(round);
  w.step(step);
  std::vector<msg::PoseQuery> out;
  for (const PoseQuery& q : queries) {
    msg::PoseQuery x;
    x.sensor(id_of(ids, q.sensor));
    x.from(wire(q.from));
    x.dt(q.dt);
    x.point(wire(q.point));
    x.time(q.time);
    x.learned(q.learned);
    x.assigned(q.assigned);
    x.has_next(q.next.has_value());
    x.next(wire(q.next.value_or(Vec3::Zero())));
    x.has_spread(q.spread.size() > 0);
    x.spread(wire(q.spread));
    out.push_back(x);
  }
  w.queries(out);
  return w;
}

namespace {

// A query's spread: a covariance of the run's dimension, or a reason to refuse the request.
Covariance spread_of(const msg::PoseQuery& x, int dimension, std::uint32_t round) {
  Covariance c = local(x.spread(), dimension);  // not const: returned by move
  if (!c.allFinite()) bad("pose request", round, "a query's spread holds a non-finite number");
  const double size = c.cwiseAbs().maxCoeff();
  if ((c - c.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(size, 1e-300))
    bad("pose request", round, "a query's spread is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Covariance> eigen(c, Eigen::EigenvaluesOnly);
  if (eigen.eigenvalues().minCoeff() < -1e-12 * std::max(size, 1e-300))
    bad("pose request", round, "a query's spread is not a covariance (a negative eigenvalue)");
  return c;
}

}  // namespace

std::vector<PoseQuery> from_wire(const msg::PoseRequest& w, const std::vector<std::string>& ids, int dimension) {
  std::vector<PoseQuery> out;
  for (const msg::PoseQuery& x : w.queries()) {
    PoseQuery q;
    q.sensor = sensor_of(ids, x.sensor(), "pose request of round " + std::to_string(w.round()));
    q.from = local(x.from());
    q.dt = x.dt();
    q.point = local(x.point());
    q.time = x.time();
    q.learned = x.learned();
    q.assigned = x.assigned();
    if (x.has_next()) q.next = local(x.next());
    if (x.has_spread()) q.spread = spread_of(x, dimension, w.round());
    if (q.next && !q.next->allFinite()) bad("pose request", w.round(), "a query holds a non-finite number");
    if (!std::isfinite(q.from.u) || !std::isfinite(q.from.u_dot) || !std::isfinite(q.from.alpha) || !std::isfinite(q.dt) ||
        !q.point.allFinite() || !std::isfinite(q.time))
      bad("pose request", w.round(), "a query holds a non-finite number");
    out.push_back(q);
  }
  return out;
}

msg::PoseOffer to_wire(const std::vector<PoseChoice>& answers, const std::string& sensor,
                       std::uint32_t round, std::uint32_t step) {
  msg::PoseOffer w;
  w.sensor(sensor);
  w.round(round);
  w.step(step);
  std::vector<msg::Pose> poses;
  std::vector<double> visibilities;
  for (const PoseChoice& c : answers) {
    msg::Pose p;
    p.u(c.state.u);
    p.alpha(c.state.alpha);
    poses.push_back(p);
    visibilities.push_back(c.visibility);
  }
  w.poses(poses);
  w.visibilities(visibilities);
  return w;
}

std::vector<PoseChoice> from_wire(const msg::PoseOffer& w, size_t expected) {
  const std::string what = "pose offer of " + w.sensor();
  if (w.poses().size() != expected || w.visibilities().size() != expected)
    bad(what, w.round(), "answers " + std::to_string(w.poses().size()) + " queries of " + std::to_string(expected));
  std::vector<PoseChoice> out;
  for (size_t i = 0; i < expected; ++i) {
    PoseChoice c;
    c.state = {w.poses()[i].u(), 0.0, w.poses()[i].alpha()};
    c.visibility = w.visibilities()[i];
    if (!std::isfinite(c.state.u) || !std::isfinite(c.state.alpha) || !std::isfinite(c.visibility) || c.visibility < 0.0)
      bad(what, w.round(), "holds a non-finite or negative number");
    out.push_back(c);
  }
  return out;
}

msg::ObservedPosition observation_of(const msg::Tick& tick) {
  if (!tick.has_observation()) bad("tick", tick.round(), "carries no observation");
  msg::ObservedPosition o;
  o.time(tick.time());
  o.position(tick.observation());
  return o;
}

std::pair<double, Vec3> from_wire(const msg::ObservedPosition& o) {
  const Vec3 p = local(o.position());
  if (!std::isfinite(o.time()) || !p.allFinite()) throw ArgusError("observation: holds a non-finite number");
  return {o.time(), p};
}

msg::Coordination coordination_to_wire(const std::string& coordination) {
  for (const auto& [name, wire] : coordinations())
    if (coordination == name) return wire;
  throw ArgusError("decision: coordination '" + coordination + "' is not in the wire contract");
}

std::string coordination_from_wire(msg::Coordination coordination) {
  for (const auto& [name, wire] : coordinations())
    if (coordination == wire) return name;
  throw ArgusError("decision: an unknown coordination outcome");
}

msg::AgentStatus status_of(const std::string& agent, msg::AgentState state, const std::map<std::uint32_t, double>& latencies) {
  msg::AgentStatus s;
  s.agent(agent);
  s.state(state);
  s.protocol(protocol_version());
  std::vector<msg::DecisionLatency> out;
  for (const auto& [round, us] : latencies) {
    msg::DecisionLatency l;
    l.round(round);
    l.microseconds(us);
    out.push_back(l);
  }
  s.latencies(out);
  return s;
}

std::string to_string(msg::AgentState state) {
  switch (state) {
    case msg::AGENT_STARTING: return "starting";
    case msg::AGENT_READY: return "ready";
    case msg::AGENT_ENDING: return "ending";
    case msg::AGENT_FINISHED: return "finished";
  }
  return "unknown";
}

}  // namespace argus::dds
