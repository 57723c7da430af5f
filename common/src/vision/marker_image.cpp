#include "argus/vision/marker_image.hpp"

#include "pixel_noise.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace argus {

cv::Matx33d camera_matrix(const PinholeCamera& c) { return {c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0}; }

cv::Mat distortion_coefficients(const PinholeCamera& c) { return cv::Mat(c.distortion, true).reshape(1, 1); }

Eigen::Matrix3d camera_axes(const SensorPose& pose) {
  const Eigen::Matrix3d head = head_frame(pose.alpha, pose.beta);
  Eigen::Matrix3d axes;
  axes.col(0) = -head.col(1);
  axes.col(1) = -head.col(2);
  axes.col(2) = head.col(0);
  return axes;
}

namespace {

void require_usable(const PinholeCamera& camera) {
  if (const auto why = camera.violation(); !why.empty()) throw ArgusError("pinhole camera: " + why);
}

// Points of the marker's rim in the camera frame.
std::vector<cv::Point3d> rim_in_camera(const SensorPose& pose, const Marker& marker, int count) {
  const Eigen::Matrix3d axes = camera_axes(pose);
  const Vec3 n = marker.target.normal.normalized();
  const Vec3 a = n.unitOrthogonal(), b = n.cross(a);
  std::vector<cv::Point3d> rim;
  rim.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double t = 2.0 * M_PI * i / count;
    const Vec3 world = marker.target.position + marker.radius * (std::cos(t) * a + std::sin(t) * b);
    const Vec3 c = axes.transpose() * (world - pose.position);
    rim.emplace_back(c.x(), c.y(), c.z());
  }
  return rim;
}

Eigen::Matrix3d conic_of(const cv::RotatedRect& box) {
  // ((R^T (p - c)).x / a)^2 + ((R^T (p - c)).y / b)^2 = 1 as p^T C p = 0, p = (u, v, 1).
  const double a = 0.5 * box.size.width, b = 0.5 * box.size.height;
  const double t = box.angle * M_PI / 180.0;
  Eigen::Matrix3d to_axes = Eigen::Matrix3d::Identity();  // p -> (x', y', 1)
  to_axes.topLeftCorner<2, 2>() << std::cos(t), std::sin(t), -std::sin(t), std::cos(t);
  to_axes.topRightCorner<2, 1>() = -to_axes.topLeftCorner<2, 2>() * Eigen::Vector2d(box.center.x, box.center.y);
  const Eigen::Matrix3d unit = Eigen::Vector3d(1.0 / (a * a), 1.0 / (b * b), -1.0).asDiagonal();
  return to_axes.transpose() * unit * to_axes;
}

// The circle the plane n.X = 1 cuts from the cone X^T Q X = 0: centre and radius.
std::pair<Vec3, double> section(const Eigen::Matrix3d& q, const Vec3& n) {
  const Vec3 a = n.unitOrthogonal(), b = n.cross(a);
  Eigen::Matrix2d m;
  m << a.dot(q * a), a.dot(q * b), b.dot(q * a), b.dot(q * b);
  const Eigen::Vector2d linear(a.dot(q * n), b.dot(q * n));
  const double constant = n.dot(q * n);
  const Eigen::Vector2d centre = -m.inverse() * linear;
  const double mu = 0.5 * m.trace();  // m = mu I for a circular section
  const double r2 = (linear.dot(m.inverse() * linear) - constant) / mu;
  return {n + centre.x() * a + centre.y() * b, std::sqrt(std::max(r2, 0.0))};
}

// The marker's blob: the largest dark region (Otsu) that does not touch the border, with the
// grey levels of the marker and of its surround, from pixels well inside and well outside it.
struct Blob {
  std::vector<cv::Point> contour;
  cv::Rect box;
  double inside = 0.0, outside = 0.0;
};

