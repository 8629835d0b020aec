// Rotating uncoupled blade modes by Rayleigh-Ritz on nonrotating cantilever modes (seed app. C).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "engine/config/config_error.hpp"
#include "engine/structure/blade_modes.hpp"
#include "engine/structure/cantilever_basis.hpp"
#include "engine/structure/mass_distribution.hpp"
#include "engine/structure/stiffness_distribution.hpp"

using namespace rs::structure;

namespace {

BladeModeInput uniform(double e, double EI, double r) {
  BladeModeInput in;
  in.root_offset = e;
  in.flap_stiffness = in.lag_stiffness = EI;
  in.torsion_stiffness = 1e-3;
  in.omega_ratio = r;
  return in;
}

// Independent check: cubic-Hermite beam finite elements (piecewise cubic, no cantilever functions),
// same energy  int EI(x) w''^2 + Om^2 T w'^2 - lag Om^2 m w^2  against  int m w^2, clamped at x = 0 (x
// from the root offset). Returns omega^2. With a mass per length m(x) (else 1) the tension T(x) =
// int_x^L m (e + xi) dxi is integrated here by its own quadrature (not the mass table's exact
// integral); without, it is the closed form.
Eigen::VectorXd hermite_fem(double e, const std::function<double(double)>& EI, double r, int elements,
                            bool lag = false, const std::function<double(double)>& m = {}) {
  const double L = 1 - e, h = L / elements;
  const int n = 2 * (elements + 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), M = Eigen::MatrixXd::Zero(n, n);
  const Quadrature q = gauss_legendre(5, 0.0, 1.0);
  const Quadrature fine = gauss_legendre(8, 0.0, 1.0);
  auto tension = [&](double x) {
    if (!m) return e * (L - x) + 0.5 * (L * L - x * x);
    double T = 0.0;  // 200 panels of 8 points
    const int panels = 200;
    for (int p = 0; p < panels; ++p)
      for (std::size_t k = 0; k < fine.x.size(); ++k) {
        const double d = (L - x) / panels, xi = x + d * (p + fine.x[k]);
        T += d * fine.w[k] * m(xi) * (e + xi);
      }
    return T;
  };
  for (int el = 0; el < elements; ++el) {
    for (std::size_t k = 0; k < q.x.size(); ++k) {
      const double t = q.x[k], x = el * h + h * t, w = q.w[k] * h;
      const double N[4] = {1 - 3 * t * t + 2 * t * t * t, h * (t - 2 * t * t + t * t * t),
                           3 * t * t - 2 * t * t * t, h * (-t * t + t * t * t)};
      const double N1[4] = {(-6 * t + 6 * t * t) / h, 1 - 4 * t + 3 * t * t, (6 * t - 6 * t * t) / h,
                            -2 * t + 3 * t * t};
      const double N2[4] = {(-6 + 12 * t) / (h * h), (-4 + 6 * t) / h, (6 - 12 * t) / (h * h),
                            (-2 + 6 * t) / h};
      const double T = r * r * tension(x), mx = m ? m(x) : 1.0;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          K(2 * el + a, 2 * el + b) +=
              w * (EI(x) * N2[a] * N2[b] + T * N1[a] * N1[b] - (lag ? r * r * mx : 0.0) * N[a] * N[b]);
          M(2 * el + a, 2 * el + b) += w * mx * N[a] * N[b];
        }
    }
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K.bottomRightCorner(n - 2, n - 2),
                                                               M.bottomRightCorner(n - 2, n - 2));
  return es.eigenvalues();
}
Eigen::VectorXd hermite_fem(double e, double EI, double r, int elements) {
  return hermite_fem(
      e, [EI](double) { return EI; }, r, elements);
}

}  // namespace

