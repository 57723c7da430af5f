// argus-tracker-check: Monte Carlo consistency of a scenario's tracker (docs/models.md,
// "Tracker"). Runs the tracker over many noisy overhead recordings of the scenario's path and
// of harder test paths (a circle, stop-and-go, the cell64 loop's corners) and prints, per
// path, the mean NEES of its estimate and of its prediction `--lead` seconds ahead beside
// the chi-square band a consistent filter's mean lies in. With --aim-ceiling SYSTEM it prints
// instead what aiming at a prediction that misses by sigma can give that system at best
// (argus/study/aim_ceiling.hpp): how sharp the tracker must be for v_n(true) to reach a target.

#include "argus/app/cli.hpp"
#include "argus/scenario/scenario.hpp"
#include "argus/study/aim_ceiling.hpp"
#include "argus/study/tracker_consistency.hpp"

#include "argus/app/exit_status.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

struct CheckFlags {
  std::string scenario;
  argus::ConsistencyOptions study;
  std::optional<std::string> model;
  std::optional<double> process_noise, manoeuvre_noise, mode_sojourn;
  std::optional<std::string> aim_ceiling_system;
  std::vector<double> aim_sigmas_mm{0.0, 2.0, 5.0, 7.5, 10.0, 15.0};
  int aim_draws = 400;
  std::string log_level = "info";
};

void add_flags(CLI::App& app, CheckFlags& flags) {
  argus::add_scenario_flag(app, flags.scenario, "Scenario YAML file: its tracker, overhead camera and trajectory");
  app.add_option("--runs", flags.study.runs, "Monte Carlo runs per path")->check(CLI::Range(10, 100000));
  app.add_option("--lead", flags.study.lead, "Prediction lead, s (the demand interval is usual)")->check(CLI::PositiveNumber);
  argus::add_seed_flag(app, flags.study.seed, "Seed of the simulated camera noise");
  app.add_option("--model", flags.model, "Override tracker.model")
      ->check(CLI::IsMember({"constant-velocity", "constant-acceleration"}));
  app.add_option("--process-noise", flags.process_noise, "Override tracker.process_noise")->check(CLI::NonNegativeNumber);
  app.add_option("--manoeuvre-noise", flags.manoeuvre_noise, "Override tracker.manoeuvre_noise (0: one mode)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--mode-sojourn", flags.mode_sojourn, "Override tracker.mode_sojourn, s")->check(CLI::PositiveNumber);
  app.add_option("--aim-ceiling", flags.aim_ceiling_system,
                 "Instead: the best mean v_n(true) of this system (carriages fixed) when its sensors are "
                 "aimed at a prediction that misses the object by --aim-sigmas");
  app.add_option("--aim-sigmas", flags.aim_sigmas_mm, "The aim's misses, mm per axis (standard deviations)")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  app.add_option("--draws", flags.aim_draws, "Misses drawn per demand instant and sigma")
      ->check(CLI::Range(1, 1000000));
  argus::add_log_level_flag(app, flags.log_level);
}

void print_aim_ceiling(const argus::Scenario& scenario, const CheckFlags& flags) {
  argus::AimCeilingOptions options;
  options.sigmas.clear();
  for (double mm : flags.aim_sigmas_mm) options.sigmas.push_back(mm / 1000.0);
  options.draws = flags.aim_draws;
  options.seed = flags.study.seed;
  const auto rows = argus::aim_ceiling(scenario, scenario.system(*flags.aim_ceiling_system), options);
  std::printf("| aim's miss, mm per axis | best mean v_n(true) of %s |\n|---|---|\n",
              flags.aim_ceiling_system->c_str());
  for (const auto& row : rows) std::printf("| %.1f | %.3f |\n", 1000.0 * row.sigma, row.mean_v_n_true);
}

std::vector<std::pair<std::string, argus::PathFunction>> test_paths(const argus::Scenario& s) {
  using argus::Vec3;
  const argus::Trajectory across = argus::Trajectory::straight(Vec3(0.1, 0.4, 0), Vec3(0.9, 0.4, 0), 0.2);
  const argus::Trajectory square({Vec3(0.15, 0.15, 0), Vec3(0.85, 0.15, 0), Vec3(0.85, 0.725, 0), Vec3(0.15, 0.725, 0),
                                  Vec3(0.15, 0.15, 0)}, 0.2);
  return {{"scenario trajectory", argus::path_of(s.trajectory)},
          {"circle r 0.3 m at 0.2 m/s", argus::circle_path(Vec3(0.5, 0.4, 0), 0.3, 0.2)},
          {"stop-and-go 0.2 m/s, 2 s go / 1 s stop", argus::stop_and_go_path(across, 2.0, 1.0)},
          {"square with corners at 0.2 m/s", argus::path_of(square)}};
}

void print_row(const std::string& name, const argus::ConsistencyResult& r) {
  std::printf("| %s | %.2f [%.2f, %.2f] | %.0f %% | %.1f | %.2f [%.2f, %.2f] | %.0f %% | %.1f |\n", name.c_str(),
              r.state_nees, r.state_band.first, r.state_band.second, 100.0 * r.state_frames_in_band,
              r.worst_frame_state_nees, r.prediction_nees, r.prediction_band.first, r.prediction_band.second,
              100.0 * r.prediction_frames_in_band, 1000.0 * r.mean_prediction_error);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "argus-tracker-check: is the scenario's tracker consistent? Monte Carlo NEES on its path and on\n"
      "a circle, a stop-and-go path and a square's corners; or, with --aim-ceiling, how sharp it must be.\n"
      "Examples: argus-tracker-check --scenario deploy/scenarios/naish2001-straight.yaml\n"
      "          argus-tracker-check --scenario deploy/scenarios/naish2001-parabolic.yaml --aim-ceiling rotate-only"};
  argus::standard_cli(app);
  CheckFlags flags;
  add_flags(app, flags);
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;
  auto log = spdlog::stderr_color_mt("argus-tracker-check");
  log->set_level(spdlog::level::from_str(flags.log_level));
  return argus::guarded_main(*log, [&] {
    const argus::Scenario scenario = argus::load_scenario(flags.scenario);
    if (flags.aim_ceiling_system) {
      print_aim_ceiling(scenario, flags);
      return 0;
    }
    argus::TrackerOptions tracker = scenario.tracker;
    if (flags.model)
      tracker.model = *flags.model == "constant-velocity" ? argus::MotionModel::kConstantVelocity
                                                          : argus::MotionModel::kConstantAcceleration;
    if (flags.process_noise) tracker.process_noise = *flags.process_noise;
    if (flags.manoeuvre_noise) tracker.manoeuvre_noise = *flags.manoeuvre_noise;
    if (flags.mode_sojourn) tracker.mode_sojourn = *flags.mode_sojourn;
    flags.study.rate = scenario.overhead.rate;
    std::printf(
        "| path | state NEES (%d dof) [95 %% band] | frames in band | worst frame | %.2g s prediction NEES [band] | "
        "frames in band | prediction error, mm |\n|---|---|---|---|---|---|---|\n",
        2 * tracker.dimension, flags.study.lead);
    for (const auto& [name, path] : test_paths(scenario)) {
      flags.study.duration = name == "scenario trajectory" ? scenario.trajectory.duration() : 10.0;
      print_row(name, argus::tracker_consistency(tracker, path, scenario.overhead.noise_sigma, flags.study));
    }
    return 0;
  });
}