std::optional<Blob> darkest_blob(const cv::Mat& grey) {
  cv::Mat dark;
  const double level = cv::threshold(grey, dark, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  double low = 0.0, high = 0.0;
  cv::minMaxLoc(grey, &low, &high);
  if (high - low < 40.0 || level <= low || level >= high) return std::nullopt;  // no contrast: nothing in view
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(dark, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  Blob blob;
  double best_area = 0.0;
  for (auto& contour : contours) {
    const cv::Rect box = cv::boundingRect(contour);
    const bool touches_border = box.x <= 3 || box.y <= 3 || box.x + box.width >= grey.cols - 3 ||
                                box.y + box.height >= grey.rows - 3;
    const double area = cv::contourArea(contour);
    if (touches_border || contour.size() < 20 || area <= best_area) continue;
    blob.contour = contour;
    blob.box = box;
    best_area = area;
  }
  if (blob.contour.empty()) return std::nullopt;
  // The grey levels well inside and well outside, in the blob's neighbourhood only.
  const cv::Rect near = cv::Rect(blob.box.x - 16, blob.box.y - 16, blob.box.width + 32, blob.box.height + 32) &
                        cv::Rect(0, 0, grey.cols, grey.rows);
  cv::Mat mask = cv::Mat::zeros(near.size(), CV_8U);
  cv::drawContours(mask, std::vector<std::vector<cv::Point>>{blob.contour}, 0, cv::Scalar(255), cv::FILLED,
                   cv::LINE_8, cv::noArray(), 0, -near.tl());
  cv::Mat inner, outer, ring;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7));
  cv::erode(mask, inner, kernel);
  cv::dilate(mask, outer, kernel, cv::Point(-1, -1), 2);
  cv::dilate(mask, ring, kernel);
  ring = outer - ring;
  if (cv::countNonZero(inner) == 0 || cv::countNonZero(ring) == 0) return std::nullopt;  // too small to measure
  blob.inside = cv::mean(grey(near), inner)[0];
  blob.outside = cv::mean(grey(near), ring)[0];
  return blob;
}

// Sub-pixel edge: where the grey level crosses half-way between the marker's and the
// surround's, interpolated between each contour pixel and its outer 4-neighbours. Why not the
// contour itself: Otsu's threshold need not sit half-way, and the contour runs through pixel
// centres, so the disc would come out up to a pixel too large or small, which at 15 px radius
// is 7 % of the distance.
std::vector<cv::Point2d> edge_points(const cv::Mat& grey, const Blob& blob) {
  const double mid = 0.5 * (blob.inside + blob.outside);
  std::vector<cv::Point2d> edge;
  edge.reserve(blob.contour.size());
  auto level = [&](int x, int y) { return static_cast<double>(grey.at<std::uint8_t>(y, x)); };
  // Re-walk the boundary at the half-way level: every pixel darker than `mid` next to one
  // that is not, within the blob's box (a margin for the blur).
  const cv::Rect area = (blob.box + cv::Size(8, 8)) - cv::Point(4, 4);
  const cv::Rect image(0, 0, grey.cols, grey.rows);
  const cv::Rect roi = area & image;
  const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int y = roi.y + 1; y < roi.y + roi.height - 1; ++y) {
    for (int x = roi.x + 1; x < roi.x + roi.width - 1; ++x) {
      const double here = level(x, y);
      if (here >= mid) continue;
      for (const auto& s : steps) {
        const double there = level(x + s[0], y + s[1]);
        if (there < mid) continue;
        const double t = (mid - here) / (there - here);
        edge.emplace_back(x + t * s[0], y + t * s[1]);
      }
    }
  }
  return edge;
}

// Fills the polygon with each pixel's grey level weighted by the share of its area inside, by
// drawing the polygon's bounding box four times finer and averaging it down. OpenCV's LINE_AA
// fill draws an anti-aliased outline around the filled interior, which makes a disc half a
// pixel wider on every side: a 15 px marker would read 7 % nearer than it is.
// Returns the box drawn in (empty when the polygon lies outside the image).
cv::Rect fill_exact(cv::Mat& image, const std::vector<cv::Point2d>& polygon, int foreground, int background) {
  constexpr int kFine = 4, kShift = 8;
  cv::Rect2d bounds = cv::boundingRect(std::vector<cv::Point2f>(polygon.begin(), polygon.end()));
  const cv::Rect box = cv::Rect(cvFloor(bounds.x) - 1, cvFloor(bounds.y) - 1, cvCeil(bounds.width) + 3,
                                cvCeil(bounds.height) + 3) & cv::Rect(0, 0, image.cols, image.rows);
  if (box.empty()) return box;
  cv::Mat fine(box.height * kFine, box.width * kFine, CV_8UC1, cv::Scalar(background));
  std::vector<cv::Point> vertices;
  vertices.reserve(polygon.size());
  // Pixel centres are at integers: the fine pixel (i, j) covers [i/4 - 1/8 ... ) of the coarse one.
  for (const cv::Point2d& p : polygon) {
    const double fx = (p.x - box.x + 0.5) * kFine - 0.5, fy = (p.y - box.y + 0.5) * kFine - 0.5;
    vertices.emplace_back(cvRound(fx * (1 << kShift)), cvRound(fy * (1 << kShift)));
  }
  cv::fillPoly(fine, std::vector<std::vector<cv::Point>>{vertices}, cv::Scalar(foreground), cv::LINE_8, kShift);
  cv::Mat coarse;
  cv::resize(fine, coarse, box.size(), 0, 0, cv::INTER_AREA);
  coarse.copyTo(image(box));
  return box;
}

