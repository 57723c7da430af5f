#include "argus/vision/camera_view.hpp"

#include "argus/models/sensor_model.hpp"

#include <cmath>

namespace argus {

namespace {

// The pixel noise's seed of one camera's frame at one demand instant: a function of the run's
// seed, the demand and the sensor only, so a frame is the same whichever process renders it and
// in whatever order (splitmix64's finaliser mixes the three).
std::uint64_t frame_seed(std::uint64_t seed, int demand, size_t sensor) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(demand) * 1024 + sensor + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

cv::Mat camera_frame(const SensorCell& cell, size_t sensor, const SensorPose& pose, const Target& truth,
                     std::span<const Obstacle> obstacles, const MeasurementOptions& options, std::uint64_t seed, int demand) {
  if (sensor >= cell.size()) throw ArgusError("camera frame of sensor " + std::to_string(sensor) + ": no such sensor");
  RenderOptions render;
  render.blur_sigma = options.blur_sigma;
  render.noise_sigma = options.noise_sigma;
  render.seed = frame_seed(seed, demand, sensor);
  render.obstacles = obstacles;
  return render_marker(cell.sensors[sensor].pinhole, pose, Marker{truth, options.marker_radius}, render);
}

Measurement SensorMeasuring::measure(const Reading& reading) const {
  if (reading.sensor >= cell_.size()) throw ArgusError("reading of sensor " + std::to_string(reading.sensor) + ": no such sensor");
  const RailSensor& sensor = cell_.sensors[reading.sensor];
  if (!reading.scene) return to_world(sensor, cell_.dimension, reading);
  if (!sensor.model->measures_images())
    throw ArgusError("reading of sensor " + sensor.id + ": a scene to image, but it is not a camera");
  if (!reading.scene->position.allFinite() || !reading.scene->normal.allFinite() || !std::isfinite(reading.state.u) ||
      !std::isfinite(reading.state.alpha) || !std::isfinite(reading.time))
    throw ArgusError("reading of sensor " + sensor.id + " at demand " + std::to_string(reading.demand) +
                     ": the scene or the encoder state is not finite");
  const SensorPose pose = sensor.sensing_pose(reading.state);
  const cv::Mat frame = camera_frame(cell_, reading.sensor, pose, *reading.scene, obstacles_at(cell_.obstacles, reading.time),
                                     options_, seed_, reading.demand);
  // The marker's normal is known to the cell (trajectory.normal): it resolves the circle's
  // two-fold ambiguity (marker_in_world).
  const auto seen = measure_marker(sensor.pinhole, pose, frame, options_.marker_radius, cell_.target_normal);
  if (!seen) {
    Measurement nothing;
    nothing.sensor = reading.sensor;
    nothing.demand = reading.demand;
    nothing.time = reading.time;
    nothing.nothing_in_view = true;
    return nothing;
  }
  Reading measured = reading;
  measured.scene.reset();
  const Eigen::Matrix3d head = head_frame(pose.alpha, pose.beta);
  measured.values = head.transpose() * (seen->position - pose.position);
  measured.normal = head.transpose() * seen->normal;
  return to_world(sensor, cell_.dimension, measured);
}

}  // namespace argus
