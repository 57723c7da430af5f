#include "combination_search.hpp"

#include "argus/visibility/fusion.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <numeric>

namespace argus::detail {

namespace {

constexpr size_t kUnlimited = CountLimits{}.at_most;

// Contribution of a proposal to instant i: the information of the sensor at its proposed
// pose (fused objective; zero where it would not see), or its stated v_ij (sum objective).
Contribution contribution_of(const JudgeInput& input, JudgeObjective objective, const ServicePlan& plan, size_t i) {
  Contribution c = Contribution::Zero();
  if (objective == JudgeObjective::kSumOfVisibilities) {
    c(0, 0) = plan.visibilities[i];
    return c;
  }
  const SensorCell& cell = *input.context.cell;
  const auto info = sensor_information(cell, plan.sensor, plan.poses[i], (*input.context.demands)[i]);
  if (info) c.topLeftCorner(cell.dimension, cell.dimension) = *info;
  return c;
}

Option option_of(const JudgeInput& input, JudgeObjective objective, const ServicePlan& plan, size_t rank, size_t m) {
  Option o;
  o.rank = rank;
  o.serves = plan.serviced;
  for (size_t i = 0; i < m; ++i)
    o.contribution.push_back(plan.serviced[i] ? contribution_of(input, objective, plan, i) : Contribution::Zero());
  return o;
}

// The smallest eigenvalue of the leading d x d block of a symmetric matrix, with its unit
// eigenvector (zero-padded to 3).
struct Eigenpair {
  double value = 0.0;
  Vec3 vector = Vec3::UnitX();
};

Eigenpair smallest_eigenpair(const Contribution& m, int d) {
  if (d == 1) return {m(0, 0), Vec3::UnitX()};
  if (d == 2) {
    // mean -/+ sqrt(half-difference^2 + off-diagonal^2); (b, lambda - a) is its eigenvector.
    const double a = m(0, 0), b = m(0, 1), c = m(1, 1);
    const double mean = 0.5 * (a + c), spread = std::hypot(0.5 * (a - c), b);
    const double lambda = mean - spread;
    Vec3 v(b, lambda - a, 0.0);
    if (v.squaredNorm() < 1e-300) v = a <= c ? Vec3::UnitX() : Vec3::UnitY();
    return {lambda, v.normalized()};
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(m);
  return {solver.eigenvalues()(0), solver.eigenvectors().col(0)};
}

// v_f from the information sum (matrix_norm.hpp's visibility_from_information), fixed size.
double fused_value(const Contribution& m, int d, MatrixNorm norm) {
  if (norm == MatrixNorm::kSpectral) return std::max(smallest_eigenpair(m, d).value, 0.0);
  return visibility_from_information(Covariance(m.topLeftCorner(d, d)), norm);
}

}  // namespace

CombinationProblem::CombinationProblem(const JudgeInput& input, const JudgeOptions& options)
    : input_(input),
      objective_(options.objective),
      norm_(input.context.cell->norm),
      dimension_(options.objective == JudgeObjective::kFusedVisibility ? input.context.cell->dimension : 1),
      weights_(*input.weights),
      limits_(input.referee->count_limits()),
      fused_floor_(input.referee->fused_visibility_floor()) {
  const size_t m = weights_.size();
  options_.resize(input.sensors);
  for (size_t j = 0; j < input.sensors; ++j) {
    for (size_t r = 1; r <= options.ranks; ++r) {
      const ServicePlan* plan = (*input.ranks)(j, r);
      if (!plan) break;
      if (plan->serviced.size() != m) throw ArgusError("judge: a proposal of sensor " + std::to_string(j) + " has " +
                                                       std::to_string(plan->serviced.size()) + " instants, not " +
                                                       std::to_string(m));
      // [0, ..., 0] is standing by, which every sensor has anyway (last).
      if (plan->first_serviced() >= 0) options_[j].push_back(option_of(input, objective_, *plan, r, m));
    }
    Option standby;
    standby.serves.assign(m, false);
    standby.contribution.assign(m, Contribution::Zero());
    options_[j].push_back(std::move(standby));
  }
}

double CombinationProblem::instant_value(const Contribution& total) const {
  if (objective_ == JudgeObjective::kSumOfVisibilities) return total(0, 0);
  return fused_value(total, dimension_, norm_);
}

bool CombinationProblem::interchangeable(size_t a, size_t b) const {
  const auto& x = options_[a];
  const auto& y = options_[b];
  if (x.size() != y.size()) return false;
  for (size_t o = 0; o < x.size(); ++o) {
    if (x[o].serves != y[o].serves) return false;
    for (size_t i = 0; i < instants(); ++i)
      if (x[o].contribution[i] != y[o].contribution[i]) return false;
  }
  return true;
}

double CombinationProblem::objective(const std::vector<size_t>& choice) const {
  double value = 0.0;
  for (size_t i = 0; i < instants(); ++i) {
    Contribution total = Contribution::Zero();
    for (size_t j = 0; j < sensors(); ++j) total += option(j, choice[j]).contribution[i];
    value += weights_[i] * instant_value(total);
  }
  return value;
}

std::vector<size_t> CombinationProblem::ranks_of(const std::vector<size_t>& choice) const {
  std::vector<size_t> ranks(sensors());
  for (size_t j = 0; j < sensors(); ++j) ranks[j] = option(j, choice[j]).rank;
  return ranks;
}

bool CombinationProblem::lawful(const std::vector<size_t>& choice) const {
  return input_.referee->satisfied(proposals_of(input_, ranks_of(choice)), input_.context);
}

std::vector<Violation> CombinationProblem::violations(const std::vector<size_t>& choice) const {
  return input_.referee->violations(proposals_of(input_, ranks_of(choice)), input_.context);
}

namespace {

// The instants' running totals and service counts of a (partial) combination.
struct Tally {
  std::vector<Contribution> total;
  std::vector<size_t> count;

