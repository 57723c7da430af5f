#pragma once
// The frame a camera sensor of the cell takes at a demand instant (scenario `measurement:
// image`): the marker through the sensor's pinhole, with the obstacles' shadows, blur and pixel
// noise seeded by the run, the demand instant and the sensor alone. The sensor agent measures
// this frame (SensorMeasuring) and argus-report draws the same pixels.

#include "argus/dispatch/sensor_cell.hpp"
#include "argus/fusion/measurement.hpp"
#include "argus/vision/marker_image.hpp"

namespace argus {

// Camera `sensor` at its sensing pose `pose` looking at the marker at `truth`.
cv::Mat camera_frame(const SensorCell& cell, size_t sensor, const SensorPose& pose, const Target& truth,
                     std::span<const Obstacle> obstacles, const MeasurementOptions& options, std::uint64_t seed, int demand);

// The sensor agents' measuring: each reading into the world frame (to_world), and, for a
// camera's reading that carries a scene (measurement: image), first its frame rendered and the
// marker measured from it. The same object in argus-sim's runner and in each argus-sensor
// process, so both measure the same pixels.
class SensorMeasuring {
 public:
  SensorMeasuring(const SensorCell& cell, const MeasurementOptions& options, std::uint64_t seed)
      : cell_(cell), options_(options), seed_(seed) {}

  // What the reading's sensor publishes: its measurement, or one that says nothing was in view.
  // Throws ArgusError as to_world does, and for a scene read by a sensor that is not a camera.
  Measurement measure(const Reading& reading) const;

 private:
  const SensorCell& cell_;
  MeasurementOptions options_;
  std::uint64_t seed_;
};

}  // namespace argus
