#pragma once
// Calibrating a camera and fitting the parametric camera model to the image pipeline.
//
// Calibration as a vision engineer does it: views of a checkerboard (rendered here through a
// known pinhole, so the result can be checked against the truth), its inner corners found and
// refined to sub-pixel (OpenCV findChessboardCorners, cornerSubPix), and calibrateCamera's
// intrinsics, distortion and root-mean-square reprojection error.
//
// The fit: the camera model's variance surface (models/camera.hpp) against the pipeline's
// measured errors over distance, bearing and off-axis angle (pipeline_errors): which constants
// make the model state what the images deliver, and how far the model's shape is from it.

#include "argus/models/camera.hpp"
#include "argus/vision/marker_image.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace argus {

struct CheckerBoard {
  int columns = 9, rows = 6;  // inner corners
  double square = 0.02;       // m
};

// The board's view from a camera at the origin (camera frame: z forward): the board's plane is
// its local z = 0, its first inner corner at the local origin, placed by `board_to_camera`.
// Dark squares on a light board with a one-square margin, over a mid-grey scene; blur and noise
// as RenderOptions (obstacles are not read).
cv::Mat render_checkerboard(const PinholeCamera& camera, const CheckerBoard& board,
                            const Eigen::Isometry3d& board_to_camera, const RenderOptions& options = {});

// `count` poses of the board a calibration would use: 0.3-0.6 m away, tilted up to 40 degrees
// about both in-plane axes (its normal at most 45 degrees from the optical axis), turned about
// its normal, and wholly in the camera's view.
std::vector<Eigen::Isometry3d> calibration_views(const PinholeCamera& camera, const CheckerBoard& board, int count,
                                                 std::uint64_t seed);

struct Calibration {
  PinholeCamera camera;           // the estimate (resolution as given)
  double reprojection_rms = 0.0;  // px, over every corner of every view used
  int views_used = 0;             // views whose corners were all found
};

// Calibrates from checkerboard images of one camera (8-bit grey, all of one size): fx, fy, cx,
// cy, k1, k2, p1, p2 (k3 is held at 0). Throws ArgusError when fewer than three views show the
// whole board.
Calibration calibrate_camera(const std::vector<cv::Mat>& images, const CheckerBoard& board);

// One cell of the survey: the geometry and the pipeline's errors there.
struct PipelineSample {
  CameraGeometry geometry;
  PipelineErrors errors;
};

// The pipeline's errors over every (distance, bearing, off-axis) combination.
std::vector<PipelineSample> survey_pipeline(const PinholeCamera& camera, double marker_radius,
                                            const std::vector<double>& distances, const std::vector<double>& bearings,
                                            const std::vector<double>& off_axes, int runs, std::uint64_t seed);

// The model's constants fitted to a survey, and how well the fitted shape follows it.
struct CameraModelFit {
  CameraParams params;
  double lateral_log_rms = 0.0;  // RMS of ln(model sigma / pipeline sigma), lateral
  double depth_log_rms = 0.0;    // the same along the line of sight
  double normal_log_rms = 0.0;   // the same for the surface normal
};

// Least squares in the logarithm of the variances (every sample weighs alike whatever its
// size): position_variance, depth_ratio, normal_variance and distance_exponent in closed form
// for each (best_bearing, bearing_gain, axis_gain) of a grid, the best of the grid kept; the
// other constants (reference distance, field of view, cut-off) stay `start`'s. Samples the
// pipeline did not measure are left out.
CameraModelFit fit_camera_model(const std::vector<PipelineSample>& survey, const CameraParams& start);

}  // namespace argus
