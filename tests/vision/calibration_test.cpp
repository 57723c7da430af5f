// Calibration from rendered checkerboards against the pinhole that rendered them, and the camera
// model's fit against a survey whose truth is known.

#include "argus/vision/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace argus {
namespace {

std::vector<cv::Mat> board_images(const PinholeCamera& camera, const CheckerBoard& board, int views) {
  std::vector<cv::Mat> images;
  RenderOptions options;
  for (const Eigen::Isometry3d& view : calibration_views(camera, board, views, 3)) {
    options.seed = images.size() + 1;
    images.push_back(render_checkerboard(camera, board, view, options));
  }
  return images;
}

// 20 noisy, blurred views of a 9 x 6 board through a lens with barrel distortion and an
// off-centre principal point: the intrinsics within 0.3 % and 1.5 px, k1 within 0.02,
// reprojection error a tenth of a pixel.
TEST(Calibration, RecoversTheCameraThatRenderedTheBoard) {
  PinholeCamera truth;
  truth.fx = 620.0;
  truth.fy = 615.0;
  truth.cx = 330.0;
  truth.cy = 236.0;
  truth.distortion = {-0.12, 0.0, 0.0, 0.0, 0.0};
  const CheckerBoard board;
  const Calibration c = calibrate_camera(board_images(truth, board, 20), board);
  EXPECT_EQ(c.views_used, 20);
  EXPECT_LT(c.reprojection_rms, 0.2);
  EXPECT_NEAR(c.camera.fx, truth.fx, 0.003 * truth.fx);
  EXPECT_NEAR(c.camera.fy, truth.fy, 0.003 * truth.fy);
  EXPECT_NEAR(c.camera.cx, truth.cx, 1.5);
  EXPECT_NEAR(c.camera.cy, truth.cy, 1.5);
  EXPECT_NEAR(c.camera.distortion[0], truth.distortion[0], 0.02);
}

TEST(Calibration, TooFewBoardsIsAClearError) {
  const PinholeCamera camera;
  const CheckerBoard board;
  const std::vector<cv::Mat> blank(4, cv::Mat(camera.height, camera.width, CV_8UC1, cv::Scalar(128)));
  try {
    calibrate_camera(blank, board);
    FAIL() << "calibrated from blank images";
  } catch (const ArgusError& e) {
    EXPECT_NE(std::string(e.what()).find("found in 0 of 4 images; at least 3 are needed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(calibrate_camera({}, board), ArgusError);
  EXPECT_THROW(calibrate_camera({cv::Mat(10, 10, CV_32F)}, board), ArgusError);
}

// A survey whose errors are exactly a camera model's (constants on the fit's grid): the fit gives
// those constants back and follows the survey exactly.
TEST(CameraModelFit, RecoversTheConstantsOfTheModelThatMadeTheSurvey) {
  CameraParams truth;
  truth.position_variance = 3e-9;
  truth.depth_ratio = 50.0;
  truth.normal_variance = 2e-4;
  truth.distance_exponent = 3.0;
  truth.best_bearing = 25.0 * kPi / 180.0;
  truth.bearing_gain = 2.0;
  truth.axis_gain = 4.0;
  const CameraModel model(truth, 3);
  std::vector<PipelineSample> survey;
  for (double d : {0.2, 0.4, 0.7})
    for (double theta_deg : {0.0, 20.0, 40.0, 60.0})
      for (double phi_deg : {0.0, 15.0}) {
        PipelineSample s;
        s.geometry = {d, theta_deg * kPi / 180.0, phi_deg * kPi / 180.0, Vec3::UnitX()};
        const double f = model.variance_factor(s.geometry);
        s.errors = {std::sqrt(truth.position_variance * f), std::sqrt(truth.depth_ratio * truth.position_variance * f),
                    std::sqrt(truth.normal_variance * f), 10};
        survey.push_back(s);
      }
  survey.push_back({CameraGeometry{0.9, 0.0, 0.0, Vec3::UnitX()}, PipelineErrors{}});  // not measured: left out
  const CameraModelFit fit = fit_camera_model(survey, CameraParams{});
  EXPECT_NEAR(fit.params.position_variance / truth.position_variance, 1.0, 1e-6);
  EXPECT_NEAR(fit.params.depth_ratio / truth.depth_ratio, 1.0, 1e-6);
  EXPECT_NEAR(fit.params.normal_variance / truth.normal_variance, 1.0, 1e-6);
  EXPECT_NEAR(fit.params.distance_exponent, truth.distance_exponent, 1e-6);
  EXPECT_NEAR(fit.params.best_bearing, truth.best_bearing, 1e-9);
  EXPECT_EQ(fit.params.bearing_gain, truth.bearing_gain);
  EXPECT_EQ(fit.params.axis_gain, truth.axis_gain);
  EXPECT_LT(fit.depth_log_rms, 1e-6);
  EXPECT_TRUE(fit.params.violation().empty()) << fit.params.violation();
}

}  // namespace
}  // namespace argus
