#include "argus/scenario/schema.hpp"

#include "argus/dispatch/dispatcher_registry.hpp"
#include "argus/dispatch/rule_registry.hpp"
#include "argus/models/registry.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace argus {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Upper bounds of the physical constants (docs/scenarios.md, "Limits"): far beyond any real
// cell, and low enough that squares and sums of them stay finite in the models.
constexpr double kMaxSpeed = 1e3;  // m/s, of the object and of the sensors
constexpr double kMinSpeed = 1e-6;  // m/s, of a path (the frames limit refuses a slow one's run)
constexpr double kMaxRotSpeed = 1e3;  // rad/s
constexpr double kMaxRate = 1e4;  // overhead frames per second
constexpr double kMaxSeconds = 1e6;  // lead time, delta, first demand, fault onset
constexpr double kMaxTrackerNoise = 1e6;  // process noises, velocity and acceleration sigmas
constexpr double kMaxBudget = 1099511627776.0;  // 2^40 search nodes or judge steps

NumberBound closed(double lo, double hi) { return {lo, hi, false, false, false, false, ""}; }
NumberBound above(double lo, double hi = kInf) { return {lo, hi, true, false, false, false, ""}; }
NumberBound open_interval(double lo, double hi) { return {lo, hi, true, true, false, false, ""}; }
NumberBound integer(double lo, double hi) { return {lo, hi, false, false, true, false, ""}; }
NumberBound angle(double lo, double hi, const char* unit = "rad") { return {lo, hi, false, false, false, true, unit}; }

SchemaKey key(std::string name, bool required, std::string meaning) {
  SchemaKey k;
  k.name = std::move(name);
  k.required = required;
  k.meaning = std::move(meaning);
  return k;
}
SchemaKey number(std::string name, bool required, NumberBound bound, std::string meaning) {
  SchemaKey k = key(std::move(name), required, std::move(meaning));
  k.bound = bound;
  return k;
}
SchemaKey words(std::string name, bool required, std::string noun, std::vector<std::string> choices,
                std::string meaning) {
  SchemaKey k = key(std::move(name), required, std::move(meaning));
  k.noun = std::move(noun);
  k.choices = std::move(choices);
  return k;
}
SchemaKey boolean(std::string name, std::string meaning) {
  return words(std::move(name), false, "value", {"true", "false"}, std::move(meaning));
}
SchemaKey opens(std::string name, bool required, std::string section, std::string meaning) {
  SchemaKey k = key(std::move(name), required, std::move(meaning));
  k.section = std::move(section);
  return k;
}

// Powers of ten beyond a thousandth or ten thousand as 10^e, integers in full, others as %g.
std::string format_bound_value(double v, bool integer) {
  if (v == kInf) return "∞";
  if (v == -kInf) return "−∞";
  std::ostringstream out;
  const double exponent = v != 0.0 ? std::log10(std::abs(v)) : 0.0;
  if (v != 0.0 && exponent == std::round(exponent) && std::abs(exponent) >= 4)
    out << (v < 0 ? "−" : "") << "10^" << static_cast<int>(exponent);
  else if (integer && v >= static_cast<double>(std::numeric_limits<long>::max()))
    out << std::numeric_limits<long>::max();  // the double rounds it up to 2^63
  else if (integer)
    out << std::fixed << std::setprecision(0) << v;
  else
    out << v;
  return out.str();
}

// The prose of the bounds the readers check by hand, from the constants they check.
std::string at_most_characters() { return "at most " + std::to_string(kMaxNameLength) + " characters"; }
std::string corner_limit() { return format_bound_value(kMaxCornerCoordinate, false) + " m"; }
std::string diagonals() { return format_bound_value(kMaxDiagonals, false) + " workspace diagonals"; }

// The trajectory syntax, shared by the object's path and a moving obstacle's.
std::vector<SchemaKey> path_keys() {
  return {
      words("type", true, "trajectory type", {"straight", "parabola", "polyline"},
            "`straight` (`from`, `to`), `parabola` (`from`, `through`, `to`; distinct x, `through` between) or "
            "`polyline` (`waypoints`, at least 2)"),
      number("speed", true, closed(kMinSpeed, kMaxSpeed), "m/s along the path"),
      key("from", false, "the first point (straight, parabola)"),
      key("through", false, "the parabola's middle point"),
      key("to", false, "the last point (straight, parabola)"),
      key("waypoints", false, "the polyline's points"),
  };
}

