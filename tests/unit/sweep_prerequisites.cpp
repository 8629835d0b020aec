// Shared prerequisites: which cases share one, in what order they run, which case is its own, and the
// counts `rotorsweep plan` prints. References: the row-major case ids worked out by hand, the base
// configuration's values, and the full resolved configurations compared as text (what the runner's
// "a case equal to its prerequisite is the prerequisite" must agree with).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "sweeps/spec/prerequisites.hpp"
#include "tests/support/sweep_plan_of.hpp"

namespace rs::sweep {
namespace {

Plan plan_of(const std::string& text, const std::string& name = "prereq.toml") {
  return rs::test::plan_of(text, name);
}
using rs::test::all_ids;

std::vector<std::vector<std::size_t>> as_lists(const PrerequisiteGroups& g) {
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t k = 0; k < g.size(); ++k)
    out.emplace_back(g.cases.begin() + g.starts[k], g.cases.begin() + g.starts[k + 1]);
  return out;
}

// Non-flight axis first, so the cases of one flight condition are not neighbours in case_id order.
const char* kGrid =
    "[axes]\nblade.torsion_frequency = [4.0, 3.17]\nflight.mu = [0.2, 0.3]\nflight.CW = [0.005]\n";

TEST(Prerequisites, KeyIsTheFlightAssignmentsOnly) {
  const Plan p = plan_of(kGrid);
  // Row-major, last axis fastest: case 1 is (4.0, 0.3, 0.005), case 3 is (3.17, 0.3, 0.005).
  EXPECT_EQ(prerequisite_key(p, point(p, 1)), "flight.mu=0.3 flight.CW=0.005");
  EXPECT_EQ(prerequisite_key(p, point(p, 3)), "flight.mu=0.3 flight.CW=0.005");
  EXPECT_NE(prerequisite_key(p, point(p, 0)), prerequisite_key(p, point(p, 1)));
}

TEST(Prerequisites, CasesOfOnePrerequisiteComeTogetherInOrderOfTheirFirstCase) {
  const Plan p = plan_of(kGrid);
  const auto g = group_by_prerequisite(p, all_ids(p));
  EXPECT_EQ(as_lists(g), (std::vector<std::vector<std::size_t>>{{0, 2}, {1, 3}}));
  EXPECT_TRUE(g.shared(0) && g.shared(1));
  // A resume runs only what is left: the same grouping of the remaining ids, and a prerequisite is
  // still shared when only one of its cases is left (the result must not depend on what was left).
  const auto r = group_by_prerequisite(p, {1, 2, 3});
  EXPECT_EQ(as_lists(r), (std::vector<std::vector<std::size_t>>{{1, 3}, {2}}));
  EXPECT_EQ(r.plan_cases, (std::vector<std::size_t>{2, 2}));
  EXPECT_TRUE(r.shared(1));
}

TEST(Prerequisites, ConfigurationIsTheBaseWithTheFlightValues) {
  const Plan p = plan_of("[base]\nblade.torsion_frequency = 3.5\n" + std::string(kGrid));
  const Resolved r = resolve_prerequisite(p, point(p, 1));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.config.flight.mu, 0.3);
  EXPECT_EQ(r.config.flight.CW, 0.005);
  EXPECT_EQ(r.config.blade.torsion_frequency, 3.5);  // [base], not the case's 4.0
}

