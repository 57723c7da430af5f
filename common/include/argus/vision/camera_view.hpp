#pragma once
// The frame a camera sensor of the cell takes at a demand instant (scenario `measurement:
// image`): the marker through the sensor's pinhole, with the obstacles' shadows, blur and pixel
// noise seeded by the run, the demand instant and the sensor alone. The world measures this frame
// (ReadingSimulator) and argus-report draws the same pixels.

#include "argus/dispatch/sensor_cell.hpp"
#include "argus/fusion/measurement.hpp"
#include "argus/vision/marker_image.hpp"

namespace argus {

// Camera `sensor` at its sensing pose `pose` looking at the marker at `truth`.
cv::Mat camera_frame(const SensorCell& cell, size_t sensor, const SensorPose& pose, const Target& truth,
                     std::span<const Obstacle> obstacles, const MeasurementOptions& options, std::uint64_t seed, int demand);

}  // namespace argus
