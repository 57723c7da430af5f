#include "argus/dispatch/joint_positioning.hpp"

#include <optional>

namespace argus {

namespace {

double visibility_of_information(const std::optional<Covariance>& info, MatrixNorm norm) {
  return info ? visibility_from_information(*info, norm) : 0.0;
}

std::optional<Covariance> add(std::optional<Covariance> sum, const std::optional<Covariance>& term) {
  if (!term) return sum;
  if (!sum) return term;
  *sum += *term;
  return sum;
}

}  // namespace

double position_jointly(const SensorCell& cell, const std::vector<size_t>& members,
                        const std::vector<FeasibleRegion>& regions, const Demand& demand,
                        const PoseSearchOptions& options, std::vector<RailState>& states) {
  std::optional<Covariance> total;
  for (size_t i = 0; i < members.size(); ++i) total = add(total, sensor_information(cell, members[i], states[i], demand));
  double best = visibility_of_information(total, cell.norm);
  if (members.size() < 2) return best;

  for (int sweep = 0; sweep < options.joint_sweeps; ++sweep) {
    for (size_t i = 0; i < members.size(); ++i) {
      std::optional<Covariance> others;
      for (size_t o = 0; o < members.size(); ++o)
        if (o != i) others = add(others, sensor_information(cell, members[o], states[o], demand));
      const auto fused = [&](const RailState& candidate) {
        return visibility_of_information(add(others, sensor_information(cell, members[i], candidate, demand)), cell.norm);
      };
      const PoseChoice choice = best_pose_for(cell.sensors[members[i]], regions[i].positions, regions[i].angles,
                                              demand, options, fused);
      if (choice.visibility > best) {
        best = choice.visibility;
        states[i] = choice.state;
      }
    }
  }
  return best;
}

}  // namespace argus
