#pragma once
// Reproducible Gaussian noise: mt19937_64 is specified bit for bit by the standard, and the
// Box-Muller transform below is ours, so a seed gives the same numbers with any standard
// library (std::normal_distribution is implementation-defined).

#include <cstdint>
#include <random>

namespace argus {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}
  double next();  // N(0, 1)
  double uniform_open();  // in (0, 1)

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace argus