std::vector<SchemaKey> dynamics_keys() {
  return {
      number("max_speed", true, closed(0.0, kMaxSpeed), "m/s along the rail"),
      number("max_rot_speed", true, angle(0.0, kMaxRotSpeed, "rad/s"), "of the pan stage"),
      number("max_accel", false, above(0.0), "m/s² along the rail (default unlimited, `.inf`)"),
  };
}

// The distinct `dispatcher:` (or `positioning:`) words of the registry, in its order.
std::vector<std::string> registered_words(std::string_view DispatcherEntry::*word) {
  std::vector<std::string> words;
  for (const DispatcherEntry& e : registered_dispatchers())
    if (std::find(words.begin(), words.end(), e.*word) == words.end()) words.emplace_back(e.*word);
  return words;
}

// "required `a`, `b1`; optional `e`": a model's keys.
std::string model_keys_text(const SensorModelEntry& e) {
  std::string required, optional;
  for (const ModelKey& k : e.keys) {
    std::string& list = k.required ? required : optional;
    list += (list.empty() ? "" : ", ") + ("`" + k.name + "`");
  }
  if (required.empty()) return "optional " + optional;
  return "required " + required + (optional.empty() ? "" : "; optional " + optional);
}

std::string sensor_model_meaning() {
  std::string text = "a named sensor model (at least one): `type` is one of the registered models";
  for (const SensorModelEntry& e : sensor_model_registry())
    text += ". `" + e.type + "`: " + e.summary + "; keys: " + model_keys_text(e);
  return text + ". Each model reads and checks its own constants; an optional one takes its default "
                "(docs/models.md has their meanings and defaults; common/src/models/registry.cpp)";
}

