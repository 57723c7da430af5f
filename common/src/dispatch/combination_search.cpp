#include "combination_search.hpp"

#include "argus/visibility/matrix_norm.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <numeric>

namespace argus::detail {

namespace {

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
    const double lambda = 0.5 * (a + c) - std::hypot(0.5 * (a - c), b);
    Vec3 v(b, lambda - a, 0.0);
    if (v.squaredNorm() < 1e-300) v = a <= c ? Vec3::UnitX() : Vec3::UnitY();
    return {lambda, v.normalized()};
  }
  // The iterative solver: the closed form loses about 1e-9 of the trace on the smallest
  // eigenvalue, which is all of it for a nearly singular sum.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
  return {solver.eigenvalues()(0), solver.eigenvectors().col(0)};
}

// Weightings W (symmetric, positive semi-definite, unit trace) that the bound tries: for any
// of them lambda_min(F) <= <W, F>, since lambda_min(F) is the minimum of <W, F> over all such
// W. Rank one, W = v v^T, is a direction; mixtures with the isotropic I/d (down to I/d
// itself, the trace bound) make each candidate count once for all directions at the same
// time, which directions alone do not. Besides the fixed ones, the mixtures of the
// projections on the eigenvectors of `near` (the greedy choice's information): the best W at
// the optimum is such a mixture, and the greedy choice is usually close to the optimum.
std::vector<Eigen::Matrix3d> bound_weightings(int dimension, const Contribution& near) {
  if (dimension == 1) return {Eigen::Matrix3d(Vec3::UnitX() * Vec3::UnitX().transpose())};
  std::vector<Vec3> directions;
  if (dimension == 2) {
    for (int k = 0; k < 8; ++k) directions.emplace_back(std::cos(k * kPi / 8), std::sin(k * kPi / 8), 0.0);
  } else {
    // The 13 directions of a cube's axes, face diagonals and body diagonals (one of each pair).
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x > 0 || (x == 0 && (y > 0 || (y == 0 && z > 0)))) directions.push_back(Vec3(x, y, z).normalized());
  }
  Eigen::Matrix3d isotropic = Eigen::Matrix3d::Zero();
  isotropic.topLeftCorner(dimension, dimension).setIdentity();
  isotropic /= dimension;
  std::vector<Eigen::Matrix3d> weightings{isotropic};
  for (const double share : {1.0 / 3.0, 2.0 / 3.0, 1.0})
    for (const Vec3& v : directions) weightings.push_back((1.0 - share) * isotropic + share * v * v.transpose());
  // Eigenvectors of the d x d block, padded with zeros.
  Eigen::SelfAdjointEigenSolver<Covariance> solver(Covariance(near.topLeftCorner(dimension, dimension)));
  Vec3 weak = Vec3::Zero(), next = Vec3::Zero();
  weak.head(dimension) = solver.eigenvectors().col(0);
  next.head(dimension) = solver.eigenvectors().col(1);
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.5 + 0.05 * k;  // from an even mix to the weakest direction alone
    weightings.push_back(t * weak * weak.transpose() + (1.0 - t) * next * next.transpose());
  }
  return weightings;
}

double weighted(const Eigen::Matrix3d& w, const Contribution& c) { return w.cwiseProduct(c).sum(); }

// The `cap` largest of a list of numbers, kept sorted.
class TopValues {
 public:
  explicit TopValues(size_t cap) : cap_(cap) {}
  void add(double v) {
    values_.insert(std::upper_bound(values_.begin(), values_.end(), v, std::greater<double>()), v);
    if (values_.size() > cap_) values_.pop_back();
  }
  double sum(size_t c) const {
    double s = 0.0;
    for (size_t t = 0; t < std::min(c, values_.size()); ++t) s += std::max(values_[t], 0.0);
    return s;
  }

 private:
  size_t cap_;
  std::vector<double> values_;
};

