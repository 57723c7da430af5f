#include "argus/visibility/fusion.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <vector>

namespace argus {
namespace {

Covariance diag2(double a, double b) {
  Covariance c = Covariance::Zero(2, 2);
  c(0, 0) = a;
  c(1, 1) = b;
  return c;
}

TEST(MatrixNorm, SpectralIsLargestEigenvalueFrobeniusIsEntrywise) {
  Covariance c(2, 2);
  c << 2.0, 1.0, 1.0, 2.0;  // eigenvalues 3 and 1
  EXPECT_NEAR(covariance_norm(c, MatrixNorm::kSpectral), 3.0, 1e-12);
  EXPECT_NEAR(covariance_norm(c, MatrixNorm::kFrobenius), std::sqrt(10.0), 1e-12);
  Covariance c3 = Covariance::Zero(3, 3);
  c3.diagonal() << 1.0, 5.0, 2.0;
  EXPECT_NEAR(covariance_norm(c3, MatrixNorm::kSpectral), 5.0, 1e-12);
  EXPECT_EQ(parse_matrix_norm("frobenius"), MatrixNorm::kFrobenius);
  EXPECT_THROW(parse_matrix_norm("euclid"), ArgusError);
}

TEST(Fusion, TwoEqualSensorsHalveTheCovariance) {
  const std::vector<std::optional<Covariance>> rs{diag2(4e-5, 1e-5), diag2(4e-5, 1e-5)};
  const auto p = fuse_covariances(rs);
  ASSERT_TRUE(p);
  EXPECT_NEAR((*p)(0, 0), 2e-5, 1e-18);
  EXPECT_NEAR((*p)(1, 1), 0.5e-5, 1e-18);
  // v_f = 1 / ||P|| = 1 / 2e-5.
  EXPECT_NEAR(fused_visibility(rs, MatrixNorm::kSpectral), 5e4, 1e-6);
}

TEST(Fusion, CrossedSensorsCoverEachOthersWeakAxis) {
  // Range variance 4 along x for one sensor, along y for the other; lateral variance 1.
  // Per axis: 1 / (1/4 + 1/1) = 0.8, so v_f = 1 / 0.8 = 1.25, five times each sensor's 1/4.
  const std::vector<std::optional<Covariance>> rs{diag2(4.0, 1.0), diag2(1.0, 4.0)};
  EXPECT_NEAR(fused_visibility(rs, MatrixNorm::kSpectral), 1.25, 1e-12);
}

TEST(Fusion, OccludedSensorsAreLeftOut) {
  const std::vector<std::optional<Covariance>> with_gap{diag2(2.0, 1.0), std::nullopt};
  EXPECT_NEAR(fused_visibility(with_gap, MatrixNorm::kSpectral), 0.5, 1e-12);
  const std::vector<std::optional<Covariance>> nobody{std::nullopt, std::nullopt};
  EXPECT_FALSE(fuse_covariances(nobody).has_value());
  EXPECT_EQ(fused_visibility(nobody, MatrixNorm::kSpectral), 0.0);
}

}  // namespace
}  // namespace argus

namespace argus {
namespace {

TEST(Fusion, InformationPathAgreesWithCovariancePath) {
  Covariance a(2, 2), b(2, 2);
  a << 3.0, 0.5, 0.5, 1.0;
  b << 1.0, -0.2, -0.2, 2.0;
  const std::vector<std::optional<Covariance>> rs{a, b, std::nullopt};
  const std::vector<std::optional<Covariance>> infos{Covariance(a.inverse()), Covariance(b.inverse()), std::nullopt};
  for (MatrixNorm norm : {MatrixNorm::kSpectral, MatrixNorm::kFrobenius})
    EXPECT_NEAR(fused_visibility_of_information(infos, norm), fused_visibility(rs, norm), 1e-12);
}

}  // namespace
}  // namespace argus
