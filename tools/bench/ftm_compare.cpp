// argus-ftm-compare: the Flexible Tolerance Method beside a plain penalty Nelder-Mead on
// standard constrained problems with known optima (Himmelblau 1972). Prints a markdown table
// for docs/results.md (tools/make-results.sh runs it).

#include "argus/app/cli.hpp"
#include "argus/optimize/flexible_tolerance.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using Eigen::VectorXd;

struct Case {
  std::string name;
  argus::ConstrainedProblem problem;
  VectorXd start;
  double optimum;
};

std::vector<Case> cases() {
  argus::ConstrainedProblem rosen;
  rosen.objective = [](const VectorXd& x) {
    return x(0) * x(0) + x(1) * x(1) + 2 * x(2) * x(2) + x(3) * x(3) - 5 * x(0) - 5 * x(1) - 21 * x(2) + 7 * x(3);
  };
  rosen.inequalities = {
      [](const VectorXd& x) { return 8 - x.squaredNorm() - x(0) + x(1) - x(2) + x(3); },
      [](const VectorXd& x) { return 10 - x(0) * x(0) - 2 * x(1) * x(1) - x(2) * x(2) - 2 * x(3) * x(3) + x(0) + x(3); },
      [](const VectorXd& x) { return 5 - 2 * x(0) * x(0) - x(1) * x(1) - x(2) * x(2) - 2 * x(0) + x(1) + x(3); }};
  argus::ConstrainedProblem bracken;
  bracken.objective = [](const VectorXd& x) { return std::pow(x(0) - 2, 2) + std::pow(x(1) - 1, 2); };
  bracken.equalities = {[](const VectorXd& x) { return x(0) - 2 * x(1) + 1; }};
  bracken.inequalities = {[](const VectorXd& x) { return 1 - x(0) * x(0) / 4 - x(1) * x(1); }};
  return {{"Rosen-Suzuki (4 variables, 3 inequalities)", rosen, VectorXd::Zero(4), -44.0},
          {"Bracken-McCormick (2 variables, 1 equality, 1 inequality)", bracken, (VectorXd(2) << 2, 2).finished(), 1.393465}};
}

// Each problem by FTM and by the penalty method at two weights, with twice FTM's evaluations.
void compare() {
  argus::FtmOptions o;
  o.initial_size = 0.5;
  o.tolerance = 1e-7;
  std::printf("| problem | method | f found | f* | infeasibility T | evaluations |\n|---|---|---|---|---|---|\n");
  for (const Case& c : cases()) {
    const argus::FtmResult ftm = argus::minimize_flexible_tolerance(c.problem, c.start, o);
    std::printf("| %s | flexible tolerance | %.5f | %.5f | %.1e | %d |\n", c.name.c_str(), ftm.value, c.optimum,
                ftm.infeasibility, ftm.evaluations);
    for (double weight : {1e2, 1e4}) {
      argus::FtmOptions p = o;
      p.max_evaluations = 2 * ftm.evaluations;  // twice FTM's budget
      const argus::FtmResult nm = argus::minimize_penalty_nelder_mead(c.problem, c.start, weight, p);
      std::printf("| %s | penalty Nelder-Mead, weight %.0e | %.5f | %.5f | %.1e | %d |\n", c.name.c_str(), weight,
                  nm.value, c.optimum, nm.infeasibility, nm.evaluations);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-ftm-compare: the Flexible Tolerance Method beside a penalty Nelder-Mead on Himmelblau's\n"
               "constrained test problems, as a markdown table on stdout. It takes no options."};
  argus::standard_cli(app);
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;
  auto log = spdlog::stderr_color_mt("argus-ftm-compare");
  return argus::guarded_main(*log, [] {
    compare();
    return 0;
  });
}
