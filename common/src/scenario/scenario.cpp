#include "argus/scenario/scenario.hpp"

#include "argus/dispatch/normalized_visibility.hpp"
#include "argus/models/registry.hpp"
#include "argus/core/yaml_field.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

namespace argus {

const SystemSpec& Scenario::system(const std::string& wanted) const {
  std::string known;
  for (const SystemSpec& s : systems) {
    if (s.name == wanted) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw ScenarioError(source + ": systems: no system named '" + wanted + "' (known: " + known + ")");
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBoundsTolerance = 1e-9;

// Upper bounds of the physical constants (docs/scenarios.md, "Limits"): far beyond any real
// cell, and low enough that squares and sums of them stay finite in the models.
constexpr double kMaxSpeed = 1e3;  // m/s, of the object and of the sensors
constexpr double kMinSpeed = 1e-6;  // m/s, of a path (the frames limit refuses a slow one's run)
constexpr double kMaxCoordinate = 1e4;  // m, of the workspace's corners
constexpr double kMaxRotSpeed = 1e3;  // rad/s
constexpr double kMaxRate = 1e4;  // overhead frames per second
constexpr double kMaxSeconds = 1e6;  // lead time, delta, first demand, fault onset
// The sensor models' constants: kMinModelVariance, kMaxModelConstant (models/registry.hpp).
constexpr double kMaxTrackerNoise = 1e6;  // process noises, velocity and acceleration sigmas
constexpr size_t kMaxNameLength = 64;

// Counts and limits in full ("4194304", "2000000000"), not as 4.1943e+06.
constexpr int kCountDigits = 12;

std::string limit_text(double limit, const ScenarioLimits& limits) {
  std::ostringstream out;
  out << std::setprecision(kCountDigits) << limit * limits.scale;
  if (limits.scale == 1.0) out << "; --limits-scale raises it";
  return out.str();
}

// yaml-cpp keeps the first of two equal keys and drops the second without a word: a scenario
// edited by hand would silently run with the value the editor did not mean.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) refuse_duplicate_keys(node[i], path + "[" + std::to_string(i) + "]", file);
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const std::string child = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second)
      throw ScenarioError(file + ":" + std::to_string(kv.first.Mark().line + 1) + ": " + child +
                          ": duplicate key (YAML would keep only the first)");
    refuse_duplicate_keys(kv.second, child, file);
  }
}

bool inside(const Scenario& s, const Vec3& p) {
  for (int i = 0; i < s.dimension; ++i)
    if (p(i) < s.workspace_min(i) - kBoundsTolerance || p(i) > s.workspace_max(i) + kBoundsTolerance) return false;
  return true;
}

void read_workspace(const YamlField& root, Scenario& s) {
  const YamlField ws = root.required("workspace");
  ws.only_keys({"dimensions", "min", "max"});
  s.dimension = static_cast<int>(ws.required("dimensions").integer_in(2, 3));
  s.workspace_min = ws.required("min").point(s.dimension);
  const YamlField max_field = ws.required("max");
  s.workspace_max = max_field.point(s.dimension);
  for (int i = 0; i < s.dimension; ++i)
    if (!(s.workspace_max(i) > s.workspace_min(i))) max_field.fail("must exceed workspace.min on every axis");
  for (const auto& [corner, key] : {std::pair{s.workspace_min, "min"}, std::pair{s.workspace_max, "max"}})
    if (corner.head(s.dimension).cwiseAbs().maxCoeff() > kMaxCoordinate)
      ws.required(key).fail("coordinates beyond +-" + std::to_string(static_cast<int>(kMaxCoordinate)) + " m");
}

double diagonal(const Scenario& s) { return (s.workspace_max - s.workspace_min).head(s.dimension).norm(); }

std::string format_point(const Vec3& p, int dimension) {
  std::ostringstream out;
  out << "(";
  for (int i = 0; i < dimension; ++i) out << (i ? ", " : "") << p(i);
  out << ")";
  return out.str();
}

void require_inside(const Scenario& s, const YamlField& field, const Vec3& p) {
  if (!inside(s, p)) field.fail("lies outside the workspace");
}

// A path in the trajectory syntax (type, speed and the type's points), read from `t`; `extra`
// names keys the caller reads itself. Points must lie in the workspace when `inside`.
Trajectory read_path(const YamlField& t, const Scenario& s, bool inside, std::initializer_list<std::string_view> extra) {
  const std::string type = t.required("type").text();
  const double speed = t.required("speed").number_in(kMinSpeed, kMaxSpeed);
  auto checked_point = [&](const YamlField& f) {
    Vec3 p = f.point(s.dimension);
    if (inside) require_inside(s, f, p);
    return p;
  };
  auto keys = [&](std::initializer_list<std::string_view> own) {
    std::vector<std::string_view> all{"type", "speed"};
    all.insert(all.end(), own.begin(), own.end());
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  };
  try {
    if (type == "straight") {
      t.only_keys(keys({"from", "to"}));
      return Trajectory::straight(checked_point(t.required("from")), checked_point(t.required("to")), speed);
    }
    if (type == "parabola") {
      t.only_keys(keys({"from", "through", "to"}));
      return Trajectory::parabola(checked_point(t.required("from")), checked_point(t.required("through")),
                                  checked_point(t.required("to")), speed);
    }
    if (type == "polyline") {
      t.only_keys(keys({"waypoints"}));
      std::vector<Vec3> points;
      for (const YamlField& w : t.required("waypoints").items()) points.push_back(checked_point(w));
      return Trajectory(std::move(points), speed);
    }
  } catch (const ScenarioError&) {
    throw;
  } catch (const ArgusError& e) {
    t.fail(e.what());
  }
  t.required("type").fail("unknown trajectory type '" + type + "' (expected straight, parabola or polyline)");
}