std::vector<SchemaSection> build_schema() {
  std::vector<SchemaSection> s;
  s.push_back({"",
               {
                   key("name", true, "letters, digits, `.`, `_`, `-`; " + at_most_characters()),
                   key("description", false, "free text"),
                   number("seed", false, integer(0, static_cast<double>(std::numeric_limits<long>::max())),
                          "observation-noise seed (1); `--seed` overrides it"),
                   opens("workspace", true, "workspace", "the cell's box"),
                   opens("trajectory", true, "trajectory",
                         "the object's path; every point of it, a parabola along its arc, lies in the workspace"),
                   opens("overhead", true, "overhead", "the overhead camera that tracks the object"),
                   opens("tracker", false, "tracker", "the tracker and predictor"),
                   opens("dispatch", true, "dispatch", "the rolling horizon and the positioning searches"),
                   opens("sensor_models", true, "sensor_models", "the sensor models the sensors name"),
                   opens("sensors", true, "sensors[]", "the sensors (at least one)"),
                   opens("obstacles", false, "obstacles[]", "obstacles that occlude the object"),
                   opens("fusion", false, "fusion", "the data-fusion agent"),
                   opens("measurement", false, "measurement", "how cameras measure"),
                   opens("faults", false, "faults[]", "injected sensor faults"),
                   opens("realtime", false, "realtime",
                         "the agents' real-time budgets, each a share of `dispatch.delta` counted from when an agent "
                         "takes up the round; read under `--clock realtime` (lockstep runs read `resume` alone; "
                         "docs/protocol.md, \"Real time\")"),
                   opens("systems", true, "systems[]", "the systems to compare (at least one)"),
               }});
  s.push_back({"workspace",
               {
                   number("dimensions", true, integer(2, 3), "2 (planar) or 3"),
                   key("min", true, "the lower corner, `dimensions` numbers, within ±" + corner_limit()),
                   key("max", true, "the upper corner, above `min` on every axis, within ±" + corner_limit()),
               }});
  std::vector<SchemaKey> trajectory = path_keys();
  trajectory.push_back(key("normal", false,
                           "the object's marker normal, a fixed non-zero vector (default +y in 2-D, +z in 3-D); "
                           "cameras depend on it"));
  s.push_back({"trajectory", trajectory});
  s.push_back(
      {"overhead",
       {
           key("noise_sigma", true,
               "per-axis Gaussian noise of the overhead camera, m, in [10^-6, " + diagonals() + "]"),
           number("rate", false, closed(1e-3, kMaxRate), "frames per second (20); also the simulation step"),
           number("lead_time", false, closed(0.0, kMaxSeconds), "seconds of observation before the object enters (0)"),
           boolean("noise_free",
                   "`true`: the frames carry the true positions, the expected trajectory naish2001b optimised "
                   "on (false)"),
       }});
  s.push_back(
      {"tracker",
       {
           words("model", false, "motion model", {"constant-velocity", "constant-acceleration"},
                 "the motion model (constant-velocity)"),
           number("process_noise", false, closed(0.0, kMaxTrackerNoise),
                  "spectral density q of the white acceleration/jerk (0.05)"),
           number("initial_velocity_sigma", false, closed(1e-6, kMaxTrackerNoise),
                  "prior of the first estimate's velocity (0.5)"),
           number("initial_accel_sigma", false, closed(1e-6, kMaxTrackerNoise),
                  "prior of the first estimate's acceleration (0.5)"),
           number("manoeuvre_noise", false, closed(0.0, kMaxTrackerNoise),
                  "process noise of a second, manoeuvring mode, > `process_noise`: the tracker becomes a "
                  "two-mode IMM (0: one mode)"),
           number("mode_sojourn", false, closed(1e-6, kMaxSeconds), "mean time in one IMM mode, s (2)"),
           number("replan_confidence", false, open_interval(0.0, 1.0),
                  "confidence region whose exit triggers replanning, a probability (0.95)"),
           words("replan_rule", false, "replan rule", {"either-outside", "new-outside-planned", "every-prediction"},
                 "`either-outside` (default: the new prediction outside the planned one's region, or the "
                 "planned point outside the new one's), `new-outside-planned` (naish2001a as written) or "
                 "`every-prediction` (every newer forecast replaces the point: the sensors re-aim at each "
                 "frame); docs/models.md, \"Replanning\""),
           words("feedback", false, "tracker feedback", {"none", "fused", "continuous"},
                 "`none` (default, the papers': the tracker sees the overhead camera alone), `fused`: each "
                 "demand instant's sensor measurements, fused without the tracker's prior, are taken into the "
                 "track when more accurate than the overhead camera on every axis and consistent with the "
                 "track (docs/models.md, \"Feeding the sensors' fix back\"), or `continuous`: that, and with "
                 "every overhead frame the reading of every polar sensor that sees the object, in the plane "
                 "(docs/models.md, \"Sensors that track\"); argus-sim and the agents over DDS run them, "
                 "argus-train refuses them"),
       }});
  s.push_back(
      {"dispatch",
       {
           number("k", true, integer(1, std::numeric_limits<int>::max()),
                  "fusion subset size, at most the number of sensors"),
           number("m", true, integer(1, 64), "rolling-horizon size"),
           number("delta", true, closed(1e-6, kMaxSeconds), "seconds between demand instants"),
           number("first_demand", false, closed(0.0, kMaxSeconds), "time of the first demand instant (0)"),
           number("demands", false, integer(1, 100000),
                  "number of demand instants (default: while the object is on its path)"),
           number("positions", false, integer(2, 100000), "samples of a feasible rail interval (32)"),
           number("refinements", false, integer(0, 200), "golden-section refinements of the best sample (20)"),
           words("norm", false, "matrix norm", {"spectral", "frobenius"}, "the norm of visibility 1/‖R‖ (spectral)"),
           words("objective", false, "objective", {"point", "expected"},
                 "`point` (default: the papers, the visibility of the predicted point) or `expected` "
                 "(over the prediction's distribution; docs/models.md, \"Aiming at the object\")"),
           opens("weights", false, "dispatch.weights", "the weights of v_c (naish2001b eq 10)"),
           key("horizon_weights", false,
               "a_1..a_m of bakhtari2008 eq 5, m numbers each in [0, 1], summing to 1 (default ∝ m, m−1, …, 1)"),
       }});
  s.push_back({"dispatch.weights",
               {
                   number("w1", true, closed(0.0, kMaxModelConstant), "weight of the worst demand instant (0.8)"),
                   number("w2", true, closed(0.0, kMaxModelConstant),
                          "weight of the first demand instant (0.0888889); w1 + w2 > 0"),
               }});
  s.push_back({"sensor_models", {key("NAME", true, sensor_model_meaning())}});
  s.push_back({"sensors[]",
               {
                   key("id", true, "unique; letters, digits, `.`, `_`, `-`; " + at_most_characters()),
                   key("model", true, "a key of `sensor_models`"),
                   opens("rail", true, "sensors[].rail", "the rail the carriage runs on"),
                   key("pan", true, "`[lo, hi]`, hard stops of the rotary stage, radians; lo ≤ hi, hi − lo ≤ 2π"),
                   number("tilt", false, angle(-kInf, kInf), "the head's fixed tilt, radians (3-D only; 0)"),
                   key("rotation_offset", false,
                       "a point in the sensor's head frame, m, at most one workspace diagonal long: where it senses "
                       "from relative to its pan axis, bakhtari2008 Appendix C (0)"),
                   opens("pinhole", false, "sensors[].pinhole",
                         "a camera's pinhole, read with `measurement.source: image` (cameras only)"),
                   opens("initial", true, "sensors[].initial", "the pose at the start"),
                   opens("dynamics", true, "sensors[].dynamics", "how fast it moves"),
               }});
  s.push_back({"sensors[].rail",
               {
                   key("from", true, "one end, inside the workspace"),
                   key("to", true, "the other end, inside the workspace, not at `from`"),
               }});
  s.push_back(
      {"sensors[].pinhole",
       {
           number("width", false, integer(16, 16384), "px (640)"),
           number("height", false, integer(16, 16384), "px (480)"),
           number("fx", false, closed(1.0, 1e6), "focal length, px (600)"),
           number("fy", false, closed(1.0, 1e6), "focal length, px (600)"),
           key("cx", false, "principal point, px, inside the image (its centre)"),
           key("cy", false, "principal point, px, inside the image (its centre)"),
           key("distortion", false,
               "`[k1, k2, p1, p2, k3]`, OpenCV's order, each in [−" + format_bound_value(kMaxDistortion, false) + ", " +
                   format_bound_value(kMaxDistortion, false) + "] (0)"),
       }});
  s.push_back({"sensors[].initial",
               {
                   key("position", true, "metres along the rail from `rail.from`, on the rail"),
                   key("alpha", true, "the pan angle, radians, within `pan`"),
               }});
  s.push_back({"sensors[].dynamics", dynamics_keys()});
  std::vector<SchemaKey> obstacle = {
      words("shape", false, "obstacle shape", {"circle", "sphere", "cylinder"},
            "`circle` in 2-D (the default there); `sphere` (the default in 3-D) or `cylinder` (vertical) in 3-D"),
      key("radius", true, "m, in [10^-6, " + diagonals() + "]"),
      key("z_range", false, "`[z_min, z_max]` of a cylinder, z_min < z_max"),
      key("centre", false, "a static obstacle's centre"),
      opens("path", false, "obstacles[].path",
            "a moving obstacle's path (instead of `centre`); may start outside the workspace"),
  };
  s.push_back({"obstacles[]", obstacle});
  s.push_back({"obstacles[].path", path_keys()});
  s.push_back(
      {"fusion",
       {
           words("method", false, "fusion method", {"optimal-region", "information"},
                 "the estimate summary.json reports first (optimal-region; both are always computed)"),
           number("interval_sigmas", false, closed(1e-3, 100.0), "δ of bakhtari2008 eq 16 in standard deviations (3)"),
           words("prior", false, "fusion prior", {"tracker", "none"},
                 "`tracker` (default): information fusion starts from the tracker's prediction of the "
                 "instant; `none`: from the measurements alone (docs/models.md)"),
           words("measurements", false, "way to read measurements", {"range-bearing", "cartesian"},
                 "`range-bearing` (default): information fusion reads each reading in its own polar "
                 "frame; `cartesian`: as a point with its world covariance (docs/models.md)"),
       }});
  s.push_back({"measurement",
               {
                   words("source", false, "measurement source", {"model", "image"},
                         "`model` (default: camera readings drawn from the camera model's covariance) or `image` "
                         "(each camera renders the marker through its pinhole, with blur, pixel noise and the "
                         "obstacles' shadows, and measures it from the image; needs a 3-D workspace with a camera; "
                         "proximity sensors always read from their model; docs/models.md, \"Cameras that see "
                         "images\")"),
                   number("marker_radius", false, closed(1e-4, 1.0),
                          "the marker's radius, m (0.0125: bakhtari2008's 25 mm marker)"),
                   number("blur_sigma", false, closed(0.0, 20.0), "the lens's blur, px (0.8)"),
                   number("noise_sigma", false, closed(0.0, 100.0), "pixel noise, grey levels (2)"),
               }});
  s.push_back({"faults[]",
               {
                   key("sensor", true, "a sensor id; at most one fault per sensor"),
                   words("kind", true, "fault kind", {"bias", "stuck", "outliers"},
                         "`bias` (with `offset`), `stuck` or `outliers` (with `probability` and `sigma`)"),
                   number("from", true, closed(-kMaxSeconds, kMaxSeconds), "s, when the fault starts"),
                   key("offset", false, "bias: a point, m, at most " + diagonals() + " long"),
                   number("probability", false, closed(0.0, 1.0), "outliers: the chance of each reading"),
                   key("sigma", false, "outliers: m, in [10^-6, " + diagonals() + "]"),
               }});
  const NumberBound share = closed(1e-3, 10.0);
  s.push_back(
      {"realtime",
       {
           number("pose_answers", false, share, "the coordinator waits for the sensors' pose answers (0.1)"),
           number("deliberation", false, share, "a sensor agent searches (0.1); at most `first_proposals`"),
           number("first_proposals", false, share,
                  "the referee and the judge wait for first-ranked proposals (0.2); at most `judge_search`"),
           number("judge_search", false, share, "the judge searches deeper ranks and waits for the verdict (0.4)"),
           number("resume", false, share,
                  "a judge started mid-run waits for the decision in force (0.1; lockstep runs too)"),
           number("fusion_wait", false, share, "the fusion agent waits for an instant's readings (0.3)"),
           number("final_drain", false, share, "the world waits for the last estimates at the end (1.0)"),
       }});
  s.push_back({"systems[]",
               {
                   key("name", true,
                       "unique, also its output directory: letters, digits, `_`, `-`, no `.`; " + at_most_characters()),
                   words("dispatcher", true, "dispatcher", registered_words(&DispatcherEntry::name),
                         "who dispatches (common/src/dispatch/dispatcher_registry.cpp)"),
                   opens("dynamics", false, "systems[].dynamics", "dynamics that replace every sensor's own"),
                   key("initial", false,
                       "poses per sensor id that replace the sensors' own (`S1: {position: 0.3, alpha: pi/2}`)"),
                   key("fixed_carriages", false,
                       "sensor ids whose carriage stays at its initial position while its pan stage is dispatched "
                       "(`[S1]`; `argus-optimize --choose-fixed-carriages` chooses them; docs/models.md, \"Fixed "
                       "carriages\"); default none"),
                   opens("multi_agent", false, "systems[].multi_agent",
                         "bakhtari2008's multi-agent dispatching: sensor agents, referee and judge (dispatcher: "
                         "multi-agent only)"),
                   words("positioning", false, "positioning", registered_words(&DispatcherEntry::positioning),
                         "`rl`: naish2004, naish2001a's coordination with positioning by a learned policy (dispatcher: "
                         "heuristic); default `heuristic`"),
                   key("policy", false,
                       "positioning: rl: argus-train's output; relative paths from the scenario's directory; "
                       "`--policy FILE` on argus-sim, argus-launch and every agent overrides it"),
                   boolean("joint_positioning",
                           "positioning: rl only: true (default) positions the fusion subset of the first demand "
                           "instant jointly from where the learned actions led; false is naish2004's dispatcher "
                           "(docs/models.md, \"Learned positioning\"); argus-train's `--joint-positioning` trains "
                           "a policy for either"),
               }});
  s.push_back({"systems[].dynamics", dynamics_keys()});
  s.push_back(
      {"systems[].multi_agent",
       {
           key("rules", false,
               "referee rules, each `name` or `{name: V}`, of: " + registered_rule_names() + " (default the first)"),
           words("judge", false, "judge", {"branch-and-bound", "iddfs"},
                 "`branch-and-bound` (ours, the default) or `iddfs` (bakhtari2008's)"),
           words("objective", false, "judge objective", {"fused", "sum"},
                 "what the branch-and-bound judge maximises: `fused` (default) or `sum`; the IDDFS always "
                 "maximises the sum, so `objective` with `judge: iddfs` is an error"),
           number("judge_ranks", false, integer(1, 1024), "the deepest rank the branch-and-bound judge asks for (4)"),
           number("max_depth", false, integer(1, 1024), "the deepest rank the IDDFS asks for (16)"),
           boolean("joint_positioning",
                   "true (default): the fusion subset the judge chose positions itself jointly; false: the "
                   "paper's agents, each at its own best pose"),
           number("search_budget", false, integer(1, kMaxBudget),
                  "search nodes of each sensor agent (2^20; a wall-clock deadline in real time)"),
           number("judge_budget", false, integer(1, kMaxBudget),
                  "judge steps (8192; a wall-clock deadline in real time)"),
           boolean("prune", "the sensor agents prune their searches by the rules (true)"),
           number("unasked_ranks", false, integer(1, 1024),
                  "ranks each sensor agent publishes with its first one over DDS before the judge has to "
                  "ask (4); it changes the round's latency, never the plans"),
       }});
  return s;
}

