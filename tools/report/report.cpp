#include "report.hpp"

#include "argus/occlusion/obstacle.hpp"
#include "argus/sim/output.hpp"
#include "argus/vision/camera_view.hpp"

#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <fcntl.h>
#include <unistd.h>
#include <fstream>
#include <sstream>

namespace argus::report {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

// Rows of a CSV file as maps from its header's column names.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path, const std::vector<std::string>& required) {
  std::ifstream in(path);
  if (!in) throw ArgusError(path.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw ArgusError(path.string() + ": empty file");
  const std::vector<std::string> header = split(line, ',');
  for (const std::string& column : required)
    if (std::find(header.begin(), header.end(), column) == header.end())
      throw ArgusError(path.string() + ": no column '" + column + "'");
  std::vector<std::map<std::string, std::string>> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> cells = split(line, ',');
    if (cells.size() != header.size()) throw ArgusError(path.string() + ":" + std::to_string(n) + ": wrong number of columns");
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& key) { return std::stod(row.at(key)); }

SystemRun load_system(const fs::path& dir, const std::string& name) {
  SystemRun s;
  s.name = name;
  for (const auto& r : read_csv(dir / "demands.csv", {"demand", "t", "true_x", "true_y", "true_z", "pred_x", "pred_y",
                                                       "pred_z", "assigned", "v_f", "v_p", "v_n"})) {
    DemandRow d;
    d.demand = std::stoi(r.at("demand"));
    d.time = number(r, "t");
    d.truth = {number(r, "true_x"), number(r, "true_y"), number(r, "true_z")};
    d.planned = {number(r, "pred_x"), number(r, "pred_y"), number(r, "pred_z")};
    d.assigned = split(r.at("assigned"), ';');
    d.v_f = number(r, "v_f");
    d.v_p = number(r, "v_p");
    d.v_n = number(r, "v_n");
    d.v_f_true = r.count("v_f_true") ? number(r, "v_f_true") : 0.0;
    d.v_p_true = r.count("v_p_true") ? number(r, "v_p_true") : 0.0;
    d.v_n_true = r.count("v_n_true") ? number(r, "v_n_true") : 0.0;
    d.coordination = r.count("coordination") ? r.at("coordination") : "";
    s.demands.push_back(std::move(d));
  }
  for (const auto& r : read_csv(dir / "sensors.csv", {"demand", "sensor", "x", "y", "z", "alpha", "role", "v_s"})) {
    s.sensors.push_back({std::stoi(r.at("demand")), r.at("sensor"), {number(r, "x"), number(r, "y"), number(r, "z")},
                         number(r, "alpha"), r.at("role"), number(r, "v_s")});
  }
  std::ifstream summary(dir / "summary.json");
  if (!summary) throw ArgusError((dir / "summary.json").string() + ": cannot open");
  s.summary = nlohmann::json::parse(summary);
  if (std::ifstream timing(dir / "timing.json"); timing) s.timing = nlohmann::json::parse(timing);
  return s;
}

}  // namespace

RunDirectory load_run(const fs::path& dir) {
  // A run that was made is reported whatever its size (it may have run with --limits-scale).
  const ScenarioLimits any_size{std::numeric_limits<double>::infinity()};
  RunDirectory run{dir, load_scenario((dir / "scenario.yaml").string(), any_size), {}};
  for (const SystemSpec& system : run.scenario.systems)
    if (fs::exists(dir / system.name / "demands.csv")) run.systems.push_back(load_system(dir / system.name, system.name));
  if (run.systems.empty()) throw ArgusError(dir.string() + ": no system of " + run.scenario.name + " has results here");
  return run;
}

