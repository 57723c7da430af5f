#include "argus/vision/pinhole.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace argus {

std::string PinholeCamera::violation() const {
  std::ostringstream out;
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(fx) || !positive(fy)) out << "focal lengths must be finite and > 0 (got " << fx << ", " << fy << ")";
  else if (width < 16 || height < 16 || width > 16384 || height > 16384)
    out << "resolution must be 16..16384 px a side (got " << width << " x " << height << ")";
  else if (!std::isfinite(cx) || !std::isfinite(cy)) out << "the principal point must be finite";
  else if (!std::all_of(distortion.begin(), distortion.end(), [](double v) { return std::isfinite(v); }))
    out << "distortion coefficients must be finite";
  return out.str();
}

}  // namespace argus
