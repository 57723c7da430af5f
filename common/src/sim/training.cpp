#include "argus/sim/training.hpp"

#include "argus/core/yaml_field.hpp"
#include "argus/roles/roles.hpp"
#include "argus/dispatch/learned_dispatcher.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace argus {

std::string TrainingOptions::violation() const {
  std::ostringstream out;
  if (const std::string s = sarsa.violation(); !s.empty())
    out << s;
  else if (episodes < 1)
    out << "episodes must be >= 1";
  else if (!(trajectory_noise >= 0.0) || !std::isfinite(trajectory_noise))
    out << "trajectory noise must be >= 0";
  else if (trajectory_points < 2)
    out << "a noisy copy needs at least 2 points";
  else if (!(w1 >= 0.0 && w2 >= 0.0) || std::abs(w1 + w2 - 1.0) > 1e-9)
    out << "w1 and w2 must be >= 0 and sum to 1";
  else if (evaluate_every < 1)
    out << "evaluate_every must be >= 1";
  return out.str();
}

double demand_reward(RewardKind kind, size_t j, size_t demands, double v_n, double w1, double& mean) {
  if (j < 1) throw ArgusError("demand reward: demands count from 1");
  if (kind == RewardKind::kPerDemand) return w1 / static_cast<double>(std::max<size_t>(demands, 1)) * v_n;
  const double before = mean;
  const double n = static_cast<double>(j);
  mean = (n - 1.0) / n * before + w1 / n * v_n;  // eq 11a
  return mean - before;
}

Trajectory noisy_copy(const Trajectory& path, int points, double sigma, const Scenario& scenario,
                      GaussianNoise& noise) {
  std::vector<Vec3> waypoints;
  for (int i = 0; i < points; ++i) {
    Vec3 p = path.position(path.duration() * i / (points - 1));
    for (int a = 0; a < scenario.dimension; ++a)
      p(a) = std::clamp(p(a) + sigma * noise.next(), scenario.workspace_min(a), scenario.workspace_max(a));
    if (!waypoints.empty() && (p - waypoints.back()).norm() < 1e-9) continue;  // keep consecutive points distinct
    waypoints.push_back(p);
  }
  if (waypoints.size() < 2) return path;
  return Trajectory(waypoints, path.speed());
}

namespace {

// The trainer's chooser: every sensor's action by softmax, each decision a SARSA(lambda) step
// with the reward the sensor has received since its last one.
class LearningChooser final : public ActionChooser {
 public:
  LearningChooser(SarsaLearner& learner, GaussianNoise& rng, size_t sensors)
      : learner_(learner), rng_(rng), pending_(sensors, 0.0) {}
  int choose(size_t sensor, const Eigen::VectorXd& state) override {
    const int a = learner_.act(sensor, state, pending_[sensor], rng_, true);
    pending_[sensor] = 0.0;
    return a;
  }
  void reward_all(double r) {
    for (double& p : pending_) p += r;
  }
  void finish(double r) {
    reward_all(r);
    learner_.end_episode(pending_);
    std::fill(pending_.begin(), pending_.end(), 0.0);
  }

 private:
  SarsaLearner& learner_;
  GaussianNoise& rng_;
  std::vector<double> pending_;
};

// One lockstep run of the world and tracker with `dispatcher`; `on_demand(record)` sees each
// demand instant as the world services it. Nothing is measured, so a scenario whose tracker
// takes the sensors' fix (tracker.feedback: fused or continuous) is refused: it would train on
// another tracker than the one it runs with.
template <typename OnDemand>
EpisodeResult run_with(const Scenario& s, const SystemSpec& system, const Dispatcher& dispatcher, std::uint64_t seed,
                       OnDemand on_demand) {
  if (s.fused_feedback)
    throw ScenarioError(s.source + ": tracker.feedback: " + (s.continuous_feedback ? "continuous" : "fused") +
                        ": argus-train runs without measurements, so its tracker would not take the sensors' fix; "
                        "train on a copy without it");
  WorldRole world(s, system, seed);
  TrackerRole tracker(s);
  std::optional<DispatchPlan> plan;
  size_t seen = 0;
  for (;;) {
    const auto tick = world.next_tick();
    while (world.take_readings()) {  // training needs no measurements
    }
    const std::vector<DemandRecord>& done = world.demands();
    for (; seen < done.size(); ++seen) on_demand(done[seen]);
    if (!tick) break;
    world.on_decision(decide_round(dispatcher, plan, *tick, tracker.on_tick(*tick)));
  }
  return world.result();
}

}  // namespace

