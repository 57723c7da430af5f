#include "argus/core/types.hpp"

#include <cmath>

namespace argus {

double wrap_angle(double radians) {
  double wrapped = std::remainder(radians, 2.0 * kPi);  // in [-pi, pi]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace argus
