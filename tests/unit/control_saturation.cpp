// HHC with actuator saturation (seed §5.2): the jet-power limit (physics-defaults.md: 1.2 kW at u ~ 0.69),
// the grid bound of harmonic_limit.hpp (tight for a pure 5/rev cosine half a grid step off), and the
// saturated optimum on synthetic linear plants, checked on a fine grid (36000 azimuths), against the exact
// trust-region solution and a brute-force search where the constraint is a disc (one harmonic), and against
// the unconstrained optimum when the limit does not bind.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "engine/control/jet_power.hpp"
#include "engine/control/saturated_optimum.hpp"

namespace {

using namespace rs::control;
constexpr double kPi = std::numbers::pi;

Eigen::MatrixXd random_matrix(std::mt19937& rng, int r, int c) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = n(rng);
  return M;
}

TEST(ControlJetPower, AmplitudeLimitFromThePowerLimit) {
  // physics-defaults.md: 3.6 kW at u = 1, 0.45 kW at u = 0.5, 1.2 kW at u ~ 0.69, 2.7 kW at u ~ 0.91.
  EXPECT_NEAR(afc_amplitude_limit(1.2), std::cbrt(1.0 / 3.0), 1e-15);
  EXPECT_NEAR(afc_amplitude_limit(1.2), 0.69, 0.005);
  EXPECT_NEAR(afc_amplitude_limit(0.45), 0.5, 1e-15);
  EXPECT_NEAR(afc_amplitude_limit(2.7), 0.91, 0.005);
  EXPECT_EQ(afc_amplitude_limit(3.6), 1.0);
  EXPECT_EQ(afc_amplitude_limit(10.0), 1.0);  // no more than full strength
  EXPECT_EQ(afc_amplitude_limit(0.0), 0.0);
  EXPECT_NEAR(jet_power_kw(afc_amplitude_limit(1.2)), 1.2, 1e-14);
  EXPECT_THROW(afc_amplitude_limit(-0.1), std::invalid_argument);
  EXPECT_THROW(afc_amplitude_limit(1.0, 0.0), std::invalid_argument);
  // One harmonic a cos(4 psi): peak P a^3, mean P a^3 (1/2pi) int |cos|^3 = P a^3 4 / (3 pi).
  Eigen::VectorXd u = Eigen::VectorXd::Zero(8);
  u(4) = 0.6;
  const JetPower p = harmonic_jet_power(afc_limit(1.0), u, 36000);
  EXPECT_NEAR(p.peak_kw, 3.6 * 0.216, 1e-12);
  EXPECT_NEAR(p.mean_kw, 3.6 * 0.216 * 4.0 / (3.0 * kPi), 1e-9);
}

TEST(ControlHarmonicLimit, GridBoundHoldsAndIsTight) {
  HarmonicLimit l = afc_limit(1.0);
  const double eps = grid_overshoot_fraction(l);  // 25 h^2 / 8
  EXPECT_NEAR(eps, 25.0 * std::pow(2.0 * kPi / 720.0, 2) / 8.0, 1e-18);
  // cos(5 (psi - h/2)): the grid misses the peak by half a step, 1 - cos(5h/2) ~ eps.
  const double h = 2.0 * kPi / l.grid_points;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(8);
  u(6) = std::cos(2.5 * h);
  u(7) = std::sin(2.5 * h);
  const LimitCheck coarse = check_on_grid(l, u, l.grid_points), fine = check_on_grid(l, u, 36000);
  const double miss = fine.max_signal - coarse.max_signal;
  EXPECT_LE(miss, eps * fine.max_signal);
  EXPECT_GE(miss, 0.99 * eps * fine.max_signal);
  // Random signals: the overshoot never exceeds the bound.
  std::mt19937 rng(9);
  for (int t = 0; t < 50; ++t) {
    const Eigen::VectorXd v = random_matrix(rng, 8, 1);
    const LimitCheck c = check_on_grid(l, v, l.grid_points), f = check_on_grid(l, v, 36000);
    const double P = std::max(f.max_signal, -f.min_signal);
    EXPECT_LE(f.max_signal - c.max_signal, eps * P);
    EXPECT_LE(c.min_signal - f.min_signal, eps * P);
  }
  EXPECT_THROW(check_limit(microflap_limit(2.0, 1.5)), std::invalid_argument);  // c0 outside [lo, hi]
  l.grid_points = 20;
  EXPECT_THROW(check_limit(l), std::invalid_argument);
}

struct Problem {
  Eigen::MatrixXd T;
  Eigen::VectorXd z0;
};

Problem random_problem(std::mt19937& rng, int nu) {
  return {random_matrix(rng, 12, nu), random_matrix(rng, 12, 1)};
}

