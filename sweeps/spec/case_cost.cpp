#include "sweeps/spec/case_cost.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace rs::sweep {
namespace {

constexpr double kCostMuScale = 0.35;  // 1 + (mu / kCostMuScale)^kCostMuPower (header)
constexpr double kCostMuPower = 7.0;
constexpr double kFreeWakeCost = 5.0;
constexpr double kFarTrailerCost = 0.22;  // per wake.far_wake_trailers, times the free wake's cost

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
  const double x = std::max(0.0, mu) / kCostMuScale;
  const double wake = free_wake ? kFreeWakeCost * (1.0 + kFarTrailerCost * std::max(0.0, trailers)) : 1.0;
  return (1.0 + std::pow(x, kCostMuPower)) * wake;
}

std::vector<std::size_t> costliest_first(const Plan& plan, const PrerequisiteGroups& groups) {
  std::vector<double> cost(groups.size(), 0.0);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t k = groups.starts[g]; k < groups.starts[g + 1]; ++k)
      cost[g] += relative_case_cost(plan, point(plan, groups.cases[k]));
    if (groups.shared(g) && groups.starts[g + 1] > groups.starts[g])
      cost[g] += cost[g] / static_cast<double>(groups.starts[g + 1] - groups.starts[g]);
  }
  std::vector<std::size_t> order(groups.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

}  // namespace rs::sweep
