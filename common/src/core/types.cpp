#include "argus/core/types.hpp"

#include <cmath>

namespace argus {

double wrap_angle(double radians) {
  // Almost every angle here is already within a turn of the range: skip the division then
  // (std::remainder is slow, and this sits in the pose searches' inner loop).
  if (radians > -kPi && radians <= kPi) return radians;
  double wrapped = radians - 2.0 * kPi * std::floor((radians + kPi) / (2.0 * kPi));  // in [-pi, pi)
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace argus