Trajectory read_trajectory(const YamlField& root, Scenario& s) {
  const YamlField t = root.required("trajectory");
  s.target_normal = s.dimension == 2 ? Vec3::UnitY() : Vec3::UnitZ();
  if (auto normal = t.optional("normal")) {
    const Vec3 n = normal->point(s.dimension);
    if (!(n.norm() > 0.0)) normal->fail("must be a non-zero vector");
    s.target_normal = n.normalized();
  }
  Trajectory path = read_path(t, s, true, {"normal"});
  // A parabola is checked at its three points only; its arc may bulge out of the cell.
  for (const Vec3& p : path.waypoints())
    if (!inside(s, p)) t.fail("the path leaves the workspace (it passes " + format_point(p, s.dimension) + ")");
  return path;
}

MovingObstacle read_obstacle(const YamlField& o, const Scenario& s) {
  o.only_keys({"shape", "centre", "radius", "z_range", "path"});
  MovingObstacle m;
  Obstacle& shape = m.shape;
  const std::string kind = o.optional("shape") ? o.required("shape").text() : (s.dimension == 2 ? "circle" : "sphere");
  if (kind == "cylinder") {
    if (s.dimension != 3) o.required("shape").fail("vertical cylinders need a 3-D workspace (use circle)");
    shape.shape = ObstacleShape::kVerticalCylinder;
    const YamlField range = o.required("z_range");
    const std::vector<YamlField> z = range.items();
    if (z.size() != 2) range.fail("must be [z_min, z_max]");
    shape.z_min = z[0].number();
    shape.z_max = z[1].number();
    if (!(shape.z_max > shape.z_min)) range.fail("needs z_min < z_max");
  } else if (!((kind == "circle" && s.dimension == 2) || (kind == "sphere" && s.dimension == 3))) {
    o.required("shape").fail("unknown obstacle shape '" + kind + "' (expected " +
                             (s.dimension == 2 ? "circle" : "sphere or cylinder") + ")");
  }
  shape.radius = o.required("radius").number_in(1e-6, 10.0 * diagonal(s));
  if (auto path = o.optional("path")) {
    if (o.optional("centre")) o.required("centre").fail("give either centre (static) or path (moving), not both");
    m.path = read_path(*path, s, false, {});
    shape.centre = m.path->position(0.0);
  } else {
    shape.centre = o.required("centre").point(s.dimension);
  }
  return m;
}

bool read_boolean(const YamlField& f) {
  const std::string v = f.text();
  if (v != "true" && v != "false") f.fail("must be true or false");
  return v == "true";
}

void read_overhead(const YamlField& root, Scenario& s) {
  const YamlField o = root.required("overhead");
  o.only_keys({"noise_sigma", "rate", "lead_time", "noise_free"});
  if (auto f = o.optional("noise_free")) s.overhead.noise_free = read_boolean(*f);
  // Ten workspaces wide is a camera that sees nothing; below a micrometre, none is that good.
  s.overhead.noise_sigma = o.required("noise_sigma").number_in(1e-6, 10.0 * diagonal(s));
  if (auto f = o.optional("rate")) s.overhead.rate = f->number_in(1e-3, kMaxRate);
  if (auto f = o.optional("lead_time")) s.overhead.lead_time = f->number_in(0.0, kMaxSeconds);
}

void read_tracker(const YamlField& root, Scenario& s) {
  s.tracker.dimension = s.dimension;
  s.tracker.measurement_sigma = s.overhead.noise_sigma;
  const auto t = root.optional("tracker");
  if (!t) return;
  t->only_keys({"model", "process_noise", "initial_velocity_sigma", "initial_accel_sigma", "manoeuvre_noise",
                "mode_sojourn", "replan_confidence", "replan_rule"});
  if (auto f = t->optional("model")) {
    const std::string model = f->text();
    if (model == "constant-velocity") s.tracker.model = MotionModel::kConstantVelocity;
    else if (model == "constant-acceleration") s.tracker.model = MotionModel::kConstantAcceleration;
    else f->fail("unknown motion model '" + model + "' (expected constant-velocity or constant-acceleration)");
  }
  if (auto f = t->optional("process_noise")) s.tracker.process_noise = f->number_in(0.0, kMaxTrackerNoise);
  if (auto f = t->optional("initial_velocity_sigma"))
    s.tracker.initial_velocity_sigma = f->number_in(1e-6, kMaxTrackerNoise);
  if (auto f = t->optional("initial_accel_sigma")) s.tracker.initial_accel_sigma = f->number_in(1e-6, kMaxTrackerNoise);
  if (auto f = t->optional("manoeuvre_noise")) {
    s.tracker.manoeuvre_noise = f->number_in(0.0, kMaxTrackerNoise);
    if (s.tracker.manoeuvre_noise > 0.0 && !(s.tracker.manoeuvre_noise > s.tracker.process_noise))
      f->fail("must exceed process_noise (" + std::to_string(s.tracker.process_noise) + "): it is the manoeuvring mode's");
  }
  if (auto f = t->optional("mode_sojourn")) s.tracker.mode_sojourn = f->number_in(1e-6, kMaxSeconds);
  if (auto f = t->optional("replan_rule")) {
    const std::string rule = f->text();
    if (rule == "either-outside") s.dispatch.replan_rule = ReplanRule::kEitherOutside;
    else if (rule == "new-outside-planned") s.dispatch.replan_rule = ReplanRule::kNewOutsidePlanned;
    else if (rule == "every-prediction")
      s.dispatch.replan_rule = ReplanRule::kEveryPrediction;
    else
      f->fail("unknown replan rule '" + rule + "' (expected either-outside, new-outside-planned or every-prediction)");
  }
  if (auto f = t->optional("replan_confidence")) {
    const double p = f->number();
    if (!(p > 0.0 && p < 1.0)) f->fail("must be a probability in (0, 1) (got " + f->text() + ")");
    s.dispatch.replan_confidence = p;
  }
}

