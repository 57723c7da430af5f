#include "argus/learn/network.hpp"

#include "argus/core/types.hpp"

#include <cmath>
#include <string>

namespace argus {

namespace {

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }

}  // namespace

ActionNetwork::ActionNetwork(int inputs, int hidden, GaussianNoise& rng, double scale)
    : inputs_(inputs), hidden_(hidden), weights_(weight_count(inputs, hidden)) {
  if (inputs < 1 || hidden < 1) throw ArgusError("action network: needs at least one input and one hidden unit");
  for (long i = 0; i < weights_.size(); ++i) weights_(i) = scale * (2.0 * rng.uniform_open() - 1.0);
}

ActionNetwork::ActionNetwork(int inputs, int hidden, Eigen::VectorXd weights)
    : inputs_(inputs), hidden_(hidden), weights_(std::move(weights)) {
  if (inputs < 1 || hidden < 1) throw ArgusError("action network: needs at least one input and one hidden unit");
  if (weights_.size() != weight_count(inputs, hidden))
    throw ArgusError("action network: " + std::to_string(weights_.size()) + " weights for " + std::to_string(inputs) +
                     " inputs and " + std::to_string(hidden) + " hidden units (expected " +
                     std::to_string(weight_count(inputs, hidden)) + ")");
}

double ActionNetwork::value(const Eigen::VectorXd& x) const {
  const long row = inputs_ + 1;
  const long out = static_cast<long>(hidden_) * row;
  double z = weights_(out + hidden_);  // output bias
  for (int j = 0; j < hidden_; ++j) {
    const double a = weights_.segment(j * row, inputs_).dot(x) + weights_(j * row + inputs_);
    z += weights_(out + j) * logistic(a);
  }
  return logistic(z);
}

double ActionNetwork::value_and_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) const {
  const long row = inputs_ + 1;
  const long out = static_cast<long>(hidden_) * row;
  gradient.resize(weights_.size());
  Eigen::VectorXd h(hidden_);
  double z = weights_(out + hidden_);
  for (int j = 0; j < hidden_; ++j) {
    h(j) = logistic(weights_.segment(j * row, inputs_).dot(x) + weights_(j * row + inputs_));
    z += weights_(out + j) * h(j);
  }
  const double y = logistic(z);
  const double dy = y * (1.0 - y);  // d y / d z
  for (int j = 0; j < hidden_; ++j) {
    gradient(out + j) = dy * h(j);
    const double dh = dy * weights_(out + j) * h(j) * (1.0 - h(j));  // d y / d (hidden unit j's input)
    gradient.segment(j * row, inputs_) = dh * x;
    gradient(j * row + inputs_) = dh;
  }
  gradient(out + hidden_) = dy;
  return y;
}

}  // namespace argus
