#include "argus/optimize/flexible_tolerance.hpp"

#include "argus/core/types.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace argus {
namespace {

using Eigen::VectorXd;

// Rosen-Suzuki (Himmelblau 1972, problem 17): optimum x* = (0, 1, 2, -1), f* = -44.
ConstrainedProblem rosen_suzuki() {
  ConstrainedProblem p;
  p.objective = [](const VectorXd& x) {
    return x(0) * x(0) + x(1) * x(1) + 2 * x(2) * x(2) + x(3) * x(3) - 5 * x(0) - 5 * x(1) - 21 * x(2) + 7 * x(3);
  };
  p.inequalities = {
      [](const VectorXd& x) { return 8 - x.squaredNorm() - x(0) + x(1) - x(2) + x(3); },
      [](const VectorXd& x) { return 10 - x(0) * x(0) - 2 * x(1) * x(1) - x(2) * x(2) - 2 * x(3) * x(3) + x(0) + x(3); },
      [](const VectorXd& x) { return 5 - 2 * x(0) * x(0) - x(1) * x(1) - x(2) * x(2) - 2 * x(0) + x(1) + x(3); },
  };
  return p;
}

// Bracken & McCormick (Himmelblau 1972, problem 1): min (x1 - 2)^2 + (x2 - 1)^2 with
// x1 - 2 x2 + 1 = 0 and 1 - x1^2/4 - x2^2 >= 0; x* = (0.8229, 0.9114), f* = 1.3935.
ConstrainedProblem bracken_mccormick() {
  ConstrainedProblem p;
  p.objective = [](const VectorXd& x) { return std::pow(x(0) - 2, 2) + std::pow(x(1) - 1, 2); };
  p.equalities = {[](const VectorXd& x) { return x(0) - 2 * x(1) + 1; }};
  p.inequalities = {[](const VectorXd& x) { return 1 - x(0) * x(0) / 4 - x(1) * x(1); }};
  return p;
}

TEST(FlexibleTolerance, SolvesRosenSuzuki) {
  FtmOptions o;
  o.initial_size = 0.5;
  o.tolerance = 1e-7;
  const FtmResult r = minimize_flexible_tolerance(rosen_suzuki(), VectorXd::Zero(4), o);
  EXPECT_EQ(r.status, FtmStatus::kConverged) << r.message;
  // The polyhedron settles on the constraint boundary a little short of x*: f to 0.1 %, x to 0.1
  // (here f = -43.975 at distance 0.075 from x*; the objective is flat there).
  EXPECT_NEAR(r.value, -44.0, 0.05);
  EXPECT_LT(r.infeasibility, 1e-4);
  const VectorXd expected = (VectorXd(4) << 0, 1, 2, -1).finished();
  EXPECT_LT((r.x - expected).norm(), 0.1) << r.x.transpose();
}

TEST(FlexibleTolerance, SolvesAnEqualityConstrainedProblem) {
  FtmOptions o;
  o.initial_size = 0.3;
  o.tolerance = 1e-7;
  const FtmResult r = minimize_flexible_tolerance(bracken_mccormick(), (VectorXd(2) << 2, 2).finished(), o);
  EXPECT_EQ(r.status, FtmStatus::kConverged) << r.message;
  EXPECT_NEAR(r.value, 1.3935, 0.01);
  EXPECT_NEAR(r.x(0), 0.8229, 0.01);
  EXPECT_NEAR(r.x(1), 0.9114, 0.01);
  EXPECT_LT(r.infeasibility, 1e-4);
}

TEST(FlexibleTolerance, RespectsBoundsAndStopsAtItsBudget) {
  ConstrainedProblem p;
  p.objective = [](const VectorXd& x) { return -x.sum(); };  // wants to run off to +infinity
  p.lower = VectorXd::Zero(3);
  p.upper = VectorXd::Ones(3);
  FtmOptions o;
  o.tolerance = 1e-6;
  const FtmResult r = minimize_flexible_tolerance(p, VectorXd::Constant(3, 0.5), o);
  EXPECT_EQ(r.status, FtmStatus::kConverged) << r.message;
  EXPECT_NEAR(r.value, -3.0, 1e-3);
  EXPECT_LT(r.infeasibility, 1e-4);
  o.max_evaluations = 10;
  EXPECT_EQ(minimize_flexible_tolerance(p, VectorXd::Constant(3, 0.5), o).status, FtmStatus::kEvaluationLimit);
}

TEST(FlexibleTolerance, RejectsMalformedProblems) {
  ConstrainedProblem p = rosen_suzuki();
  p.lower = VectorXd::Ones(4);
  p.upper = VectorXd::Zero(4);
  EXPECT_THROW(minimize_flexible_tolerance(p, VectorXd::Zero(4), {}), ArgusError);  // contradictory bounds
  FtmOptions bad;
  bad.initial_size = -1;
  EXPECT_THROW(minimize_flexible_tolerance(rosen_suzuki(), VectorXd::Zero(4), bad), ArgusError);
  EXPECT_THROW(minimize_flexible_tolerance(rosen_suzuki(), VectorXd::Zero(0), {}), ArgusError);
}

TEST(PenaltyNelderMead, IsTheBaselineOnTheSameProblems) {
  FtmOptions o;
  o.initial_size = 0.5;
  const FtmResult r = minimize_penalty_nelder_mead(rosen_suzuki(), VectorXd::Zero(4), 1e4, o);
  EXPECT_NEAR(r.value, -44.0, 0.5);  // close, slightly infeasible: the penalty's nature
}

}  // namespace
}  // namespace argus
