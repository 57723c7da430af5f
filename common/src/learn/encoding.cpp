#include "argus/learn/encoding.hpp"

#include "argus/core/types.hpp"

#include <cmath>

namespace argus {

bool behind(const EgocentricView& v) {
  return (v.sensor < v.demand && v.next_demand > v.demand) || (v.sensor > v.demand && v.next_demand < v.demand);
}

Eigen::VectorXd range_encoding(double range, bool is_behind, int nodes) {
  if (nodes < 2 || nodes % 2) throw ArgusError("range encoding: N must be an even number >= 2");
  const int half = nodes / 2;
  const double w = 4.0 * nodes, u = 1.0 / (2.0 * nodes);
  Eigen::VectorXd o = Eigen::VectorXd::Zero(nodes);
  for (int i = 1; i <= half; ++i) {
    const double b = (2.0 * i - 1.0) / (nodes + 1.0);
    o((is_behind ? 0 : half) + i - 1) = 1.0 / (1.0 + std::exp(w * (b - range + u)));
  }
  return o;
}

Eigen::VectorXd position_encoding(double x, int nodes, double variance) {
  if (nodes < 1 || !(variance > 0.0)) throw ArgusError("position encoding: needs N >= 1 and a variance > 0");
  Eigen::VectorXd o(nodes);
  for (int i = 1; i <= nodes; ++i) {
    const double d = x - static_cast<double>(i) / nodes;
    o(i - 1) = std::exp(-d * d / (2.0 * variance));
  }
  return o;
}

Eigen::VectorXd encode(const EgocentricView& v) {
  Eigen::VectorXd x(kEgocentricInputs);
  x(0) = v.assigned ? 1.0 : 0.0;
  x.segment(1, kRangeNodes) = range_encoding(v.range, behind(v));
  x.segment(1 + kRangeNodes, kPositionNodes) = position_encoding(v.demand);
  x.segment(1 + kRangeNodes + kPositionNodes, kPositionNodes) = position_encoding(v.sensor);
  return x;
}

int ActionSet::size() const {
  int n = 1;
  for (int a = 0; a < axes; ++a) n *= 3;
  return n;
}

int ActionSet::rho(int action, int axis) const {
  if (action < 0 || action >= size() || axis < 0 || axis >= axes) throw ArgusError("action set: no such action or axis");
  for (int a = 0; a < axis; ++a) action /= 3;
  return action % 3 - 1;
}

std::string ActionSet::name(int action) const {
  static const char* first[] = {"left", "stop", "right"};
  static const char* second[] = {"down", "still", "up"};
  std::string out;
  for (int axis = 0; axis < axes; ++axis) {
    const int r = rho(action, axis) + 1;
    out += (axis ? "+" : "") + std::string(axis == 0 ? first[r] : second[r]);
  }
  return out;
}

}  // namespace argus
