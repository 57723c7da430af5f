#include "argus/models/camera.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>

namespace argus {
namespace {

// A camera at distance d from a marker at the origin facing +y, seen from bearing theta off
// the normal, its axis pointed straight at the marker.
SensorPose looking_at_origin(double distance, double bearing) {
  const Vec3 position(distance * std::sin(bearing), distance * std::cos(bearing), 0.0);
  return {position, std::atan2(-position.y(), -position.x()), 0.0};
}

const Target kMarker(Vec3::Zero(), Vec3::UnitY());

TEST(Camera, VarianceGrowsWithDistance) {
  const CameraModel cam(CameraParams{}, 2);
  double previous = std::numeric_limits<double>::infinity();
  for (double d : {0.1, 0.2, 0.3, 0.5, 0.8}) {
    const double v = cam.visibility(looking_at_origin(d, kPi / 6), kMarker, MatrixNorm::kSpectral);
    EXPECT_LT(v, previous) << d;
    previous = v;
  }
  // At d0 and theta*, on the axis, f = 1: depth variance 4 * 4e-8, so v = 1 / 1.6e-7.
  EXPECT_NEAR(cam.visibility(looking_at_origin(0.3, kPi / 6), kMarker, MatrixNorm::kSpectral), 1.0 / 1.6e-7, 1.0);
}

TEST(Camera, BestBearingIsBetween20And40DegreesFromTheNormal) {
  const CameraModel cam(CameraParams{}, 2);
  double best_bearing = 0.0, best = 0.0;
  for (int deg = 0; deg < 75; ++deg) {
    const double v = cam.visibility(looking_at_origin(0.3, deg * kPi / 180), kMarker, MatrixNorm::kSpectral);
    if (v > best) {
      best = v;
      best_bearing = deg;
    }
  }
  EXPECT_GE(best_bearing, 20);
  EXPECT_LE(best_bearing, 40);
  EXPECT_EQ(cam.visibility(looking_at_origin(0.3, 80 * kPi / 180), kMarker, MatrixNorm::kSpectral), 0.0);  // too oblique
}

TEST(Camera, TargetOutsideTheFieldOfViewIsNotSeen) {
  const CameraModel cam(CameraParams{}, 2);
  SensorPose pose = looking_at_origin(0.3, kPi / 6);
  const double on_axis = cam.visibility(pose, kMarker, MatrixNorm::kSpectral);
  pose.alpha += 0.2;  // inside the 30 deg half field of view, off the axis: worse
  EXPECT_LT(cam.visibility(pose, kMarker, MatrixNorm::kSpectral), on_axis);
  EXPECT_GT(cam.visibility(pose, kMarker, MatrixNorm::kSpectral), 0.0);
  pose.alpha += 0.4;  // 0.6 rad > fov
  EXPECT_EQ(cam.visibility(pose, kMarker, MatrixNorm::kSpectral), 0.0);
  EXPECT_FALSE(cam.covariance(pose, kMarker).has_value());
  EXPECT_TRUE(std::isinf(cam.normal_variance(pose, kMarker)));
}

TEST(Camera, DepthVarianceLiesAlongTheLineOfSight) {
  for (int dimension : {2, 3}) {
    const CameraModel cam(CameraParams{}, dimension);
    const SensorPose pose = looking_at_origin(0.4, 0.4);
    const Covariance r = *cam.covariance(pose, kMarker);
    const VecN los = (kMarker.position - pose.position).normalized().head(dimension);
    const double along = los.dot(r * los);
    EXPECT_NEAR(along, cam.params().depth_ratio * r.trace() / (cam.params().depth_ratio + dimension - 1), 1e-15);
    EXPECT_TRUE((r * *cam.information(pose, kMarker)).isApprox(Covariance::Identity(dimension, dimension), 1e-9));
    for (MatrixNorm norm : {MatrixNorm::kSpectral, MatrixNorm::kFrobenius})
      EXPECT_NEAR(cam.visibility(pose, kMarker, norm), 1.0 / covariance_norm(r, norm), 1e-6 / covariance_norm(r, norm));
  }
}

TEST(Camera, RejectsBadParameters) {
  CameraParams p;
  p.depth_ratio = 0.5;
  EXPECT_NE(p.violation().find("depth_ratio"), std::string::npos);
  EXPECT_THROW(CameraModel(p, 2), ArgusError);
  p = CameraParams{};
  p.max_bearing = 0.1;  // below best_bearing
  EXPECT_NE(p.violation().find("max_bearing"), std::string::npos);
}

}  // namespace
}  // namespace argus