TEST(CantileverBasis, RootsOfCosCoshEqualsMinusOne) {
  // Reference: Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1 (clamped-free).
  const double ref[] = {1.87510406871196, 4.69409113297418, 7.85475743823761, 10.9955407348755,
                        14.1371683910465};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(cantilever_root(j), ref[j], 1e-12) << j;
  // Asymptotically beta_j L -> (2j+1) pi / 2.
  EXPECT_NEAR(cantilever_root(29), 59 * std::numbers::pi / 2, 1e-12);
}

TEST(CantileverBasis, StableAtHighOrderAndSatisfiesBoundaryConditions) {
  const double L = 0.9;
  CantileverBasis b(30, L);
  for (int j = 0; j < 30; ++j) {
    double f, d1, d2;
    b.bending(j, 0.0, f, d1, d2);
    EXPECT_NEAR(f, 0, 1e-12) << j;
    EXPECT_NEAR(d1, 0, 1e-12 * b.beta(j)) << j;
    b.bending(j, L, f, d1, d2);
    // Normalised cantilever mode: |f(L)| = 2/sqrt(L) exactly, and the tip is moment-free.
    EXPECT_NEAR(std::abs(f), 2 / std::sqrt(L), 1e-10) << j;
    EXPECT_NEAR(d2, 0, 1e-10 * b.beta(j) * b.beta(j)) << j;
    // No cosh-sinh blow-up anywhere on the span.
    for (int k = 0; k <= 100; ++k) {
      b.bending(j, L * k / 100, f, d1, d2);
      EXPECT_LT(std::abs(f), 2.1 / std::sqrt(L));
    }
  }
}

TEST(CantileverBasis, DerivativesMatchFiniteDifferences) {
  CantileverBasis b(12, 1.0);
  const double hstep = 1e-5;
  for (int j : {0, 3, 11}) {
    for (double x : {0.1, 0.47, 0.93}) {
      double fm, f1m, f2m, f, f1, f2, fp, f1p, f2p;
      b.bending(j, x - hstep, fm, f1m, f2m);
      b.bending(j, x, f, f1, f2);
      b.bending(j, x + hstep, fp, f1p, f2p);
      EXPECT_NEAR((fp - fm) / (2 * hstep), f1, 1e-6 * b.beta(j));
      EXPECT_NEAR((f1p - f1m) / (2 * hstep), f2, 1e-6 * b.beta(j) * b.beta(j));
      b.torsion(j, x - hstep, fm, f1m, f2m);
      b.torsion(j, x, f, f1, f2);
      b.torsion(j, x + hstep, fp, f1p, f2p);
      EXPECT_NEAR((fp - fm) / (2 * hstep), f1, 1e-6 * b.gamma(j));
      EXPECT_NEAR((f1p - f1m) / (2 * hstep), f2, 1e-6 * b.gamma(j) * b.gamma(j));
    }
  }
}

TEST(CantileverBasis, OrthonormalUnderQuadrature) {
  const double L = 0.8;
  CantileverBasis b(15, L);
  const Quadrature q = gauss_legendre(20, 0, L, 40);
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j) {
      double m = 0, k = 0, mt = 0;
      for (std::size_t p = 0; p < q.x.size(); ++p) {
        double fi, di, ci, fj, dj, cj;
        b.bending(i, q.x[p], fi, di, ci);
        b.bending(j, q.x[p], fj, dj, cj);
        m += q.w[p] * fi * fj;
        k += q.w[p] * ci * cj;
        b.torsion(i, q.x[p], fi, di, ci);
        b.torsion(j, q.x[p], fj, dj, cj);
        mt += q.w[p] * fi * fj;
      }
      EXPECT_NEAR(m, i == j ? 1.0 : 0.0, 1e-11) << i << "," << j;
      EXPECT_NEAR(mt, i == j ? 1.0 : 0.0, 1e-11) << i << "," << j;
      const double b4 = std::pow(b.beta(i), 4);
      EXPECT_NEAR(k / b4, i == j ? 1.0 : 0.0, 1e-10) << i << "," << j;
    }
}