// Where the pixel at (u, v) of the camera at `pose` sees the marker's plane (world frame), or
// nothing when its ray runs parallel to the plane or away from it.
std::optional<Vec3> on_marker_plane(const Vec3& ray_in_camera, const Eigen::Matrix3d& axes, const Vec3& eye,
                                    const Marker& marker) {
  const Vec3 ray = axes * ray_in_camera;
  const Vec3 n = marker.target.normal.normalized();
  const double facing = n.dot(ray);
  if (std::abs(facing) < 1e-12) return std::nullopt;
  const double t = n.dot(marker.target.position - eye) / facing;
  if (!(t > 0.0)) return std::nullopt;
  return eye + t * ray;
}

// Paints over, in the surround's grey, every pixel of `box` whose ray meets the marker behind
// an obstacle: the obstacles' shadows on the marker as the camera sees them. Pixel centres are
// tested (the shadow's edge is not anti-aliased: the detector refuses a cut disc anyway).
void hide_behind_obstacles(cv::Mat& image, const cv::Rect& box, const PinholeCamera& camera, const SensorPose& pose,
                           const Marker& marker, const RenderOptions& options) {
  if (options.obstacles.empty() || box.empty()) return;
  std::vector<cv::Point2d> pixels, ideal;
  pixels.reserve(static_cast<size_t>(box.area()));
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) pixels.emplace_back(x, y);
  cv::undistortPoints(pixels, ideal, camera_matrix(camera), distortion_coefficients(camera));  // normalised coordinates
  const Eigen::Matrix3d axes = camera_axes(pose);
  const double reach = 1.5 * marker.radius;  // the blurred rim included
  for (size_t i = 0; i < pixels.size(); ++i) {
    const auto seen = on_marker_plane(Vec3(ideal[i].x, ideal[i].y, 1.0), axes, pose.position, marker);
    if (!seen || (*seen - marker.target.position).norm() > reach) continue;
    if (any_occludes(options.obstacles, pose.position, *seen, 3))
      image.at<std::uint8_t>(cvRound(pixels[i].y), cvRound(pixels[i].x)) = static_cast<std::uint8_t>(options.background);
  }
}

}  // namespace

cv::Mat render_marker(const PinholeCamera& camera, const SensorPose& pose, const Marker& marker,
                      const RenderOptions& options) {
  require_usable(camera);
  cv::Mat image(camera.height, camera.width, CV_8UC1, cv::Scalar(options.background));
  const Eigen::Matrix3d axes = camera_axes(pose);
  const Vec3 centre = axes.transpose() * (marker.target.position - pose.position);
  const Vec3 normal = axes.transpose() * marker.target.normal.normalized();
  const bool in_front = centre.z() > marker.radius;
  const bool facing = normal.dot(-centre) > 0.0;
  if (in_front && facing) {
    const std::vector<cv::Point3d> rim = rim_in_camera(pose, marker, 256);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(rim, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(camera), distortion_coefficients(camera), projected);
    const cv::Rect drawn = fill_exact(image, projected, options.foreground, options.background);
    hide_behind_obstacles(image, drawn, camera, pose, marker, options);
    // The background is uniform: blurring it changes nothing, so only the marker's box is blurred.
    if (options.blur_sigma > 0.0 && !drawn.empty()) {
      const int margin = cvCeil(4.0 * options.blur_sigma) + 1;
      const cv::Rect around = cv::Rect(drawn.x - margin, drawn.y - margin, drawn.width + 2 * margin,
                                       drawn.height + 2 * margin) & cv::Rect(0, 0, image.cols, image.rows);
      cv::Mat patch = image(around);
      cv::GaussianBlur(patch, patch, cv::Size(0, 0), options.blur_sigma, 0.0, cv::BORDER_REPLICATE);
    }
  }
  if (options.noise_sigma > 0.0) add_pixel_noise(image, options.noise_sigma, options.seed);
  return image;
}

