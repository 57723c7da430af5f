#include "argus/fusion/measurement.hpp"

#include "argus/models/camera.hpp"
#include "argus/models/proximity_sensor.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>

namespace argus {

std::string to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::kStuck: return "stuck";
    case FaultKind::kOutliers: return "outliers";
    case FaultKind::kBias: break;
  }
  return "bias";
}

std::string to_string(MeasurementSource source) { return source == MeasurementSource::kImage ? "image" : "model"; }

namespace {

const ProximityModel* as_proximity(const RailSensor& s) { return dynamic_cast<const ProximityModel*>(s.model.get()); }
const CameraModel* as_camera(const RailSensor& s) { return dynamic_cast<const CameraModel*>(s.model.get()); }

// Two unit directions across `n`, for drawing a perturbed normal.
std::pair<Vec3, Vec3> across(const Vec3& n) {
  const Vec3 seed = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 a = n.cross(seed).normalized();
  return {a, n.cross(a)};
}

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

ReadingSimulator::ReadingSimulator(const SensorCell& cell, std::vector<SensorFault> faults, std::uint64_t seed,
                                   MeasurementOptions measurement)
    // Its own stream: measurements never shift the overhead camera's noise (seeded by `seed`).
    : cell_(cell),
      faults_(std::move(faults)),
      measurement_(measurement),
      noise_(seed ^ 0x6d65617375726573ULL),
      last_sound_(cell.size()) {}

Vec3 ReadingSimulator::sensed_values(size_t sensor, const SensorPose& pose, const Target& truth,
                                     std::optional<Vec3>& normal) {
  const RailSensor& s = cell_.sensors[sensor];
  const int dim = cell_.dimension;
  const double g[5] = {noise_.next(), noise_.next(), noise_.next(), noise_.next(), noise_.next()};
  if (const ProximityModel* p = as_proximity(s)) {
    const PolarGeometry geo = polar_geometry(pose, truth.position);
    const double range = geo.range + std::sqrt(p->range_variance(geo.range)) * g[0];
    const double bearing = geo.bearing + std::sqrt(p->params().c + p->params().d * geo.bearing * geo.bearing) * g[1];
    const double elevation =
        dim == 2 ? 0.0 : geo.elevation + std::sqrt(p->params().e + p->params().f * geo.elevation * geo.elevation) * g[2];
    return {range, bearing, elevation};
  }
  const CameraModel* c = as_camera(s);
  if (!c) throw ArgusError("sensor " + s.id + ": no measurement model for its sensor kind");
  const Covariance r = c->accuracy(pose, truth);
  const VecN noise = r.llt().matrixL() * Eigen::Map<const Eigen::VectorXd>(g, dim);
  Vec3 seen = truth.position;
  seen.head(dim) += noise;
  const Eigen::Matrix3d frame = head_frame(pose.alpha, pose.beta);
  const double sigma_n = std::sqrt(c->params().normal_variance * c->variance_factor(c->geometry(pose, truth)));
  const auto [a, b] = across(truth.normal);
  normal = frame.transpose() * (truth.normal + sigma_n * (g[3] * a + g[4] * b)).normalized();
  return frame.transpose() * (seen - pose.position);
}

Reading ReadingSimulator::read(size_t sensor, const RailState& state, const Target& truth, int demand, double time) {
  if (sensor >= cell_.size()) throw ArgusError("reading of sensor " + std::to_string(sensor) + ": no such sensor");
  Target seen = truth;
  // Every reading draws the same numbers, faulty or not (common random numbers).
  const double u = noise_.uniform_open();
  const Vec3 jump(noise_.next(), noise_.next(), noise_.next());
  const SensorFault* fault = nullptr;
  for (const SensorFault& f : faults_)
    if (f.sensor == sensor && time >= f.from) fault = &f;
  if (fault && fault->kind == FaultKind::kBias) seen.position += fault->offset;
  if (fault && fault->kind == FaultKind::kOutliers && u < fault->probability) seen.position += fault->sigma * jump;
  if (cell_.dimension == 2) seen.position.z() = truth.position.z();

  Reading reading;
  reading.sensor = sensor;
  reading.demand = demand;
  reading.time = time;
  reading.state = state;
  reading.values = sensed_values(sensor, cell_.sensors[sensor].sensing_pose(state), seen, reading.normal);
  if (measurement_.source == MeasurementSource::kImage && as_camera(cell_.sensors[sensor])) {
    // The numbers above are drawn all the same (common random numbers); the camera's own frame
    // is its pixel noise.
    reading.values = Vec3::Zero();
    reading.normal.reset();
    reading.scene = seen;
  }
  if (fault && fault->kind == FaultKind::kStuck) {
    // A stuck sensor repeats its last sound values, or, if it never had one, its first.
    if (!last_sound_[sensor]) last_sound_[sensor] = reading;
    reading.values = last_sound_[sensor]->values;
    reading.normal = last_sound_[sensor]->normal;
    reading.scene = last_sound_[sensor]->scene;
  } else if (!fault) {
    last_sound_[sensor] = reading;
  }
  return reading;
}

Measurement to_world(const RailSensor& sensor, int dimension, const Reading& reading) {
  if (reading.scene)
    throw ArgusError("reading of sensor " + sensor.id + " at demand " + std::to_string(reading.demand) +
                     ": a scene to measure from an image, not values");
  if (!finite(reading.values) || (reading.normal && !finite(*reading.normal)) || !std::isfinite(reading.state.u) ||
      !std::isfinite(reading.state.alpha))
    throw ArgusError("reading of sensor " + sensor.id + " at demand " + std::to_string(reading.demand) +
                     ": a value is not a finite number");
  const SensorPose pose = sensor.sensing_pose(reading.state);
  Measurement m;
  m.sensor = reading.sensor;
  m.demand = reading.demand;
  m.time = reading.time;
  const Eigen::Matrix3d frame = head_frame(pose.alpha, pose.beta);
  if (const ProximityModel* p = as_proximity(sensor)) {
    m.position = p->to_cartesian(pose, reading.values(0), reading.values(1), reading.values(2));
    if (dimension == 2) m.sighting = Sighting{pose.position, pose.alpha, reading.values(0), reading.values(1)};
  } else if (const CameraModel* c = as_camera(sensor)) {
    if (!reading.normal) throw ArgusError("reading of camera " + sensor.id + ": no surface normal");
    m.position = pose.position + frame * reading.values;
    m.normal = (frame * *reading.normal).normalized();
    const Target seen(m.position, *m.normal);
    m.normal_variance = c->params().normal_variance * c->variance_factor(c->geometry(pose, seen));
  } else {
    throw ArgusError("sensor " + sensor.id + ": no measurement model for its sensor kind");
  }
  if (dimension == 2) m.position.z() = 0.0;
  m.covariance = sensor.model->accuracy(pose, Target(m.position, m.normal.value_or(Vec3::UnitZ())));
  return m;
}

}  // namespace argus