void read_dispatch(const YamlField& root, Scenario& s, long sensor_count) {
  const YamlField d = root.required("dispatch");
  d.only_keys({"k", "m", "delta", "first_demand", "demands", "positions", "refinements", "norm", "weights",
               "horizon_weights", "objective"});
  const YamlField k = d.required("k");
  s.dispatch.k = static_cast<size_t>(k.integer_in(1, std::numeric_limits<int>::max()));
  if (static_cast<long>(s.dispatch.k) > sensor_count)
    k.fail("fusion subset size k = " + std::to_string(s.dispatch.k) + " exceeds the number of sensors n = " +
           std::to_string(sensor_count));
  s.schedule.m = static_cast<size_t>(d.required("m").integer_in(1, 64));
  s.schedule.delta = d.required("delta").number_in(1e-6, kMaxSeconds);
  if (auto f = d.optional("first_demand")) s.schedule.first_demand = f->number_in(0.0, kMaxSeconds);
  if (auto f = d.optional("demands")) s.schedule.count = static_cast<int>(f->integer_in(1, 100000));
  if (auto f = d.optional("positions")) s.dispatch.search.positions = static_cast<int>(f->integer_in(2, 100000));
  if (auto f = d.optional("refinements")) s.dispatch.search.refinements = static_cast<int>(f->integer_in(0, 200));
  if (auto f = d.optional("objective")) {
    const std::string objective = f->text();
    if (objective == "expected") s.objective = DemandObjective::kExpected;
    else if (objective == "point") s.objective = DemandObjective::kPoint;
    else f->fail("unknown objective '" + objective + "' (expected expected or point)");
  }
  if (auto f = d.optional("norm")) {
    try {
      s.norm = parse_matrix_norm(f->text());
    } catch (const ScenarioError&) {
      throw;
    } catch (const ArgusError& e) {
      f->fail(e.what());
    }
  }
  if (auto w = d.optional("horizon_weights")) {
    double total = 0.0;
    for (const YamlField& a : w->items()) {
      s.horizon_weights.push_back(a.number_in(0.0, 1.0));
      total += s.horizon_weights.back();
    }
    if (s.horizon_weights.size() != s.schedule.m)
      w->fail("must list m = " + std::to_string(s.schedule.m) + " weights (got " + std::to_string(s.horizon_weights.size()) + ")");
    if (std::abs(total - 1.0) > 1e-6) w->fail("must sum to 1 (seed 002 eq 6; got " + std::to_string(total) + ")");
  }
  if (auto w = d.optional("weights")) {
    w->only_keys({"w1", "w2"});
    s.weights.w1 = w->required("w1").number_in(0.0, kMaxModelConstant);
    s.weights.w2 = w->required("w2").number_in(0.0, kMaxModelConstant);
    if (s.weights.w1 + s.weights.w2 <= 0.0) w->fail("w1 + w2 must be > 0");
  }
}

// Each model reads its own constants (models/registry.hpp).
std::map<std::string, SensorModelPtr> read_models(const YamlField& root, const Scenario& s) {
  std::map<std::string, SensorModelPtr> models;
  const ModelContext context{s.dimension, diagonal(s)};
  for (const auto& [name, m] : root.required("sensor_models").entries()) models[name] = read_sensor_model(m, context);
  if (models.empty()) root.required("sensor_models").fail("must define at least one sensor model");
  return models;
}

Dynamics read_dynamics(const YamlField& f) {
  f.only_keys({"max_speed", "max_accel", "max_rot_speed"});
  Dynamics d;
  d.max_speed = f.required("max_speed").number_in(0.0, kMaxSpeed);
  d.max_accel = f.optional("max_accel") ? f.required("max_accel").number_above(0.0, true) : kInf;
  d.max_rot_speed = f.required("max_rot_speed").angle();
  if (d.max_rot_speed < 0.0 || d.max_rot_speed > kMaxRotSpeed)
    f.required("max_rot_speed").fail("must be in [0, " + std::to_string(static_cast<int>(kMaxRotSpeed)) + "] rad/s");
  return d;
}