TEST(BladeModes, NonrotatingCantileverClosedForm) {
  // Beam theory: omega_j = (beta_j L)^2 sqrt(EI / (m L^4)), beta L = 1.8751, 4.6941, 7.8548.
  for (double e : {0.0, 0.1}) {
    const double EI = 2.5, L = 1 - e;
    const BladeModes m = compute_blade_modes(uniform(e, EI, 0.0));
    const double bl[] = {1.8751, 4.6941, 7.8548};
    for (int j = 0; j < 3; ++j) {
      const double ref = bl[j] * bl[j] * std::sqrt(EI / std::pow(L, 4));
      EXPECT_NEAR(m.flap.frequency(j) / ref, 1, 5e-5) << j;
      const double exact = std::pow(cantilever_root(j), 2) * std::sqrt(EI / std::pow(L, 4));
      EXPECT_NEAR(m.flap.frequency(j) / exact, 1, 1e-11) << j;
    }
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(m.lag.frequency(j), m.flap.frequency(j), 1e-10);
  }
}

TEST(BladeModes, RotatingFlapAgainstPublishedAndIndependentSolutions) {
  // Hodges & Rutkowski, AIAA J. 19(11), 1981, table 1 (also Wright et al., J. Sound Vib. 1982):
  // uniform cantilever, no hub radius, first flap frequency omega sqrt(m L^4/EI) at
  // Omega sqrt(m L^4/EI) = 1, 2, 12: 3.6816, 4.1373, 13.1702. In our units EI = 1/Obar^2 and
  // omega/Omega = omega_bar/Obar.
  const double obar[] = {1, 2, 12}, ref[] = {3.6816, 4.1373, 13.1702};
  // The 9-function value is an upper bound 3e-5 high at Obar = 12; 30 functions match the table's digits.
  for (int k = 0; k < 3; ++k) {
    BladeModeInput in = uniform(0, 1 / (obar[k] * obar[k]), 1.0);
    EXPECT_NEAR(compute_modes(in, Direction::flap, 1).frequency(0) * obar[k] / ref[k], 1, 5e-5) << obar[k];
    in.ritz_functions = 30;
    EXPECT_NEAR(compute_modes(in, Direction::flap, 1).frequency(0) * obar[k], ref[k], 6e-5) << obar[k];
  }
  // Independent discretisation: 80 cubic-Hermite finite elements, and a 30-function Ritz solution;
  // with a hub offset too.
  for (double e : {0.0, 0.08}) {
    const double EI = 0.0123;
    BladeModeInput in = uniform(e, EI, 1.0);
    const ModeSet nine = compute_modes(in, Direction::flap, 3);
    in.ritz_functions = 30;
    const ModeSet thirty = compute_modes(in, Direction::flap, 3);
    const Eigen::VectorXd fem = hermite_fem(e, EI, 1.0, 80);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(thirty.frequency(j), std::sqrt(fem[j]), 1e-7 * thirty.frequency(j)) << e << " " << j;
      EXPECT_NEAR(nine.frequency(j), thirty.frequency(j), 2e-4 * thirty.frequency(j)) << e << " " << j;
      EXPECT_GE(nine.frequency(j), thirty.frequency(j) - 1e-12);  // Ritz: upper bounds
    }
  }
}

