#include "argus/dispatch/normalized_visibility.hpp"

#include "argus/core/subsets.hpp"
#include "argus/dispatch/joint_positioning.hpp"
#include "argus/visibility/fusion.hpp"

#include <algorithm>
#include <functional>
#include <limits>

namespace argus {

double subset_visibility(const SensorCell& cell, const std::vector<size_t>& members,
                         const std::vector<RailState>& states, const Demand& demand) {
  std::vector<std::optional<Covariance>> informations;
  informations.reserve(members.size());
  for (size_t i : members) informations.push_back(sensor_information(cell, i, states[i], demand));
  return fused_visibility_of_information(informations, cell.norm);
}

namespace {

constexpr int kMostSweeps = 200;      // a bound on the work, never reached on the shipped cells
constexpr double kConverged = 1e-13;  // relative gain of a sweep below which the ascent has converged

// Coordinate ascent of `members` from `states` (updated) until a sweep gains nothing: not the
// dispatchers' fixed number of sweeps, since v_p must bound what they reach (two sweeps from
// the best-possible poses stopped up to 1.8 % short of a dispatcher's poses).
double ascend_to_convergence(const SensorCell& cell, const std::vector<size_t>& members,
                             const std::vector<FeasibleRegion>& regions, const Demand& demand,
                             const PoseSearchOptions& options, std::vector<RailState>& states) {
  PoseSearchOptions one_sweep = options;
  one_sweep.joint_sweeps = 1;
  double value = position_jointly(cell, members, regions, demand, one_sweep, states);
  for (int sweep = 1; sweep < kMostSweeps; ++sweep) {
    const double next = position_jointly(cell, members, regions, demand, one_sweep, states);
    const bool converged = next <= value * (1.0 + kConverged);
    value = std::max(value, next);
    if (converged) break;
  }
  return value;
}

// `members` (index order) positioned jointly over the whole rails and stages, each from
// starts[member]: the value v_p takes the maximum of.
double jointly_best(const SensorCell& cell, const std::vector<size_t>& members, const std::vector<RailState>& starts,
                    const Demand& demand, const PoseSearchOptions& options) {
  std::vector<FeasibleRegion> regions;
  std::vector<RailState> states;
  for (size_t i : members) {
    regions.push_back(whole_range(cell, i));
    states.push_back(starts[i]);
  }
  return ascend_to_convergence(cell, members, regions, demand, options, states);
}

// Sensors v_p cannot tell apart. Whole-range searches read of a sensor its rail, pan limits,
// tilt and model (its dynamics are not used), so two sensors equal in these have the same
// best-possible pose, the same occlusion, and put in the same place in a member list they give
// position_jointly the same result. rotation_offset is not read by v_p (visibility is planned
// at the axis); comparing it keeps the classes sound should that ever change.
bool interchangeable(const RailSensor& a, const RailSensor& b) {
  return a.rail.from == b.rail.from && a.rail.to == b.rail.to && a.pan.lo == b.pan.lo && a.pan.hi == b.pan.hi &&
         a.tilt == b.tilt && a.model == b.model && a.rotation_offset == b.rotation_offset;
}

// The class of every sensor; classes are numbered in the order of their first sensors, whose
// indices `firsts` receives.
std::vector<size_t> interchangeable_classes(const SensorCell& cell, std::vector<size_t>& firsts) {
  std::vector<size_t> class_of(cell.size());
  for (size_t i = 0; i < cell.size(); ++i) {
    const auto same = std::find_if(firsts.begin(), firsts.end(),
                                   [&](size_t f) { return interchangeable(cell.sensors[f], cell.sensors[i]); });
    class_of[i] = static_cast<size_t>(same - firsts.begin());
    if (same == firsts.end()) firsts.push_back(i);
  }
  return class_of;
}

// next[p][c]: the first sensor of class c at an index >= p, or n when there is none (the
// transitions of the subsequence automaton of the class list).
std::vector<std::vector<size_t>> first_of_class_from(const std::vector<size_t>& class_of, size_t classes) {
  const size_t n = class_of.size();
  std::vector<std::vector<size_t>> next(n + 1, std::vector<size_t>(classes, n));
  for (size_t p = n; p-- > 0;) {
    next[p] = next[p + 1];
    next[p][class_of[p]] = p;
  }
  return next;
}

// sums[p][r]: the sum of the r largest values[j] with j >= p, for r <= min(k, n - p); the
// entries beyond are +inf (no bound).
std::vector<std::vector<double>> largest_sums_from(const std::vector<double>& values, size_t k) {
  const size_t n = values.size();
  std::vector<std::vector<double>> sums(n + 1, std::vector<double>(k + 1, std::numeric_limits<double>::infinity()));
  sums[n][0] = 0.0;
  std::vector<double> largest;  // descending, at most k
  for (size_t p = n; p-- > 0;) {
    largest.insert(std::upper_bound(largest.begin(), largest.end(), values[p], std::greater<>()), values[p]);
    if (largest.size() > k) largest.pop_back();
    sums[p][0] = 0.0;
    for (size_t r = 1; r <= largest.size(); ++r) sums[p][r] = sums[p][r - 1] + largest[r - 1];
  }
  return sums;
}

// v_p by depth-first search over class sequences with branch and bound.
//
// position_jointly's result depends on the classes of its members in list order only, so the
// values the enumeration maximises over are those of the distinct class sequences c_1..c_k
// that occur as index-increasing subsequences of the class list. Each is visited once, at its
// leftmost members: after the last member p, a class is continued with its first sensor after
// p (a later one of the same class leaves fewer continuations, never more).
//
// Bound (naish2001a eq 6: the fused information is F = sum_j R_j^-1 over the members that see):
// spectral v_f = lambda_min(F) and Frobenius v_f = 1/||F^-1||_F <= lambda_min(F), and
// lambda_min(F) <= tr(F)/d <= sum_j T_j / d, with T_j the information-trace ceiling of sensor j
// anywhere on its rail at any pan (SensorModel::variance_floor). A branch whose members' T plus
// the largest T still available cannot beat the best value found is left out. Every value
// found is the fused visibility of real poses, so it never exceeds the bound: pruning never
// changes the maximum.
class ClassSequenceSearch {
 public:
  ClassSequenceSearch(const SensorCell& cell, size_t k, const Demand& demand, const PoseSearchOptions& options)
      : cell_(cell), demand_(demand), options_(options), k_(std::min(k, cell.size())) {
    std::vector<size_t> firsts;
    class_of_ = interchangeable_classes(cell, firsts);
    next_ = first_of_class_from(class_of_, firsts.size());
    take_class_poses(firsts);
    largest_ceilings_ = largest_sums_from(ceiling_, k_);
  }