RailState read_initial(const YamlField& f, const RailSensor& sensor) {
  f.only_keys({"position", "alpha"});
  RailState state;
  const YamlField position = f.required("position");
  state.u = position.number();
  if (state.u < 0.0 || state.u > sensor.rail.length() + kBoundsTolerance)
    position.fail("must lie on the rail, in [0, " + std::to_string(sensor.rail.length()) + "] m");
  const YamlField alpha = f.required("alpha");
  state.alpha = alpha.angle();
  if (state.alpha < sensor.pan.lo - kBoundsTolerance || state.alpha > sensor.pan.hi + kBoundsTolerance)
    alpha.fail("must lie within the sensor's pan limits [" + std::to_string(sensor.pan.lo) + ", " +
               std::to_string(sensor.pan.hi) + "]");
  return state;
}

// Names become file and directory names (OUT/<system>/, topic keys, certificates): letters,
// digits, '_' and '-', 64 at most; sensor ids and scenario names may also hold '.', system
// names not, so that no system's directory can take the place of a file such as scenario.yaml.
std::string checked_name(const YamlField& f, const char* what, bool dots = true) {
  std::string name = f.text();
  static const std::regex with_dots("^[A-Za-z0-9][A-Za-z0-9._-]*$");
  static const std::regex without_dots("^[A-Za-z0-9][A-Za-z0-9_-]*$");
  if (!std::regex_match(name, dots ? with_dots : without_dots))
    f.fail(std::string(what) + " '" + name + "' must start with a letter or digit and use only letters, digits, " +
           (dots ? "'.', " : "") + "'_' and '-'");
  if (name.size() > kMaxNameLength)
    f.fail(std::string(what) + " is " + std::to_string(name.size()) + " characters long; at most " +
           std::to_string(kMaxNameLength));
  return name;
}

// Every key is optional; the defaults are PinholeCamera's (docs/models.md). Sizes up to
// 16384 px a side, the principal point inside the image, focal lengths 1..1e6 px.
PinholeCamera read_pinhole(const YamlField& f) {
  f.only_keys({"width", "height", "fx", "fy", "cx", "cy", "distortion"});
  PinholeCamera c;
  if (auto w = f.optional("width")) c.width = static_cast<int>(w->integer_in(16, 16384));
  if (auto h = f.optional("height")) c.height = static_cast<int>(h->integer_in(16, 16384));
  // A principal point not given stays at the image's centre, whatever its size.
  c.cx = 0.5 * (c.width - 1);
  c.cy = 0.5 * (c.height - 1);
  if (auto v = f.optional("fx")) c.fx = v->number_in(1.0, 1e6);
  if (auto v = f.optional("fy")) c.fy = v->number_in(1.0, 1e6);
  if (auto v = f.optional("cx")) c.cx = v->number_in(0.0, c.width - 1.0);
  if (auto v = f.optional("cy")) c.cy = v->number_in(0.0, c.height - 1.0);
  if (auto d = f.optional("distortion")) {
    const std::vector<YamlField> k = d->items();
    if (k.size() != 5) d->fail("must list five coefficients [k1, k2, p1, p2, k3] (OpenCV's order)");
    for (size_t i = 0; i < 5; ++i) c.distortion[i] = k[i].number_in(-10.0, 10.0);
  }
  return c;
}

SensorSpec read_sensor(const YamlField& f, const Scenario& s, const std::map<std::string, SensorModelPtr>& models) {
  f.only_keys({"id", "model", "rail", "pan", "tilt", "rotation_offset", "pinhole", "initial", "dynamics"});
  SensorSpec spec;
  RailSensor& sensor = spec.sensor;
  sensor.id = checked_name(f.required("id"), "sensor id");
  const YamlField model = f.required("model");
  const auto found = models.find(model.text());
  if (found == models.end()) model.fail("unknown sensor model '" + model.text() + "' (not in sensor_models)");
  sensor.model = found->second;

  const YamlField rail = f.required("rail");
  rail.only_keys({"from", "to"});
  sensor.rail.from = rail.required("from").point(s.dimension);
  sensor.rail.to = rail.required("to").point(s.dimension);
  require_inside(s, rail.required("from"), sensor.rail.from);
  require_inside(s, rail.required("to"), sensor.rail.to);
  if (!(sensor.rail.length() > 0.0)) rail.fail("rail ends coincide (zero length)");

  const YamlField pan = f.required("pan");
  const std::vector<YamlField> limits = pan.items();
  if (limits.size() != 2) pan.fail("must be [lo, hi]");
  sensor.pan = {limits[0].angle(), limits[1].angle()};
  if (!(sensor.pan.lo <= sensor.pan.hi) || sensor.pan.hi - sensor.pan.lo > 2 * kPi + 1e-12)
    pan.fail("needs lo <= hi and hi - lo <= 2 pi");
  if (auto tilt = f.optional("tilt")) {
    sensor.tilt = tilt->angle();
    if (s.dimension == 2 && sensor.tilt != 0.0) tilt->fail("must be 0 in a planar workspace");
  }
  if (auto offset = f.optional("rotation_offset")) {
    // The sensing point sits at a mount's length from the rotation axis, not outside the cell.
    sensor.rotation_offset = offset->point(s.dimension);
    if (sensor.rotation_offset.norm() > diagonal(s)) offset->fail("longer than the workspace's diagonal");
  }
  if (auto pinhole = f.optional("pinhole")) {
    if (!sensor.model->measures_images())
      pinhole->fail("only a sensor that measures from images (a camera) has a pinhole");
    sensor.pinhole = read_pinhole(*pinhole);
  }
  spec.initial = read_initial(f.required("initial"), sensor);
  spec.dynamics = read_dynamics(f.required("dynamics"));
  return spec;
}

