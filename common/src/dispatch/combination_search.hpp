#pragma once
// The branch-and-bound judge's search (judge.hpp), private to dispatch/.
//
// Every sensor's proposal may be accepted in part: a sensor told to skip some of the instants
// its plan services can still reach every pose of the others (it has more time, and the
// motion through the skipped pose was itself admissible). So once each sensor's plan is fixed,
// who services an instant is a choice of that instant alone: at most `at_most` and at least
// `at_least` of the sensors whose plans service it, for the best value there. The search
// solves those choices one instant at a time, each by a branch and bound over subsets.

#include "argus/dispatch/judge.hpp"

#include <optional>
#include <vector>

namespace argus::detail {

// What one sensor's plan adds to one instant: its information matrix R^-1 at its proposed
// pose in the leading d x d block (fused objective), or [v_ij] in the top-left entry (sum
// objective). Fixed 3 x 3 storage keeps the arithmetic free of size checks.
using Contribution = Eigen::Matrix3d;

struct Candidate {
  size_t sensor = 0;
  Contribution contribution = Contribution::Zero();
};

// The value of an instant under an objective: v_f of the summed information, or the sum.
class InstantValue {
 public:
  InstantValue(JudgeObjective objective, MatrixNorm norm, int dimension);
  double operator()(const Contribution& total) const;
  int dimension() const { return dimension_; }  // of the contributions: d (fused) or 1 (sum)
  bool fused() const { return objective_ == JudgeObjective::kFusedVisibility; }

 private:
  JudgeObjective objective_;
  MatrixNorm norm_;
  int dimension_;
};

struct InstantChoice {
  std::vector<size_t> servers;  // indices into the candidates, ascending
  double value = 0.0;
  bool complete = true;  // the search proved it best (false: stopped early, the best found)
  bool lawful = true;    // the count limits (and a fused floor) hold
};

// The best servers of one instant: greedy additions and exchanges first, then (unless
// `should_stop` says stop at once) a depth-first branch and bound over subsets, whose bound
// is lambda_min(F + sum I) <= <W, F> + (the largest <W, I> of the remaining candidates) for
// unit-trace positive semi-definite weightings W (v_f <= lambda_min under both norms).
InstantChoice best_servers(const std::vector<Candidate>& candidates, const InstantValue& value,
                           const CountLimits& limits, double fused_floor, const StopPredicate& should_stop);

}  // namespace argus::detail
