#include "argus/sim/episode.hpp"

#include "argus/dispatch/normalized_visibility.hpp"
#include "argus/sim/random.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace argus {

namespace {

// Events closer than this are simultaneous (demand instants and observation ticks are
// computed from different multiples and rarely agree to the last bit).
constexpr double kSameInstant = 1e-9;

class Episode {
 public:
  Episode(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed)
      : scenario_(scenario),
        cell_(make_cell(scenario, system)),
        states_(initial_states(scenario, system)),
        tracker_(scenario.tracker),
        dispatcher_(make_dispatcher(system, cell_, scenario.dispatch)),
        noise_(seed),
        demand_times_(demand_times(scenario)) {
    result_.system = system.name;
  }

  EpisodeResult run();

 private:
  double observation_time(size_t i) const {
    return -scenario_.overhead.lead_time + static_cast<double>(i) / scenario_.overhead.rate;
  }
  void move_sensors(double until);
  void observe(double t);
  void start_interval(size_t demand, double now);
  void service(size_t demand, double now);
  std::vector<PointPrediction> horizon_predictions(size_t demand, std::vector<int>& demands) const;
  DispatchRequest request(double now, const std::vector<PointPrediction>& horizon, std::vector<int> demands) const;

  const Scenario& scenario_;
  SensorCell cell_;
  std::vector<RailState> states_;
  KalmanTracker tracker_;
  std::unique_ptr<Dispatcher> dispatcher_;
  GaussianNoise noise_;
  std::vector<double> demand_times_;

  std::optional<TrackState> track_;
  std::optional<DispatchPlan> plan_;
  double now_ = 0.0;
  int replans_ = 0;
  EpisodeResult result_;
};

void Episode::move_sensors(double until) {
  const double h = until - now_;
  if (plan_ && h > 0.0) {
    for (size_t i = 0; i < states_.size(); ++i) {
      const RailState& goal = plan_->tasks[i].goal;
      states_[i] = advance(states_[i], goal.u, goal.alpha, cell_.dynamics[i], h);
    }
  }
  now_ = until;
}

void Episode::observe(double t) {
  const int d = scenario_.dimension;
  VecN z = head(scenario_.trajectory.position(t), d);
  for (int i = 0; i < d; ++i) z(i) += scenario_.overhead.noise_sigma * noise_.next();
  track_ = track_ ? tracker_.update(tracker_.predict(*track_, t), z) : tracker_.initialize(z, t);
}

std::vector<PointPrediction> Episode::horizon_predictions(size_t demand, std::vector<int>& demands) const {
  std::vector<PointPrediction> horizon;
  for (size_t p = 0; p < scenario_.schedule.m && demand + p < demand_times_.size(); ++p) {
    horizon.push_back(tracker_.predict_point(*track_, demand_times_[demand + p]));
    demands.push_back(static_cast<int>(demand + p));
  }
  return horizon;
}

DispatchRequest Episode::request(double now, const std::vector<PointPrediction>& horizon,
                                 std::vector<int> demands) const {
  DispatchRequest r;
  r.now = now;
  r.states = &states_;
  r.horizon = &horizon;
  r.demands = std::move(demands);
  return r;
}

void Episode::start_interval(size_t demand, double now) {
  std::vector<int> demands;
  const std::vector<PointPrediction> horizon = horizon_predictions(demand, demands);
  plan_ = dispatcher_->plan(request(now, horizon, std::move(demands)));
  replans_ = 0;
}

void Episode::service(size_t demand, double now) {
  const HorizonSlot& slot = plan_->slots.front();
  DemandRecord record;
  record.demand = static_cast<int>(demand);
  record.time = now;
  record.truth = scenario_.trajectory.position(now);
  record.planned = to_point(slot.planned.mean);
  record.assigned = plan_->fusion_subset;
  const size_t k = scenario_.dispatch.k;
  const PoseSearchOptions& search = scenario_.dispatch.search;
  const Demand planned = cell_.demand_at(record.planned, now);
  const Demand truth = cell_.demand_at(record.truth, now);
  record.v_f = subset_visibility(cell_, record.assigned, states_, planned);
  record.v_p = best_possible_visibility(cell_, k, planned, search);
  record.v_n = normalized_visibility(record.v_f, record.v_p);
  record.v_f_true = subset_visibility(cell_, record.assigned, states_, truth);
  record.v_p_true = best_possible_visibility(cell_, k, truth, search);
  record.v_n_true = normalized_visibility(record.v_f_true, record.v_p_true);
  record.replans = replans_;
  record.coordination = plan_->coordination;
  result_.demands.push_back(std::move(record));

  for (size_t i = 0; i < states_.size(); ++i) {
    SensorRecord s;
    s.demand = static_cast<int>(demand);
    s.sensor = i;
    const SensorPose pose = cell_.sensors[i].pose(states_[i]);
    s.position = pose.position;
    s.alpha = pose.alpha;
    s.role = plan_->tasks[i].role;
    s.v_s = sensor_visibility(cell_, i, states_[i], planned);
    result_.sensors.push_back(s);
  }
}

EpisodeResult Episode::run() {
  size_t next_observation = 0;
  size_t next_demand = 0;
  now_ = std::min(observation_time(0), demand_times_.front());
  while (next_demand < demand_times_.size()) {
    const double t_obs = observation_time(next_observation);
    const double t_dem = demand_times_[next_demand];
    const double t = std::min(t_obs, t_dem);
    move_sensors(t);
    const bool observation_due = t_obs - t < kSameInstant;
    const bool demand_due = t_dem - t < kSameInstant;
    if (observation_due) {
      observe(t);
      ++next_observation;
    }
    // The first interval starts with the first observation (the object is seen); a demand
    // instant that comes before any plan is serviced from the initial configuration.
    if (!plan_ && track_) start_interval(next_demand, t);
    if (demand_due) {
      if (!plan_) throw ArgusError("no observation of the object before the first demand instant");
      service(next_demand, t);
      ++next_demand;
      if (next_demand < demand_times_.size()) start_interval(next_demand, t);
    } else if (observation_due && plan_) {
      std::vector<int> demands;
      const std::vector<PointPrediction> horizon = horizon_predictions(next_demand, demands);
      replans_ += dispatcher_->replan(*plan_, request(t, horizon, std::move(demands)));
    }
  }
  result_.summary = summarize(result_.demands, scenario_.weights);
  return std::move(result_);
}

}  // namespace

