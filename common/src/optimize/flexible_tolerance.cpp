#include "argus/optimize/flexible_tolerance.hpp"

#include "argus/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace argus {

using Eigen::VectorXd;

std::string ConstrainedProblem::violation(const VectorXd& x0) const {
  if (!objective) return "objective: missing";
  const long n = x0.size();
  if (n == 0) return "x0: empty";
  if (!x0.allFinite()) return "x0: not finite";
  if (static_cast<long>(equalities.size()) >= n) return "equalities: there must be fewer than the " + std::to_string(n) + " variables";
  if ((lower.size() != 0 && lower.size() != n) || (upper.size() != 0 && upper.size() != n))
    return "bounds: lower and upper must have one entry per variable";
  if (lower.size() == n && upper.size() == n)
    for (long i = 0; i < n; ++i)
      if (!(lower(i) <= upper(i))) return "bounds: lower[" + std::to_string(i) + "] > upper[" + std::to_string(i) + "] (contradictory)";
  return "";
}

std::string FtmOptions::violation() const {
  if (!(initial_size > 0.0) || !std::isfinite(initial_size)) return "initial_size: must be a finite number > 0";
  if (!(tolerance > 0.0)) return "tolerance: must be > 0";
  if (max_evaluations < 1) return "max_evaluations: must be >= 1";
  if (feasibility_iterations < 1) return "feasibility_iterations: must be >= 1";
  return "";
}

double infeasibility(const ConstrainedProblem& problem, const VectorXd& x) {
  double sum = 0.0;
  for (const Function& h : problem.equalities) sum += std::pow(h(x), 2);
  for (const Function& g : problem.inequalities) sum += std::pow(std::min(g(x), 0.0), 2);
  for (long i = 0; i < problem.lower.size(); ++i) sum += std::pow(std::min(x(i) - problem.lower(i), 0.0), 2);
  for (long i = 0; i < problem.upper.size(); ++i) sum += std::pow(std::min(problem.upper(i) - x(i), 0.0), 2);
  return std::sqrt(sum);
}

namespace {

// Nelder-Mead coefficients (Himmelblau's alpha, gamma, beta).
constexpr double kReflect = 1.0, kExpand = 2.0, kContract = 0.5, kShrink = 0.5;

struct Vertex {
  VectorXd x;
  double value = 0.0;
};

VectorXd centroid(const std::vector<Vertex>& vs, size_t skip) {
  VectorXd c = VectorXd::Zero(vs.front().x.size());
  for (size_t i = 0; i < vs.size(); ++i)
    if (i != skip) c += vs[i].x;
  return c / static_cast<double>(vs.size() - (skip < vs.size() ? 1 : 0));
}

std::vector<Vertex> axis_polyhedron(const VectorXd& x0, size_t vertices, double size) {
  std::vector<Vertex> vs{{x0, 0.0}};
  for (size_t i = 1; i < vertices; ++i) {
    VectorXd x = x0;
    x(static_cast<long>((i - 1) % static_cast<size_t>(x0.size()))) += size;
    vs.push_back({x, 0.0});
  }
  return vs;
}

// Unconstrained Nelder-Mead on `f` from `start` until `good_enough(best)` or `iterations`.
Vertex nelder_mead(const Function& f, const VectorXd& start, double size, int iterations,
                   const std::function<bool(double)>& good_enough) {
  std::vector<Vertex> vs = axis_polyhedron(start, static_cast<size_t>(start.size()) + 1, size);
  for (Vertex& v : vs) v.value = f(v.x);
  for (int it = 0; it < iterations; ++it) {
    std::sort(vs.begin(), vs.end(), [](const Vertex& a, const Vertex& b) { return a.value < b.value; });
    if (good_enough(vs.front().value)) break;
    const size_t h = vs.size() - 1;
    const VectorXd c = centroid(vs, h);
    Vertex r{c + kReflect * (c - vs[h].x), 0.0};
    r.value = f(r.x);
    if (r.value < vs.front().value) {
      Vertex e{c + kExpand * (r.x - c), 0.0};
      e.value = f(e.x);
      vs[h] = e.value < r.value ? e : r;
    } else if (r.value < vs[h - 1].value) {
      vs[h] = r;
    } else {
      Vertex k{c + kContract * ((r.value < vs[h].value ? r.x : vs[h].x) - c), 0.0};
      k.value = f(k.x);
      if (k.value < std::min(vs[h].value, r.value)) {
        vs[h] = k;
      } else {
        for (size_t i = 1; i < vs.size(); ++i) {
          vs[i].x = vs.front().x + kShrink * (vs[i].x - vs.front().x);
          vs[i].value = f(vs[i].x);
        }
      }
    }
  }
  return *std::min_element(vs.begin(), vs.end(), [](const Vertex& a, const Vertex& b) { return a.value < b.value; });
}

class FlexibleTolerance {
 public:
  FlexibleTolerance(const ConstrainedProblem& problem, const FtmOptions& options)
      : problem_(problem), options_(options), m_(problem.equalities.size()) {}