TEST(BladeModes, FlapFrequenciesRiseWithRotorSpeedSouthwell) {
  const BladeModeInput in = uniform(0, 0.01, 1.0);
  const auto fan = fan_plot(in, {0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2});
  for (std::size_t k = 1; k < fan.size(); ++k)
    for (int j = 0; j < 3; ++j) EXPECT_GT(fan[k].flap[j], fan[k - 1].flap[j]);
  // Southwell: omega^2 = omega_0^2 + K1 Omega^2 + O(Omega^4); first-mode coefficient of a uniform
  // cantilever without hub offset K1 = 1.1933 (Bramwell, Helicopter Dynamics, 2001, sec. 8.3;
  // equals int T phi_1'^2 / int phi_1^2 with the nonrotating mode). At small Omega the quotient
  // (omega^2 - omega_0^2)/Omega^2 must approach it.
  BladeModeInput small = uniform(0, 1.0, 0.0);
  const double w0 = compute_modes(small, Direction::flap, 1).frequency(0);
  small.omega_ratio = 0.01;
  const double w1 = compute_modes(small, Direction::flap, 1).frequency(0);
  EXPECT_NEAR((w1 * w1 - w0 * w0) / 1e-4, 1.1933, 5e-4);
  // Large Omega, tiny EI: the first frequency tends to the string value 1/rev from above.
  const double soft = compute_modes(uniform(0, 1e-4, 1.0), Direction::flap, 1).frequency(0);
  EXPECT_GT(soft, 1.0);
  EXPECT_LT(soft, 1.02);
}

TEST(BladeModes, RitzConvergesMonotonicallyFromAbove) {
  for (double r : {0.0, 1.0}) {
    BladeModeInput in = uniform(0.05, 0.008, r);
    double prev[3] = {1e300, 1e300, 1e300};
    for (int n : {3, 5, 7, 9}) {
      in.ritz_functions = n;
      const ModeSet flap = compute_modes(in, Direction::flap, 3);
      for (int j = 0; j < 3; ++j) {
        EXPECT_LE(flap.frequency(j), prev[j] * (1 + 1e-13)) << n << " " << j;
        prev[j] = flap.frequency(j);
      }
    }
    in.ritz_functions = 30;
    const ModeSet fine = compute_modes(in, Direction::flap, 3);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(prev[j] / fine.frequency(j), 1, 5e-4) << j;
  }
}

TEST(BladeModes, QuadratureConverged) {
  BladeModeInput in = uniform(0.05, 0.008, 1.0);
  const BladeModes a = compute_blade_modes(in);
  in.quadrature_panels = 60;
  const BladeModes b = compute_blade_modes(in);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.flap.frequency(j), b.flap.frequency(j), 1e-12);
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(a.lag.frequency(j), b.lag.frequency(j), 1e-12);
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(a.torsion.frequency(j), b.torsion.frequency(j), 1e-12);
}

TEST(BladeModes, LagIsFlapMinusOmegaSquared) {
  // Same EI: the lag operator is the flap operator minus Omega^2 times the mass, so
  // omega_lag^2 = omega_flap^2 - Omega^2 for every mode and the shapes coincide (exact).
  for (double e : {0.0, 0.1})
    for (double r : {0.5, 1.0, 1.2}) {
      BladeModeInput in = uniform(e, 0.004, r);
      in.lag_modes = 3;
      const BladeModes m = compute_blade_modes(in);
      for (int j = 0; j < 3; ++j) {
        const double fl = m.flap.frequency(j), lg = m.lag.frequency(j);
        EXPECT_NEAR(lg * lg, fl * fl - r * r, 1e-11) << e << " " << r << " " << j;
        double f1, d1, c1, f2, d2, c2;
        m.flap.eval(j, 0.7 * (1 - e), f1, d1, c1);
        m.lag.eval(j, 0.7 * (1 - e), f2, d2, c2);
        EXPECT_NEAR(f1, f2, 1e-9);
      }
    }
  // Zero-stiffness limits, e = 0: flap -> 1/rev, lag -> 0 (rigid hinged blade), from above.
  BladeModeInput in = uniform(0, 0, 1.0);
  in.ritz_functions = 30;
  const double zf = zero_stiffness_frequency(in, Direction::flap),
               zl = zero_stiffness_frequency(in, Direction::lag);
  EXPECT_GT(zf, 1.0);
  EXPECT_LT(zf, 1.01);
  EXPECT_NEAR(zl * zl, zf * zf - 1, 1e-12);
}