void read_fusion(const YamlField& root, Scenario& s) {
  const auto f = root.optional("fusion");
  if (!f) return;
  f->only_keys({"method", "interval_sigmas", "prior", "measurements"});
  if (auto m = f->optional("method")) {
    const std::string method = m->text();
    if (method == "information") s.fusion.method = FusionMethod::kInformation;
    else if (method == "optimal-region") s.fusion.method = FusionMethod::kOptimalRegion;
    else m->fail("unknown fusion method '" + method + "' (expected optimal-region or information)");
  }
  if (auto k = f->optional("interval_sigmas")) s.fusion.interval_sigmas = k->number_in(1e-3, 100.0);
  if (auto p = f->optional("prior")) {
    const std::string prior = p->text();
    if (prior == "tracker") s.fusion.tracker_prior = true;
    else if (prior == "none") s.fusion.tracker_prior = false;
    else p->fail("unknown fusion prior '" + prior + "' (expected tracker or none)");
  }
  if (auto m = f->optional("measurements")) {
    const std::string read_as = m->text();
    if (read_as == "range-bearing") s.fusion.range_bearing = true;
    else if (read_as == "cartesian") s.fusion.range_bearing = false;
    else m->fail("unknown way to read measurements '" + read_as + "' (expected range-bearing or cartesian)");
  }
}

bool has_camera(const Scenario& s) {
  return std::any_of(s.sensors.begin(), s.sensors.end(),
                     [](const SensorSpec& spec) { return spec.sensor.model->measures_images(); });
}

// After the sensors: images need cameras in a 3-D cell.
void read_measurement(const YamlField& root, Scenario& s) {
  const auto f = root.optional("measurement");
  if (!f) return;
  f->only_keys({"source", "marker_radius", "blur_sigma", "noise_sigma"});
  MeasurementOptions& m = s.measurement;
  if (auto source = f->optional("source")) {
    const std::string v = source->text();
    if (v == "image") m.source = MeasurementSource::kImage;
    else if (v == "model") m.source = MeasurementSource::kModel;
    else source->fail("unknown measurement source '" + v + "' (expected model or image)");
    if (m.source == MeasurementSource::kImage && (s.dimension != 3 || !has_camera(s)))
      source->fail("image needs a 3-D workspace with at least one camera sensor");
  }
  if (auto v = f->optional("marker_radius")) m.marker_radius = v->number_in(1e-4, 1.0);
  if (auto v = f->optional("blur_sigma")) m.blur_sigma = v->number_in(0.0, 20.0);
  if (auto v = f->optional("noise_sigma")) m.noise_sigma = v->number_in(0.0, 100.0);
}

size_t sensor_named(const YamlField& f, const Scenario& s) {
  const std::string id = f.text();
  for (size_t i = 0; i < s.sensors.size(); ++i)
    if (s.sensors[i].sensor.id == id) return i;
  f.fail("unknown sensor id '" + id + "'");
}

SensorFault read_fault(const YamlField& f, const Scenario& s) {
  SensorFault fault;
  fault.sensor = sensor_named(f.required("sensor"), s);
  fault.from = f.required("from").number_in(-kMaxSeconds, kMaxSeconds);
  const YamlField kind = f.required("kind");
  const std::string k = kind.text();
  if (k == "bias") {
    f.only_keys({"sensor", "kind", "from", "offset"});
    fault.kind = FaultKind::kBias;
    fault.offset = f.required("offset").point(s.dimension);
    if (fault.offset.norm() > 10.0 * diagonal(s)) f.required("offset").fail("longer than ten workspace diagonals");
  } else if (k == "stuck") {
    f.only_keys({"sensor", "kind", "from"});
    fault.kind = FaultKind::kStuck;
  } else if (k == "outliers") {
    f.only_keys({"sensor", "kind", "from", "probability", "sigma"});
    fault.kind = FaultKind::kOutliers;
    fault.probability = f.required("probability").number_in(0.0, 1.0);
    fault.sigma = f.required("sigma").number_in(1e-6, 10.0 * diagonal(s));
  } else {
    kind.fail("unknown fault kind '" + k + "' (expected bias, stuck or outliers)");
  }
  return fault;
}

// Each share in [0.001, 10] of Delta; a round's steps in their order: the sensors deliberate
// before the referee and the judge stop waiting for their proposals, which is before the
// judge stops searching.
void read_realtime(const YamlField& root, Scenario& s) {
  const auto f = root.optional("realtime");
  if (!f) return;
  f->only_keys(
      {"pose_answers", "deliberation", "first_proposals", "judge_search", "resume", "fusion_wait", "final_drain"});
  RealtimeBudgets& r = s.realtime;
  const auto share = [&](const char* key, double& value) {
    if (auto v = f->optional(key)) value = v->number_in(1e-3, 10.0);
  };
  share("pose_answers", r.pose_answers);
  share("deliberation", r.deliberation);
  share("first_proposals", r.first_proposals);
  share("judge_search", r.judge_search);
  share("resume", r.resume);
  share("fusion_wait", r.fusion_wait);
  share("final_drain", r.final_drain);
  const auto text = [](double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  };
  if (r.deliberation > r.first_proposals)
    f->fail("deliberation (" + text(r.deliberation) + ") must not exceed first_proposals (" + text(r.first_proposals) +
            "): the proposals come after the sensors' deliberation");
  if (r.first_proposals > r.judge_search)
    f->fail("first_proposals (" + text(r.first_proposals) + ") must not exceed judge_search (" + text(r.judge_search) +
            "): the judge searches after the first proposals are in");
}

