// argus-camera-check: does the parametric camera model resemble what a camera measures? For
// distances, bearings (theta, from the marker's normal) and off-axis angles (phi), the image
// pipeline's root-mean-square errors over noisy renders of the marker (Argus::vision) beside the
// standard deviations the scenario's camera model states (docs/models.md, "Camera").

#include "argus/models/camera.hpp"
#include "argus/scenario/scenario.hpp"
#include "argus/vision/marker_image.hpp"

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

struct CheckFlags {
  std::string scenario;
  double marker_radius = 0.0125;
  int runs = 100;
  std::uint64_t seed = 1;
  std::string log_level = "info";
};

void add_flags(CLI::App& app, CheckFlags& flags) {
  app.add_option("--scenario", flags.scenario, "Scenario YAML file holding the camera model")->required()->check(CLI::ExistingFile);
  app.add_option("--marker-radius", flags.marker_radius, "Marker radius, m (seed 002's marker is 25 mm across)")
      ->check(CLI::PositiveNumber);
  app.add_option("--runs", flags.runs, "Noisy renders per view")->check(CLI::Range(10, 100000));
  app.add_option("--seed", flags.seed, "Seed of the pixel noise");
  app.add_option("--log-level", flags.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
}

// The model of the scenario's first camera.
std::shared_ptr<const argus::CameraModel> camera_model(const argus::Scenario& s) {
  for (const argus::SensorSpec& spec : s.sensors)
    if (auto camera = std::dynamic_pointer_cast<const argus::CameraModel>(spec.sensor.model)) return camera;
  throw argus::ArgusError("the scenario has no camera");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-camera-check: the image pipeline's errors beside the parametric camera model's.\n"
               "Example: argus-camera-check --scenario deploy/scenarios/bakhtari2008-sim.yaml"};
  CheckFlags flags;
  add_flags(app, flags);
  CLI11_PARSE(app, argc, argv);
  auto log = spdlog::stderr_color_mt("argus-camera-check");
  log->set_level(spdlog::level::from_str(flags.log_level));
  return argus::guarded_main(*log, [&] {
    const argus::Scenario scenario = argus::load_scenario(flags.scenario);
    const auto model = camera_model(scenario);
    const argus::PinholeCamera camera;
    std::printf("Marker radius %.1f mm, camera %d x %d px, f = %.0f px, %d renders per view.\n\n", 1e3 * flags.marker_radius,
                camera.width, camera.height, camera.fx, flags.runs);
    std::printf("| d [m] | theta [deg] | phi [deg] | pipeline lateral / depth [mm] | model lateral / depth [mm] | "
                "pipeline / model normal [deg] | measured |\n|---|---|---|---|---|---|---|\n");
    for (const double d : {0.2, 0.3, 0.5, 0.8}) {
      for (const double theta_deg : {0.0, 15.0, 30.0, 45.0, 60.0}) {
        for (const double phi_deg : {0.0, 15.0}) {
          const double theta = theta_deg * argus::kPi / 180.0, phi = phi_deg * argus::kPi / 180.0;
          const argus::PipelineErrors e =
              argus::pipeline_errors(camera, flags.marker_radius, d, theta, phi, flags.runs, flags.seed);
          const argus::CameraGeometry g{d, theta, phi, argus::Vec3::UnitX()};
          const double f = model->variance_factor(g);
          const double lateral = std::sqrt(model->params().position_variance * f);
          const double depth = std::sqrt(model->params().depth_ratio) * lateral;
          const double normal = std::sqrt(model->params().normal_variance * f);
          std::printf("| %.1f | %.0f | %.0f | %.3f / %.3f | %.3f / %.3f | %.2f / %.2f | %d of %d |\n", d, theta_deg, phi_deg,
                      1e3 * e.lateral, 1e3 * e.depth, 1e3 * lateral, 1e3 * depth, e.normal * 180.0 / argus::kPi,
                      normal * 180.0 / argus::kPi, e.measured, flags.runs);
        }
      }
    }
    return 0;
  });
}
