// The order a sweep starts its work in (sweeps/spec/case_cost.hpp). References: Graham's
// longest-processing-time rule (SIAM J. Appl. Math. 17, 1969), simulated on two workers with the
// per-case times measured on this VM for the 12-case mu sweep the estimate was fitted to, and the
// orders worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "sweeps/spec/case_cost.hpp"
#include "tests/support/sweep_plan_of.hpp"

namespace rs::sweep {
namespace {

Plan plan_of(const std::string& text, const std::string& name = "cost.toml") {
  return rs::test::plan_of(text, name);
}
using rs::test::all_ids;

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
  const std::vector<double> t{0.240, 0.234, 0.284, 0.353, 0.405, 0.920,
                              0.234, 0.254, 0.261, 0.322, 0.397, 0.760};
  std::vector<std::size_t> plan_order(t.size());
  std::iota(plan_order.begin(), plan_order.end(), std::size_t{0});
  const double total = std::accumulate(t.begin(), t.end(), 0.0);
  const double lower = std::max(total / 2.0, *std::max_element(t.begin(), t.end()));
  const double lpt = makespan(t, costliest_first(p, g)), in_plan = makespan(t, plan_order);
  // By hand: in plan order the last case (0.760 s) starts alone at 1.84 s and ends at 2.60 s, 11 %
  // above the bound (2.33 s); in the estimated costliest-first order the workers end at 2.39 and
  // 2.28 s.
  EXPECT_NEAR(in_plan, 2.595, 1e-9);
  EXPECT_NEAR(lpt, 2.388, 1e-9);
  // Graham's bound for m = 2 against OPT >= lower (holds for the true times; the order here is from
  // the estimate, so this checks the estimate orders these cases well enough).
  EXPECT_LE(lpt, (4.0 / 3.0 - 1.0 / 6.0) * lower);
}

// The free wake over mu against the times measured for it (s, 1 thread, this VM, defaults, one
// baseline sweep each, 2026-12-25): flat from mu = 0.2, steep below it, where the relaxation needs
// more revolutions or fails after all of its relaxations (0.05-0.15 failed: their cost is what a
// sweep pays for them). The estimate is against the uniform-inflow case at low mu (mean of 0.05-0.20:
// 0.234 s). Within 25 % at every mu (the estimate before, 5 (1 + (mu / 0.35)^7), was 91 % low at 0.05
// and 49 % high at 0.35).
TEST(CaseCost, AFreeWakeCaseCostsWhatItWasMeasuredToCost) {
  const Plan p = plan_of(
      "[axes]\ninflow.model = [\"uniform\", \"free_wake\"]\n"
      "flight.mu = [0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35]\n",
      "cost_fw.toml");
  const std::vector<double> uniform{0.235, 0.234, 0.235, 0.232, 0.289, 0.354, 0.408};
  const std::vector<double> wake{12.81, 19.17, 4.06, 1.57, 1.50, 1.62, 1.55};
  const double unit = (uniform[0] + uniform[1] + uniform[2] + uniform[3]) / 4.0;
  for (std::size_t m = 0; m < wake.size(); ++m) {
    EXPECT_NEAR(relative_case_cost(p, point(p, 7 + m)), wake[m] / unit, 0.25 * wake[m] / unit) << m;
    EXPECT_NEAR(relative_case_cost(p, point(p, m)), uniform[m] / unit, 0.25 * uniform[m] / unit) << m;
  }
}

// A closed-loop case runs its HHC iterations: 3.6x the baseline case at its mu. Measured (s, 1
// thread, this VM, uniform inflow, the seed's Fig. 6.19 settings; case id = 2 i_mu + i_hhc): cases
// 0.714, 0.740 (mu 0.20), 1.500, 1.225 (0.30), 1.422, 1.722 (0.35) against the baseline's 0.232,
// 0.354, 0.408; each within 20 % of the estimate. The prerequisites (trim and T) took 1.693, 1.877
// and 2.391 s, 2.33, 1.38 and 1.52 of their cases' mean (1.74 on average; the estimate 1.7).
TEST(CaseCost, AClosedLoopCaseAndItsPrerequisiteCostMore) {
  const std::string axes = "[axes]\nflight.mu = [0.20, 0.30, 0.35]\nhhc = [\"classical\", \"adaptive\"]\n";
  const Plan p =
      plan_of("[sweep]\nstudy = \"closed_loop\"\n[base]\nactuator.kind = \"afc\"\n" + axes, "cost_cl.toml");
  const Plan b = plan_of("[axes]\nflight.mu = [0.20, 0.30, 0.35]\n", "cost_base.toml");
  const std::vector<double> cases{0.714, 0.740, 1.500, 1.225, 1.422, 1.722}, base{0.232, 0.354, 0.408};
  for (std::size_t id = 0; id < cases.size(); ++id) {
    const double ratio = relative_case_cost(p, point(p, id)) / relative_case_cost(b, point(b, id / 2));
    EXPECT_NEAR(ratio, cases[id] / base[id / 2], 0.2 * cases[id] / base[id / 2]) << id;
  }
  EXPECT_NEAR(prerequisite_cost_share(p), (2.33 + 1.38 + 1.52) / 3.0, 0.05);
  EXPECT_EQ(prerequisite_cost_share(b), 1.0);
}

TEST(CaseCost, TheFarWakesSheetCostsMore) {
  // Measured (README, "Free wake: the far wake's inboard sheet"; mu = 0.30, 2 threads): 1.8 s rolled
  // up, 2.8 s at 4 trailers and 8.2 s at 16; the estimate 1 + 0.22 N (its slope from the 16) gives
  // 1.88 and 4.52 for measured ratios 1.56 and 4.56: 21 % high at 4, 1 % at 16. Bounds 25 % and 5 %.
  const Plan p = plan_of(
      "[base]\ninflow.model = \"free_wake\"\n[axes]\nwake.far_wake_trailers = [0, 4, 16]\nflight.mu = "
      "[0.3]\n",
      "cost_sheet.toml");
  const double rolled = relative_case_cost(p, point(p, 0));
  EXPECT_NEAR(relative_case_cost(p, point(p, 1)) / rolled, 2.8 / 1.8, 0.25 * 2.8 / 1.8);
  EXPECT_NEAR(relative_case_cost(p, point(p, 2)) / rolled, 8.2 / 1.8, 0.05 * 8.2 / 1.8);
}

TEST(CaseCost, ASharedPrerequisiteOfABaselineCountsAsACaseMore) {
  // Listed points: mu = 0.3 twice (a shared prerequisite), 0.35 once. A resume left one case of
  // each: 0.3 costs 1.34 + 1.34 for its prerequisite, more than 0.35's 2.0 (by hand), so it goes
  // first; without the prerequisite's share it would go last.
  const Plan q = plan_of(
      "[sampling]\nmethod = \"list\"\n[axes]\nflight.mu = [0.3, 0.3, 0.35]\n"
      "blade.torsion_frequency = [3.17, 3.5, 3.17]\n",
      "cost_list.toml");
  const auto g = group_by_prerequisite(q, {1, 2});
  ASSERT_EQ(g.size(), 2u);
  ASSERT_TRUE(g.shared(0));
  ASSERT_FALSE(g.shared(1));
  EXPECT_EQ(costliest_first(q, g), (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace rs::sweep
