#include "sweeps/spec/case_cost.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace rs::sweep {
namespace {

constexpr double kCostMuScale = 0.35;  // 1 + (mu / kCostMuScale)^kCostMuPower (header)
constexpr double kCostMuPower = 7.0;
constexpr double kFreeWakeCost = 6.7;  // kFreeWakeCost min(kLowMuCap, max(1, (kLowMu / mu)^kLowMuPower))
constexpr double kLowMu = 0.2;
constexpr double kLowMuPower = 3.5;
constexpr double kLowMuCap = 10.0;
constexpr double kFarTrailerCost = 0.22;         // per wake.far_wake_trailers, times the free wake's cost
constexpr double kClosedLoopCost = 3.6;          // a closed-loop case against the baseline case
constexpr double kClosedLoopPrerequisite = 1.7;  // its prerequisite, in its cases

}  // namespace

double relative_case_cost(const Plan& plan, const CasePoint& point) {
  double mu = plan.base.flight.mu;
  bool free_wake = plan.base.inflow.model == InflowModel::free_wake;
  double trailers = plan.base.wake.far_wake_trailers;
  for (std::size_t a = 0; a < plan.spec.axes.size() && a < point.values.size(); ++a) {
    const Axis& axis = plan.spec.axes[a];
    if (axis.key == "flight.mu") mu = point.values[a];
    if (axis.key == "inflow.model" && !axis.labels.empty()) {
      const auto k = static_cast<std::size_t>(point.values[a]);
      if (k < axis.labels.size()) free_wake = axis.labels[k] == "free_wake";
    }
    if (axis.key == "wake.far_wake_trailers") trailers = point.values[a];
  }
  mu = std::max(0.0, mu);
  const double study = plan.spec.study == Study::closed_loop ? kClosedLoopCost : 1.0;
  if (!free_wake) return study * (1.0 + std::pow(mu / kCostMuScale, kCostMuPower));
  const double low = mu > 0.0 ? std::clamp(std::pow(kLowMu / mu, kLowMuPower), 1.0, kLowMuCap) : kLowMuCap;
  return study * kFreeWakeCost * low * (1.0 + kFarTrailerCost * std::max(0.0, trailers));
}

double prerequisite_cost_share(const Plan& plan) {
  return plan.spec.study == Study::closed_loop ? kClosedLoopPrerequisite : 1.0;
}

std::vector<std::size_t> costliest_first(const Plan& plan, const PrerequisiteGroups& groups) {
  std::vector<double> cost(groups.size(), 0.0);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t k = groups.starts[g]; k < groups.starts[g + 1]; ++k)
      cost[g] += relative_case_cost(plan, point(plan, groups.cases[k]));
    if (groups.shared(g) && groups.starts[g + 1] > groups.starts[g])
      cost[g] += prerequisite_cost_share(plan) * cost[g] /
                 static_cast<double>(groups.starts[g + 1] - groups.starts[g]);
  }
  std::vector<std::size_t> order(groups.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

}  // namespace rs::sweep
