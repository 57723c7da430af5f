#include "argus/vision/calibration.hpp"

#include "pixel_noise.hpp"

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace argus {

namespace {

constexpr int kFine = 4, kShift = 8;  // supersampling of the checkerboard, fixed-point bits of fillPoly

// The outline of the board-plane rectangle [x0, x1] x [y0, y1], eight points per side (so that
// lens distortion bends its sides), in the board's frame.
std::vector<cv::Point3d> outline(double x0, double y0, double x1, double y1) {
  constexpr int kPerSide = 8;
  const double corners[5][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
  std::vector<cv::Point3d> out;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < kPerSide; ++i) {
      const double t = static_cast<double>(i) / kPerSide;
      out.emplace_back(corners[side][0] + t * (corners[side + 1][0] - corners[side][0]),
                       corners[side][1] + t * (corners[side + 1][1] - corners[side][1]), 0.0);
    }
  return out;
}

// `polygon` (board frame) projected into the fine canvas, in fillPoly's fixed point.
std::vector<cv::Point> on_fine_canvas(const PinholeCamera& camera, const Eigen::Isometry3d& board_to_camera,
                                      const std::vector<cv::Point3d>& polygon) {
  std::vector<cv::Point3d> in_camera;
  for (const cv::Point3d& p : polygon) {
    const Eigen::Vector3d c = board_to_camera * Eigen::Vector3d(p.x, p.y, p.z);
    if (!(c.z() > 1e-3)) throw ArgusError("checkerboard: the board reaches behind the camera");
    in_camera.emplace_back(c.x(), c.y(), c.z());
  }
  std::vector<cv::Point2d> projected;
  cv::projectPoints(in_camera, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(camera), distortion_coefficients(camera),
                    projected);
  std::vector<cv::Point> fine;
  for (const cv::Point2d& p : projected)
    fine.emplace_back(cvRound(((p.x + 0.5) * kFine - 0.5) * (1 << kShift)), cvRound(((p.y + 0.5) * kFine - 0.5) * (1 << kShift)));
  return fine;
}

// The board's outer rectangle (one square of margin around the squares) in its frame.
std::vector<cv::Point3d> board_outline(const CheckerBoard& board) {
  const double s = board.square;
  return outline(-2 * s, -2 * s, (board.columns + 1) * s, (board.rows + 1) * s);
}

}  // namespace

cv::Mat render_checkerboard(const PinholeCamera& camera, const CheckerBoard& board,
                            const Eigen::Isometry3d& board_to_camera, const RenderOptions& options) {
  if (const auto why = camera.violation(); !why.empty()) throw ArgusError("pinhole camera: " + why);
  constexpr int kScene = 120, kBoard = 215, kDark = 30;
  cv::Mat fine(camera.height * kFine, camera.width * kFine, CV_8UC1, cv::Scalar(kScene));
  auto fill = [&](const std::vector<cv::Point3d>& polygon, int grey) {
    cv::fillPoly(fine, std::vector<std::vector<cv::Point>>{on_fine_canvas(camera, board_to_camera, polygon)},
                 cv::Scalar(grey), cv::LINE_8, kShift);
  };
  fill(board_outline(board), kBoard);
  const double s = board.square;
  // Squares (i, j) from -1: the inner corners are where four squares meet.
  for (int j = -1; j < board.rows; ++j)
    for (int i = -1; i < board.columns; ++i)
      if ((i + j) % 2 == 0) fill(outline(i * s, j * s, (i + 1) * s, (j + 1) * s), kDark);
  cv::Mat image;
  cv::resize(fine, image, cv::Size(camera.width, camera.height), 0, 0, cv::INTER_AREA);
  if (options.blur_sigma > 0.0) cv::GaussianBlur(image, image, cv::Size(0, 0), options.blur_sigma);
  if (options.noise_sigma > 0.0) add_pixel_noise(image, options.noise_sigma, options.seed);
  return image;
}

std::vector<Eigen::Isometry3d> calibration_views(const PinholeCamera& camera, const CheckerBoard& board, int count,
                                                 std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(engine); };
  const double s = board.square;
  const Eigen::Vector3d middle(0.5 * (board.columns - 1) * s, 0.5 * (board.rows - 1) * s, 0.0);
  constexpr double kTilt = 40.0 * kPi / 180.0, kTurn = 30.0 * kPi / 180.0, kSteepest = 45.0 * kPi / 180.0;
  constexpr int kMargin = 10;  // px between the board and the image border
  std::vector<Eigen::Isometry3d> views;
  for (int attempt = 0; static_cast<int>(views.size()) < count; ++attempt) {
    if (attempt > 1000 * count) throw ArgusError("checkerboard: the board does not fit in the camera's view");
    const double distance = between(0.3, 0.6);
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(between(-kTurn, kTurn), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(between(-kTilt, kTilt), Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(between(-kTilt, kTilt), Eigen::Vector3d::UnitY()))
                                     .toRotationMatrix();
    const Eigen::Vector3d centre(between(-0.15, 0.15) * distance, between(-0.1, 0.1) * distance, distance);
    // Steeper than 45 degrees, findChessboardCorners often fails, and slowly (seconds a view).
    if (std::abs(turn(2, 2)) < std::cos(kSteepest)) continue;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = turn;
    pose.translation() = centre - turn * middle;
    bool in_view = true;
    for (const cv::Point3d& p : board_outline(board)) {
      const Eigen::Vector3d c = pose * Eigen::Vector3d(p.x, p.y, p.z);
      const double u = camera.fx * c.x() / c.z() + camera.cx, v = camera.fy * c.y() / c.z() + camera.cy;
      in_view = in_view && c.z() > 0.05 && u > kMargin && v > kMargin && u < camera.width - kMargin &&
                v < camera.height - kMargin;
    }
    if (in_view) views.push_back(pose);
  }
  return views;
}

Calibration calibrate_camera(const std::vector<cv::Mat>& images, const CheckerBoard& board) {
  if (images.empty()) throw ArgusError("calibration: no images");
  const cv::Size size = images.front().size(), pattern(board.columns, board.rows);
  std::vector<cv::Point3f> grid;
  for (int j = 0; j < board.rows; ++j)
    for (int i = 0; i < board.columns; ++i)
      grid.emplace_back(static_cast<float>(i * board.square), static_cast<float>(j * board.square), 0.0f);
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  for (const cv::Mat& image : images) {
    if (image.empty() || image.type() != CV_8UC1 || image.size() != size)
      throw ArgusError("calibration: every image must be 8-bit grey and of one size");
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(image, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
      continue;
    cv::cornerSubPix(image, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
    object_points.push_back(grid);
    image_points.push_back(std::move(corners));
  }
  if (object_points.size() < 3)
    throw ArgusError("calibration: the whole board was found in " + std::to_string(object_points.size()) + " of " +
                     std::to_string(images.size()) + " images; at least 3 are needed");
  cv::Mat k, distortion;
  std::vector<cv::Mat> rotations, translations;
  Calibration out;
  // k3 stays 0: from a few dozen views of a board that fills part of the image, k2 and k3 trade
  // off against each other and come out large with opposite signs (we saw k3 = -4.5 for a lens
  // without distortion). Wide-angle lenses that need k3 need views reaching the image corners.
  out.reprojection_rms = cv::calibrateCamera(object_points, image_points, size, k, distortion, rotations, translations,
                                             cv::CALIB_FIX_K3);
  out.views_used = static_cast<int>(object_points.size());
  out.camera.width = size.width;
  out.camera.height = size.height;
  out.camera.fx = k.at<double>(0, 0);
  out.camera.fy = k.at<double>(1, 1);
  out.camera.cx = k.at<double>(0, 2);
  out.camera.cy = k.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) out.camera.distortion[static_cast<size_t>(i)] = distortion.at<double>(0, i);
  return out;
}

std::vector<PipelineSample> survey_pipeline(const PinholeCamera& camera, double marker_radius,
                                            const std::vector<double>& distances, const std::vector<double>& bearings,
                                            const std::vector<double>& off_axes, int runs, std::uint64_t seed) {
  std::vector<PipelineSample> survey;
  for (double d : distances)
    for (double theta : bearings)
      for (double phi : off_axes)
        survey.push_back({CameraGeometry{d, theta, phi, Vec3::UnitX()},
                          pipeline_errors(camera, marker_radius, d, theta, phi, runs, seed)});
  return survey;
}

namespace {

// The log-variance observations of a survey: ln(sigma^2) of each kind, with the sample's geometry.
struct Observation {
  const CameraGeometry* geometry;
  int kind;  // 0 lateral, 1 depth, 2 normal
  double log_variance;
};

std::vector<Observation> observations_of(const std::vector<PipelineSample>& survey) {
  std::vector<Observation> out;
  for (const PipelineSample& s : survey) {
    if (s.errors.measured == 0) continue;
    const double sigma[3] = {s.errors.lateral, s.errors.depth, s.errors.normal};
    for (int kind = 0; kind < 3; ++kind)
      if (sigma[kind] > 0.0) out.push_back({&s.geometry, kind, 2.0 * std::log(sigma[kind])});
  }
  return out;
}

// ln f(d, theta, phi) less its distance term: the shape terms of the grid point.
double shape_term(const CameraGeometry& g, double best_bearing, double bearing_gain, double axis_gain) {
  const double off = g.bearing - best_bearing;
  return std::log1p(bearing_gain * off * off) + std::log1p(axis_gain * g.off_axis * g.off_axis);
}

}  // namespace

namespace {

// The shape constants the fit tries: every (best_bearing, bearing_gain, axis_gain) of a grid.
struct Shape {
  double best_bearing, bearing_gain, axis_gain;
};

std::vector<Shape> shape_grid() {
  std::vector<Shape> grid;
  for (int degrees = 0; degrees <= 60; degrees += 5)
    for (double bearing_gain : {0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0})
      for (double axis_gain : {0.0, 1.0, 2.0, 4.0, 8.0, 16.0}) grid.push_back({degrees * kPi / 180.0, bearing_gain, axis_gain});
  return grid;
}

// The fit for one shape, in closed form: least squares for ln(position_variance), ln(the depth
// variance at d0 and theta*), ln(normal_variance) and p; `cost` is the squared residual.
CameraModelFit fit_for_shape(const std::vector<Observation>& obs, const Shape& shape, const CameraParams& start,
                             double& cost) {
  const auto n = static_cast<long>(obs.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, 4);
  Eigen::VectorXd y(n);
  for (long r = 0; r < n; ++r) {
    const Observation& o = obs[static_cast<size_t>(r)];
    a(r, o.kind) = 1.0;
    a(r, 3) = std::log(o.geometry->distance / start.reference_distance);
    y(r) = o.log_variance - shape_term(*o.geometry, shape.best_bearing, shape.bearing_gain, shape.axis_gain);
  }
  const Eigen::Vector4d x = a.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd residual = a * x - y;
  cost = residual.squaredNorm();
  CameraModelFit fit;
  fit.params = start;
  fit.params.position_variance = std::exp(x(0));
  fit.params.depth_ratio = std::exp(x(1) - x(0));
  fit.params.normal_variance = std::exp(x(2));
  fit.params.distance_exponent = x(3);
  fit.params.best_bearing = shape.best_bearing;
  fit.params.bearing_gain = shape.bearing_gain;
  fit.params.axis_gain = shape.axis_gain;
  double sums[3] = {0, 0, 0};
  int counts[3] = {0, 0, 0};
  for (long r = 0; r < n; ++r) {
    const double in_log_sigma = 0.5 * residual(r);
    sums[obs[static_cast<size_t>(r)].kind] += in_log_sigma * in_log_sigma;
    ++counts[obs[static_cast<size_t>(r)].kind];
  }
  auto rms = [&](int kind) { return counts[kind] ? std::sqrt(sums[kind] / counts[kind]) : 0.0; };
  fit.lateral_log_rms = rms(0);
  fit.depth_log_rms = rms(1);
  fit.normal_log_rms = rms(2);
  return fit;
}

}  // namespace

CameraModelFit fit_camera_model(const std::vector<PipelineSample>& survey, const CameraParams& start) {
  const std::vector<Observation> obs = observations_of(survey);
  if (obs.size() < 4) throw ArgusError("camera model fit: fewer than four measured errors in the survey");
  CameraModelFit best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const Shape& shape : shape_grid()) {
    double cost = 0.0;
    CameraModelFit fit = fit_for_shape(obs, shape, start, cost);
    if (cost < best_cost) {
      best_cost = cost;
      best = fit;
    }
  }
  return best;
}

}  // namespace argus