  explicit Tally(const CombinationProblem& p) : total(p.instants(), Contribution::Zero()), count(p.instants(), 0) {}
  void add(const Option& o) {
    for (size_t i = 0; i < total.size(); ++i) {
      if (!o.serves[i]) continue;
      total[i] += o.contribution[i];
      ++count[i];
    }
  }
};

Tally tally_of(const CombinationProblem& p, const std::vector<size_t>& choice) {
  Tally t(p);
  for (size_t j = 0; j < p.sensors(); ++j) t.add(p.option(j, choice[j]));
  return t;
}

// ---- The greedy construction ----

class Construction {
 public:
  explicit Construction(const CombinationProblem& p)
      : p_(p), choice_(standbys(p)), tally_(p) {}

  Combination run() {
    cover_lower_limits();
    ascend();
    Combination c{choice_, p_.objective(choice_), p_.lawful(choice_)};
    return c;
  }

 private:
  static std::vector<size_t> standbys(const CombinationProblem& p) {
    std::vector<size_t> s(p.sensors());
    for (size_t j = 0; j < p.sensors(); ++j) s[j] = p.standby(j);
    return s;
  }

  // Objective change of replacing, at every instant, `out` options by `in` ones.
  double gain(const std::vector<const Option*>& out, const std::vector<const Option*>& in) const {
    double delta = 0.0;
    for (size_t i = 0; i < p_.instants(); ++i) {
      bool touched = false;
      Contribution total = tally_.total[i];
      for (const Option* o : out)
        if (o->serves[i]) total -= o->contribution[i], touched = true;
      for (const Option* o : in)
        if (o->serves[i]) total += o->contribution[i], touched = true;
      if (touched) delta += p_.weight(i) * (p_.instant_value(total) - p_.instant_value(tally_.total[i]));
    }
    return delta;
  }

  // Counts after the change stay within [at_least (only where already met), at_most].
  bool counts_allow(const std::vector<const Option*>& out, const std::vector<const Option*>& in) const {
    const CountLimits& limits = p_.limits();
    for (size_t i = 0; i < p_.instants(); ++i) {
      long count = static_cast<long>(tally_.count[i]);
      for (const Option* o : out) count -= o->serves[i];
      for (const Option* o : in) count += o->serves[i];
      if (limits.at_most != kUnlimited && count > static_cast<long>(limits.at_most)) return false;
      const bool was_met = tally_.count[i] >= limits.at_least;
      if (was_met && count < static_cast<long>(limits.at_least)) return false;
    }
    return true;
  }

  size_t short_instants_covered(const Option& o) const {
    size_t covered = 0;
    for (size_t i = 0; i < p_.instants(); ++i) covered += o.serves[i] && tally_.count[i] < p_.limits().at_least;
    return covered;
  }