// "" for a bound that bounds nothing (an angle written any way).
std::string bound_text(const NumberBound& b) {
  if (b.lo == -kInf && b.hi == kInf) return "";
  const std::string lo = format_bound_value(b.lo, b.integer), hi = format_bound_value(b.hi, b.integer);
  const std::string unit = *b.unit ? std::string(" ") + b.unit : "";
  if (b.hi == kInf) return (b.lo_open ? "> " : "≥ ") + lo + unit;
  return std::string(b.integer ? "an integer in " : "in ") + (b.lo_open ? "(" : "[") + lo + ", " + hi +
         (b.hi_open ? ")" : "]") + unit;
}

std::string full_path(const std::string& section, const std::string& key) {
  return section.empty() ? key : section + "." + key;
}

std::string row_meaning(const SchemaKey& k) {
  std::string text = k.meaning;
  if (!k.choices.empty() && k.noun != "value") {
    std::string listed;
    for (size_t i = 0; i < k.choices.size(); ++i) listed += (i ? ", " : "") + ("`" + k.choices[i] + "`");
    text += "; one of " + listed;
  }
  if (k.noun == "value") text += "; `true` or `false`";
  if (k.bound && !bound_text(*k.bound).empty()) text += "; " + bound_text(*k.bound);
  if (!k.section.empty()) text += "; the keys `" + k.section + ".*` below";
  return text;
}

}  // namespace