namespace {

// True when the edge points lie on the fitted ellipse: at most 5 % of them more than a pixel
// from it (a whole marker's edge stays within a few tenths of a pixel at the default noise; a
// disc cut by an obstacle's shadow has its straight cut pixels away). The distance of a point
// from the conic is taken to first order, |x^T C x| / |grad|.
bool lies_on_ellipse(const Eigen::Matrix3d& conic, const std::vector<cv::Point2d>& points) {
  constexpr double kFarPx = 1.0, kMostFar = 0.05;
  size_t far = 0;
  for (const cv::Point2d& p : points) {
    const Vec3 x(p.x, p.y, 1.0);
    const Vec3 g = conic * x;
    const double gradient = 2.0 * std::hypot(g.x(), g.y());
    if (!(gradient > 0.0) || std::abs(x.dot(g)) / gradient > kFarPx) ++far;
  }
  return static_cast<double>(far) <= kMostFar * static_cast<double>(points.size());
}

}  // namespace

std::optional<ImageEllipse> detect_marker_ellipse(const PinholeCamera& camera, const cv::Mat& image) {
  require_usable(camera);
  if (image.empty()) throw ArgusError("marker image: the image is empty");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw ArgusError("marker image: expected 8-bit grey or BGR pixels (OpenCV type " + std::to_string(image.type()) + ")");
  if (image.cols != camera.width || image.rows != camera.height)
    throw ArgusError("marker image: " + std::to_string(image.cols) + " x " + std::to_string(image.rows) +
                     " px where the camera has " + std::to_string(camera.width) + " x " + std::to_string(camera.height));
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  const auto blob = darkest_blob(grey);
  if (!blob) return std::nullopt;
  std::vector<cv::Point2d> raw = edge_points(grey, *blob), ideal;
  if (raw.size() < 20) return std::nullopt;
  cv::undistortPoints(raw, ideal, camera_matrix(camera), distortion_coefficients(camera), cv::noArray(), camera_matrix(camera));
  std::vector<cv::Point2f> points(ideal.begin(), ideal.end());
  ImageEllipse out;
  out.box = cv::fitEllipse(points);
  out.conic = conic_of(out.box);
  out.contour_points = static_cast<int>(points.size());
  if (!lies_on_ellipse(out.conic, ideal)) return std::nullopt;
  return out;
}

std::vector<cv::Point2d> ellipse_outline(const PinholeCamera& camera, const ImageEllipse& ellipse) {
  std::vector<cv::Point2d> ideal;
  cv::ellipse2Poly(cv::Point2d(ellipse.box.center), cv::Size2d(0.5 * ellipse.box.size.width, 0.5 * ellipse.box.size.height),
                   static_cast<int>(std::lround(ellipse.box.angle)), 0, 360, 5, ideal);
  // Ideal pixels -> normalised rays -> the lens's distortion, as the camera images them.
  std::vector<cv::Point3d> rays;
  for (const cv::Point2d& p : ideal) rays.emplace_back((p.x - camera.cx) / camera.fx, (p.y - camera.cy) / camera.fy, 1.0);
  std::vector<cv::Point2d> outline;
  if (!rays.empty())
    cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(camera), distortion_coefficients(camera), outline);
  return outline;
}