TEST(Prerequisites, OwnPrerequisiteMeansTheSameResolvedConfiguration) {
  // torsion 3.17 and cd0 0.0074 are the preset's values; twist -8 is replaced by [base]; the optional
  // stiffness is unset in the base, so no value of it is the base's.
  const Plan p = plan_of(
      "[base]\nrotor.twist_deg = -10.0\n[axes]\nflight.mu = [0.2, 0.3]\nblade.torsion_frequency = [3.17, "
      "4.0]\n"
      "aero.cd0 = [0.0074, 0.008]\nrotor.twist_deg = [-8.0, -10.0]\n");
  std::size_t own = 0;
  for (std::size_t id = 0; id < p.size(); ++id) {
    const CasePoint c = point(p, id);
    const Resolved a = resolve(p, c), b = resolve_prerequisite(p, c);
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_EQ(is_own_prerequisite(p, c), a.toml == b.toml) << id;
    own += is_own_prerequisite(p, c) ? 1 : 0;
    EXPECT_EQ(is_own_prerequisite(p, c), c.values[1] == 3.17 && c.values[2] == 0.0074 && c.values[3] == -10.0)
        << id;
  }
  EXPECT_EQ(own, 2u);  // one per mu
  const Plan s = plan_of("[axes]\nflight.mu = [0.3]\nblade.torsion_stiffness = [0.01, 0.02]\n", "opt.toml");
  EXPECT_FALSE(is_own_prerequisite(s, point(s, 0)));
  EXPECT_FALSE(is_own_prerequisite(s, point(s, 1)));
}

TEST(Prerequisites, WithoutFlightAxesThereIsOneThatIsTheBaseCase) {
  const Plan p = plan_of("[axes]\naero.cd0 = [0.007, 0.0074, 0.008]\n");
  EXPECT_EQ(prerequisite_key(p, point(p, 0)), "");
  EXPECT_EQ(as_lists(group_by_prerequisite(p, all_ids(p))),
            (std::vector<std::vector<std::size_t>>{{0, 1, 2}}));
  const Resolved r = resolve_prerequisite(p, point(p, 0));
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.toml, resolve(p, point(p, 1)).toml);  // case 1 is at the base value 0.0074
}

TEST(Prerequisites, SampledAndListedDesigns) {
  const Plan l = plan_of(
      "[sampling]\nmethod = \"lhs\"\nsamples = 6\nseed = 1\n[axes]\nflight.mu = [0.2, 0.3]\n"
      "blade.torsion_frequency = [3.0, 4.0]\n",
      "lhs.toml");
  // LHS: every point has its own mu, so nothing is shared: each case is one trim from the default
  // guess (a prerequisite for one case would cost a second trim).
  const PlanEstimate el = estimate(l, 1);
  EXPECT_EQ(el.flight_conditions, 6u);
  EXPECT_EQ(el.prerequisites, 0u);
  EXPECT_EQ(el.from_prerequisite, 0u);
  EXPECT_EQ(el.trims, 6u);
  const auto gl = group_by_prerequisite(l, all_ids(l));
  for (std::size_t k = 0; k < gl.size(); ++k) EXPECT_FALSE(gl.shared(k));
  // A list: rows 0 and 2 share mu = 0.2; row 2 is at the base torsion frequency.
  const Plan s = plan_of(
      "[sampling]\nmethod = \"list\"\n[axes]\nflight.mu = [0.2, 0.3, 0.2]\nblade.torsion_frequency = [4.0, "
      "4.0, "
      "3.17]\n",
      "list.toml");
  EXPECT_EQ(as_lists(group_by_prerequisite(s, all_ids(s))),
            (std::vector<std::vector<std::size_t>>{{0, 2}, {1}}));
  const PlanEstimate es = estimate(s, 1);
  EXPECT_EQ(es.flight_conditions, 2u);
  EXPECT_EQ(es.prerequisites, 1u);      // mu = 0.2, which row 2 is
  EXPECT_EQ(es.from_prerequisite, 1u);  // row 0
  EXPECT_EQ(es.trims, 2u);              // rows 1 and 2
}