namespace {

// World x-y to image pixels, y up, with a margin; one scale for both axes.
struct Canvas {
  double xmin, ymin, scale;
  int width, height, margin = 40;
  cv::Point at(const Vec3& p) const {
    return {margin + static_cast<int>((p.x() - xmin) * scale), height - margin - static_cast<int>((p.y() - ymin) * scale)};
  }
};

Canvas canvas_of(const Scenario& s) {
  const double w = s.workspace_max.x() - s.workspace_min.x(), h = s.workspace_max.y() - s.workspace_min.y();
  Canvas c{s.workspace_min.x(), s.workspace_min.y(), 720.0 / w, 0, 0};
  c.width = 720 + 2 * c.margin;
  c.height = static_cast<int>(h * c.scale) + 2 * c.margin + 30;
  return c;
}

cv::Mat render(const RunDirectory& run, const SystemRun& system, size_t index) {
  const Scenario& s = run.scenario;
  const Canvas c = canvas_of(s);
  cv::Mat image(c.height, c.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const DemandRow& d = system.demands.at(index);
  cv::rectangle(image, c.at(s.workspace_min), c.at(s.workspace_max), cv::Scalar(160, 160, 160), 1);

  // Obstacles where they are at this instant, and their shadows with the demand point as light.
  const double reach = (s.workspace_max - s.workspace_min).norm() * 2.0;
  for (const MovingObstacle& m : s.obstacles) {
    const Obstacle o = m.at(d.time);
    const std::vector<Vec3> shadow = shadow_polygon(o, d.planned, reach);
    if (!shadow.empty()) {
      std::vector<cv::Point> poly;
      for (const Vec3& p : shadow) poly.push_back(c.at(p));
      cv::Mat layer = image.clone();
      cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(215, 215, 215));
      cv::addWeighted(layer, 0.6, image, 0.4, 0.0, image);
    }
    cv::circle(image, c.at(o.centre), static_cast<int>(o.radius * c.scale), cv::Scalar(60, 60, 170), cv::FILLED);
  }
  cv::rectangle(image, c.at(s.workspace_min), c.at(s.workspace_max), cv::Scalar(160, 160, 160), 1);
  for (const SensorSpec& spec : s.sensors)
    cv::line(image, c.at(spec.sensor.rail.from), c.at(spec.sensor.rail.to), cv::Scalar(200, 200, 200), 5);

  // Demand points of the run: predicted (+, the plan's) and true (o); this instant's larger.
  for (size_t j = 0; j < system.demands.size(); ++j) {
    const int size = j == index ? 9 : 5;
    cv::drawMarker(image, c.at(system.demands[j].planned), cv::Scalar(180, 90, 0), cv::MARKER_CROSS, 2 * size, j == index ? 2 : 1);
    cv::circle(image, c.at(system.demands[j].truth), size, cv::Scalar(0, 140, 0), j == index ? 2 : 1);
  }

  // Sensors: assigned black, preassigned grey, idle pale; axis and field of view.
  for (size_t i = 0; i < s.sensors.size(); ++i) {
    const SensorRow& row = system.sensors.at(index * s.sensors.size() + i);
    const cv::Scalar colour = row.role == "assigned" ? cv::Scalar(0, 0, 0)
                              : row.role == "preassigned" ? cv::Scalar(128, 128, 128)
                                                          : cv::Scalar(205, 205, 205);
    const double fov = s.sensors[i].sensor.model->half_field_of_view();
    const double ray = 0.12 * (s.workspace_max.x() - s.workspace_min.x());
    for (double side : {-1.0, 1.0}) {
      const Vec3 edge = row.position + ray * Vec3(std::cos(row.alpha + side * fov), std::sin(row.alpha + side * fov), 0.0);
      cv::line(image, c.at(row.position), c.at(edge), colour, 1, cv::LINE_AA);
    }
    const Vec3 tip = row.position + 1.5 * ray * Vec3(std::cos(row.alpha), std::sin(row.alpha), 0.0);
    cv::arrowedLine(image, c.at(row.position), c.at(tip), colour, 2, cv::LINE_AA, 0, 0.15);
    cv::circle(image, c.at(row.position), 7, colour, cv::FILLED);
    cv::putText(image, row.sensor, c.at(row.position) + cv::Point(9, -9), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
  }
  char caption[160];
  std::snprintf(caption, sizeof caption, "%s / %s   demand %d   t = %.2f s   v_n = %.3f", s.name.c_str(),
                system.name.c_str(), d.demand, d.time, d.v_n);
  cv::putText(image, caption, {c.margin, c.height - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  return image;
}

// Sends this process's stderr to /dev/null for its lifetime.
class QuietStderr {
 public:
  QuietStderr() : saved_(dup(STDERR_FILENO)) {
    std::fflush(stderr);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) {
      dup2(null, STDERR_FILENO);
      close(null);
    }
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      dup2(saved_, STDERR_FILENO);
      close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

}  // namespace

void draw_snapshot(const RunDirectory& run, const SystemRun& system, size_t demand, const fs::path& png) {
  if (!cv::imwrite(png.string(), render(run, system, demand))) throw ArgusError(png.string() + ": cannot write");
}

namespace {

std::string fixed(double v, int digits = 4) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// The sensing pose of `sensor` as sensors.csv recorded its pan axis at `demand`.
SensorPose recorded_sensing_pose(const SystemRun& system, int demand, const RailSensor& sensor) {
  for (const SensorRow& row : system.sensors)
    if (row.demand == demand && row.sensor == sensor.id) {
      RailState state;
      state.u = sensor.rail.closest(row.position);
      state.alpha = row.alpha;
      return sensor.sensing_pose(state);
    }
  throw ArgusError(system.name + "/sensors.csv: no row for sensor " + sensor.id + " at demand " + std::to_string(demand));
}

}  // namespace

std::vector<std::pair<std::string, std::string>> draw_camera_images(const RunDirectory& run, const SystemRun& system,
                                                                    size_t index, const fs::path& dir,
                                                                    const std::string& prefix) {
  const Scenario& s = run.scenario;
  const DemandRow& d = system.demands.at(index);
  const SensorCell cell = make_cell(s, s.system(system.name));
  const std::uint64_t seed = system.summary.value("seed", s.seed);
  const std::vector<Obstacle> obstacles = obstacles_at(s.obstacles, d.time);
  const Target truth(d.truth, s.target_normal);
  const bool measured = s.measurement.source == MeasurementSource::kImage;
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t i = 0; i < cell.size(); ++i) {
    const RailSensor& sensor = cell.sensors[i];
    if (!sensor.model->measures_images()) continue;
    const SensorPose pose = recorded_sensing_pose(system, d.demand, sensor);
    const cv::Mat frame = camera_frame(cell, i, pose, truth, obstacles, s.measurement, seed, d.demand);
    cv::Mat picture;
    cv::cvtColor(frame, picture, cv::COLOR_GRAY2BGR);
    std::string caption = s.name + " / " + system.name + ", demand " + std::to_string(d.demand) + ", " + sensor.id + ": ";
    if (const auto ellipse = detect_marker_ellipse(sensor.pinhole, frame)) {
      std::vector<cv::Point> outline;
      for (const cv::Point2d& p : ellipse_outline(sensor.pinhole, *ellipse))
        outline.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));  // 4 fractional bits
      cv::polylines(picture, outline, true, cv::Scalar(0, 200, 0), 1, cv::LINE_AA, 4);
      const Target seen = marker_in_world(sensor.pinhole, pose, *ellipse, s.measurement.marker_radius, s.target_normal);
      caption += "ellipse found, centre " + fixed(1e3 * (seen.position - d.truth).norm(), 1) + " mm from the truth";
    } else {
      caption += "no whole marker in view (no measurement)";
    }
    if (!measured) caption += "; this run read the camera model, not images";
    const std::string file = prefix + "-" + sensor.id + ".png";
    if (!cv::imwrite((dir / file).string(), picture)) throw ArgusError((dir / file).string() + ": cannot write");
    out.emplace_back(caption, file);
  }
  return out;
}

bool write_animation(const RunDirectory& run, const SystemRun& system, const fs::path& webm) {
  const cv::Mat first = render(run, system, 0);
  cv::VideoWriter video;
  {
    // OpenCV's FFmpeg backend prints (with fprintf, past its own log levels) that 'VP80' is not
    // a WebM tag, then encodes VP8 as asked; keep that line off the user's terminal.
    QuietStderr quiet;
    video.open(webm.string(), cv::VideoWriter::fourcc('V', 'P', '8', '0'), 2.0, first.size());
  }
  if (!video.isOpened()) return false;
  for (size_t j = 0; j < system.demands.size(); ++j) video.write(j == 0 ? first : render(run, system, j));
  return true;
}

namespace {

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else out += ch;
  }
  return out;
}


}  // namespace