TEST(BladeModes, TorsionClosedForm) {
  // omega_j^2 = GJ ((2j-1) pi / 2L)^2 / km^2 + Omega^2 (km2^2 - km1^2) / km^2: the sine basis holds the
  // exact modes of a uniform clamped-free shaft.
  for (double e : {0.0, 0.1}) {
    BladeModeInput in = uniform(e, 0.01, 0.9);
    in.torsion_stiffness = 7e-4;
    in.km1_sq = 0.3e-4;
    in.km2_sq = 1.7e-4;
    in.km_sq = 2.0e-4;
    in.torsion_modes = 3;
    const ModeSet t = compute_modes(in, Direction::torsion, 3);
    const double L = 1 - e;
    for (int j = 1; j <= 3; ++j) {
      const double g = (2 * j - 1) * std::numbers::pi / (2 * L);
      const double ref =
          std::sqrt((in.torsion_stiffness * g * g + 0.81 * (in.km2_sq - in.km1_sq)) / in.km_sq);
      EXPECT_NEAR(t.frequency(j - 1), ref, 1e-10 * ref) << j;
    }
  }
}

TEST(BladeModes, StiffnessSolveHitsDefaultTargets) {
  for (double e : {0.0, 0.05}) {
    rs::CaseConfig cfg;
    cfg.rotor.root_offset = e;
    const BladeModeInput in = blade_mode_input(cfg);
    const BladeModes m = compute_blade_modes(in);
    EXPECT_NEAR(m.flap.frequency(0), 1.12, 1e-8);
    EXPECT_NEAR(m.lag.frequency(0), 0.73, 1e-8);
    EXPECT_NEAR(m.torsion.frequency(0), 3.17, 1e-8);
    const double km = 0.25 * 0.27 / 4.91;
    EXPECT_NEAR(in.km_sq, km * km, 1e-15);
    // Torsion has a closed form to check the solver against.
    const double g = std::numbers::pi / (2 * (1 - e));
    EXPECT_NEAR(in.torsion_stiffness, (3.17 * 3.17 - 1) * km * km / (g * g), 1e-12);
  }
  rs::CaseConfig cfg;
  cfg.blade.flap_stiffness = 0.02;
  EXPECT_EQ(blade_mode_input(cfg).flap_stiffness, 0.02);
}

TEST(BladeModes, UnreachableTargetsThrow) {
  const BladeModeInput in = uniform(0, 0.01, 1.0);
  EXPECT_THROW(stiffness_for_frequency(in, Direction::flap, 0.99), std::invalid_argument);
  EXPECT_THROW(stiffness_for_frequency(in, Direction::flap, zero_stiffness_frequency(in, Direction::flap)),
               std::invalid_argument);
  EXPECT_THROW(stiffness_for_frequency(in, Direction::lag, 0.0), std::invalid_argument);
  EXPECT_THROW(stiffness_for_frequency(in, Direction::lag, -0.5), std::invalid_argument);
  EXPECT_THROW(stiffness_for_frequency(in, Direction::torsion, 0.95), std::invalid_argument);
  // Hinge offset raises the floor: the rigid hinged blade has sqrt(1 + 3e/(2(1-e))) /rev, an upper
  // bound for the string limit, so a target just above 1 becomes unreachable at e = 0.1.
  const BladeModeInput off = uniform(0.1, 0.01, 1.0);
  const double floor = zero_stiffness_frequency(off, Direction::flap);
  EXPECT_GT(floor, 1.05);
  EXPECT_THROW(stiffness_for_frequency(off, Direction::flap, 1.03), std::invalid_argument);
  rs::CaseConfig cfg;
  cfg.blade.lag_frequency = 0;
  EXPECT_THROW(blade_mode_input(cfg), std::invalid_argument);
  // Just above the floor is reachable.
  EXPECT_NO_THROW(stiffness_for_frequency(off, Direction::flap, floor * 1.001));
}

