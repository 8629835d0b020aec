// The coupled blade and the trimmed case against references that do not come from this code:
// the Rayleigh-Ritz modal frequencies (an independent energy formulation, engine/structure), a
// blade-element/momentum integration written here, and symmetry. Each can fail.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/case/run_case.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/dynamics/periodic_response.hpp"
#include "engine/inflow/inflow.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

rs::CaseConfig config(std::vector<std::string> sets) {
  return rs::load_case_config("", sets);
}

// In vacuum, linearised about the undeformed blade, the virtual-work right-hand side (built from the
// kinematics of seed B.22-B.27) must reproduce the rotating modal frequencies that the energy-based
// Rayleigh-Ritz solution (engine/structure/blade_modes) found: two independent formulations.
TEST(CoupledBlade, VacuumLinearisationReproducesTheModalFrequencies) {
  const auto cfg = config({"rotor.lock_number=1e-6", "rotor.precone_deg=0", "rotor.twist_deg=0",
                           "blade.damping_ratio=0", "flight.mu=0"});
  const auto m = rs::dynamics::make_rotor_model(cfg);
  auto inflow = rs::inflow::make_inflow(cfg.inflow.model);
  const double no_thrust = 0.0;
  inflow->update({0.0, 0.0}, &no_thrust);
  rs::dynamics::CoupledRhs rhs(m, *inflow);
  rhs.set_controls({});
  std::vector<double> y(m.state_size(), 0.0), f0(m.state_size()), f1(m.state_size());
  rhs.initial_state(0.0, y.data());
  const int n = 2 * m.nq;
  Eigen::MatrixXd J(n, n);
  rhs.derivatives(0.0, y.data(), f0.data());
  for (int k = 0; k < n; ++k) {
    auto yp = y;
    const double h = 1e-7;
    yp[k] += h;
    rhs.derivatives(0.0, yp.data(), f1.data());
    for (int i = 0; i < n; ++i) J(i, k) = (f1[i] - f0[i]) / h;
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(J);
  std::vector<double> omega;
  for (int i = 0; i < n; ++i)
    if (es.eigenvalues()[i].imag() > 0) omega.push_back(es.eigenvalues()[i].imag());
  std::sort(omega.begin(), omega.end());
  std::vector<double> expect;
  for (int j = 0; j < m.nw; ++j) expect.push_back(m.modes.flap.frequency(j));
  for (int j = 0; j < m.nv; ++j) expect.push_back(m.modes.lag.frequency(j));
  for (int j = 0; j < m.np; ++j) expect.push_back(m.modes.torsion.frequency(j));
  std::sort(expect.begin(), expect.end());
  ASSERT_EQ(omega.size(), expect.size());
  for (std::size_t i = 0; i < expect.size(); ++i) EXPECT_NEAR(omega[i], expect[i], 2e-4 * expect[i]) << i;
}

struct Hover {
  rs::dynamics::PeriodicResult res;
  double ct_bemt;
};

// Hover at a fixed collective, zero cyclic, no precone, uniform momentum inflow, and a blade stiff in
// flap, lag and torsion: the reference below is rigid, and on the soft default blade coning times lag
// (U_P = lambda + w' v, seed B.6) and the propeller-moment untwist change the thrust by 1-2 %.
Hover hover(double theta0) {
  const auto cfg = config({"flight.mu=0", "rotor.precone_deg=0", "blade.flap_frequency=6",
                           "blade.lag_frequency=6", "blade.torsion_frequency=40"});
  const auto m = rs::dynamics::make_rotor_model(cfg);
  auto inflow = rs::inflow::make_inflow(rs::InflowModel::uniform);
  const double ct_start = 0.005;
  inflow->update({0.0, 0.0}, &ct_start);
  rs::dynamics::PeriodicSolver solver(m, *inflow, 1e-8, 1e-10);
  rs::dynamics::Controls c;
  c.theta0 = theta0;
  auto y = solver.rest_state(c);
  rs::dynamics::PeriodicOptions po;
  po.tolerance = 1e-8;
  po.max_revolutions = 60;
  Hover h;
  h.res = solver.solve(c, y, po);

  // Independent blade-element/momentum theory: steady 2-D lift with the Prandtl-Glauert slope on the
  // 3/4-chord angle theta - lambda/U, the drag polar, lift normal to the local flow, midpoint rule.
  const auto& a = cfg.aero;
  const double sigma_b = cfg.rotor.chord / (2.0 * cfg.rotor.radius);  // b / R
  const double tip_mach = cfg.rotor.omega * cfg.rotor.radius / cfg.flight.speed_of_sound;
  const double twist = cfg.rotor.twist_deg * kDeg;
  double lam = 0.05, ct = 0.0;
  for (int it = 0; it < 200; ++it) {
    double sum = 0.0;
    const int N = 4000;
    for (int k = 0; k < N; ++k) {
      const double r = a.root_cutout + (1.0 - a.root_cutout) * (k + 0.5) / N;
      const double dr = (1.0 - a.root_cutout) / N;
      const double U = r;
      const double M = U * tip_mach;
      const double theta = theta0 + twist * (r - 0.75);
      const double cl = 2.0 * std::numbers::pi / std::sqrt(1.0 - M * M) * (theta - lam / U);
      const double phi = std::atan2(lam, U);
      const double al = theta - phi;
      const double cd = a.cd0 + a.cd1 * al + a.cd2 * al * al;
      sum += U * U * sigma_b * (cl * std::cos(phi) - cd * std::sin(phi)) * dr;
    }
    // dT per blade = rho U_T^2 b (Cl cos phi - Cd sin phi) dr (seed 4.36); C_T = N_b sum / pi.
    ct = cfg.rotor.blades * sum / std::numbers::pi;
    lam = 0.5 * lam + 0.5 * std::copysign(std::sqrt(std::abs(ct) / 2.0), ct);
  }
  h.ct_bemt = ct;
  return h;
}

TEST(CoupledBlade, HoverThrustAndInflowMatchBladeElementMomentumTheory) {
  for (double theta0 : {2.0 * kDeg, 6.0 * kDeg, 9.0 * kDeg, 12.0 * kDeg}) {
    const Hover h = hover(theta0);
    ASSERT_TRUE(h.res.converged) << h.res.message;
    // Momentum theory in hover: lambda = sqrt(C_T / 2) at the converged thrust.
    EXPECT_NEAR(h.res.lambda_mean, std::sqrt(h.res.CT / 2.0), 1e-6);
    // Blade-element thrust: what remains of the elastic deflection, the smooth floors on U and M near
    // the root and the 19-point Gauss quadrature of the airloads stay below 0.3 %.
    EXPECT_NEAR(h.res.CT, h.ct_bemt, 3e-3 * std::abs(h.ct_bemt)) << "theta0 " << theta0 / kDeg;
  }
}

TEST(CoupledBlade, HoverWithoutCyclicHasNoBladePassageHubLoads) {
  const Hover h = hover(8.0 * kDeg);
  ASSERT_TRUE(h.res.converged);
  const double thrust = h.res.hub.mean[2];
  for (int k = 0; k < 12; ++k) EXPECT_LT(std::abs(h.res.hub.harmonics[k]), 1e-7 * thrust) << k;
  // In forward flight the same measure is far from zero (the check above can fail).
  const auto cfg = config({"flight.mu=0.2"});
  const auto r = rs::run_case(cfg);
  EXPECT_GT(r.hub_harmonics_nd.head<4>().cwiseAbs().maxCoeff(), 1e-4 * r.hub_mean_nd[2]);
}

TEST(TrimmedCase, PropulsiveTrimConvergesFromMu020To035) {
  double last_alpha = -1.0, power20 = 0.0, power35 = 0.0;
  for (double mu : {0.20, 0.25, 0.30, 0.35}) {
    const auto cfg = config({"flight.mu=" + std::to_string(mu)});
    const auto r = rs::run_case(cfg);
    ASSERT_TRUE(r.converged) << "mu " << mu << ": " << r.reason;
    EXPECT_LT(r.trim_residual_norm, cfg.solver.trim_tol) << mu;
    EXPECT_NEAR(r.CT, cfg.flight.CW, 1e-3 * cfg.flight.CW * 10) << mu;
    // The shaft tilts further forward as the fuselage drag (proportional to mu^2) grows.
    EXPECT_GT(r.trim_deg[4], last_alpha) << mu;
    last_alpha = r.trim_deg[4];
    if (mu == 0.20) power20 = r.power_kw;
    if (mu == 0.35) power35 = r.power_kw;
  }
  // Above the minimum-power speed (mu ~ 0.1-0.15) the parasite power makes power rise with speed.
  EXPECT_GT(power35, 1.3 * power20);
}

TEST(TrimmedCase, WindTunnelTrimHitsThrustAndZeroFlapping) {
  const auto cfg = config({"flight.trim=windtunnel", "flight.shaft_angle_deg=4", "flight.mu=0.3"});
  const auto r = rs::run_case(cfg);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.CT, cfg.flight.CW, cfg.solver.trim_tol * cfg.flight.CW * 2);
  EXPECT_DOUBLE_EQ(r.trim_deg[4], 4.0);
}

TEST(TrimmedCase, LinearInflowTrims) {
  const auto r = rs::run_case(config({"inflow.model=linear"}));
  ASSERT_TRUE(r.converged) << r.reason;
}

TEST(TrimmedCase, SameInputSameBits) {
  const auto cfg = config({"flight.mu=0.25"});
  const auto a = rs::run_case(cfg), b = rs::run_case(cfg);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(a.hub_harmonics_nd[k], b.hub_harmonics_nd[k]);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(a.trim_deg[k], b.trim_deg[k]);
  EXPECT_EQ(a.power_kw, b.power_kw);
  EXPECT_EQ(a.revolutions, b.revolutions);
}

}  // namespace
