// The contract every registered sensor model keeps (models/sensor_model.hpp), run over the
// registry: a model added with one registration line is tested here without a line of its own
// (docs/extending.md). What dispatching scores (covariance, information, visibility), what the
// world simulates and fusion reads (simulate, to_world, polar_variances) and what a scenario
// reads (the registry's reader) must agree with each other.

#include "argus/models/registry.hpp"
#include "argus/visibility/matrix_norm.hpp"
#include "registered_models.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <random>
#include <string>

namespace argus {
namespace {

// A pose at the origin of the cell looking along +x (pan alpha, no elevation).
SensorPose pose_along(double alpha) { return {Vec3(0.2, 0.3, 0.0), alpha, 0.0}; }

// A target `range` from the pose, `bearing` off its axis, its marker facing the sensor.
Target target_at(const SensorPose& pose, double range, double bearing) {
  const double azimuth = pose.alpha + bearing;
  const Vec3 direction(std::cos(azimuth), std::sin(azimuth), 0.0);
  return Target(pose.position + range * direction, -direction);
}

double relative_difference(const Covariance& a, const Covariance& b) { return (a - b).norm() / b.norm(); }

class SensorModelContract : public ::testing::TestWithParam<ModelCase> {
 protected:
  const SensorModel& model() const { return *GetParam().model; }
};

TEST_P(SensorModelContract, IsRegisteredUnderItsOwnType) {
  const SensorModelEntry* entry = find_sensor_model(model().type());
  ASSERT_NE(entry, nullptr) << model().type();
  EXPECT_EQ(entry->type, model().type());
  EXPECT_FALSE(entry->summary.empty());
  EXPECT_GT(model().half_field_of_view(), 0.0);
  EXPECT_LE(model().half_field_of_view(), kPi);
}

TEST_P(SensorModelContract, SeesATargetOnItsAxisAndNothingBeyondItsFieldOfView) {
  const SensorPose pose = pose_along(0.7);
  EXPECT_TRUE(model().covariance(pose, target_at(pose, 0.5, 0.0)).has_value());
  EXPECT_GT(model().visibility(pose, target_at(pose, 0.5, 0.0), MatrixNorm::kSpectral), 0.0);
  const double beyond = model().half_field_of_view() + 0.05;
  if (beyond >= kPi) GTEST_SKIP() << "the field of view is all round";
  for (double side : {-1.0, 1.0}) {
    const Target outside = target_at(pose, 0.5, side * beyond);
    EXPECT_FALSE(model().covariance(pose, outside).has_value());
    EXPECT_FALSE(model().information(pose, outside).has_value());
    EXPECT_EQ(model().visibility(pose, outside, MatrixNorm::kSpectral), 0.0);
  }
}

// Where the target is seen: R symmetric positive definite, the information its inverse, the
// visibility 1/||R|| in both norms, and the accuracy R itself (the cut lifted changes nothing
// inside the view).
TEST_P(SensorModelContract, CovarianceInformationVisibilityAndAccuracyAgree) {
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> range(0.1, 1.2), off(-1.0, 1.0), pan(-kPi, kPi);
  int seen = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const SensorPose pose = pose_along(pan(engine));
    const Target target = target_at(pose, range(engine), off(engine) * model().half_field_of_view());
    const auto r = model().covariance(pose, target);
    if (!r) continue;
    ++seen;
    ASSERT_EQ(r->rows(), model().dimension());
    ASSERT_LT((*r - r->transpose()).norm(), 1e-12 * r->norm()) << "trial " << trial;
    Eigen::SelfAdjointEigenSolver<Covariance> eigen(*r, Eigen::EigenvaluesOnly);
    ASSERT_GT(eigen.eigenvalues().minCoeff(), 0.0) << "trial " << trial;
    const auto information = model().information(pose, target);
    ASSERT_TRUE(information.has_value());
    ASSERT_LT(relative_difference(*information, Covariance(r->inverse())), 1e-8) << "trial " << trial;
    for (MatrixNorm norm : {MatrixNorm::kSpectral, MatrixNorm::kFrobenius})
      ASSERT_NEAR(model().visibility(pose, target, norm) * covariance_norm(*r, norm), 1.0, 1e-9) << "trial " << trial;
    ASSERT_LT(relative_difference(model().accuracy(pose, target), *r), 1e-12) << "trial " << trial;
  }
  EXPECT_GT(seen, 500);
}

TEST_P(SensorModelContract, ANoiseFreeReadingIsTheTruth) {
  const SensorPose pose = pose_along(-0.4);
  const Target truth = target_at(pose, 0.45, 0.1);
  const RawReading reading = model().simulate(pose, truth, NoiseDraws{});
  const WorldReading world = model().to_world(pose, reading);
  EXPECT_LT((world.position - truth.position).head(model().dimension()).norm(), 1e-12);
  if (world.normal) EXPECT_LT((*world.normal - truth.normal).head(model().dimension()).norm(), 1e-12);
  EXPECT_EQ(world.normal.has_value(), world.normal_variance.has_value());
}

// The readings' scatter about the truth is what the accuracy claims: the mean squared
// Mahalanobis distance of the world points is the dimension (to 10 %, with 4000 readings; the
// models' maps to the world are close to linear at these errors).
TEST_P(SensorModelContract, SimulatedReadingsScatterAsTheAccuracySays) {
  const SensorPose pose = pose_along(1.1);
  const Target truth = target_at(pose, 0.5, 0.0);
  const Covariance accuracy = model().accuracy(pose, truth);
  const Covariance information = accuracy.inverse();
  std::mt19937_64 engine(5);
  std::normal_distribution<double> gauss;
  constexpr int kReadings = 4000;
  double squared = 0.0;
  for (int i = 0; i < kReadings; ++i) {
    const NoiseDraws draws{gauss(engine), gauss(engine), gauss(engine), gauss(engine), gauss(engine)};
    const WorldReading world = model().to_world(pose, model().simulate(pose, truth, draws));
    const VecN error = (world.position - truth.position).head(model().dimension());
    squared += error.dot(information * error);
  }
  EXPECT_NEAR(squared / kReadings, model().dimension(), 0.1 * model().dimension());
}

// A model with polar variances gives every reading a sighting, and its covariance is the
// polar variances mapped through the polar-to-Cartesian Jacobian (planar).
TEST_P(SensorModelContract, PolarVariancesAreTheCovarianceInPolarTerms) {
  const SensorPose pose = pose_along(0.3);
  const double range = 0.6, bearing = 0.2;
  const Target target = target_at(pose, range, bearing);
  const auto polar = model().polar_variances(range, bearing);
  const WorldReading world = model().to_world(pose, model().simulate(pose, target, NoiseDraws{}));
  EXPECT_EQ(polar.has_value(), world.sighting.has_value());
  if (!polar) GTEST_SKIP() << "not a polar model";
  ASSERT_EQ(model().dimension(), 2);
  EXPECT_NEAR(world.sighting->range, range, 1e-12);
  EXPECT_NEAR(world.sighting->bearing, bearing, 1e-12);
  const double azimuth = pose.alpha + bearing, c = std::cos(azimuth), s = std::sin(azimuth);
  Covariance jacobian(2, 2);
  jacobian << c, -range * s, s, range * c;
  const Covariance expected =
      jacobian * Eigen::Vector2d(polar->range, polar->bearing).asDiagonal() * jacobian.transpose();
  EXPECT_LT(relative_difference(*model().covariance(pose, target), expected), 1e-9);
  EXPECT_TRUE(std::isinf(model().polar_variances(range, model().half_field_of_view() + 0.01)->bearing) ||
              model().half_field_of_view() + 0.01 >= kPi);
}

TEST_P(SensorModelContract, ItsReaderRefusesAnUnknownKeyByName) {
  const std::string yaml = "{type: " + std::string(model().type()) + ", no_such_constant: 1}";
  const YamlField fields(YAML::Load(yaml), "sensor_models.m", "cell.yaml");
  try {
    read_sensor_model(fields, ModelContext{model().dimension(), 1.3});
    FAIL() << "read an unknown key";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_constant"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cell.yaml"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryModel, SensorModelContract, ::testing::ValuesIn(registered_model_cases()),
                         [](const auto& info) { return info.param.name; });

TEST(SensorModelRegistry, AnUnknownTypeIsRefusedListingTheRegisteredOnes) {
  const YamlField fields(YAML::Load("{type: sonar}"), "sensor_models.m", "cell.yaml");
  try {
    read_sensor_model(fields, ModelContext{2, 1.3});
    FAIL() << "read an unknown type";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown sensor model type 'sonar'"), std::string::npos) << what;
    for (const SensorModelEntry& entry : sensor_model_registry())
      EXPECT_NE(what.find(entry.type), std::string::npos) << what;
  }
}

TEST(SensorModelRegistry, AModelIsRefusedInADimensionItDoesNotSupport) {
  const YamlField fields(YAML::Load("{type: laser-scanner}"), "sensor_models.m", "cell.yaml");
  try {
    read_sensor_model(fields, ModelContext{3, 1.3});
    FAIL() << "read a planar scanner into a 3-D cell";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("2-D workspace"), std::string::npos) << e.what();
  }
}

TEST(SensorModelRegistry, TypesAreUnique) {
  const auto& entries = sensor_model_registry();
  for (size_t i = 0; i < entries.size(); ++i)
    for (size_t j = i + 1; j < entries.size(); ++j) EXPECT_NE(entries[i].type, entries[j].type);
}

}  // namespace
}  // namespace argus