void write_html(const fs::path& html, const std::vector<RunDirectory>& runs, const Figures& figures) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Argus report</title>\n"
      << "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse}"
      << "td,th{border:1px solid #bbb;padding:4px 8px;text-align:right}th{background:#eee}td:first-child{text-align:left}"
      << "img{max-width:100%;border:1px solid #ddd;margin:4px 0}figure{display:inline-block;width:48%;margin:0.5%}"
      << "figcaption{font-size:small;color:#555}</style></head><body>\n<h1>Argus report</h1>\n";
  for (const RunDirectory& run : runs) {
    out << "<h2>" << escape(run.scenario.name) << "</h2>\n<p>" << escape(run.scenario.description) << "</p>\n"
        << "<p>Results: <code>" << escape(run.path.string()) << "</code></p>\n<table><tr><th>system</th><th>dispatcher</th>"
        << "<th>demands</th><th>mean v_n</th><th>min v_n</th><th>v_c</th><th>mean v_n (true)</th><th>median round</th></tr>\n";
    for (const SystemRun& s : run.systems) {
      out << "<tr><td>" << escape(s.name) << "</td><td>" << escape(s.summary.value("dispatcher", "")) << "</td><td>"
          << s.demands.size() << "</td><td>" << fixed(s.summary.value("mean_v_n", 0.0)) << "</td><td>"
          << fixed(s.summary.value("min_v_n", 0.0)) << "</td><td>" << fixed(s.summary.value("v_c", 0.0)) << "</td><td>"
          << fixed(s.summary.value("mean_v_n_true", 0.0)) << "</td><td>"
          << (s.timing ? fixed(s.timing->value("median_us", 0.0) / 1000.0, 3) + " ms" : "–") << "</td></tr>\n";
    }
    out << "</table>\n";
  }
  out << "<h2>Visibility per demand instant</h2>\n";
  for (const std::string& chart : figures.charts) out << "<figure><img src=\"" << chart << "\" alt=\"" << chart << "\"></figure>\n";
  out << "<h2>Workspace snapshots</h2>\n<p>Assigned sensors black, preassigned grey, idle pale; predicted demand points +, "
      << "true ones o; obstacles with their occlusion shadows (the demand point as light source).</p>\n";
  for (const auto& [caption, file] : figures.snapshots)
    out << "<figure><img src=\"" << file << "\" alt=\"" << escape(caption) << "\"><figcaption>" << escape(caption)
        << "</figcaption></figure>\n";
  if (!figures.camera_images.empty())
    out << "<h2>Camera images</h2>\n<p>Each camera's frame at the snapshot instants as the image pipeline sees it, "
        << "the detected marker ellipse in green (docs/models.md, \"Cameras that see images\").</p>\n";
  for (const auto& [caption, file] : figures.camera_images)
    out << "<figure><img src=\"" << file << "\" alt=\"" << escape(caption) << "\"><figcaption>" << escape(caption)
        << "</figcaption></figure>\n";
  if (!figures.animations.empty()) out << "<h2>Animations</h2>\n";
  for (const auto& [caption, file] : figures.animations)
    out << "<p><a href=\"" << file << "\">" << escape(caption) << "</a></p>\n<video controls width=\"600\" src=\"" << file
        << "\"></video>\n";
  out << "</body></html>\n";
  std::ofstream(html) << out.str();
}

std::string text_summary(const std::vector<RunDirectory>& runs) {
  std::ostringstream out;
  for (const RunDirectory& run : runs) {
    std::vector<SummaryRow> rows;
    for (const SystemRun& s : run.systems) rows.push_back(read_summary(run.path / s.name / "summary.json"));
    out << run.scenario.name << "\n" << summary_table(rows);
  }
  return out.str();
}

}  // namespace argus::report
