// Benchmark: one episode of the 4-sensor scenario through argus-sim's library path.
// Target (issue 2): a 20-demand episode in under 20 ms on one core. The straight-line
// scenario is slowed to 0.1 m/s so that the object stays on its path for 20 demand instants.

#include "argus/optimize/initial_configuration.hpp"
#include "argus/scenario/scenario.hpp"
#include "argus/sim/episode.hpp"

#include <benchmark/benchmark.h>

namespace {

argus::Scenario twenty_demand_scenario() {
  argus::Scenario s = argus::load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml");
  const auto& points = s.trajectory.waypoints();
  s.trajectory = argus::Trajectory::straight(points.front(), points.back(), 0.1);
  s.schedule.count = 20;
  return s;
}

// With `dispatch.objective: expected` (BM_EpisodeExpected) every pose the searches weigh
// integrates the sensor's information over the prediction's distribution (about 300 readings
// of the model instead of one), measured beside the point objective's episode.
void run_episodes(benchmark::State& state, const char* system_name, argus::DemandObjective objective) {
  argus::Scenario scenario = twenty_demand_scenario();
  scenario.objective = objective;
  const argus::SystemSpec& system = scenario.system(system_name);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    argus::EpisodeResult result = argus::run_episode(scenario, system, seed++);
    benchmark::DoNotOptimize(result.summary.mean_v_n);
  }
  state.counters["demands"] = 20;
}

void BM_Episode(benchmark::State& state, const char* system_name) {
  run_episodes(state, system_name, argus::DemandObjective::kPoint);
}
void BM_EpisodeExpected(benchmark::State& state, const char* system_name) {
  run_episodes(state, system_name, argus::DemandObjective::kExpected);
}

BENCHMARK_CAPTURE(BM_Episode, fast, "fast")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, slow, "slow")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, static, "static")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, non_dispatching, "non-dispatching")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EpisodeExpected, fast, "fast")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EpisodeExpected, slow, "slow")->Unit(benchmark::kMillisecond);

// One objective evaluation of argus-optimize: the shipped straight-line scenario (9 demand
// instants), one system, one simulation; and the two-trajectory objective (two simulations on
// two threads).
void BM_ConfigurationObjective(benchmark::State& state) {
  const argus::Scenario s = argus::load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml");
  const argus::Scenario parabola = argus::load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-parabolic.yaml");
  argus::InitialConfigurationProblem p{&s, "slow", {}, 1};
  if (state.range(0) == 2) p.trajectories = {{s.trajectory, 0.5, "straight"}, {parabola.trajectory, 0.5, "parabola"}};
  const Eigen::VectorXd x = argus::initial_vector(s, s.system("slow"));
  for (auto _ : state) benchmark::DoNotOptimize(argus::configuration_visibility(p, x));
  state.counters["evaluations_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ConfigurationObjective)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
