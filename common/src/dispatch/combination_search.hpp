#pragma once
// The judge's branch and bound over combinations of proposals (judge.hpp), and the greedy
// construction it starts from, which also repairs the IDDFS's fallback. Private to dispatch/.

#include "argus/dispatch/judge.hpp"

#include <optional>
#include <vector>

namespace argus::detail {

// What one sensor adds to one instant: its information matrix R^-1 at its proposed pose in
// the leading d x d block (fused objective), or [v_ij] in the top-left entry (sum objective).
// Fixed 3 x 3 storage keeps the search's arithmetic free of size checks.
using Contribution = Eigen::Matrix3d;

// One way a sensor can take part in a round: one of its proposals, or standing by.
struct Option {
  size_t rank = kStandBy;
  std::vector<bool> serves;                // per horizon instant
  std::vector<Contribution> contribution;  // per instant (zero where it does not serve)
};

// The proposals weighed, as contributions to every instant, with the rules' limits.
class CombinationProblem {
 public:
  CombinationProblem(const JudgeInput& input, const JudgeOptions& options);

  size_t sensors() const { return options_.size(); }
  size_t instants() const { return weights_.size(); }
  const std::vector<Option>& options(size_t sensor) const { return options_[sensor]; }
  const Option& option(size_t sensor, size_t index) const { return options_[sensor][index]; }
  size_t standby(size_t sensor) const { return options_[sensor].size() - 1; }  // always last
  double weight(size_t instant) const { return weights_[instant]; }
  int dimension() const { return dimension_; }  // of the contributions: d (fused) or 1 (sum)
  const CountLimits& limits() const { return limits_; }
  double fused_floor() const { return fused_floor_; }
  bool fused() const { return objective_ == JudgeObjective::kFusedVisibility; }

  // The value of one instant whose servicing sensors' contributions add up to `total`.
  double instant_value(const Contribution& total) const;
  // The objective of a combination (an option index per sensor), summed in sensor order.
  double objective(const std::vector<size_t>& choice) const;
  // Whether the combination keeps every rule (the referee's own check).
  bool lawful(const std::vector<size_t>& choice) const;
  std::vector<Violation> violations(const std::vector<size_t>& choice) const;
  std::vector<size_t> ranks_of(const std::vector<size_t>& choice) const;
  // Whether two sensors' options are the same in every respect but who offers them.
  bool interchangeable(size_t a, size_t b) const;

 private:
  const JudgeInput& input_;
  JudgeObjective objective_;
  MatrixNorm norm_;
  int dimension_;
  std::vector<double> weights_;
  std::vector<std::vector<Option>> options_;
  CountLimits limits_;
  double fused_floor_;
};

struct Combination {
  std::vector<size_t> choice;  // option index per sensor
  double value = 0.0;
  bool lawful = false;
};

// Greedy: stand everyone by, meet the lower count limits with the options that cover the
// most instants still short (best gain first), never above the upper limits; then steepest
// ascent over moves of one sensor to another option, or of one in and one out at an instant
// that is full. Polynomial; it keeps the rules whenever it finds a way to.
Combination construct(const CombinationProblem& problem);

struct SearchResult {
  std::optional<Combination> best;  // the best lawful combination found
  bool complete = false;            // the whole tree was searched: `best` is optimal
  double bound = 0.0;               // upper bound of the objective at the root
  size_t nodes = 0;
};

// Depth first over the sensors (strongest first), each branch one of its options, cut where
// the admissible bound cannot beat the incumbent or a count limit can no longer be met.
SearchResult branch_and_bound(const CombinationProblem& problem, std::optional<Combination> incumbent,
                              const StopPredicate& should_stop);

}  // namespace argus::detail