void read_faults(const YamlField& root, Scenario& s) {
  const auto faults = root.optional("faults");
  if (!faults) return;
  std::set<size_t> faulty;
  for (const YamlField& f : faults->items()) {
    const SensorFault fault = read_fault(f, s);
    if (!faulty.insert(fault.sensor).second)
      f.required("sensor").fail("sensor '" + s.sensors[fault.sensor].sensor.id + "' already has a fault");
    s.faults.push_back(fault);
  }
}

// A rule as a scenario writes it: a bare name, or `{name: V}` for a rule that takes a value;
// either must be a registered rule (rule_registry.hpp).
std::string unknown_rule(const std::string& name) {
  return "unknown referee rule '" + name + "' (registered: " + registered_rule_names() + ")";
}

RuleSpec read_rule(const YamlField& r) {
  if (!r.is_map()) {
    const RuleEntry* entry = find_rule(r.text());
    if (!entry) r.fail(unknown_rule(r.text()));
    if (entry->takes_value) r.fail("referee rule '" + r.text() + "' takes a value: {" + r.text() + ": V}");
    return {r.text(), 0.0};
  }
  const auto entries = r.entries();
  if (entries.size() != 1) r.fail("a referee rule with a value is one key, its name: {name: V}");
  const auto& [name, value] = entries.front();
  const RuleEntry* entry = find_rule(name);
  if (!entry) r.fail(unknown_rule(name));
  if (!entry->takes_value) value.fail("referee rule '" + name + "' takes no value: write it as " + name);
  return {name, value.number_in(entry->min_value, entry->max_value)};
}

std::vector<RuleSpec> read_rules(const YamlField& f) {
  std::vector<RuleSpec> rules;
  for (const YamlField& r : f.items()) rules.push_back(read_rule(r));
  return rules;
}

JudgeKind read_judge_kind(const YamlField& f) {
  const std::string v = f.text();
  if (v == "branch-and-bound") return JudgeKind::kBranchAndBound;
  if (v != "iddfs") f.fail("unknown judge '" + v + "' (expected branch-and-bound or iddfs)");
  return JudgeKind::kIddfs;
}

JudgeObjective read_judge_objective(const YamlField& f) {
  const std::string v = f.text();
  if (v == "fused") return JudgeObjective::kFusedVisibility;
  if (v != "sum") f.fail("unknown judge objective '" + v + "' (expected fused or sum)");
  return JudgeObjective::kSumOfVisibilities;
}

AgentOptions read_agents(const YamlField& f, const Scenario& s) {
  f.only_keys({"rules", "search_budget", "judge_budget", "max_depth", "prune", "unasked_ranks", "judge", "objective",
               "judge_ranks", "joint_positioning"});
  AgentOptions a;
  if (auto j = f.optional("judge")) a.judge.kind = read_judge_kind(*j);
  if (auto o = f.optional("objective")) {
    if (a.judge.kind == JudgeKind::kIddfs) o->fail("the iddfs judge maximises the sum of the sensors' v_j (seed 002); objective is for judge: branch-and-bound");
    a.judge.objective = read_judge_objective(*o);
  }
  if (auto r = f.optional("judge_ranks")) a.judge.ranks = static_cast<size_t>(r->integer_in(1, 1024));
  if (auto p = f.optional("joint_positioning")) a.joint_positioning = read_boolean(*p);
  if (auto r = f.optional("rules")) a.rules = read_rules(*r);
  if (auto b = f.optional("search_budget")) a.search_budget = static_cast<size_t>(b->integer_in(1, 1L << 40));
  if (auto b = f.optional("judge_budget")) a.judge_budget = static_cast<size_t>(b->integer_in(1, 1L << 40));
  if (auto u = f.optional("unasked_ranks")) a.unasked_ranks = static_cast<size_t>(u->integer_in(1, 1024));
  if (auto d = f.optional("max_depth")) a.judge.max_depth = static_cast<size_t>(d->integer_in(1, 1024));
  if (auto p = f.optional("prune")) a.search.prune = read_boolean(*p);
  (void)s;
  return a;
}

