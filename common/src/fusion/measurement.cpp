#include "argus/fusion/measurement.hpp"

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

bool finite(const Vec3& v) { return v.allFinite(); }

// The model's head-to-world conversion, its complaint naming the sensor and the demand.
WorldReading world_reading(const RailSensor& sensor, const SensorPose& pose, const Reading& reading) {
  try {
    return sensor.model->to_world(pose, {reading.values, reading.normal});
  } catch (const ArgusError& e) {
    throw ArgusError("reading of sensor " + sensor.id + " at demand " + std::to_string(reading.demand) + ": " +
                     e.what());
  }
}

}  // namespace

ReadingSimulator::ReadingSimulator(const SensorCell& cell, std::vector<SensorFault> faults, std::uint64_t seed,
                                   MeasurementOptions measurement)
    // Its own stream: measurements never shift the overhead camera's noise (seeded by `seed`).
    : cell_(cell),
      faults_(std::move(faults)),
      measurement_(measurement),
      noise_(seed ^ 0x6d65617375726573ULL),
      last_sound_(cell.size()) {}

RawReading ReadingSimulator::sensed_values(size_t sensor, const SensorPose& pose, const Target& truth) {
  // Every model takes the same five draws, whatever it uses (common random numbers).
  const NoiseDraws draws{noise_.next(), noise_.next(), noise_.next(), noise_.next(), noise_.next()};
  return cell_.sensors[sensor].model->simulate(pose, truth, draws);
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
  const RawReading raw = sensed_values(sensor, cell_.sensors[sensor].sensing_pose(state), seen);
  reading.values = raw.values;
  reading.normal = raw.normal;
  if (measurement_.source == MeasurementSource::kImage && cell_.sensors[sensor].model->measures_images()) {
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
  const WorldReading world = world_reading(sensor, pose, reading);
  m.position = world.position;
  m.normal = world.normal;
  m.normal_variance = world.normal_variance.value_or(0.0);
  m.sighting = world.sighting;
  if (dimension == 2) m.position.z() = 0.0;
  m.covariance = sensor.model->accuracy(pose, Target(m.position, m.normal.value_or(Vec3::UnitZ())));
  return m;
}

}  // namespace argus
