// argus-optimize: naish2001b's initial configuration. Searches every sensor's initial rail
// position and pan angle with the Flexible Tolerance Method, a dispatching simulation of the
// system in the loop, and writes the scenario with the configuration found.

#include "argus/app/cli.hpp"
#include "argus/app/exit_status.hpp"
#include "argus/optimize/initial_configuration.hpp"
#include "argus/core/yaml_field.hpp"
#include "argus/sim/output.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>

namespace {

std::string fixed_list(const std::set<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out.empty() ? "none" : out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "argus-optimize: the initial configuration of a system (naish2001b), by the Flexible Tolerance Method\n"
      "over dispatching simulations. Example:\n"
      "  argus-optimize --scenario deploy/scenarios/naish2001-straight.yaml --system slow --out runs/slow.yaml"};
  argus::standard_cli(app);
  std::string scenario_file, system, out, log_level = "info";
  std::vector<std::string> trajectories, start_files;
  std::optional<std::uint64_t> seed;  // default: the scenario's, as every other executable
  argus::FtmOptions options;
  options.initial_size = 0.1;
  options.tolerance = 1e-4;
  options.max_evaluations = 3000;
  argus::add_scenario_flag(app, scenario_file);
  app.add_option("--trajectory", trajectories,
                 "FILE:PROBABILITY, repeatable: optimise over these scenarios' trajectories weighted by probability "
                 "(they must sum to 1); default: the scenario's own trajectory");
  app.add_option("--system", system, "System whose initial poses are optimised")->required();
  app.add_option(
      "--start", start_files,
      "FILE[:SYSTEM], repeatable: one more search starts from the initial poses of SYSTEM (default: --system) "
      "in scenario FILE (a configuration found before, say for another trajectory or a faster system); "
      "besides the given configuration and its mirror image. Its fixed_carriages are not taken: the "
      "search keeps the scenario's own, or chooses them with --choose-fixed-carriages");
  app.add_option("--out", out,
                 "Scenario file to write, with the optimised initial poses (and the system's fixed_carriages)")
      ->required();
  argus::add_seed_flag(
      app, seed,
      "Seed of the simulations' observation noise (the search is deterministic for it); default: the scenario's");
  app.add_option("--max-evaluations", options.max_evaluations,
                 "Simulations at most per FTM search (with --choose-fixed-carriages a start runs up to three, and the "
                 "descents over the carriages add their own)")
      ->check(CLI::PositiveNumber);
  app.add_option("--initial-size", options.initial_size, "Edge of the initial polyhedron (m and rad)")->check(CLI::PositiveNumber);
  app.add_option("--tolerance", options.tolerance, "Stop when the flexible tolerance falls below this")->check(CLI::PositiveNumber);
  bool choose_fixed = false;
  app.add_flag("--choose-fixed-carriages", choose_fixed,
               "Also choose which sensors' carriages stay where they start (their pan stages are still dispatched): "
               "a greedy dispatcher can spend a slow carriage's travel on the next instant and miss a later one. "
               "Written as the system's fixed_carriages (docs/models.md, \"Fixed carriages\"); default: the "
               "scenario's own choice is kept, as naish2001b searched");
  argus::add_log_level_flag(app, log_level);
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;
  auto log = spdlog::stderr_color_mt("argus-optimize");
  log->set_level(spdlog::level::from_str(log_level));
  return argus::guarded_main(
      *log,
      [&] {
        const argus::Scenario scenario = argus::load_scenario(scenario_file);
        argus::prepare_output_file(out);
        argus::InitialConfigurationProblem problem{&scenario, system, {}, seed.value_or(scenario.seed), choose_fixed};
        for (const std::string& t : trajectories) problem.trajectories.push_back(argus::weighted_trajectory(t));
        if (const std::string why = problem.violation(); !why.empty()) throw argus::ScenarioError(why);
        const double start_value = argus::configuration_visibility(problem, argus::initial_vector(scenario, scenario.system(system)));
        log->info("{} / {}: {} parameters, v_c of the given configuration {:.5f}", scenario.name, system,
                  2 * scenario.sensors.size(), start_value);
        const auto started = std::chrono::steady_clock::now();
        int last_report = 0;
        const auto progress = [&](const argus::FtmResult& r) {
          if (r.evaluations - last_report < 50) return true;
          last_report = r.evaluations;
          const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
          const double left = elapsed / r.evaluations * (options.max_evaluations - r.evaluations);
          std::fprintf(stderr, "%siteration %5d  best v_c %.5f  evaluations %5d  tolerance %.2e  at most %.0f s left   %s",
                       argus::progress_start(), r.iterations, -r.value, r.evaluations, r.tolerance, left,
                       argus::progress_end());
          return true;
        };
        std::vector<Eigen::VectorXd> extra;
        for (const std::string& f : start_files) extra.push_back(start_from(f, scenario, system));
        const argus::InitialConfiguration found =
            argus::optimize_initial_configuration(problem, options, progress, 2, extra);
        const argus::FtmResult& r = found.search;
        if (argus::progress_on_terminal()) std::fprintf(stderr, "\n");
        const std::filesystem::path target(out);
        if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
        const std::filesystem::path partial = target.string() + ".partial";
        std::ofstream(partial) << argus::scenario_with_initial(scenario, system, r.x, found.fixed_carriages, target);
        std::filesystem::rename(partial, target);
        std::printf("v_c %.5f (given configuration %.5f) after %d simulations: %s\n", r.value, start_value,
                    r.evaluations, r.message.c_str());
        if (choose_fixed) std::printf("fixed carriages: %s\n", fixed_list(found.fixed_carriages).c_str());
        std::printf("wrote %s\n", out.c_str());
        return argus::kExitOk;
      });
}
