#include "argus/core/random.hpp"

#include "argus/core/types.hpp"

#include <cmath>

namespace argus {

double GaussianNoise::uniform_open() {
  // 53 random bits, shifted by half a step so that 0 never occurs.
  return (static_cast<double>(engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double GaussianNoise::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double radius = std::sqrt(-2.0 * std::log(uniform_open()));
  const double angle = 2.0 * kPi * uniform_open();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

}  // namespace argus