  BestPossible run() {
    consider(incumbent());
    descend(0, 0.0);
    return best_;
  }

 private:
  // Per class, once: its best-possible pose, that pose's v_s and the trace ceiling T; and the
  // order classes are tried in (best v_s first, so good values come early and prune more).
  void take_class_poses(const std::vector<size_t>& firsts) {
    std::vector<PoseChoice> best(firsts.size());
    std::vector<double> ceiling(firsts.size());
    for (size_t c = 0; c < firsts.size(); ++c) {
      best[c] = best_possible_pose(cell_, firsts[c], demand_, options_);
      const Interval rail = whole_range(cell_, firsts[c]).positions;
      ceiling[c] = information_trace_ceiling(variance_floor(cell_, firsts[c], rail, demand_));
    }
    for (size_t c : class_of_) {
      starts_.push_back(best[c].state);
      visibility_.push_back(best[c].visibility);
      ceiling_.push_back(ceiling[c]);
    }
    order_.resize(firsts.size());
    for (size_t c = 0; c < order_.size(); ++c) order_[c] = c;
    std::stable_sort(order_.begin(), order_.end(),
                     [&](size_t a, size_t b) { return best[a].visibility > best[b].visibility; });
  }

  // The k sensors of the best v_s (ties: lower index), in index order: a subset the
  // enumeration evaluates too, and usually a good one.
  std::vector<size_t> incumbent() {
    std::vector<size_t> by_visibility(cell_.size());
    for (size_t i = 0; i < by_visibility.size(); ++i) by_visibility[i] = i;
    std::stable_sort(by_visibility.begin(), by_visibility.end(),
                     [&](size_t a, size_t b) { return visibility_[a] > visibility_[b]; });
    std::vector<size_t> members(by_visibility.begin(), by_visibility.begin() + static_cast<long>(k_));
    std::sort(members.begin(), members.end());
    incumbent_classes_ = classes_of(members);
    return members;
  }

  std::vector<size_t> classes_of(const std::vector<size_t>& members) const {
    std::vector<size_t> classes;
    classes.reserve(members.size());
    for (size_t i : members) classes.push_back(class_of_[i]);
    return classes;
  }

  // Extends members_ (the last at from - 1, their T summing to `chosen`) by every class that
  // can still be followed by enough sensors, leftmost members only.
  void descend(size_t from, double chosen) {
    const size_t remaining = k_ - members_.size();
    if (remaining == 0) {
      evaluate();
      return;
    }
    const size_t n = cell_.size();
    for (size_t c : order_) {
      const size_t q = next_[from][c];
      if (q == n || n - q < remaining) continue;
      const double with_q = chosen + ceiling_[q];
      if (cannot_beat_best(with_q + largest_ceilings_[q + 1][remaining - 1])) continue;
      members_.push_back(q);
      descend(q + 1, with_q);
      members_.pop_back();
    }
  }