TEST(BladeModes, NormalisedOrthogonalClampedTipPositive) {
  rs::CaseConfig cfg;
  cfg.rotor.root_offset = 0.04;
  const BladeModes m = compute_blade_modes(blade_mode_input(cfg));
  for (const ModeSet* s : {&m.flap, &m.lag, &m.torsion}) {
    const double L = s->length();
    EXPECT_NEAR(L, 0.96, 1e-15);
    // Independent quadrature through eval(): int f_i f_j = delta_ij (the mass matrix of a uniform
    // blade; torsion's generalised inertia is then km^2).
    const Quadrature q = gauss_legendre(24, 0, L, 30);
    for (int i = 0; i < s->count(); ++i) {
      for (int j = 0; j < s->count(); ++j) {
        double mij = 0;
        for (std::size_t p = 0; p < q.x.size(); ++p) {
          double fi, a, b, fj;
          s->eval(i, q.x[p], fi, a, b);
          s->eval(j, q.x[p], fj, a, b);
          mij += q.w[p] * fi * fj;
        }
        EXPECT_NEAR(mij, i == j ? 1.0 : 0.0, 1e-10);
      }
      double f, d1, d2;
      s->eval(i, 0, f, d1, d2);
      EXPECT_NEAR(f, 0, 1e-12);
      if (s->direction() != Direction::torsion) {
        EXPECT_NEAR(d1, 0, 1e-10);
      }
      s->eval(i, L, f, d1, d2);
      EXPECT_GT(f, 0);
    }
  }
}

// The message a table's parser throws for text ("" if it parses).
template <class Table>
std::string parse_error(const std::string& text, const std::string& name, double e) {
  try {
    Table::parse(text, name, e);
  } catch (const rs::ConfigError& x) {
    return x.what();
  }
  return "";
}

// Two blades with the same modes (a uniform table against no table): every frequency to 1e-12.
void expect_same_frequencies(const BladeModes& a, const BladeModes& b) {
  for (int j = 0; j < a.flap.count(); ++j)
    EXPECT_NEAR(a.flap.frequency(j), b.flap.frequency(j), 1e-12 * a.flap.frequency(j));
  for (int j = 0; j < a.lag.count(); ++j)
    EXPECT_NEAR(a.lag.frequency(j), b.lag.frequency(j), 1e-12 * a.lag.frequency(j));
  for (int j = 0; j < a.torsion.count(); ++j)
    EXPECT_NEAR(a.torsion.frequency(j), b.torsion.frequency(j), 1e-12 * a.torsion.frequency(j));
}

// A spanwise stiffness distribution (blade.stiffness_table): the Ritz frequencies against the finite
// elements above with the same EI(x), a stiff root (10x over the inner 0.2 R, the shape of
// data/bo105_stiffness_estimate.csv) in flap and in lag.
TEST(StiffnessDistribution, RitzMatchesFiniteElementsWithTheSameStiffness) {
  const std::string csv = "r_over_R,flap,lag,torsion\n0.0,10,10,1\n0.2,10,10,1\n0.22,1,1,1\n1.0,1,1,1\n";
  const double e = 0.0;
  const auto d = std::make_shared<const StiffnessDistribution>(StiffnessDistribution::parse(csv, "t.csv", e));
  // The shape is scaled to a mean of 1 over the blade: (0.2 * 10 + 0.02 * 5.5 + 0.78) = 2.89.
  EXPECT_NEAR(d->at(Direction::flap, 0.1), 10.0 / 2.89, 1e-12);
  EXPECT_NEAR(d->at(Direction::flap, 0.5), 1.0 / 2.89, 1e-12);
  EXPECT_NEAR(d->at(Direction::torsion, 0.5), 1.0, 1e-12);
  BladeModeInput in = uniform(e, 0.004, 1.0);
  in.distribution = d;
  in.ritz_functions = 16;
  in.flap_modes = in.lag_modes = 3;
  const BladeModes m = compute_blade_modes(in);
  auto EI = [&](double x) { return 0.004 * d->at(Direction::flap, e + x); };
  const Eigen::VectorXd flap = hermite_fem(e, EI, 1.0, 100), lag = hermite_fem(e, EI, 1.0, 100, true);
  for (int j = 0; j < 3; ++j) {
    // Ritz converges from above; 16 smooth functions on a stiffness that changes 10x over 0.02 R.
    EXPECT_NEAR(m.flap.frequency(j), std::sqrt(flap[j]), 5e-3 * std::sqrt(flap[j])) << j;
    EXPECT_GE(m.flap.frequency(j), std::sqrt(flap[j]) * (1 - 1e-9)) << j;
    EXPECT_NEAR(m.lag.frequency(j), std::sqrt(lag[j]), 5e-3 * std::sqrt(lag[j])) << j;
  }
}

