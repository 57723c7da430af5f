#pragma once
// Value types shared by every room of the library.
//
// Positions are in metres, angles in radians, times in seconds. The world is
// planar (dimension 2, z ignored and kept 0) or spatial (dimension 3); points
// are always stored as 3-vectors so that one code path serves both.

#include <Eigen/Core>

#include <stdexcept>
#include <string>

namespace argus {

using Vec3 = Eigen::Vector3d;

// A covariance of size dimension x dimension (2 or 3) without heap allocation.
using Covariance = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 3, 3>;
using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 3, 1>;

// Thrown for misuse and bad input inside the library; executables map it to an exit code.
class ArgusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input from the user (a scenario, a policy, a flag, an output path): executables exit
// with status 2 for it, and nothing has run or been written.
class InputError : public ArgusError {
 public:
  using ArgusError::ArgusError;
};

// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double width() const { return hi - lo; }
  bool contains(double x) const { return x >= lo && x <= hi; }
};

constexpr double kPi = 3.14159265358979323846;

// Wraps an angle to (-pi, pi].
double wrap_angle(double radians);

// First `dimension` coordinates of a point.
inline VecN head(const Vec3& p, int dimension) { return p.head(dimension); }

}  // namespace argus
