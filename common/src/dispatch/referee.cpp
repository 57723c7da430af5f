#include "argus/dispatch/referee.hpp"

#include "argus/visibility/fusion.hpp"

#include <algorithm>

namespace argus {

namespace {

// The horizon's instants: the context's demands (a set of sensors that all stand by still
// leaves every instant unserviced), else a proposal's length.
size_t horizon_size(const ProposalSet& proposals, const RuleContext& context) {
  if (context.demands) return context.demands->size();
  for (const ServicePlan* p : proposals)
    if (p) return p->serviced.size();
  return 0;
}

size_t servicing_count(const ProposalSet& proposals, size_t i) {
  size_t count = 0;
  for (const ServicePlan* p : proposals) count += p && p->serviced[i];
  return count;
}

}  // namespace

std::vector<size_t> AtLeastOnePerInstant::broken_at(const ProposalSet& proposals, const RuleContext& context) const {
  std::vector<size_t> broken;
  for (size_t i = 0; i < horizon_size(proposals, context); ++i)
    if (servicing_count(proposals, i) == 0) broken.push_back(i);
  return broken;
}

std::vector<size_t> AtMostKPerInstant::broken_at(const ProposalSet& proposals, const RuleContext& context) const {
  std::vector<size_t> broken;
  for (size_t i = 0; i < horizon_size(proposals, context); ++i)
    if (servicing_count(proposals, i) > k_) broken.push_back(i);
  return broken;
}

double fused_visibility_at(const ProposalSet& proposals, const RuleContext& context, size_t i) {
  std::vector<std::optional<Covariance>> informations;
  for (const ServicePlan* p : proposals) {
    if (!p || !p->serviced[i]) continue;
    informations.push_back(sensor_information(*context.cell, p->sensor, p->poses[i], (*context.demands)[i]));
  }
  return fused_visibility_of_information(informations, context.cell->norm);
}

std::vector<size_t> MinFusedVisibility::broken_at(const ProposalSet& proposals, const RuleContext& context) const {
  std::vector<size_t> broken;
  for (size_t i = 0; i < horizon_size(proposals, context); ++i)
    if (fused_visibility_at(proposals, context, i) < v_min_) broken.push_back(i);
  return broken;
}

std::vector<Violation> Referee::violations(const ProposalSet& proposals, const RuleContext& context) const {
  std::vector<Violation> out;
  for (const auto& rule : rules_) {
    std::vector<size_t> at = rule->broken_at(proposals, context);
    if (!at.empty()) out.push_back({rule->name(), std::move(at)});
  }
  return out;
}

bool Referee::monotone_in_service() const {
  for (const auto& rule : rules_)
    if (!rule->monotone_in_service()) return false;
  return true;
}

CountLimits Referee::count_limits() const {
  CountLimits all;
  for (const auto& rule : rules_) {
    const CountLimits c = rule->count_limits();
    all.at_least = std::max(all.at_least, c.at_least);
    all.at_most = std::min(all.at_most, c.at_most);
  }
  return all;
}

double Referee::fused_visibility_floor() const {
  double floor = 0.0;
  for (const auto& rule : rules_) floor = std::max(floor, rule->fused_visibility_floor());
  return floor;
}

bool Referee::satisfied(const ProposalSet& proposals, const RuleContext& context) const {
  for (const auto& rule : rules_)
    if (!rule->broken_at(proposals, context).empty()) return false;
  return true;
}

}  // namespace argus