TEST(StiffnessDistribution, AUniformTableIsTheUniformBlade) {
  BladeModeInput in = uniform(0.05, 0.01, 1.0);
  const BladeModes a = compute_blade_modes(in);
  in.distribution = std::make_shared<const StiffnessDistribution>(
      StiffnessDistribution::parse("r_over_R,flap,lag,torsion\n0,3,3,3\n1,3,3,3\n", "t.csv", 0.05));
  expect_same_frequencies(a, compute_blade_modes(in));
}

TEST(StiffnessDistribution, BadTablesNameTheLine) {
  auto error_of = [](const std::string& text, double e = 0.0) {
    return parse_error<StiffnessDistribution>(text, "t.csv", e);
  };
  const std::string h = "r_over_R,flap,lag,torsion\n";
  EXPECT_NE(error_of(h + "0,1,1,1\n0.5,1,1,1\n0.5,1,1,1\n1,1,1,1\n")
                .find("t.csv:4: column 'r_over_R': must increase strictly"),
            std::string::npos);
  EXPECT_NE(error_of(h + "0,1,0,1\n1,1,1,1\n").find("t.csv:2: column 'lag': stiffness must be > 0"),
            std::string::npos);
  EXPECT_NE(
      error_of(h + "0.1,1,1,1\n1,1,1,1\n", 0.05).find("must cover the blade from rotor.root_offset = 0.05"),
      std::string::npos);
  EXPECT_NE(error_of(h + "0,1,1,1\n0.9,1,1,1\n").find("to the tip 1"), std::string::npos);
  EXPECT_NE(error_of(h + "0,1,1,1\n").find("at least 2 stations"), std::string::npos);
  EXPECT_NE(error_of("r_over_R,flap,lag\n0,1,1\n1,1,1\n").find("column 'torsion': missing from the header"),
            std::string::npos);
}