void read_positioning(const YamlField& f, const Scenario& s, SystemSpec& system) {
  if (auto p = f.optional("positioning")) {
    const std::string kind = p->text();
    if (!is_registered_positioning(kind))
      p->fail("unknown positioning '" + kind + "' (registered: " + registered_positioning_names() + ")");
    if (!find_dispatcher(system.dispatcher_name, kind))
      p->fail("positioning: " + kind + " needs dispatcher: " + dispatchers_positioned_by(kind) + " (got " +
              system.dispatcher_name + ")");
    if (kind == kLearnedPositioning) system.positioning = Positioning::kLearned;
  }
  const auto policy = f.optional("policy");
  const auto joint = f.optional("joint_positioning");
  if (system.positioning != Positioning::kLearned) {
    if (policy) policy->fail("only a system with positioning: rl takes a policy");
    if (joint)
      joint->fail("only a system with positioning: rl takes joint_positioning (the heuristic always positions its "
                  "fusion subset jointly; agents have agents: {joint_positioning})");
    return;
  }
  if (joint) system.learned.joint_positioning = read_boolean(*joint);
  if (!policy) f.required("policy");  // says it is missing
  const std::filesystem::path file = policy->text();
  if (file.empty()) policy->fail("must name a policy file (argus-train writes one)");
  const std::filesystem::path base = std::filesystem::path(s.source).parent_path();
  system.policy = (file.is_relative() && !base.empty() ? base / file : file).string();
}

SystemSpec read_system(const YamlField& f, const Scenario& s) {
  f.only_keys({"name", "dispatcher", "dynamics", "initial", "agents", "positioning", "policy", "joint_positioning"});
  SystemSpec system;
  system.name = checked_name(f.required("name"), "system name", false);
  const YamlField dispatcher = f.required("dispatcher");
  system.dispatcher_name = dispatcher.text();
  if (!is_registered_dispatcher(system.dispatcher_name))
    dispatcher.fail("unknown dispatcher '" + system.dispatcher_name +
                    "' (registered: " + registered_dispatcher_names() + ")");
  system.dispatcher = dispatcher_entry(system.dispatcher_name).cluster;
  if (auto a = f.optional("agents")) {
    if (system.dispatcher != DispatcherKind::kAgents) a->fail("only a system with dispatcher: agents takes agent options");
    system.agents = read_agents(*a, s);
  }
  read_positioning(f, s, system);
  system.agents.search.positioning = s.dispatch.search;
  system.agents.horizon_weights = s.horizon_weights;
  if (auto d = f.optional("dynamics")) system.dynamics = read_dynamics(*d);
  if (auto initial = f.optional("initial")) {
    for (const auto& [id, pose] : initial->entries()) {
      const SensorSpec* sensor = nullptr;
      for (const SensorSpec& spec : s.sensors)
        if (spec.sensor.id == id) sensor = &spec;
      if (!sensor) pose.fail("unknown sensor id '" + id + "'");
      system.initial[id] = read_initial(pose, sensor->sensor);
    }
  }
  return system;
}

Scenario read_scenario(const YAML::Node& document, const std::string& source) {
  const YamlField root(document, "", source);
  root.only_keys({"name", "description", "seed", "workspace", "trajectory", "overhead", "tracker", "dispatch",
                  "sensor_models", "sensors", "obstacles", "fusion", "measurement", "faults", "realtime", "systems"});
  Scenario s;
  s.source = source;
  s.name = checked_name(root.required("name"), "scenario name");
  if (auto d = root.optional("description")) s.description = d->text();
  if (auto seed = root.optional("seed")) s.seed = static_cast<std::uint64_t>(seed->integer_in(0, std::numeric_limits<long>::max()));
  read_workspace(root, s);
  s.trajectory = read_trajectory(root, s);
  read_overhead(root, s);
  read_tracker(root, s);

  const auto models = read_models(root, s);
  const YamlField sensors = root.required("sensors");
  std::set<std::string> ids;
  for (const YamlField& f : sensors.items()) {
    SensorSpec spec = read_sensor(f, s, models);
    if (!ids.insert(spec.sensor.id).second) f.required("id").fail("duplicate sensor id '" + spec.sensor.id + "'");
    s.sensors.push_back(std::move(spec));
  }
  if (s.sensors.empty()) sensors.fail("must list at least one sensor");
  read_dispatch(root, s, static_cast<long>(s.sensors.size()));

  if (auto obstacles = root.optional("obstacles")) {
    for (const YamlField& o : obstacles->items()) s.obstacles.push_back(read_obstacle(o, s));
  }
  read_fusion(root, s);
  read_measurement(root, s);
  read_faults(root, s);
  read_realtime(root, s);

  const YamlField systems = root.required("systems");
  std::set<std::string> names;
  for (const YamlField& f : systems.items()) {
    SystemSpec system = read_system(f, s);
    if (!names.insert(system.name).second) f.required("name").fail("duplicate system name '" + system.name + "'");
    s.systems.push_back(std::move(system));
  }
  if (s.systems.empty()) systems.fail("must list at least one system");
  return s;
}

std::string count_text(double value) {
  std::ostringstream out;
  out << std::setprecision(kCountDigits) << value;
  return out.str();
}

// How many demand instants the schedule has (a double: it is checked against the limits
// before any list of that length is made).
double demand_count(const Scenario& scenario) {
  const DemandSchedule& s = scenario.schedule;
  if (s.count > 0) return s.count;
  const double span = scenario.trajectory.duration() - s.first_demand;
  // The 1e-9 s tolerance keeps an instant that lands on the path's end by rounding.
  const double count = span < 0.0 ? 0.0 : std::floor(span / s.delta + 1e-9) + 1.0;
  if (count <= 0.0)
    throw ScenarioError(scenario.source + ": dispatch.first_demand: comes after the object has left its path (at " +
                        count_text(scenario.trajectory.duration()) + " s)");
  return count;
}