class ServerSearch {
 public:
  ServerSearch(const std::vector<Candidate>& candidates, const InstantValue& value, const CountLimits& limits,
               double fused_floor, const StopPredicate& should_stop)
      : c_(candidates), value_(value), at_least_(limits.at_least),
        at_most_(std::min(limits.at_most, candidates.size())), floor_(value.fused() ? fused_floor : 0.0),
        should_stop_(should_stop) {}

  InstantChoice run() {
    if (at_most_ == c_.size()) return everyone();  // nothing limits: more never lowers v_f (or the sum)
    best_ = greedy();
    exchange(best_);
    best_.complete = false;
    if (should_stop_()) return finish();
    prepare_bound();
    std::vector<size_t> chosen;
    best_.complete = descend(0, chosen, Contribution::Zero());
    return finish();
  }

 private:
  double value_of(const std::vector<size_t>& servers) const {
    Contribution total = Contribution::Zero();
    for (size_t s : servers) total += c_[s].contribution;
    return value_(total);
  }

  InstantChoice with(std::vector<size_t> servers) const {
    std::sort(servers.begin(), servers.end());
    InstantChoice choice;
    choice.value = value_of(servers);
    choice.servers = std::move(servers);
    return choice;
  }

  InstantChoice everyone() const {
    std::vector<size_t> all(c_.size());
    std::iota(all.begin(), all.end(), 0);
    InstantChoice choice = with(all);
    choice.lawful = c_.size() >= at_least_ && choice.value >= floor_;
    return choice;
  }

  InstantChoice finish() {
    best_.lawful = best_.servers.size() >= at_least_ && best_.value >= floor_;
    return best_;
  }

  // Adds the candidate of the highest value with the ones before, while room remains and it
  // helps (or the lower limit still asks for more).
  InstantChoice greedy() const {
    std::vector<size_t> servers;
    std::vector<bool> in(c_.size(), false);
    Contribution total = Contribution::Zero();
    double current = value_(total);
    while (servers.size() < at_most_) {
      size_t pick = c_.size();
      double pick_value = -std::numeric_limits<double>::infinity();
      for (size_t q = 0; q < c_.size(); ++q) {
        if (in[q]) continue;
        const double v = value_(total + c_[q].contribution);
        if (v > pick_value) pick = q, pick_value = v;
      }
      if (pick == c_.size() || (pick_value <= current && servers.size() >= at_least_)) break;
      servers.push_back(pick);
      in[pick] = true;
      total += c_[pick].contribution;
      current = pick_value;
    }
    return with(servers);
  }

  // One out, one in, while that improves (each move strictly improves: it ends).
  void exchange(InstantChoice& choice) const {
    for (size_t pass = 0; pass < 4 * c_.size() + 4; ++pass) {
      std::vector<bool> in(c_.size(), false);
      for (size_t s : choice.servers) in[s] = true;
      std::optional<std::pair<size_t, size_t>> move;
      double best = choice.value * (1.0 + 1e-12);
      for (size_t out = 0; out < choice.servers.size(); ++out) {
        std::vector<size_t> trial = choice.servers;
        for (size_t q = 0; q < c_.size(); ++q) {
          if (in[q]) continue;
          trial[out] = q;
          const double v = value_of(trial);
          if (v > best) best = v, move = std::pair(out, q);
        }
      }
      if (!move) return;
      std::vector<size_t> servers = choice.servers;
      servers[move->first] = move->second;
      choice = with(servers);
    }
  }