double greedy_mean_v_n(const Scenario& scenario, const SystemSpec& system, std::shared_ptr<const QFunction> q,
                       std::uint64_t seed) {
  const SensorCell cell = make_cell(scenario, system);
  const LearnedDispatcher dispatcher(cell, scenario.dispatch, std::make_shared<GreedyChooser>(std::move(q)), {},
                                     system.learned);
  return run_with(scenario, system, dispatcher, seed, [](const DemandRecord&) {}).summary.mean_v_n;
}

TrainingResult train_policy(const Scenario& scenario, const SystemSpec& system, const TrainingOptions& options,
                            const TrainingProgress& progress) {
  if (const std::string why = options.violation(); !why.empty()) throw ArgusError("training: " + why);
  if (system.dispatcher != DispatcherKind::kHeuristic)
    throw ArgusError("training: system '" + system.name +
                     "' must use dispatcher: heuristic (naish2004's coordination)");
  GaussianNoise rng(options.seed);
  ActionSet rail;
  auto q = std::make_shared<QFunction>(kEgocentricInputs, rail.size(), options.sarsa.hidden, rng);
  SarsaLearner learner(*q, options.sarsa, scenario.sensors.size());
  TrainingResult result{Policy{*q, rail, {}}, {}};
  double best = -1.0;  // the greedy evaluation the kept weights reached
  for (size_t e = 1; e <= options.episodes; ++e) {
    Scenario episode = scenario;
    episode.trajectory =
        noisy_copy(scenario.trajectory, options.trajectory_points, options.trajectory_noise, scenario, rng);
    const SensorCell cell = make_cell(episode, system);
    auto chooser = std::make_shared<LearningChooser>(learner, rng, cell.size());
    const LearnedDispatcher dispatcher(cell, episode.dispatch, chooser, {}, system.learned);
    const size_t demands = demand_times(episode).size();
    double mean = 0.0, min_v_n = 1.0, total = 0.0;
    size_t j = 0;
    run_with(episode, system, dispatcher, options.seed + e, [&](const DemandRecord& d) {
      const double r = demand_reward(options.reward, ++j, demands, d.v_n, options.w1, mean);
      min_v_n = std::min(min_v_n, d.v_n);
      chooser->reward_all(r);
      total += r;
    });
    const double terminal = options.w2 * (j ? min_v_n : 0.0);  // eq 11b
    chooser->finish(terminal);
    EpisodeReport report{e, total + terminal, learner.updates(), std::nullopt};
    if (e % options.evaluate_every == 0 || e == options.episodes) {
      report.greedy_mean_v_n = greedy_mean_v_n(scenario, system, q, options.seed);
      // Keep the weights that served the expected trajectory best so far: learning with a
      // fixed step keeps moving them, and a later episode can undo what an earlier one found.
      if (*report.greedy_mean_v_n > best) {
        best = *report.greedy_mean_v_n;
        result.policy.q = *q;
        result.greedy_mean_v_n = best;
        result.kept_episode = e;
      }
    }
    result.episodes.push_back(report);
    if (progress && !progress(report)) break;
  }
  result.policy.trained.system = system.name;
  result.policy.trained.scenario = scenario.name;
  result.policy.trained.episodes = result.episodes.size();
  result.policy.trained.updates = learner.updates();
  result.policy.trained.seed = options.seed;
  result.policy.trained.sarsa = options.sarsa;
  result.policy.trained.reward = options.reward == RewardKind::kCumulative ? "cumulative" : "per-demand";
  return result;
}

}  // namespace argus
