#pragma once
// A camera sensor's optics: a pinhole with OpenCV's lens distortion, in pixels. Plain data so
// that the scenario and the sensor cell carry it without OpenCV's headers; the image pipeline
// (marker_image.hpp) uses it.

#include <array>
#include <string>

namespace argus {

// Defaults (docs/models.md, "Cameras that see images"): a VGA sensor behind a lens of about
// 56 degrees horizontal field of view, centred, without distortion.
struct PinholeCamera {
  double fx = 600.0, fy = 600.0;  // focal lengths, px
  double cx = 319.5, cy = 239.5;  // principal point, px
  int width = 640, height = 480;
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3 (OpenCV's order)

  std::string violation() const;  // empty when usable
  bool operator==(const PinholeCamera&) const = default;
};

}  // namespace argus