  FtmResult run(const VectorXd& x0, const FtmProgress& progress) {
    const size_t n = static_cast<size_t>(x0.size());
    const size_t r = n - m_;  // degrees of freedom
    phi_ = 2.0 * static_cast<double>(m_ + 1) * options_.initial_size;
    std::vector<Vertex> vs = axis_polyhedron(x0, r + 1, options_.initial_size);
    for (Vertex& v : vs) place(v);
    FtmResult result;
    for (int it = 0; evaluations_ < options_.max_evaluations; ++it) {
      phi_ = std::min(phi_, spread(vs, r));
      // A vertex accepted under a looser tolerance must meet the tighter one too.
      for (Vertex& v : vs)
        if (infeasibility(problem_, v.x) > phi_) place(v);
      std::sort(vs.begin(), vs.end(), [](const Vertex& a, const Vertex& b) { return a.value < b.value; });
      fill(result, vs.front(), it);
      if (progress && !progress(result)) {
        result.message = "stopped by the caller";
        return result;
      }
      if (phi_ < options_.tolerance) {
        result.status = FtmStatus::kConverged;
        result.message = "the tolerance criterion fell below " + std::to_string(options_.tolerance);
        return result;
      }
      step(vs);
    }
    std::sort(vs.begin(), vs.end(), [](const Vertex& a, const Vertex& b) { return a.value < b.value; });
    fill(result, vs.front(), result.iterations);
    result.message = "stopped at the limit of " + std::to_string(options_.max_evaluations) + " evaluations";
    return result;
  }

 private:
  // (m + 1) / (r + 1) * sum of the vertices' distances to their centroid.
  double spread(const std::vector<Vertex>& vs, size_t r) const {
    const VectorXd c = centroid(vs, vs.size());
    double sum = 0.0;
    for (const Vertex& v : vs) sum += (v.x - c).norm();
    return static_cast<double>(m_ + 1) / static_cast<double>(r + 1) * sum;
  }

  // Makes v near-feasible (moving it by a search on T when it is not), then evaluates f.
  void place(Vertex& v) {
    if (infeasibility(problem_, v.x) > phi_) {
      const Function t = [&](const VectorXd& x) { return infeasibility(problem_, x); };
      v.x = nelder_mead(t, v.x, std::max(phi_, 1e-3 * options_.initial_size), options_.feasibility_iterations,
                        [&](double value) { return value <= phi_; }).x;
    }
    v.value = problem_.objective(v.x);
    ++evaluations_;
  }

  Vertex placed(const VectorXd& x) {
    Vertex v{x, 0.0};
    place(v);
    return v;
  }

  void step(std::vector<Vertex>& vs) {
    const size_t h = vs.size() - 1;
    const VectorXd c = centroid(vs, h);
    const Vertex r = placed(c + kReflect * (c - vs[h].x));
    if (r.value < vs.front().value) {
      const Vertex e = placed(c + kExpand * (r.x - c));
      vs[h] = e.value < r.value ? e : r;
    } else if (h == 0 || r.value < vs[h - 1].value) {
      vs[h] = r;
    } else {
      const Vertex k = placed(c + kContract * ((r.value < vs[h].value ? r.x : vs[h].x) - c));
      if (k.value < std::min(vs[h].value, r.value)) {
        vs[h] = k;
      } else {
        for (size_t i = 1; i < vs.size(); ++i) vs[i] = placed(vs.front().x + kShrink * (vs[i].x - vs.front().x));
      }
    }
  }

  void fill(FtmResult& result, const Vertex& best, int iterations) const {
    result.x = best.x;
    result.value = best.value;
    result.infeasibility = infeasibility(problem_, best.x);
    result.tolerance = phi_;
    result.evaluations = evaluations_;
    result.iterations = iterations;
  }

  const ConstrainedProblem& problem_;
  const FtmOptions& options_;
  size_t m_;
  double phi_ = 0.0;
  int evaluations_ = 0;
};

void check(const ConstrainedProblem& problem, const VectorXd& x0, const FtmOptions& options) {
  if (const std::string why = problem.violation(x0); !why.empty()) throw ArgusError("constrained problem: " + why);
  if (const std::string why = options.violation(); !why.empty()) throw ArgusError("optimizer options: " + why);
}

}  // namespace

FtmResult minimize_flexible_tolerance(const ConstrainedProblem& problem, const VectorXd& x0, const FtmOptions& options,
                                      const FtmProgress& progress) {
  check(problem, x0, options);
  return FlexibleTolerance(problem, options).run(x0, progress);
}

FtmResult minimize_penalty_nelder_mead(const ConstrainedProblem& problem, const VectorXd& x0, double weight,
                                       const FtmOptions& options) {
  check(problem, x0, options);
  int evaluations = 0;
  const Function penalised = [&](const VectorXd& x) {
    ++evaluations;
    return problem.objective(x) + weight * std::pow(infeasibility(problem, x), 2);
  };
  const int iterations = options.max_evaluations / 2;
  const Vertex best = nelder_mead(penalised, x0, options.initial_size, iterations, [](double) { return false; });
  FtmResult result;
  result.status = FtmStatus::kEvaluationLimit;
  result.x = best.x;
  result.value = problem.objective(best.x);
  result.infeasibility = infeasibility(problem, best.x);
  result.evaluations = evaluations;
  result.iterations = iterations;
  result.message = "penalty Nelder-Mead, weight " + std::to_string(weight);
  return result;
}

}  // namespace argus
