// What estimates the object: the overhead camera, the tracker, the data fusion and how cameras
// measure.

#include "reading.hpp"

#include <algorithm>

namespace argus::reading {

void read_overhead(const Section& root, Scenario& s) {
  const Section o(root.required("overhead"), "overhead");
  if (auto v = o.optional_boolean("noise_free")) s.overhead.noise_free = *v;
  // Ten workspaces wide is a camera that sees nothing; below a micrometre, none is that good.
  s.overhead.noise_sigma = o.required("noise_sigma").number_in(1e-6, kMaxDiagonals * diagonal(s));
  if (auto v = o.optional_number("rate")) s.overhead.rate = *v;
  if (auto v = o.optional_number("lead_time")) s.overhead.lead_time = *v;
}

void read_tracker(const Section& root, Scenario& s) {
  s.tracker.dimension = s.dimension;
  s.tracker.measurement_sigma = s.overhead.noise_sigma;
  const auto field = root.optional("tracker");
  if (!field) return;
  const Section t(*field, "tracker");
  if (auto model =
          t.optional_choice<MotionModel>("model", {{"constant-velocity", MotionModel::kConstantVelocity},
                                                   {"constant-acceleration", MotionModel::kConstantAcceleration}}))
    s.tracker.model = *model;
  if (auto v = t.optional_number("process_noise")) s.tracker.process_noise = *v;
  if (auto v = t.optional_number("initial_velocity_sigma")) s.tracker.initial_velocity_sigma = *v;
  if (auto v = t.optional_number("initial_accel_sigma")) s.tracker.initial_accel_sigma = *v;
  if (auto v = t.optional_number("manoeuvre_noise")) {
    s.tracker.manoeuvre_noise = *v;
    if (*v > 0.0 && !(*v > s.tracker.process_noise))
      t.required("manoeuvre_noise")
          .fail("must exceed process_noise (" + std::to_string(s.tracker.process_noise) +
                "): it is the manoeuvring mode's");
  }
  if (auto v = t.optional_number("mode_sojourn")) s.tracker.mode_sojourn = *v;
  if (auto rule = t.optional_choice<ReplanRule>("replan_rule", {{"either-outside", ReplanRule::kEitherOutside},
                                                                {"new-outside-planned", ReplanRule::kNewOutsidePlanned},
                                                                {"every-prediction", ReplanRule::kEveryPrediction}}))
    s.dispatch.replan_rule = *rule;
  if (auto v = t.optional_number("replan_confidence")) s.dispatch.replan_confidence = *v;
  if (auto feedback = t.optional_choice<int>("feedback", {{"none", 0}, {"fused", 1}, {"continuous", 2}})) {
    s.fused_feedback = *feedback >= 1;
    s.continuous_feedback = *feedback == 2;
    if (s.continuous_feedback && s.dimension != 2)
      t.required("feedback").fail("continuous is for planar cells: a sighting is a planar range and bearing");
  }
}

void read_fusion(const Section& root, Scenario& s) {
  const auto field = root.optional("fusion");
  if (!field) return;
  const Section f(*field, "fusion");
  if (auto method = f.optional_choice<FusionMethod>(
          "method", {{"information", FusionMethod::kInformation}, {"optimal-region", FusionMethod::kOptimalRegion}}))
    s.fusion.method = *method;
  if (auto v = f.optional_number("interval_sigmas")) s.fusion.interval_sigmas = *v;
  if (auto prior = f.optional_choice<bool>("prior", {{"tracker", true}, {"none", false}}))
    s.fusion.tracker_prior = *prior;
  if (auto polar = f.optional_choice<bool>("measurements", {{"range-bearing", true}, {"cartesian", false}}))
    s.fusion.range_bearing = *polar;
}

namespace {

bool has_camera(const Scenario& s) {
  return std::any_of(s.sensors.begin(), s.sensors.end(),
                     [](const SensorSpec& spec) { return spec.sensor.model->measures_images(); });
}

}  // namespace

// After the sensors: images need cameras in a 3-D cell.
void read_measurement(const Section& root, Scenario& s) {
  const auto field = root.optional("measurement");
  if (!field) return;
  const Section f(*field, "measurement");
  MeasurementOptions& m = s.measurement;
  if (auto source = f.optional_choice<MeasurementSource>(
          "source", {{"image", MeasurementSource::kImage}, {"model", MeasurementSource::kModel}})) {
    m.source = *source;
    if (m.source == MeasurementSource::kImage && (s.dimension != 3 || !has_camera(s)))
      f.required("source").fail("image needs a 3-D workspace with at least one camera sensor");
  }
  if (auto v = f.optional_number("marker_radius")) m.marker_radius = *v;
  if (auto v = f.optional_number("blur_sigma")) m.blur_sigma = *v;
  if (auto v = f.optional_number("noise_sigma")) m.noise_sigma = *v;
}

}  // namespace argus::reading