  void set(size_t j, size_t option) {
    choice_[j] = option;
    tally_ = tally_of(p_, choice_);  // from scratch: no drift from subtractions
  }

  void cover_lower_limits() {
    for (;;) {
      size_t best_j = 0, best_o = 0, best_cover = 0;
      double best_gain = -1.0;
      for (size_t j = 0; j < p_.sensors(); ++j) {
        if (choice_[j] != p_.standby(j)) continue;
        for (size_t o = 0; o < p_.standby(j); ++o) {
          const Option& option = p_.option(j, o);
          const size_t cover = short_instants_covered(option);
          if (cover == 0 || !counts_allow({}, {&option})) continue;
          const double g = gain({}, {&option});
          if (cover > best_cover || (cover == best_cover && g > best_gain)) {
            best_j = j, best_o = o, best_cover = cover, best_gain = g;
          }
        }
      }
      if (best_cover == 0) return;
      set(best_j, best_o);
    }
  }

  struct Move {
    size_t j = 0, option = 0;
    std::optional<size_t> out;  // a sensor sent to stand by to make room
    double gain = 0.0;
  };

  // The first instant at which `in` would take the count above the upper limit (replacing
  // `current`), if any.
  std::optional<size_t> overflow(const Option& current, const Option& in) const {
    const size_t at_most = p_.limits().at_most;
    if (at_most == kUnlimited) return std::nullopt;
    for (size_t i = 0; i < p_.instants(); ++i)
      if (in.serves[i] && !current.serves[i] && tally_.count[i] >= at_most) return i;
    return std::nullopt;
  }

  // Moving sensor j to option o, and when an instant is full, also sending one of the sensors
  // servicing it to stand by: the best such move if it beats `best`.
  void consider(size_t j, size_t o, Move& best) const {
    const Option& current = p_.option(j, choice_[j]);
    const Option& in = p_.option(j, o);
    const std::optional<size_t> full = overflow(current, in);
    if (!full) {
      if (!counts_allow({&current}, {&in})) return;
      const double g = gain({&current}, {&in});
      if (g > best.gain) best = {j, o, std::nullopt, g};
      return;
    }
    for (size_t b = 0; b < p_.sensors(); ++b) {
      if (b == j || !p_.option(b, choice_[b]).serves[*full]) continue;
      const Option& leaving = p_.option(b, choice_[b]);
      if (!counts_allow({&current, &leaving}, {&in})) continue;
      const double g = gain({&current, &leaving}, {&in});
      if (g > best.gain) best = {j, o, b, g};
    }
  }

  // Steepest ascent; every move strictly improves, so it ends. The pass limit only bounds
  // the time: a round's worth of additions (the instants' room) and changes of everyone.
  void ascend() {
    constexpr double kRelativeGain = 1e-12;
    const size_t room = p_.limits().at_most == kUnlimited ? p_.sensors() : std::min(p_.limits().at_most, p_.sensors());
    const size_t passes = p_.instants() * room + p_.sensors() + 8;
    for (size_t pass = 0; pass < passes; ++pass) {
      Move best;
      for (size_t j = 0; j < p_.sensors(); ++j)
        for (size_t o = 0; o < p_.options(j).size(); ++o)
          if (o != choice_[j]) consider(j, o, best);
      if (best.gain <= kRelativeGain * std::max(1.0, std::abs(p_.objective(choice_)))) return;
      if (best.out) choice_[*best.out] = p_.standby(*best.out);
      set(best.j, best.option);
    }
  }