// A spanwise mass distribution (blade.mass_table): its scaling keeps the flap inertia about the hub,
// its tension is the exact integral, and the Ritz frequencies match the finite elements with the same
// m(x): a heavy root (3x over the inner 0.2 R) and a tip weight (2x outboard of 0.92 R).
TEST(MassDistribution, ScaledToTheFlapInertiaAndRitzMatchesFiniteElements) {
  const std::string csv = "r_over_R,mass\n0,3\n0.2,3\n0.22,1\n0.9,1\n0.92,2\n1.0,2\n";
  for (double e : {0.0, 0.05}) {
    const auto d = std::make_shared<const MassDistribution>(MassDistribution::parse(csv, "m.csv", e));
    // Independent integrals by a fine midpoint rule: flap inertia, tension at 0.5 R, total mass.
    const int n = 200000;
    double inertia = 0.0, tension = 0.0, total = 0.0;
    for (int k = 0; k < n; ++k) {
      const double r = e + (1 - e) * (k + 0.5) / n, dr = (1 - e) / n;
      inertia += d->at(r) * r * r * dr;
      total += d->at(r) * dr;
      if (r > 0.5) tension += d->at(r) * r * dr;
    }
    EXPECT_NEAR(inertia, (1 - e * e * e) / 3, 1e-8) << e;
    EXPECT_NEAR(d->total(), total, 1e-8) << e;
    EXPECT_NEAR(d->tension(0.5), tension, 2e-5) << e;  // the midpoint rule's error at the node 0.5 R
    EXPECT_NEAR(d->tension(1.0), 0.0, 1e-15);
    BladeModeInput in = uniform(e, 0.004, 1.0);
    in.mass = d;
    in.ritz_functions = 16;
    in.flap_modes = in.lag_modes = 3;
    const BladeModes m = compute_blade_modes(in);
    auto mass = [&](double x) { return d->at(e + x); };
    const auto EI = [](double) { return 0.004; };
    const Eigen::VectorXd flap = hermite_fem(e, EI, 1.0, 100, false, mass),
                          lag = hermite_fem(e, EI, 1.0, 100, true, mass);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(m.flap.frequency(j), std::sqrt(flap[j]), 5e-3 * std::sqrt(flap[j])) << e << " flap " << j;
      EXPECT_NEAR(m.lag.frequency(j), std::sqrt(lag[j]), 5e-3 * std::sqrt(lag[j])) << e << " lag " << j;
    }
    // The modes are orthonormal in the blade's mass (a quadrature of its own, split at the table's kinks).
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double mij = 0.0;
        const double cuts[] = {0.0, 0.2 - e, 0.22 - e, 0.9 - e, 0.92 - e, 1 - e};
        for (int c = 0; c < 5; ++c) {
          const Quadrature q = gauss_legendre(20, cuts[c], cuts[c + 1], 8);
          for (std::size_t k = 0; k < q.x.size(); ++k) {
            double fi, fj, a, b;
            m.flap.eval(i, q.x[k], fi, a, b);
            m.flap.eval(j, q.x[k], fj, a, b);
            mij += q.w[k] * d->at(e + q.x[k]) * fi * fj;
          }
        }
        EXPECT_NEAR(mij, i == j ? 1.0 : 0.0, 1e-9) << i << j;
      }
  }
}

TEST(MassDistribution, AUniformTableIsTheUniformBlade) {
  BladeModeInput in = uniform(0.05, 0.01, 1.0);
  const BladeModes a = compute_blade_modes(in);
  in.mass = std::make_shared<const MassDistribution>(
      MassDistribution::parse("r_over_R,mass\n0,7\n1,7\n", "m.csv", 0.05));
  EXPECT_NEAR(in.mass->at(0.5), 1.0, 1e-14);
  EXPECT_NEAR(in.mass->total(), 0.95, 1e-14);
  expect_same_frequencies(a, compute_blade_modes(in));
}

TEST(MassDistribution, BadTablesNameTheLine) {
  auto error_of = [](const std::string& text, double e = 0.0) {
    return parse_error<MassDistribution>(text, "m.csv", e);
  };
  EXPECT_NE(error_of("r_over_R,mass\n0,1\n0.5,0\n1,1\n")
                .find("m.csv:3: column 'mass': mass per length must be > 0"),
            std::string::npos);
  EXPECT_NE(
      error_of("r_over_R,mass\n0,1\n0.5,1\n0.5,1\n1,1\n").find("m.csv:4: column 'r_over_R': must increase"),
      std::string::npos);
  EXPECT_NE(error_of("r_over_R,mass\n0.1,1\n1,1\n", 0.05)
                .find("must cover the blade from rotor.root_offset = 0.05"),
            std::string::npos);
  EXPECT_NE(error_of("r_over_R,mass\n0,1\n").find("at least 2 stations"), std::string::npos);
  EXPECT_NE(error_of("r_over_R\n0\n1\n").find("column 'mass': missing from the header"), std::string::npos);
}
