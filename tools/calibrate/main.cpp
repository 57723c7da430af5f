// argus-calibrate: calibrates the scenario's first camera from rendered checkerboard views (OpenCV
// calibrateCamera; the true pinhole is the scenario's, so the estimate is checked against it), then
// fits the parametric camera model's constants (docs/models.md, "Camera") to the image pipeline's
// errors over distance, bearing and off-axis angle, and prints the survey beside the scenario's
// model and the fitted one, with the fitted constants as a sensor_models block.

#include "argus/app/cli.hpp"
#include "argus/models/camera.hpp"
#include "argus/scenario/scenario.hpp"
#include "argus/vision/calibration.hpp"

#include "argus/app/exit_status.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

struct CalibrateFlags {
  std::string scenario;
  int views = 20;
  int runs = 50;
  std::uint64_t seed = 1;
  std::string log_level = "info";
};

void add_flags(CLI::App& app, CalibrateFlags& flags) {
  argus::add_scenario_flag(app, flags.scenario, "Scenario YAML file with a camera sensor (its pinhole and model)");
  app.add_option("--views", flags.views, "Checkerboard views to calibrate from")->check(CLI::Range(3, 200));
  app.add_option("--runs", flags.runs, "Noisy marker renders per surveyed view")->check(CLI::Range(10, 100000));
  argus::add_seed_flag(app, flags.seed, "Seed of the board poses and the pixel noise");
  argus::add_log_level_flag(app, flags.log_level);
}

// The scenario's first camera sensor.
const argus::RailSensor& first_camera(const argus::Scenario& s) {
  for (const argus::SensorSpec& spec : s.sensors)
    if (argus::camera_model_of(*spec.sensor.model)) return spec.sensor;
  throw argus::ArgusError(s.source + ": the scenario has no camera sensor");
}

void print_calibration(const argus::PinholeCamera& truth, const argus::Calibration& c, int views) {
  std::printf("## Calibration (%d of %d checkerboard views used, 9 x 6 inner corners, 20 mm squares)\n\n", c.views_used,
              views);
  std::printf("| | fx | fy | cx | cy | k1 | k2 | p1 | p2 | k3 |\n|---|---|---|---|---|---|---|---|---|---|\n");
  auto row = [](const char* name, const argus::PinholeCamera& p) {
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.4f | %.4f | %.5f | %.5f | %.4f |\n", name, p.fx, p.fy, p.cx, p.cy,
                p.distortion[0], p.distortion[1], p.distortion[2], p.distortion[3], p.distortion[4]);
  };
  row("true (scenario)", truth);
  row("calibrated", c.camera);
  std::printf("\nReprojection error: %.3f px RMS.\n\n", c.reprojection_rms);
}

// Lateral, depth and normal standard deviations a camera model states at `g`.
struct Sigmas {
  double lateral, depth, normal;
};
Sigmas stated(const argus::CameraParams& p, const argus::CameraGeometry& g) {
  const double f = argus::CameraModel(p, 3).variance_factor(g);
  const double lateral = std::sqrt(p.position_variance * f);
  return {lateral, std::sqrt(p.depth_ratio) * lateral, std::sqrt(p.normal_variance * f)};
}

void print_survey(const std::vector<argus::PipelineSample>& survey, int runs, const argus::CameraParams& model,
                  const argus::CameraModelFit& fit) {
  constexpr double kDeg = 180.0 / argus::kPi;
  std::printf("## The pipeline against the camera model (lateral / depth in mm, normal in deg)\n\n");
  std::printf("| d [m] | theta [deg] | phi [deg] | pipeline | scenario's model | fitted model | measured |\n"
              "|---|---|---|---|---|---|---|\n");
  for (const argus::PipelineSample& s : survey) {
    const Sigmas m = stated(model, s.geometry), f = stated(fit.params, s.geometry);
    std::printf("| %.1f | %.0f | %.0f | ", s.geometry.distance, s.geometry.bearing * kDeg, s.geometry.off_axis * kDeg);
    if (s.errors.measured == 0) std::printf("not measured");
    else std::printf("%.3f / %.3f / %.2f", 1e3 * s.errors.lateral, 1e3 * s.errors.depth, s.errors.normal * kDeg);
    std::printf(" | %.3f / %.3f / %.2f | %.3f / %.3f / %.2f | %d of %d |\n", 1e3 * m.lateral, 1e3 * m.depth, m.normal * kDeg,
                1e3 * f.lateral, 1e3 * f.depth, f.normal * kDeg, s.errors.measured, runs);
  }
  const argus::CameraParams& p = fit.params;
  std::printf("\n## Fitted constants\n\nHow far the fitted shape is from the pipeline, RMS of ln(model sigma / pipeline sigma): "
              "lateral %.2f, depth %.2f, normal %.2f (0.69 is a factor of 2).\n\n",
              fit.lateral_log_rms, fit.depth_log_rms, fit.normal_log_rms);
  std::printf("```yaml\nsensor_models:\n  camera:\n    type: camera\n    position_variance: %.4g\n    reference_distance: %.4g\n"
              "    distance_exponent: %.3f\n    depth_ratio: %.4g\n    best_bearing: %.4f\n    bearing_gain: %.3g\n"
              "    normal_variance: %.4g\n    axis_gain: %.3g\n```\n",
              p.position_variance, p.reference_distance, p.distance_exponent, p.depth_ratio, p.best_bearing, p.bearing_gain,
              p.normal_variance, p.axis_gain);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-calibrate: calibrate a camera from checkerboard views and fit the camera model to the image pipeline.\n"
               "Example: argus-calibrate --scenario deploy/scenarios/bakhtari2008-sim.yaml"};
  argus::standard_cli(app);
  CalibrateFlags flags;
  add_flags(app, flags);
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;
  auto log = spdlog::stderr_color_mt("argus-calibrate");
  log->set_level(spdlog::level::from_str(flags.log_level));
  return argus::guarded_main(*log, [&] {
    const argus::Scenario scenario = argus::load_scenario(flags.scenario);
    const argus::RailSensor& camera = first_camera(scenario);
    const argus::CheckerBoard board;
    std::vector<cv::Mat> images;
    argus::RenderOptions render;
    for (const Eigen::Isometry3d& view : argus::calibration_views(camera.pinhole, board, flags.views, flags.seed)) {
      render.seed = flags.seed + images.size();
      images.push_back(argus::render_checkerboard(camera.pinhole, board, view, render));
    }
    const argus::Calibration calibration = argus::calibrate_camera(images, board);
    print_calibration(camera.pinhole, calibration, flags.views);
    log->info("calibrated {}: {:.3f} px RMS over {} views; surveying the marker pipeline", camera.id,
              calibration.reprojection_rms, calibration.views_used);

    const argus::CameraModel* model = argus::camera_model_of(*camera.model);
    constexpr double kDeg = argus::kPi / 180.0;
    const auto survey = argus::survey_pipeline(camera.pinhole, scenario.measurement.marker_radius, {0.2, 0.3, 0.5, 0.8},
                                               {0.0, 15 * kDeg, 30 * kDeg, 45 * kDeg, 60 * kDeg}, {0.0, 15 * kDeg},
                                               flags.runs, flags.seed);
    print_survey(survey, flags.runs, model->params(), argus::fit_camera_model(survey, model->params()));
    return 0;
  });
}