  const CombinationProblem& p_;
  std::vector<size_t> choice_;
  Tally tally_;
};

// ---- The branch and bound ----

// Weightings W (symmetric, positive semi-definite, unit trace) that the bound tries: for any
// of them lambda_min(F) <= <W, F>, since lambda_min(F) is the minimum of <W, F> over all
// such W. Rank one, W = v v^T, is a direction; mixtures with the isotropic I/d (down to
// I/d itself, the trace bound) make every sensor count once for all directions at the same
// time, which directions alone do not: a sensor that sees well along x and another that sees
// well along y would each fill both bounds.
std::vector<Eigen::Matrix3d> bound_weightings(int dimension) {
  std::vector<Vec3> directions;
  if (dimension == 1) return {Eigen::Matrix3d(Vec3::UnitX() * Vec3::UnitX().transpose())};
  if (dimension == 2) {
    for (int k = 0; k < 8; ++k) directions.emplace_back(std::cos(k * kPi / 8), std::sin(k * kPi / 8), 0.0);
  } else {
    // The 13 directions of a cube's axes, face diagonals and body diagonals (one of each pair).
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z) {
          const bool first_of_pair = x > 0 || (x == 0 && (y > 0 || (y == 0 && z > 0)));
          if (first_of_pair) directions.push_back(Vec3(x, y, z).normalized());
        }
  }
  Eigen::Matrix3d isotropic = Eigen::Matrix3d::Zero();
  isotropic.topLeftCorner(dimension, dimension).setIdentity();
  isotropic /= dimension;
  std::vector<Eigen::Matrix3d> weightings{isotropic};
  for (const double share : {1.0 / 3.0, 2.0 / 3.0, 1.0})
    for (const Vec3& v : directions) weightings.push_back((1.0 - share) * isotropic + share * v * v.transpose());
  return weightings;
}

// The `cap` largest of a list of non-negative numbers, kept as running prefix sums.
class TopValues {
 public:
  explicit TopValues(size_t cap) : cap_(cap) {}
  void add(double v) {
    if (cap_ == kUnlimited) {
      all_ += v;
      return;
    }
    values_.insert(std::upper_bound(values_.begin(), values_.end(), v, std::greater<double>()), v);
    if (values_.size() > cap_) values_.pop_back();
  }
  // Sum of the c largest.
  double sum(size_t c) const {
    if (cap_ == kUnlimited) return all_;
    double s = 0.0;
    for (size_t t = 0; t < std::min(c, values_.size()); ++t) s += values_[t];
    return s;
  }

 private:
  size_t cap_;
  double all_ = 0.0;
  std::vector<double> values_;
};

class BranchAndBound {
 public:
  BranchAndBound(const CombinationProblem& p, std::optional<Combination> incumbent, const StopPredicate& should_stop)
      : p_(p), should_stop_(should_stop), best_(std::move(incumbent)), choice_(p.sensors()) {
    choose_weightings();
    order_sensors();
    precompute_suffixes();
  }

  SearchResult run() {
    Tally root(p_);
    result_.bound = upper_bound(root, 0, true);
    const bool finished = descend(0, root);
    result_.complete = finished;
    result_.best = best_;
    if (finished && best_) result_.bound = best_->value;
    return result_;
  }

