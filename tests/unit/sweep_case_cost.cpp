// The order a sweep starts its work in (sweeps/spec/case_cost.hpp). References: Graham's
// longest-processing-time rule (SIAM J. Appl. Math. 17, 1969), simulated on two workers with the
// per-case times measured on this VM for the 12-case mu sweep the estimate was fitted to, and the
// orders worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "sweeps/spec/case_cost.hpp"
#include "tests/support/scratch_path.hpp"

namespace rs::sweep {
namespace {

Plan plan_of(const std::string& text, const std::string& name = "cost.toml") {
  const auto path = rs::test::scratch_path(name);
  std::ofstream(path) << text;
  return make_plan(load_sweep_spec(path.string()));
}

std::vector<std::size_t> all_ids(const Plan& p) {
  std::vector<std::size_t> ids(p.size());
  std::iota(ids.begin(), ids.end(), std::size_t{0});
  return ids;
}

// The largest finishing time when 2 workers take the jobs in this order, each the next as it frees.
double makespan(const std::vector<double>& t, const std::vector<std::size_t>& order) {
  double w[2] = {0.0, 0.0};
  for (std::size_t i : order) *std::min_element(w, w + 2) += t[i];
  return std::max(w[0], w[1]);
}

const char* kMuSweep =
    "[axes]\nflight.mu = [0.15, 0.20, 0.25, 0.30, 0.35, 0.40]\nflight.CW = [0.005, 0.006]\n";

TEST(CaseCost, TheFastestAdvanceRatiosGoLast) {
  const Plan p = plan_of(kMuSweep);
  const auto g = group_by_prerequisite(p, all_ids(p));
  ASSERT_EQ(g.size(), 12u);  // every flight condition is its own
  const auto order = costliest_first(p, g);
  // mu descending; the two C_W of one mu cost the same and keep their order (by hand: case id =
  // 2 i_mu + i_CW).
  EXPECT_EQ(order, (std::vector<std::size_t>{10, 11, 8, 9, 6, 7, 4, 5, 2, 3, 0, 1}));
}

TEST(CaseCost, TwoWorkersFinishSoonerCostliestFirst) {
  // C_W first: in plan order the slowest case (mu = 0.40) comes last.
  const Plan p =
      plan_of("[axes]\nflight.CW = [0.005, 0.006]\nflight.mu = [0.15, 0.20, 0.25, 0.30, 0.35, 0.40]\n",
              "cost_cw.toml");
  const auto g = group_by_prerequisite(p, all_ids(p));
  // Wall time of each case (s, 1 thread, this VM, case id = 6 i_CW + i_mu), from the sweep's cube.
  const std::vector<double> t{0.407, 0.399, 0.540, 0.579, 0.670, 1.687,
                              0.353, 0.457, 0.467, 0.529, 0.621, 1.263};
  std::vector<std::size_t> plan_order(t.size());
  std::iota(plan_order.begin(), plan_order.end(), std::size_t{0});
  const double total = std::accumulate(t.begin(), t.end(), 0.0);
  const double lower = std::max(total / 2.0, *std::max_element(t.begin(), t.end()));
  const double lpt = makespan(t, costliest_first(p, g)), in_plan = makespan(t, plan_order);
  // By hand: in plan order the last case (1.263 s) starts alone at 3.20 s and ends at 4.47 s, 12 %
  // above the bound (3.99 s); in the estimated costliest-first order the workers end at 4.11 and 3.86 s.
  EXPECT_NEAR(in_plan, 4.465, 1e-9);
  EXPECT_NEAR(lpt, 4.114, 1e-9);
  EXPECT_LE(lpt, (4.0 / 3.0 - 1.0 / 6.0) * lower);  // Graham's bound for m = 2 against OPT >= lower
}

TEST(CaseCost, AFreeWakeCaseCostsMoreAndASharedPrerequisiteCounts) {
  const Plan p =
      plan_of("[axes]\ninflow.model = [\"uniform\", \"free_wake\"]\nflight.mu = [0.3]\n", "cost_fw.toml");
  EXPECT_GT(relative_case_cost(p, point(p, 1)), 4.0 * relative_case_cost(p, point(p, 0)));
  // Two flight conditions, one with three cases (a shared prerequisite) and one with one: the shared
  // group goes first even though its cases are at the lower mu.
  const Plan q =
      plan_of("[axes]\nflight.mu = [0.2, 0.3]\nblade.torsion_frequency = [3.17, 3.5, 4.0]\n", "cost_g.toml");
  auto g = group_by_prerequisite(q, all_ids(q));
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(costliest_first(q, g), (std::vector<std::size_t>{1, 0}));  // mu = 0.3 first: equal sizes
  g = group_by_prerequisite(q, {0, 1, 2, 3});  // a resume: three cases of 0.2 left, one of 0.3
  EXPECT_EQ(costliest_first(q, g), (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace rs::sweep