// KKT on the continuous problem: grad J/2 = H u + g = -sum_i lambda_i sign_i a(psi_i), lambda_i >= 0, with
// sign_i the side of the bound the signal touches at psi_i.
void expect_kkt(const Problem& p, const HarmonicLimit& l, const SaturatedSolution& s) {
  const HhcQuadratic q = hhc_quadratic(p.T, p.z0, Eigen::VectorXd::Zero(p.T.cols()));
  const Eigen::VectorXd grad = q.H * s.u + q.g;
  Eigen::MatrixXd N(p.T.cols(), s.active_psi.size());
  for (std::size_t i = 0; i < s.active_psi.size(); ++i) {
    const double psi = s.active_psi[i];
    const double side = harmonic_signal(l, s.u, psi) > l.c0 ? 1.0 : -1.0;
    for (std::size_t k = 0; k < l.harmonics.size(); ++k) {
      N(2 * k, i) = side * std::cos(l.harmonics[k] * psi);
      N(2 * k + 1, i) = side * std::sin(l.harmonics[k] * psi);
    }
  }
  const Eigen::VectorXd lambda = N.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(-grad);
  EXPECT_GE(lambda.minCoeff(), -1e-9 * lambda.norm());
  EXPECT_LE((N * lambda + grad).norm(), 1e-9 * q.g.norm());
}

TEST(ControlSaturatedHhc, AfcLimitHoldsOnAFineGridAndTheOptimumIsAKktPoint) {
  std::mt19937 rng(101);
  const Problem p = random_problem(rng, 8);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(8);
  const HhcSolution free = hhc_optimal_control(p.T, p.z0, u0);
  const double peak = check_on_grid(afc_limit(1.0), free.u).max_signal;
  const HarmonicLimit l = afc_limit(0.3 * peak);  // binds hard
  const SaturatedSolution s = saturated_optimal_control(p.T, p.z0, u0, l);
  ASSERT_EQ(s.status, QpStatus::Optimal) << s.message;
  EXPECT_TRUE(s.saturated);
  EXPECT_LE(s.fine_check.max_excess, 1e-12 * l.hi);  // the continuous limit holds (36000 points)
  // ... and is used: the peak is within the grid margin of the limit.
  EXPECT_GE(std::max(s.fine_check.max_signal, -s.fine_check.min_signal),
            l.hi * (1.0 - 2 * grid_overshoot_fraction(l)));
  EXPECT_GT(s.J, free.J);
  EXPECT_LT(s.J, p.z0.squaredNorm());
  expect_kkt(p, l, s);
}

TEST(ControlSaturatedHhc, MicroflapAndAsymmetricLimits) {
  std::mt19937 rng(202);
  const Problem p = random_problem(rng, 8);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(8);
  for (const HarmonicLimit& l : {microflap_limit(0.75, 1.5), HarmonicLimit{{2, 3, 4, 5}, 0.1, -0.2, 0.5}}) {
    const SaturatedSolution s = saturated_optimal_control(p.T, p.z0, u0, l);
    ASSERT_EQ(s.status, QpStatus::Optimal) << s.message;
    EXPECT_TRUE(s.saturated);
    EXPECT_LE(s.fine_check.max_excess, 1e-12);
    EXPECT_GE(s.fine_check.min_signal, l.lo - 1e-12);
    EXPECT_LE(s.fine_check.max_signal, l.hi + 1e-12);
    expect_kkt(p, l, s);
  }
}

TEST(ControlSaturatedHhc, ALimitThatDoesNotBindGivesTheUnconstrainedOptimum) {
  std::mt19937 rng(303);
  const Problem p = random_problem(rng, 8);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(8);
  const HhcSolution free = hhc_optimal_control(p.T, p.z0, u0);
  const LimitCheck fc = check_on_grid(afc_limit(1.0), free.u);
  const double peak = std::max(fc.max_signal, -fc.min_signal);
  const SaturatedSolution s = saturated_optimal_control(p.T, p.z0, u0, afc_limit(1.01 * peak));
  EXPECT_FALSE(s.saturated);
  EXPECT_EQ((s.u - free.u).norm(), 0.0);
  // The QP itself, forced to run with loose constraints, returns -H^{-1} g to round-off.
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  limit_constraints(afc_limit(1.01 * peak), A, b);
  const HhcQuadratic q = hhc_quadratic(p.T, p.z0, u0);
  const QpResult r = solve_qp(q.H, q.g, A, b);
  EXPECT_TRUE(r.active.empty());
  EXPECT_LE((r.x - free.u).norm(), 1e-13 * free.u.norm());
}