TEST(Prerequisites, PlanPrintsWhatTheRunnerDoes) {
  const Plan p = plan_of(kGrid);
  const PlanEstimate e = estimate(p, 1);
  EXPECT_EQ(e.flight_conditions, 2u);
  EXPECT_EQ(e.prerequisites, 2u);
  EXPECT_EQ(e.from_prerequisite, 2u);
  EXPECT_EQ(e.trims, 2u);  // the prerequisites, which are cases 2 and 3
  EXPECT_DOUBLE_EQ(e.core_seconds, 2 * kSecondsPerTrimmedCase + 2 * kSecondsPerCaseFromPrerequisite);
  const std::string d = describe_plan(p);
  EXPECT_NE(d.find("shared prerequisites: 2 of 2 distinct flight conditions"), std::string::npos) << d;
  EXPECT_NE(d.find("2 cases start from one"), std::string::npos) << d;
  // No case at the base torsion frequency: each prerequisite is a trim of its own.
  const Plan q = plan_of("[axes]\nflight.mu = [0.2, 0.3]\nblade.torsion_frequency = [3.5, 4.0]\n", "q.toml");
  const PlanEstimate eq = estimate(q, 1);
  EXPECT_EQ(eq.prerequisites, 2u);
  EXPECT_EQ(eq.from_prerequisite, 4u);
  EXPECT_EQ(eq.trims, 2u);
}

}  // namespace
}  // namespace rs::sweep

namespace rs::sweep {
namespace {

// Open loop: the prerequisite of a case is its configuration without the actuator, so cases that
// differ only in actuation share one, and a configuration axis (here the torsion frequency) gives
// each of its values its own baseline. Reference: the configurations written out by hand.
const char* kOpenLoop =
    "[sweep]\nstudy = \"open_loop\"\n[base]\nactuator.kind = \"afc\"\n[axes]\n"
    "blade.torsion_frequency = [4.0, 3.17]\nharmonic = [3, 4]\namplitude = [0, 0.5]\n";

TEST(OpenLoopPrerequisites, TheBaselineIsTheCaseWithoutItsActuator) {
  const Plan p = plan_of(kOpenLoop, "ol_prereq.toml");
  const auto g = group_by_prerequisite(p, all_ids(p));
  // Row-major (torsion, harmonic, amplitude): cases 0-3 have torsion 4.0, cases 4-7 have 3.17.
  EXPECT_EQ(as_lists(g), (std::vector<std::vector<std::size_t>>{{0, 1, 2, 3}, {4, 5, 6, 7}}));
  EXPECT_EQ(prerequisite_key(p, point(p, 5)), "blade.torsion_frequency=3.17");
  const Resolved base = resolve_prerequisite(p, point(p, 5));
  ASSERT_TRUE(base.ok) << base.error;
  EXPECT_EQ(base.config.actuator.kind, ActuatorKind::none);
  EXPECT_EQ(base.config.blade.torsion_frequency, 3.17);
  // The baseline is computed even for a group of one case: it is what the changes are measured against.
  const auto one = group_by_prerequisite(plan_of("[sweep]\nstudy = \"open_loop\"\n[base]\nactuator.kind = "
                                                 "\"afc\"\n[axes]\nharmonic = [4]\n",
                                                 "ol_one.toml"),
                                         {0});
  EXPECT_TRUE(one.shared(0));
}

TEST(OpenLoopPrerequisites, ZeroAmplitudeIsItsOwnBaseline) {
  const Plan p = plan_of(kOpenLoop, "ol_own.toml");
  // amplitude 0 (even ids) is no actuator: the case is its baseline, bit for bit (dynamics_afc tests).
  for (std::size_t id = 0; id < p.size(); ++id)
    EXPECT_EQ(is_own_prerequisite(p, point(p, id)), id % 2 == 0) << id;
  const Resolved own = resolve(p, point(p, 0));
  const Resolved base = resolve_prerequisite(p, point(p, 0));
  EXPECT_TRUE(actuator_is_off(own.config.actuator));
  EXPECT_FALSE(actuator_is_off(resolve(p, point(p, 1)).config.actuator));
  EXPECT_EQ(base.config.blade.torsion_frequency, own.config.blade.torsion_frequency);
}

}  // namespace
}  // namespace rs::sweep
