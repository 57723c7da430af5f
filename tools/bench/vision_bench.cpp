// The camera image pipeline per camera per demand instant (issue 17's speed target: <= 2 ms at
// 640 x 480 on one core): rendering the marker's view, detecting its ellipse, and the circle's
// pose from it, each alone and together, at 0.3 m (an 80 px marker) and 1 m (24 px).

#include "argus/vision/marker_image.hpp"

#include <benchmark/benchmark.h>

namespace {

using argus::Vec3;

argus::Marker marker_at(double distance) {
  return {argus::Target(Vec3(distance, 0.01, 0.0), Vec3(-0.8, 0.6, 0.0)), 0.02};
}

const argus::SensorPose kOrigin{Vec3::Zero(), 0.0, 0.0};

void BM_Render(benchmark::State& state) {
  const argus::PinholeCamera camera;
  const argus::Marker m = marker_at(state.range(0) / 10.0);
  for (auto _ : state) benchmark::DoNotOptimize(argus::render_marker(camera, kOrigin, m));
}

void BM_Detect(benchmark::State& state) {
  const argus::PinholeCamera camera;
  const cv::Mat image = argus::render_marker(camera, kOrigin, marker_at(state.range(0) / 10.0));
  for (auto _ : state) benchmark::DoNotOptimize(argus::detect_marker_ellipse(camera, image));
}

void BM_RenderDetectPose(benchmark::State& state) {
  const argus::PinholeCamera camera;
  const argus::Marker m = marker_at(state.range(0) / 10.0);
  for (auto _ : state) {
    const cv::Mat image = argus::render_marker(camera, kOrigin, m);
    const auto ellipse = argus::detect_marker_ellipse(camera, image);
    benchmark::DoNotOptimize(argus::marker_in_world(camera, kOrigin, *ellipse, m.radius, m.target.normal));
  }
}

}  // namespace

BENCHMARK(BM_Render)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Detect)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderDetectPose)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
