// argus-report: the report of one or more run directories (as argus-sim or argus-launch
// write them): charts by matplotlib, workspace snapshots and animations by OpenCV,
// report.html beside them.

#include "argus/app/cli.hpp"
#include "report.hpp"

#include "argus/core/yaml_field.hpp"

#include "argus/app/exit_status.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using argus::report::RunDirectory;

std::string tag_of(const RunDirectory& run, size_t index) { return std::to_string(index + 1) + "-" + run.scenario.name; }

nlohmann::json chart_data(const std::vector<RunDirectory>& runs) {
  nlohmann::json data = {{"runs", nlohmann::json::array()}};
  for (size_t r = 0; r < runs.size(); ++r) {
    nlohmann::json systems = nlohmann::json::array();
    for (const auto& s : runs[r].systems) {
      nlohmann::json sys = {{"name", s.name}, {"demand", {}}, {"v_n", {}}, {"v_f", {}}, {"v_n_true", {}}, {"sensor_v_s", nlohmann::json::object()}};
      for (const auto& d : s.demands) {
        sys["demand"].push_back(d.demand);
        sys["v_n"].push_back(d.v_n);
        sys["v_f"].push_back(std::max(d.v_f, 1e-9));  // log axis
        sys["v_n_true"].push_back(d.v_n_true);
      }
      for (const auto& row : s.sensors) sys["sensor_v_s"][row.sensor].push_back(std::max(row.v_s, 1e-9));
      systems.push_back(sys);
    }
    data["runs"].push_back({{"tag", tag_of(runs[r], r)}, {"title", runs[r].scenario.name}, {"systems", systems}});
  }
  return data;
}

// The chart script: where `cmake --install` puts it relative to this executable (any prefix,
// the .deb's /usr), else in the source tree this build was configured from.
fs::path charts_script() {
  fs::path installed =
      (fs::canonical("/proc/self/exe").parent_path() / ARGUS_CHARTS_SCRIPT_FROM_BIN).lexically_normal();
  if (fs::is_regular_file(installed)) return installed;
  if (fs::is_regular_file(ARGUS_CHARTS_SCRIPT_SOURCE)) return ARGUS_CHARTS_SCRIPT_SOURCE;
  throw argus::ArgusError("the chart script is neither at " + installed.string() + " (installed) nor at " +
                          std::string(ARGUS_CHARTS_SCRIPT_SOURCE) + " (source tree)");
}

std::vector<std::string> draw_charts(const std::vector<RunDirectory>& runs, const fs::path& out,
                                     const std::string& python, spdlog::logger& log) {
  const fs::path data = out / "report-data.json";
  std::ofstream(data) << chart_data(runs).dump();
  const fs::path names = out / "report-charts.txt";
  const fs::path script = charts_script();
  log.debug("chart script {}", script.string());
  const std::string command = "'" + python + "' '" + script.string() + "' '" + data.string() + "' '" + out.string() +
                              "' > '" + names.string() + "'";
  if (std::system(command.c_str()) != 0) throw argus::ArgusError("the chart script failed: " + command);
  std::vector<std::string> charts;
  std::ifstream in(names);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) charts.push_back(line);
  fs::remove(names);
  return charts;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-report: charts, workspace snapshots and an animation of one or more runs, in report.html.\n"
               "Example: argus-report runs/main   (writes runs/main/report.html)"};
  argus::standard_cli(app);
  std::vector<std::string> dirs;
  std::string out, python = "/usr/bin/python3", log_level = "info";
  int snapshots = 3;
  std::vector<int> at;
  bool no_animation = false, no_camera_images = false;
  app.add_option("DIR", dirs, "Run directories (each holds scenario.yaml and one sub-directory per system)")
      ->required()->check(CLI::ExistingDirectory);
  app.add_option("--out", out, "Where report.html and its figures go; default: the first DIR");
  app.add_option("--snapshots", snapshots, "Workspace snapshots per system, spread over the run")->check(CLI::Range(1, 50));
  app.add_option("--at", at, "Snapshot these demand instants (indices as in demands.csv) instead of --snapshots spread ones")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--no-animation", no_animation, "Skip the animations");
  app.add_flag("--no-camera-images", no_camera_images,
               "Skip the camera images (each camera's frame at the snapshot instants, the detected ellipse drawn on it)");
  app.add_option("--python", python, "Python with matplotlib (Debian's python3-matplotlib)");
  argus::add_log_level_flag(app, log_level);
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;
  auto log = spdlog::stderr_color_mt("argus-report");
  log->set_level(spdlog::level::from_str(log_level));
  return argus::guarded_main(
      *log,
      [&] {
        std::vector<RunDirectory> runs;
        for (const std::string& d : dirs) runs.push_back(argus::report::load_run(d));
        const fs::path target = out.empty() ? fs::path(dirs.front()) : fs::path(out);
        fs::create_directories(target);
        argus::report::Figures figures;
        figures.charts = draw_charts(runs, target, python, *log);
        for (size_t r = 0; r < runs.size(); ++r) {
          for (const auto& s : runs[r].systems) {
            const size_t n = s.demands.size();
            std::vector<size_t> chosen;
            for (int demand : at)
              if (static_cast<size_t>(demand) < n) chosen.push_back(static_cast<size_t>(demand));
              else log->warn("{} / {} has no demand instant {}", runs[r].scenario.name, s.name, demand);
            for (int k = 0; at.empty() && k < std::min<int>(snapshots, static_cast<int>(n)); ++k)
              chosen.push_back(snapshots == 1 ? 0 : static_cast<size_t>(k) * (n - 1) / static_cast<size_t>(snapshots - 1));
            for (const size_t j : chosen) {
              const std::string file = tag_of(runs[r], r) + "-" + s.name + "-demand" + std::to_string(s.demands[j].demand) + ".png";
              argus::report::draw_snapshot(runs[r], s, j, target / file);
              figures.snapshots.emplace_back(runs[r].scenario.name + " / " + s.name + ", demand " + std::to_string(s.demands[j].demand), file);
              if (!no_camera_images) {
                const auto images = argus::report::draw_camera_images(runs[r], s, j, target, file.substr(0, file.size() - 4));
                figures.camera_images.insert(figures.camera_images.end(), images.begin(), images.end());
              }
            }
            if (no_animation) continue;
            const std::string video = tag_of(runs[r], r) + "-" + s.name + ".webm";
            if (argus::report::write_animation(runs[r], s, target / video))
              figures.animations.emplace_back(runs[r].scenario.name + " / " + s.name + ": one frame per demand instant", video);
            else
              log->warn("OpenCV cannot encode WebM here: no animation of {}", s.name);
          }
        }
        const fs::path html = target / "report.html";
        argus::report::write_html(html, runs, figures);
        std::cout << argus::report::text_summary(runs) << "Report: " << fs::absolute(html).string() << "\n";
        return 0;
      });
}