std::array<CirclePose, 2> circle_poses_from_ellipse(const PinholeCamera& camera, const ImageEllipse& ellipse, double radius) {
  if (!(std::isfinite(radius) && radius > 0.0)) throw ArgusError("marker radius must be finite and > 0");
  Eigen::Matrix3d k;
  const cv::Matx33d m = camera_matrix(camera);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) k(r, c) = m(r, c);
  // The cone of rays through the rim, in the camera frame: X^T Q X = 0 with Q = K^T C K.
  Eigen::Matrix3d q = k.transpose() * ellipse.conic * k;
  q = 0.5 * (q + q.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(q);
  Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  Eigen::Matrix3d e = eigen.eigenvectors();
  if (lambda(1) < 0.0) {  // two negative: flip the sign so that two are positive
    lambda = -lambda.reverse().eval();
    e = e.rowwise().reverse().eval();
  }
  // Now lambda(0) < 0 < lambda(1) <= lambda(2): l1 >= l2 > 0 > l3 in the usual notation.
  const double l1 = lambda(2), l2 = lambda(1), l3 = lambda(0);
  const Vec3 e1 = e.col(2), e3 = e.col(0);
  const double along = std::sqrt(std::max((l1 - l2) / (l1 - l3), 0.0));
  const double across = std::sqrt(std::max((l2 - l3) / (l1 - l3), 0.0));
  std::array<CirclePose, 2> poses;
  for (int s = 0; s < 2; ++s) {
    Vec3 n = (s == 0 ? 1.0 : -1.0) * along * e1 + across * e3;
    if (n.z() < 0.0) n = -n;  // a plane n.X = 1 in front of the camera
    const auto [centre, unit_radius] = section(q, n);
    if (!(unit_radius > 0.0)) throw ArgusError("marker ellipse: the conic has no circular section");
    poses[static_cast<size_t>(s)].centre = (radius / unit_radius) * centre;
    poses[static_cast<size_t>(s)].normal = n.dot(-centre) > 0.0 ? n : Vec3(-n);
  }
  return poses;
}

Target marker_in_world(const PinholeCamera& camera, const SensorPose& pose, const ImageEllipse& ellipse, double radius,
                       const Vec3& expected_normal) {
  const Eigen::Matrix3d axes = camera_axes(pose);
  const std::array<CirclePose, 2> candidates = circle_poses_from_ellipse(camera, ellipse, radius);
  const Vec3 first = axes * candidates[0].normal, second = axes * candidates[1].normal;
  const bool take_first = first.dot(expected_normal) >= second.dot(expected_normal);
  const CirclePose& chosen = take_first ? candidates[0] : candidates[1];
  return Target(pose.position + axes * chosen.centre, take_first ? first : second);
}

std::optional<Target> measure_marker(const PinholeCamera& camera, const SensorPose& pose, const cv::Mat& image,
                                     double radius, const Vec3& expected_normal) {
  const auto ellipse = detect_marker_ellipse(camera, image);
  if (!ellipse) return std::nullopt;
  return marker_in_world(camera, pose, *ellipse, radius, expected_normal);
}

PipelineErrors pipeline_errors(const PinholeCamera& camera, double marker_radius, double distance, double bearing,
                               double off_axis, int runs, std::uint64_t seed) {
  const SensorPose origin{Vec3::Zero(), 0.0, 0.0};
  const Vec3 sight(std::cos(off_axis), std::sin(off_axis), 0.0);  // camera -> marker
  // The normal turned from the way back to the camera by `bearing`, away from the axis.
  const Vec3 normal = Eigen::AngleAxisd(bearing, Vec3::UnitZ()) * Vec3(-sight);
  const Marker marker{Target(distance * sight, normal), marker_radius};
  PipelineErrors out;
  double lateral2 = 0.0, depth2 = 0.0, normal2 = 0.0;
  for (int run = 0; run < runs; ++run) {
    RenderOptions options;
    options.seed = seed + static_cast<std::uint64_t>(run);
    const auto ellipse = detect_marker_ellipse(camera, render_marker(camera, origin, marker, options));
    if (!ellipse) continue;
    const Target seen = marker_in_world(camera, origin, *ellipse, marker_radius, normal);
    const Vec3 e = seen.position - marker.target.position;
    const double along = e.dot(sight);
    depth2 += along * along;
    lateral2 += (e - along * sight).squaredNorm() / 2.0;
    const double angle = std::acos(std::clamp(seen.normal.dot(normal), -1.0, 1.0));
    normal2 += angle * angle;
    ++out.measured;
  }
  if (out.measured > 0) {
    out.lateral = std::sqrt(lateral2 / out.measured);
    out.depth = std::sqrt(depth2 / out.measured);
    out.normal = std::sqrt(normal2 / out.measured);
  }
  return out;
}

}  // namespace argus