std::vector<double> demand_times(const Scenario& scenario) {
  const DemandSchedule& s = scenario.schedule;
  int count = s.count;
  if (count == 0) {
    const double span = scenario.trajectory.duration() - s.first_demand;
    count = span < 0.0 ? 0 : static_cast<int>(std::floor(span / s.delta + kSameInstant)) + 1;
  }
  if (count <= 0) throw ArgusError(scenario.source + ": dispatch.first_demand: comes after the object has left its path");
  std::vector<double> times(static_cast<size_t>(count));
  for (int j = 0; j < count; ++j) times[static_cast<size_t>(j)] = s.first_demand + j * s.delta;
  return times;
}

std::unique_ptr<Dispatcher> make_dispatcher(const SystemSpec& system, const SensorCell& cell,
                                            const DispatchOptions& options) {
  switch (system.dispatcher) {
    case DispatcherKind::kNonDispatching: return std::make_unique<NonDispatcher>(cell, options);
    case DispatcherKind::kAgents: return std::make_unique<AgentDispatcher>(cell, options, system.agents);
    case DispatcherKind::kHeuristic: break;
  }
  return std::make_unique<HeuristicDispatcher>(cell, options);
}

EpisodeSummary summarize(const std::vector<DemandRecord>& demands, const VisibilityWeights& weights) {
  EpisodeSummary s;
  if (demands.empty()) return s;
  s.min_v_n = s.min_v_n_true = std::numeric_limits<double>::infinity();
  for (const DemandRecord& d : demands) {
    s.mean_v_n += d.v_n;
    s.mean_v_f += d.v_f;
    s.mean_v_n_true += d.v_n_true;
    s.min_v_n = std::min(s.min_v_n, d.v_n);
    s.min_v_n_true = std::min(s.min_v_n_true, d.v_n_true);
    s.replans += d.replans;
  }
  const double n = static_cast<double>(demands.size());
  s.mean_v_n /= n;
  s.mean_v_f /= n;
  s.mean_v_n_true /= n;
  s.v_c = weights.w1 * s.min_v_n + weights.w2 * demands.front().v_n;
  return s;
}

EpisodeResult run_episode(const Scenario& scenario, const SystemSpec& system, std::uint64_t seed) {
  return Episode(scenario, system, seed).run();
}

}  // namespace argus

namespace argus {

std::vector<EpisodeResult> run_systems(const Scenario& scenario, const std::vector<std::string>& names,
                                       std::uint64_t seed) {
  std::vector<const SystemSpec*> selected;
  if (names.empty()) {
    for (const SystemSpec& s : scenario.systems) selected.push_back(&s);
  } else {
    for (const std::string& name : names) selected.push_back(&scenario.system(name));
  }
  std::vector<EpisodeResult> results;
  for (const SystemSpec* system : selected) results.push_back(run_episode(scenario, *system, seed));
  return results;
}

}  // namespace argus