  // Candidates strongest first; for every weighting and position p, the largest <W, I> of
  // the candidates from p on.
  void prepare_bound() {
    order_.resize(c_.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::vector<double> alone(c_.size());
    for (size_t q = 0; q < c_.size(); ++q) alone[q] = value_(c_[q].contribution);
    std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return alone[a] > alone[b]; });
    Contribution near = Contribution::Zero();
    for (size_t s : best_.servers) near += c_[s].contribution;
    weightings_ = bound_weightings(value_.dimension(), near);
    tops_.assign(weightings_.size() * (c_.size() + 1), TopValues(at_most_));
    for (size_t w = 0; w < weightings_.size(); ++w) {
      TopValues running(at_most_);
      tops_[w * (c_.size() + 1) + c_.size()] = running;
      for (size_t p = c_.size(); p-- > 0;) {
        running.add(weighted(weightings_[w], c_[order_[p]].contribution));
        tops_[w * (c_.size() + 1) + p] = running;
      }
    }
  }

  // An upper bound of the value reachable from F with `room` more of the candidates from p on.
  double bound(const Contribution& total, size_t p, size_t room) const {
    if (room == 0 || p == c_.size()) return value_(total);
    double b = std::numeric_limits<double>::infinity();
    for (size_t w = 0; w < weightings_.size(); ++w)
      b = std::min(b, weighted(weightings_[w], total) + tops_[w * (c_.size() + 1) + p].sum(room));
    return b;
  }

  // The same with F's own weakest direction, at the cost of a pass over the candidates.
  double refined_bound(const Contribution& total, size_t p, size_t room, double b) const {
    if (room == 0 || p == c_.size() || value_.dimension() == 1) return b;
    const Eigenpair weakest = smallest_eigenpair(total, value_.dimension());
    TopValues top(room);
    for (size_t q = p; q < c_.size(); ++q)
      top.add(weakest.vector.dot(c_[order_[q]].contribution * weakest.vector));
    return std::min(b, weakest.value + top.sum(room));
  }

  // Returns false when told to stop.
  bool descend(size_t p, std::vector<size_t>& chosen, const Contribution& total) {
    if (should_stop_()) return false;
    const size_t room = at_most_ - chosen.size();
    if (chosen.size() + (c_.size() - p) < at_least_) return true;  // too few left to reach the lower limit
    if (room == 0 || p == c_.size()) {
      leaf(chosen, total);
      return true;
    }
    const double cut = best_.value * (1.0 + 1e-12);
    const double b = bound(total, p, room);
    if (b <= cut || refined_bound(total, p, room, b) <= cut) {
      leaf(chosen, total);  // the chosen ones alone may still be the best
      return true;
    }
    chosen.push_back(order_[p]);
    const bool go_on = descend(p + 1, chosen, total + c_[order_[p]].contribution);
    chosen.pop_back();
    return go_on && descend(p + 1, chosen, total);
  }

  void leaf(const std::vector<size_t>& chosen, const Contribution& total) {
    if (chosen.size() < at_least_) return;
    const double v = value_(total);
    if (v > best_.value * (1.0 + 1e-12)) best_ = with(chosen);
  }

  const std::vector<Candidate>& c_;
  const InstantValue& value_;
  size_t at_least_, at_most_;
  double floor_;
  const StopPredicate& should_stop_;
  InstantChoice best_;
  std::vector<size_t> order_;
  std::vector<Eigen::Matrix3d> weightings_;
  std::vector<TopValues> tops_;
};

}  // namespace

InstantValue::InstantValue(JudgeObjective objective, MatrixNorm norm, int dimension)
    : objective_(objective), norm_(norm), dimension_(objective == JudgeObjective::kFusedVisibility ? dimension : 1) {}

double InstantValue::operator()(const Contribution& total) const {
  if (objective_ == JudgeObjective::kSumOfVisibilities) return total(0, 0);
  if (norm_ == MatrixNorm::kSpectral) return std::max(smallest_eigenpair(total, dimension_).value, 0.0);
  return visibility_from_information(Covariance(total.topLeftCorner(dimension_, dimension_)), norm_);
}

InstantChoice best_servers(const std::vector<Candidate>& candidates, const InstantValue& value,
                           const CountLimits& limits, double fused_floor, const StopPredicate& should_stop) {
  return ServerSearch(candidates, value, limits, fused_floor, should_stop).run();
}

}  // namespace argus::detail
