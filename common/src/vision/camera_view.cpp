#include "argus/vision/camera_view.hpp"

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

}  // namespace argus