  // True when a subset whose T sum to at most `trace_ceiling` cannot beat the best value:
  // v_f <= trace_ceiling / d. The relative margin covers rounding in the floors and in the
  // eigenvalues (about 1e-15); it only ever prunes less.
  bool cannot_beat_best(double trace_ceiling) const {
    constexpr double kRoundingMargin = 1e-9;
    return trace_ceiling / cell_.dimension * (1.0 + kRoundingMargin) <= best_.value;
  }

  void evaluate() {
    if (classes_of(members_) == incumbent_classes_) return;  // its value is in best_ already
    consider(members_);
  }

  void consider(const std::vector<size_t>& members) {
    best_.value = std::max(best_.value, jointly_best(cell_, members, starts_, demand_, options_));
    ++best_.evaluated;
  }

  const SensorCell& cell_;
  const Demand& demand_;
  const PoseSearchOptions& options_;
  const size_t k_;
  std::vector<size_t> class_of_;                    // per sensor
  std::vector<std::vector<size_t>> next_;           // first_of_class_from
  std::vector<RailState> starts_;                   // per sensor: its class's best-possible pose
  std::vector<double> visibility_;                  // per sensor: v_s there
  std::vector<double> ceiling_;                     // per sensor: T_j
  std::vector<std::vector<double>> largest_ceilings_;  // largest_sums_from(ceiling_)
  std::vector<size_t> order_;                       // classes, best v_s first
  std::vector<size_t> members_;                     // the branch being searched
  std::vector<size_t> incumbent_classes_;
  BestPossible best_;
};

}  // namespace

// The distinct class sequences of length k among the index-increasing subsequences of the
// class list: the leaves ClassSequenceSearch may visit. The standard count of distinct
// subsequences: a sensor of class c ends count[j - 1] sequences of length j, of which those
// its class's previous sensor already ended (the counts before that sensor) are not new.
// Doubles: the count is only compared with a limit, and C(64, 32) ~ 1.8e18 fits.
double best_possible_search_size(const SensorCell& cell, size_t k) {
  std::vector<size_t> firsts;
  const std::vector<size_t> class_of = interchangeable_classes(cell, firsts);
  k = std::min(k, cell.size());
  std::vector<double> count(k + 1, 0.0);
  count[0] = 1.0;
  std::vector<std::vector<double>> before_previous(firsts.size(), std::vector<double>(k + 1, 0.0));
  for (size_t c : class_of) {
    const std::vector<double> before = count;
    for (size_t j = 1; j <= k; ++j) count[j] += before[j - 1] - before_previous[c][j - 1];
    before_previous[c] = before;
  }
  return count[k];
}

BestPossible best_possible_visibility_by_enumeration(const SensorCell& cell, size_t k, const Demand& demand,
                                                     const PoseSearchOptions& options) {
  const size_t n = cell.size();
  std::vector<RailState> starts(n);
  for (size_t i = 0; i < n; ++i) starts[i] = best_possible_pose(cell, i, demand, options).state;
  BestPossible best;
  for_each_subset(n, k, [&](const std::vector<size_t>& members) {
    best.value = std::max(best.value, jointly_best(cell, members, starts, demand, options));
    ++best.evaluated;
  });
  return best;
}

BestPossible best_possible_visibility_by_search(const SensorCell& cell, size_t k, const Demand& demand,
                                                const PoseSearchOptions& options) {
  return ClassSequenceSearch(cell, k, demand, options).run();
}

double best_possible_visibility(const SensorCell& cell, size_t k, const Demand& demand,
                                const PoseSearchOptions& options) {
  return best_possible_visibility_by_search(cell, k, demand, options).value;
}

double best_possible_visibility(const SensorCell& cell, size_t k, const Demand& demand,
                                const PoseSearchOptions& options, const AchievedPoses& achieved) {
  const double searched = best_possible_visibility(cell, k, demand, options);
  // A subset of more than k sensors is not among v_p's (the non-dispatching baseline fuses all).
  if (achieved.members.empty() || achieved.members.size() > std::min(k, cell.size())) return searched;
  // The achieved value itself, not only its ascent: position_jointly evaluates the fused
  // visibility along another path, and v_n must not exceed 1 by a rounding.
  const double reached = subset_visibility(cell, achieved.members, achieved.states, demand);
  return std::max({searched, reached, jointly_best(cell, achieved.members, achieved.states, demand, options)});
}

double normalized_visibility(double achieved, double best_possible) {
  return best_possible > 0.0 ? achieved / best_possible : 0.0;
}

}  // namespace argus
