// The contract of SensorModel::variance_floor, run over every registered model: for any pose and any
// target at a distance in [lo, hi] that the sensor sees, every principal variance is at least
// its floor, so the visibility and the information trace stay under the ceilings the floor
// implies (what v_p's branch and bound prunes with). And the floors are reached where the
// models say they are, so they are no looser than they need be.

#include "argus/models/camera.hpp"
#include "argus/models/proximity_sensor.hpp"
#include "registered_models.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <random>
#include <string>

namespace argus {
namespace {

// Relative slack for rounding: the floors and the model's variances are computed apart.
constexpr double kRounding = 1e-12;

VecN sorted(VecN v) {
  std::sort(v.begin(), v.end());
  return v;
}

VecN eigenvalues_of(const Covariance& r) {
  Eigen::SelfAdjointEigenSolver<Covariance> solver(r, Eigen::EigenvaluesOnly);
  return solver.eigenvalues();  // ascending
}

// A random pose and a target at a distance in [lo, hi] up to 0.6 rad off its axis, with a
// random marker normal (in the plane for a planar model).
struct View {
  SensorPose pose;
  Target target;
};

View random_view(int dimension, double lo, double hi, std::mt19937_64& engine) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), off(-0.6, 0.6);
  std::normal_distribution<double> gauss;
  View v;
  v.pose.position = Vec3(unit(engine), unit(engine), dimension == 3 ? unit(engine) : 0.0);
  v.pose.alpha = kPi * (2 * unit(engine) - 1);
  v.pose.beta = dimension == 3 ? 1.2 * (2 * unit(engine) - 1) : 0.0;
  const double azimuth = v.pose.alpha + off(engine);
  const double elevation = dimension == 3 ? v.pose.beta + off(engine) : 0.0;
  const Vec3 direction(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                       std::sin(elevation));
  Vec3 normal(gauss(engine), gauss(engine), dimension == 3 ? gauss(engine) : 0.0);
  v.target = Target(v.pose.position + (lo + (hi - lo) * unit(engine)) * direction, normal.normalized());
  return v;
}

class VarianceFloor : public ::testing::TestWithParam<ModelCase> {};

TEST_P(VarianceFloor, HoldsForEveryViewAtADistanceInTheRange) {
  const SensorModel& model = *GetParam().model;
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int seen = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double lo = 0.6 * unit(engine) * unit(engine), hi = lo + 0.8 * unit(engine);  // lo often below r*
    const View v = random_view(model.dimension(), lo, hi, engine);
    const auto r = model.covariance(v.pose, v.target);
    if (!r) continue;
    ++seen;
    const VecN floor = model.variance_floor(lo, hi);
    ASSERT_EQ(floor.size(), model.dimension());
    const VecN lambda = eigenvalues_of(*r), least = sorted(floor);
    for (int i = 0; i < floor.size(); ++i) ASSERT_GE(lambda(i), least(i) * (1 - kRounding)) << "trial " << trial;
    for (MatrixNorm norm : {MatrixNorm::kSpectral, MatrixNorm::kFrobenius})
      ASSERT_LE(model.visibility(v.pose, v.target, norm), visibility_ceiling(floor, norm) * (1 + kRounding))
          << "trial " << trial;
    ASSERT_LE(model.information(v.pose, v.target)->trace(), information_trace_ceiling(floor) * (1 + kRounding))
        << "trial " << trial;
  }
  EXPECT_GT(seen, 2000);  // the views are not vacuous
}

INSTANTIATE_TEST_SUITE_P(EveryModel, VarianceFloor, ::testing::ValuesIn(registered_model_cases()),
                         [](const auto& info) { return info.param.name; });

TEST(ProximityVarianceFloor, IsReachedOnTheAxisAtTheNearestRange) {
  const ProximityModel m(ProximityParams{}, 2);
  const SensorPose pose{Vec3::Zero(), 0.0, 0.0};
  // Beyond r*: range variance a + b2 (lo - r*)^2 and bearing variance lo^2 c, both at lo.
  const VecN floor = m.variance_floor(0.4, 0.9);
  EXPECT_DOUBLE_EQ(floor(0), m.range_variance(0.4));
  EXPECT_DOUBLE_EQ(floor(1), 0.16 * 8e-5);
  EXPECT_DOUBLE_EQ(m.visibility(pose, Vec3(0.4, 0.0, 0.0), MatrixNorm::kSpectral),
                   visibility_ceiling(floor, MatrixNorm::kSpectral));
  // Around r*: the range variance's floor is a itself.
  EXPECT_DOUBLE_EQ(m.variance_floor(0.01, 0.9)(0), 2.5e-5);
  // In 3-D the bearing variance r^2 cos^2(elevation) sigma_theta^2 has no floor: no trace ceiling.
  EXPECT_TRUE(std::isinf(information_trace_ceiling(ProximityModel(ProximityParams{}, 3).variance_floor(0.4, 0.9))));
}

TEST(CameraVarianceFloor, IsReachedOnTheAxisAtTheBestBearingAndTheNearestDistance) {
  const CameraModel cam(CameraParams{}, 3);
  // A camera 0.5 m from the marker, on its axis, at theta* = 30 deg from the marker's normal.
  const SensorPose pose{Vec3::Zero(), 0.0, 0.0};
  const Target marker(Vec3(0.5, 0.0, 0.0), Vec3(-std::cos(kPi / 6), std::sin(kPi / 6), 0.0));
  const VecN floor = cam.variance_floor(0.5, 0.9);
  const VecN lambda = eigenvalues_of(*cam.covariance(pose, marker));
  const VecN least = sorted(floor);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(lambda(i), least(i), 1e-12 * least(i));
  // Lateral 4e-8 (0.5 / 0.3)^2, depth four times that.
  EXPECT_NEAR(floor(1), 4e-8 * 25.0 / 9.0, 1e-20);
  EXPECT_NEAR(floor(0), 4.0 * floor(1), 1e-20);
}

}  // namespace
}  // namespace argus
