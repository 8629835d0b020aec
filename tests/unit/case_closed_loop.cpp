// Closed-loop HHC of one case on the real engine (engine/case/closed_loop.hpp), mu = 0.30, with the
// cheaper tolerances solver.periodic_tol = solver.trim_tol = 1e-3. References:
//  - the baseline's own vibration objective (the loop must lower it: seed §6.5, Figs. 5.5, 6.12, 6.14
//    report 80-92 % reductions; our margin is stated below from what we measure);
//  - the saturation limit itself (seed §5.2), checked on a 36000-point azimuth grid independently of
//    the QP's discretisation;
//  - the continuous result for the discrete jets (seed §5.4, Fig. 5.5: "the differences in the
//    vibratory loads are minor");
//  - the microflap's travel 0 <= delta <= delta_max (seed §5.3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/case/closed_loop.hpp"
#include "engine/case/control_runs.hpp"
#include "engine/config/config_loader.hpp"

namespace {

rs::CaseConfig config(std::vector<std::string> sets) {
  std::vector<std::string> base = {"flight.mu=0.3", "solver.periodic_tol=1e-3", "solver.trim_tol=1e-3",
                                   "control.hhc=classical"};
  base.insert(base.end(), sets.begin(), sets.end());
  return rs::load_case_config("", base);
}

void print(const char* what, const rs::ClosedLoopResult& r) {
  std::printf(
      "%s: ok %d converged %d updates %d saturated %d J %.4e -> %.4e (%.2f %%), discrete %.2f %%, "
      "excess %.2e, revs %d (T %d), %.2f s\n",
      what, r.ok, r.converged, r.updates, r.saturated, r.baseline.vibration_objective_nd,
      r.final.vibration_objective_nd, r.vibration_reduction_pct, r.vibration_reduction_discrete_pct,
      r.limit_check_excess, r.revolutions, r.identification_revolutions, r.wall_time_s);
  for (std::size_t k = 0; k < r.J_history.size(); ++k) {
    std::printf("  k %zu J %.4e u", k, r.J_history[k]);
    for (int i = 0; i < 8; ++i) std::printf(" %+.4f", r.u_history[k][i]);
    std::printf("\n");
  }
  std::printf("  linearity");
  for (Eigen::Index i = 0; i < r.sensitivity.linearity.size(); ++i)
    std::printf(" %.3f", r.sensitivity.linearity[i]);
  std::printf("\n  power: drag %.3f %% actuation %.3f %% jets %.4f kW\n", r.power_penalty_drag_pct,
              r.power_penalty_actuation_pct, r.jet_power_kw);
}

TEST(ClosedLoop, AfcWithSaturationLowersVibrationWithinTheLimit) {
  const auto cfg = config({"actuator.kind=afc", "control.saturation_power_kw=0.1", "control.fd_step=0.05"});
  const rs::ClosedLoopResult r = rs::run_closed_loop(cfg);
  print("afc", r);
  ASSERT_TRUE(r.ok) << r.reason;
  // Measured: 97.4 % after 2 updates (J 1.08e-6 -> 2.8e-8 retrimmed), the limit binding; the margin
  // 80 % is the seed's own order at 1.2 kW (Fig. 6.12: 80 %) and leaves room for other platforms.
  EXPECT_GT(r.vibration_reduction_pct, 80.0);
  EXPECT_TRUE(r.saturated);
  const double u_lim = std::cbrt(0.1 / 3.6);
  EXPECT_NEAR(r.u_limit, u_lim, 1e-12);
  const Eigen::VectorXd& u = r.u_history.back();
  double peak = 0.0;
  for (int i = 0; i < 36000; ++i)
    peak =
        std::max(peak, std::abs(rs::control::harmonic_signal(r.limit, u, 2 * std::numbers::pi * i / 36000)));
  EXPECT_LE(peak, u_lim * (1 + 1e-12));
  // Converged: the last update asked for a change below control.update_tol.
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.updates, 5);
  // The retrim keeps the thrust at its baseline's (trim tolerance 1e-3 on the residual).
  EXPECT_NEAR(r.final.CT, r.baseline.CT, 5e-3 * r.baseline.CT);

  // Discrete jets (seed §5.4, Fig. 5.5: minor differences). Measured here: the continuous control
  // lowers J by 97.4 %, its discrete rerun by 97.2 %; the discrete hub loads differ from the
  // continuous ones by 0.089 of the baseline's |z|. The delta modulator keeps the 2-5/rev harmonics of
  // the ROM's lift to 5-7 % at its own flow condition (tests/unit/actuators_delta_modulation.cpp); the
  // blade's sections see other Mach numbers and angles. The control's contribution cancels ~|z_base|,
  // hence the tolerances: 0.15 |z_base|, 3 points of reduction, the discrete result above 90 %. (With
  // the modulator's former rule, off inside the band: 86.9 % and 0.28 |z_base|.)
  ASSERT_TRUE(r.discrete.has_value());
  const double dz =
      (r.discrete->hub_harmonics_nd - r.final.hub_harmonics_nd).norm() / r.baseline.hub_harmonics_nd.norm();
  std::printf("  discrete: |z_disc - z_cont| / |z_base| = %.3f, jet power %.4f kW\n", dz,
              r.jet_power_discrete_kw);
  EXPECT_GT(r.vibration_reduction_discrete_pct, 90.0);
  EXPECT_LT(std::abs(r.vibration_reduction_pct - r.vibration_reduction_discrete_pct), 3.0);
  EXPECT_LT(dz, 0.15);
  // The pulses run at the continuous peak strength, so the jets stay within the power limit too.
  EXPECT_LE(r.jet_power_discrete_kw, 4 * 0.1 * (1 + 1e-9));
}

TEST(ClosedLoop, MicroflapRunsWithinItsTravel) {
  const auto cfg =
      config({"actuator.kind=microflap", "control.fd_step=0.05", "control.discrete_rerun=false"});
  const rs::ClosedLoopResult r = rs::run_closed_loop(cfg);
  print("microflap", r);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_FALSE(r.discrete.has_value());
  // Measured: 99.3 % after 5 updates; the microflap is not at issue here beyond running and its travel.
  EXPECT_GT(r.vibration_reduction_pct, 50.0);
  const auto& a = cfg.actuator;
  const Eigen::VectorXd& u = r.u_history.back();
  for (int i = 0; i < 36000; ++i) {
    const double p = rs::control::harmonic_signal(r.limit, u, 2 * std::numbers::pi * i / 36000);
    const double delta = a.microflap_delta0 + 0.5 * a.microflap_max * p;  // unclipped command
    EXPECT_GE(delta, -1e-12);
    EXPECT_LE(delta, a.microflap_max + 1e-12);
  }
}

}  // namespace