const SchemaKey& SchemaSection::key(std::string_view name) const {
  for (const SchemaKey& k : keys)
    if (k.name == name) return k;
  throw std::logic_error("scenario schema: section '" + path + "' declares no key '" + std::string(name) + "'");
}

std::vector<std::string_view> SchemaSection::names() const {
  std::vector<std::string_view> out;
  for (const SchemaKey& k : keys) out.emplace_back(k.name);
  return out;
}

// The readers take an open end only of a real number (integer_in and angles check closed
// intervals): a schema that declares another is refused at once.
void check_bounds(const std::vector<SchemaSection>& schema) {
  for (const SchemaSection& section : schema)
    for (const SchemaKey& key : section.keys)
      if (key.bound && (key.bound->integer || key.bound->angle) && (key.bound->lo_open || key.bound->hi_open))
        throw std::logic_error("scenario schema: " + section.path + "." + key.name +
                               ": an open end on an integer or an angle, which the readers do not take");
}

const std::vector<SchemaSection>& scenario_schema() {
  static const std::vector<SchemaSection> schema = [] {
    std::vector<SchemaSection> built = build_schema();
    check_bounds(built);
    return built;
  }();
  return schema;
}

const SchemaSection& schema_section(std::string_view path) {
  for (const SchemaSection& s : scenario_schema())
    if (s.path == path) return s;
  throw std::logic_error("scenario schema: no section '" + std::string(path) + "'");
}

std::string either_of(const std::vector<std::string>& words) {
  std::string text;
  for (size_t i = 0; i < words.size(); ++i) text += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return text;
}

std::string scenario_schema_markdown() {
  std::ostringstream out;
  out << "| key | required | meaning (default) |\n|---|---|---|\n";
  for (const SchemaSection& s : scenario_schema())
    for (const SchemaKey& k : s.keys)
      out << "| `" << full_path(s.path, k.name) << "` | " << (k.required ? "yes" : "no") << " | " << row_meaning(k)
          << " |\n";
  return out.str();
}

}  // namespace argus