// How close the grid solution u_d is to the continuous optimum u*. The discrete feasible set lies inside the
// continuous one and contains it shrunk by m = grid_margin / (half-range) (a signal within (1 - m) of the
// limit everywhere passes the tightened grid bounds), so with J(u) = u^T H u + 2 g^T u
//   0 <= J(u_d) - J(u*) <= J((1 - m) u*) - J(u*) = -m grad J(u*).u* + m^2 u*^T H u* =: gap
// and, J being strongly convex with modulus lambda_min(H) and u* optimal on a convex set containing u_d,
//   |u_d - u*|^2 <= gap / lambda_min(H).
// The objective converges like h^2, the control like h: a vertex of the grid polygon can sit up to half a
// grid step in phase away from u*.
void expect_within_grid_bound(const HhcQuadratic& q, const HarmonicLimit& l, const Eigen::VectorXd& u_d,
                              const Eigen::VectorXd& u_star) {
  const double m = grid_margin(l) / std::max(l.hi - l.c0, l.c0 - l.lo);
  auto J = [&](const Eigen::VectorXd& u) { return u.dot(q.H * u) + 2.0 * q.g.dot(u); };
  const double gap = -m * 2.0 * (q.H * u_star + q.g).dot(u_star) + m * m * u_star.dot(q.H * u_star);
  const double round = 1e-12 * (std::abs(J(u_star)) + q.c);
  EXPECT_GE(J(u_d) - J(u_star), -round);
  EXPECT_LE(J(u_d) - J(u_star), gap + round);
  const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(q.H).eigenvalues().minCoeff();
  EXPECT_LE((u_d - u_star).norm(), std::sqrt((gap + round) / lmin));
}

TEST(ControlSaturatedHhc, AfcOptimumConvergesUnderGridRefinement) {
  // u* approximated by the 36000-point solution, whose own gap is 2500 times smaller.
  std::mt19937 rng(101);
  const Problem p = random_problem(rng, 8);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(8);
  const LimitCheck fc = check_on_grid(afc_limit(1.0), hhc_optimal_control(p.T, p.z0, u0).u);
  HarmonicLimit fine = afc_limit(0.3 * std::max(fc.max_signal, -fc.min_signal));
  const HarmonicLimit coarse = fine;
  fine.grid_points = 36000;
  const SaturatedSolution sc = saturated_optimal_control(p.T, p.z0, u0, coarse);
  const SaturatedSolution sf = saturated_optimal_control(p.T, p.z0, u0, fine);
  ASSERT_EQ(sf.status, QpStatus::Optimal) << sf.message;
  expect_within_grid_bound(hhc_quadratic(p.T, p.z0, u0), coarse, sc.u, sf.u);
}

// One harmonic (4/rev): |u4c cos 4psi + u4s sin 4psi| <= L is exactly the disc |u| <= L, so the saturated
// optimum is the trust-region solution u* = -(H + mu I)^{-1} g with |u*| = L (mu >= 0 by bisection), and a
// brute-force search over the disc (polar grid, then 12 rounds of 4x local refinement) must find it too
// (to ~1e-8 L: locating a minimum from J values resolves ~sqrt(machine eps)). The grid solutions (720 and
// 7200 points) must be within the bound above.
TEST(ControlSaturatedHhc, OneHarmonicMatchesTrustRegionAndBruteForce) {
  std::mt19937 rng(404);
  Problem p = random_problem(rng, 2);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(2);
  const HhcQuadratic q = hhc_quadratic(p.T, p.z0, u0);
  const Eigen::VectorXd free = -q.H.ldlt().solve(q.g);
  const double L = 0.4 * free.norm();

  double lo = 0.0, hi = 1.0;
  auto u_of = [&](double mu) -> Eigen::VectorXd {
    return -(q.H + mu * Eigen::MatrixXd::Identity(2, 2)).ldlt().solve(q.g);
  };
  while (u_of(hi).norm() > L) hi *= 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (u_of(mid).norm() > L ? lo : hi) = mid;
  }
  const Eigen::VectorXd exact = u_of(hi);

  auto J = [&](double r, double th) {
    Eigen::Vector2d u(r * std::cos(th), r * std::sin(th));
    return u.dot(q.H * u) + 2.0 * q.g.dot(u);
  };
  double br = 0.0, bt = 0.0, bJ = J(0.0, 0.0);
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j < 720; ++j) {
      const double r = L * i / 200.0, th = 2.0 * kPi * j / 720.0;
      if (const double v = J(r, th); v < bJ) bJ = v, br = r, bt = th;
    }
  double dr = L / 200.0, dt = 2.0 * kPi / 720.0;
  for (int round = 0; round < 12; ++round) {
    const double r0 = br, t0 = bt;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        const double r = std::clamp(r0 + dr * i / 10.0, 0.0, L), th = t0 + dt * j / 10.0;
        if (const double v = J(r, th); v < bJ) bJ = v, br = r, bt = th;
      }
    dr /= 4.0;
    dt /= 4.0;
  }
  const Eigen::VectorXd brute = Eigen::Vector2d(br * std::cos(bt), br * std::sin(bt));
  EXPECT_LE((brute - exact).norm(), 1e-7 * L);

  HarmonicLimit l = afc_limit(L);
  l.harmonics = {4};
  for (int M : {720, 7200}) {
    l.grid_points = M;
    const SaturatedSolution s = saturated_optimal_control(p.T, p.z0, u0, l);
    ASSERT_EQ(s.status, QpStatus::Optimal) << s.message;
    EXPECT_TRUE(s.saturated);
    EXPECT_LE(s.fine_check.max_excess, 1e-12 * L) << M;
    expect_within_grid_bound(q, l, s.u, exact);
    expect_within_grid_bound(q, l, s.u, brute);
  }
}

}  // namespace