// The work the scenario asks for, against ScenarioLimits, before anything runs.
void check_work(const Scenario& s, const ScenarioLimits& limits) {
  auto refuse_above = [&](double value, double limit, const std::string& keys, const std::string& what) {
    if (value > limit * limits.scale)
      throw ScenarioError(s.source + ": " + keys + ": " + what + " " + count_text(value) + ", more than a run may (" +
                          limit_text(limit, limits) + ")");
  };
  const double sensors = static_cast<double>(s.sensors.size());
  refuse_above(sensors, ScenarioLimits::kSensors, "sensors", "lists sensors:");
  const double instants = demand_count(s);
  refuse_above(instants, ScenarioLimits::kDemandInstants, "dispatch.demands, dispatch.delta",
               "asks for demand instants:");
  const double last_instant = s.schedule.first_demand + (instants - 1.0) * s.schedule.delta;
  const double frames = std::floor((last_instant + s.overhead.lead_time) * s.overhead.rate) + 1.0;
  refuse_above(frames, ScenarioLimits::kFrames, "overhead.rate, overhead.lead_time",
               "asks for overhead frames (rate x (lead_time + the last demand instant)):");
  // Every system's cell has the same rails, pan limits and models: v_p's subsets are the same.
  const double subsets = best_possible_search_size(make_cell(s, s.systems.front()), s.dispatch.k);
  refuse_above(subsets, ScenarioLimits::kSubsetsPerInstant, "dispatch.k, sensors",
               "v_p positions distinct fusion subsets of k sensors per demand instant, up to");
  const double poses = instants * static_cast<double>(s.schedule.m) * sensors *
                       static_cast<double>(s.dispatch.search.positions) * (1.0 + s.dispatch.search.refinements);
  refuse_above(poses, ScenarioLimits::kPoseEvaluations, "dispatch.positions, dispatch.refinements, dispatch.m",
               "the positioning searches evaluate poses (instants x m x sensors x positions x (1 + refinements)):");
}

}  // namespace

std::vector<double> demand_times(const Scenario& scenario) {
  // load_scenario has checked the count against the limits.
  std::vector<double> times(static_cast<size_t>(demand_count(scenario)));
  for (size_t j = 0; j < times.size(); ++j)
    times[j] = scenario.schedule.first_demand + static_cast<double>(j) * scenario.schedule.delta;
  return times;
}

Vec3 object_position(const Scenario& scenario, double t) {
  return scenario.trajectory.position(std::min(t, scenario.trajectory.duration()));
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name, const ScenarioLimits& limits) {
  if (static_cast<double>(yaml_text.size()) > ScenarioLimits::kFileBytes * limits.scale)
    throw ScenarioError(source_name + ": holds " + std::to_string(yaml_text.size()) +
                        " bytes, more than a scenario may (" + limit_text(ScenarioLimits::kFileBytes, limits) + ")");
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (documents.size() > 1)
    throw ScenarioError(source_name + ":" + std::to_string(documents[1].Mark().line + 1) +
                        ": a second YAML document ('---'); "
                        "a scenario is one document");
  if (documents.empty() || !documents.front().IsMap())
    throw ScenarioError(source_name + ": (top level): must be a mapping of keys to values");
  const YAML::Node& document = documents.front();
  refuse_duplicate_keys(document, "", source_name);
  try {
    Scenario s = read_scenario(document, source_name);
    check_work(s, limits);
    s.text = yaml_text;
    return s;
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Scenario load_scenario(const std::string& path, const ScenarioLimits& limits) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) throw ScenarioError(path + ": cannot open scenario file (no such file)");
  if (!std::filesystem::is_regular_file(status))
    throw ScenarioError(path + ": cannot read a scenario from it (not a regular file)");
  if (static_cast<double>(std::filesystem::file_size(path, error)) > ScenarioLimits::kFileBytes * limits.scale)
    throw ScenarioError(path + ": larger than a scenario may be (" + limit_text(ScenarioLimits::kFileBytes, limits) +
                        ")");
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, limits);
}

void override_policy(Scenario& scenario, const std::string& policy) {
  for (SystemSpec& system : scenario.systems)
    if (system.positioning == Positioning::kLearned) system.policy = policy;
}

SensorCell make_cell(const Scenario& scenario, const SystemSpec& system) {
  SensorCell cell;
  cell.dimension = scenario.dimension;
  cell.norm = scenario.norm;
  cell.objective = scenario.objective;
  cell.obstacles = scenario.obstacles;
  cell.target_normal = scenario.target_normal;
  cell.workspace_diagonal = (scenario.workspace_max - scenario.workspace_min).head(scenario.dimension).norm();
  for (const SensorSpec& spec : scenario.sensors) {
    cell.sensors.push_back(spec.sensor);
    Dynamics d = system.dynamics.value_or(spec.dynamics);
    if (system.dispatcher == DispatcherKind::kNonDispatching) d = {0.0, kInf, 0.0};  // static by definition
    cell.dynamics.push_back(d);
  }
  return cell;
}

std::vector<RailState> initial_states(const Scenario& scenario, const SystemSpec& system) {
  std::vector<RailState> states;
  for (const SensorSpec& spec : scenario.sensors) {
    const auto it = system.initial.find(spec.sensor.id);
    states.push_back(it != system.initial.end() ? it->second : spec.initial);
  }
  return states;
}

}  // namespace argus