 private:
  // Strongest sensors first (the most any one of their options is worth alone); sensors with
  // the same options side by side, so that only one order of them is searched (a twin takes
  // an option no earlier in the list than its predecessor's: every combination has one such
  // arrangement, so nothing is lost).
  void order_sensors() {
    const size_t n = p_.sensors();
    std::vector<double> potential(n, 0.0);
    std::vector<size_t> family(n);
    for (size_t j = 0; j < n; ++j) {
      for (const Option& o : p_.options(j)) {
        double alone = 0.0;
        for (size_t i = 0; i < p_.instants(); ++i)
          if (o.serves[i]) alone += p_.weight(i) * p_.instant_value(o.contribution[i]);
        potential[j] = std::max(potential[j], alone);
      }
      family[j] = j;
      for (size_t e = 0; e < j; ++e)
        if (family[e] == e && p_.interchangeable(e, j)) {
          family[j] = e;
          break;
        }
    }
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0);
    std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) {
      if (potential[family[a]] != potential[family[b]]) return potential[family[a]] > potential[family[b]];
      return family[a] < family[b];
    });
    twin_of_previous_.assign(n, false);
    for (size_t q = 1; q < n; ++q) twin_of_previous_[q] = family[order_[q]] == family[order_[q - 1]];
  }

  // Every instant tries the fixed weightings and, from the incumbent, the mixtures of the
  // projections on its fused information's eigenvectors there: the best weighting of the
  // bound at the optimum is such a mixture, and the incumbent is usually close to it.
  void choose_weightings() {
    const std::vector<Eigen::Matrix3d> fixed = bound_weightings(p_.dimension());
    const int d = p_.dimension();
    const Tally incumbent = best_ ? tally_of(p_, best_->choice) : Tally(p_);
    for (size_t i = 0; i < p_.instants(); ++i) {
      std::vector<Eigen::Matrix3d> w = fixed;
      if (d > 1) {
        // Eigenvectors of the d x d block, padded with zeros (a padded I/d block would not do:
        // its padding's eigenvector is orthogonal to every contribution).
        Eigen::SelfAdjointEigenSolver<Covariance> solver(Covariance(incumbent.total[i].topLeftCorner(d, d)));
        Vec3 weak = Vec3::Zero(), next = Vec3::Zero();
        weak.head(d) = solver.eigenvectors().col(0);
        next.head(d) = solver.eigenvectors().col(1);
        for (int k = 0; k <= 10; ++k) {
          const double t = 0.5 + 0.05 * k;  // from an even mix to the weakest direction alone
          w.push_back(t * weak * weak.transpose() + (1.0 - t) * next * next.transpose());
        }
      }
      weightings_.push_back(std::move(w));
    }
  }

  static double weighted(const Option& o, size_t i, const Eigen::Matrix3d& w) {
    return o.serves[i] ? w.cwiseProduct(o.contribution[i]).sum() : 0.0;
  }
  static double directional(const Option& o, size_t i, const Vec3& v) {
    return o.serves[i] ? v.dot(o.contribution[i] * v) : 0.0;
  }

  // For every instant, weighting and position p: the largest <W, I> the sensors order_[p..]
  // can add (one option each), and how many of them could service the instant at all.
  void precompute_suffixes() {
    const size_t n = p_.sensors(), m = p_.instants(), dirs = weightings_.front().size();
    const size_t cap = p_.limits().at_most == kUnlimited ? kUnlimited : std::min(p_.limits().at_most, n);
    tops_.assign(m * dirs * (n + 1), TopValues(cap));
    can_serve_.assign(m * (n + 1), 0);
    for (size_t i = 0; i < m; ++i) {
      for (size_t d = 0; d < dirs; ++d) {
        TopValues running(cap);
        tops_[index(i, d, n)] = running;
        for (size_t p = n; p-- > 0;) {
          double best = 0.0;
          for (const Option& o : p_.options(order_[p])) best = std::max(best, weighted(o, i, weightings_[i][d]));
          running.add(best);
          tops_[index(i, d, p)] = running;
        }
      }
      for (size_t p = n; p-- > 0;) {
        bool serves = false;
        for (const Option& o : p_.options(order_[p])) serves = serves || o.serves[i];
        can_serve_[i * (n + 1) + p] = can_serve_[i * (n + 1) + p + 1] + serves;
      }
    }
  }

  size_t index(size_t i, size_t d, size_t p) const {
    return (i * weightings_.front().size() + d) * (p_.sensors() + 1) + p;
  }

  size_t room(const Tally& t, size_t i) const {
    const size_t at_most = p_.limits().at_most;
    if (at_most == kUnlimited) return kUnlimited;
    return at_most > t.count[i] ? at_most - t.count[i] : 0;
  }

  // An upper bound of instant i's value once the sensors order_[p..] have chosen: for any
  // weighting W, lambda_min(F + sum I) <= <W, F> + (the largest `room` <W, I> they can add),
  // and v_f <= lambda_min under both norms. The sum objective is the one-dimensional case,
  // where this is exact per instant. `refined` also tries the direction of F's own smallest
  // eigenvalue, which costs a pass over the sensors.
  double instant_bound(const Tally& t, size_t i, size_t p, bool refined) const {
    const size_t c = room(t, i);
    if (c == 0 || p == p_.sensors()) return p_.instant_value(t.total[i]);
    double bound = std::numeric_limits<double>::infinity();
    for (size_t d = 0; d < weightings_[i].size(); ++d)
      bound = std::min(bound, weightings_[i][d].cwiseProduct(t.total[i]).sum() + tops_[index(i, d, p)].sum(c));
    if (refined && p_.dimension() > 1 && t.count[i] > 0) bound = std::min(bound, eigen_direction_bound(t, i, p, c));
    return bound;
  }

  double eigen_direction_bound(const Tally& t, size_t i, size_t p, size_t c) const {
    const Eigenpair weakest = smallest_eigenpair(t.total[i], p_.dimension());
    TopValues top(c);
    for (size_t q = p; q < p_.sensors(); ++q) {
      double best = 0.0;
      for (const Option& o : p_.options(order_[q])) best = std::max(best, directional(o, i, weakest.vector));
      top.add(best);
    }
    return weakest.value + top.sum(c);
  }

  double upper_bound(const Tally& t, size_t p, bool refined) const {
    double bound = 0.0;
    for (size_t i = 0; i < p_.instants(); ++i) bound += p_.weight(i) * instant_bound(t, i, p, refined);
    return bound;
  }

  // The rules that count, and a fused floor, can still be met from here.
  bool may_still_hold(const Tally& t, size_t p) const {
    const size_t n = p_.sensors();
    for (size_t i = 0; i < p_.instants(); ++i) {
      if (t.count[i] + can_serve_[i * (n + 1) + p] < p_.limits().at_least) return false;
      if (p_.fused() && p_.fused_floor() > 0.0 && instant_bound(t, i, p, true) < p_.fused_floor()) return false;
    }
    return true;
  }

  // Whether the bound says the node cannot beat the incumbent: first with the fixed
  // directions, then, if that is not enough, with each instant's own weakest direction.
  bool cannot_improve(const Tally& t, size_t p) const {
    if (!best_) return false;
    return upper_bound(t, p, false) <= best_->value || upper_bound(t, p, true) <= best_->value;
  }

  bool fits(const Tally& t, const Option& o) const {
    for (size_t i = 0; i < p_.instants(); ++i)
      if (o.serves[i] && room(t, i) == 0) return false;
    return true;
  }

  // Returns false when told to stop.
  bool descend(size_t p, const Tally& t) {
    if (should_stop_()) return false;
    ++result_.nodes;
    p = past_forced_standbys(p, t);
    if (p == p_.sensors()) {
      leaf();
      return true;
    }
    if (!may_still_hold(t, p) || cannot_improve(t, p)) return true;
    const size_t j = order_[p];
    for (size_t o : options_by_gain(p, t)) {
      choice_[j] = o;
      if (o == p_.standby(j)) {
        if (!descend(p + 1, t)) return false;
        continue;
      }
      Tally next = t;
      next.add(p_.option(j, o));
      if (!descend(p + 1, next)) return false;
    }
    return true;
  }

  // Sensors from position p on with nothing that fits but standing by stand by: no branch.
  size_t past_forced_standbys(size_t p, const Tally& t) {
    for (; p < p_.sensors(); ++p) {
      const size_t j = order_[p];
      const size_t earliest = twin_of_previous_[p] ? choice_[order_[p - 1]] : 0;
      for (size_t o = earliest; o < p_.standby(j); ++o)
        if (fits(t, p_.option(j, o))) return p;
      choice_[j] = p_.standby(j);
    }
    return p;
  }

  // The options of the sensor at position p that fit (and, for a twin, come no earlier than
  // its predecessor's), the most valuable first; standing by last among equals.
  std::vector<size_t> options_by_gain(size_t p, const Tally& t) const {
    const size_t j = order_[p];
    const size_t earliest = twin_of_previous_[p] ? choice_[order_[p - 1]] : 0;
    std::vector<std::pair<double, size_t>> ranked;
    for (size_t o = earliest; o < p_.options(j).size(); ++o) {
      const Option& option = p_.option(j, o);
      if (!fits(t, option)) continue;
      double g = 0.0;
      for (size_t i = 0; i < p_.instants(); ++i)
        if (option.serves[i])
          g += p_.weight(i) * (p_.instant_value(t.total[i] + option.contribution[i]) - p_.instant_value(t.total[i]));
      ranked.emplace_back(g, o);
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<size_t> out;
    for (const auto& [g, o] : ranked) out.push_back(o);
    return out;
  }

  void leaf() {
    const double value = p_.objective(choice_);
    if (best_ && value <= best_->value) return;
    if (!p_.lawful(choice_)) return;
    best_ = Combination{choice_, value, true};
  }

  const CombinationProblem& p_;
  const StopPredicate& should_stop_;
  std::optional<Combination> best_;
  std::vector<std::vector<Eigen::Matrix3d>> weightings_;  // per instant
  std::vector<size_t> choice_;
  std::vector<size_t> order_;
  std::vector<bool> twin_of_previous_;
  std::vector<TopValues> tops_;
  std::vector<size_t> can_serve_;
  SearchResult result_;
};

}  // namespace

Combination construct(const CombinationProblem& problem) { return Construction(problem).run(); }

SearchResult branch_and_bound(const CombinationProblem& problem, std::optional<Combination> incumbent,
                              const StopPredicate& should_stop) {
  return BranchAndBound(problem, std::move(incumbent), should_stop).run();
}

}  // namespace argus::detail
