// The free-vortex wake (engine/inflow/free_wake.hpp). References: hand-computed trailed-vorticity
// centroids; Helmholtz's theorem (vortex lines do not end: at every node of the lattice the
// circulations in and out balance); momentum theory for the hover inflow (lambda = sqrt(C_T / 2));
// Landgrebe's hover wake (JAHS 17(4), 1972) for the tip-vortex contraction and descent.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>
#include <vector>

#include "engine/inflow/free_wake.hpp"
#include "engine/inflow/wake_lattice.hpp"
#include "engine/inflow/wake_structure.hpp"
#include "kernels/biot_savart.hpp"
#include "tests/support/bo105_wake_setup.hpp"

namespace {

using namespace rs::inflow;

WakeSetup bo105_setup(double omega = 0.5) {
  return rs::test::bo105_wake_setup(omega);
}

TEST(WakeStructure, SinglePeakReleasesTheTipVortexAtTheCentroidOfTheOutboardTrailedVorticity) {
  const std::vector<double> edges{0.2, 0.4, 0.6, 0.8, 1.0};
  const std::vector<double> g{1.0, 3.0, 2.0, 0.5};  // peak at station 1
  TrailStructure s;
  trail_structure(edges, g, 0.02, s);
  EXPECT_FALSE(s.dual);
  EXPECT_EQ(s.peak, 1);
  EXPECT_EQ(s.src, (std::vector<int>{0, 1, 1, 1}));
  // Trailed outboard of the peak: 1.0 at 0.6, 1.5 at 0.8, 0.5 at 1.0; centroid by hand.
  EXPECT_NEAR(s.node[4], (1.0 * 0.6 + 1.5 * 0.8 + 0.5 * 1.0) / 3.0, 1e-15);
  for (int m = 0; m < 4; ++m) EXPECT_LT(s.node[m], s.node[m + 1]);
  EXPECT_EQ(s.envelope, (std::vector<int>{0, 1, 2, 3}));  // falls monotonically: no dip
  // A second maximum outboard: the outboard envelope (3, 2, 2) rolls up, trailing 1 at 0.6 and 2 at
  // 1.0 (by hand); strip 2's dip (1 - 2) stays in the near wake (envelope[2] = 3).
  const std::vector<double> two{1.0, 3.0, 1.0, 2.0};
  trail_structure(edges, two, 0.02, s);
  EXPECT_EQ(s.peak, 1);
  EXPECT_EQ(s.envelope, (std::vector<int>{0, 1, 3, 3}));
  EXPECT_NEAR(s.node[4], (1.0 * 0.6 + 2.0 * 1.0) / 3.0, 1e-15);
}

TEST(WakeStructure, DualPeakCarriesTheOutboardPeakInTheTipVortex) {
  const std::vector<double> edges{0.2, 0.4, 0.6, 0.8, 1.0};
  const std::vector<double> g{1.0, 2.0, -1.5, -0.5};  // inboard peak 2 at station 1, outboard -1.5 at 2
  TrailStructure s;
  trail_structure(edges, g, 0.5, s);
  ASSERT_TRUE(s.dual);
  EXPECT_EQ(s.src, (std::vector<int>{0, 1, 2, 2}));  // tip vortex strength = outboard peak
  EXPECT_EQ(s.mid, 2);
  EXPECT_NEAR(s.node[2], 0.6, 1e-15);  // between the peaks only edge 0.6 trails (3.5)
  // Outboard of the outboard peak: -1.0 at 0.8 and -0.5 at 1.0 (tau = g[m-1] - g[m]).
  EXPECT_NEAR(s.node[4], (-1.0 * 0.8 - 0.5 * 1.0) / -1.5, 1e-15);
  // Below the threshold the same circulation is single-peak.
  trail_structure(edges, g, 0.8, s);
  EXPECT_FALSE(s.dual);
}

// Helmholtz: the lattice is built from closed rings, so at every node the circulation flowing in
// equals the circulation flowing out, for any circulation, at any step.
TEST(WakeLattice, VortexLinesDoNotEnd) {
  const WakeSetup setup = bo105_setup();
  WakeSetup s = setup;
  s.wake.azimuth_step_deg = 30.0;
  s.wake.turns = 2;
  s.wake.near_wake_deg = 60.0;
  const WakeGrid g = wake_grid(s);
  const int J = g.J, K = g.K, M = g.M;
  std::vector<double> edges(M + 1);
  edges[0] = 0.2, edges[M] = 1.0;
  for (int i = 1; i < M; ++i) edges[i] = 0.5 * (s.stations[i - 1] + s.stations[i]);
  std::vector<double> gamma(J * M);
  std::vector<TrailStructure> st(J);
  for (int c = 0; c < J; ++c) {
    for (int i = 0; i < M; ++i)  // a negative tip part on some steps: dual-peak structures too
      gamma[c * M + i] = std::sin(3.0 * s.stations[i] + c) + 0.4 * std::cos(7.0 * s.stations[i] * (c + 1));
    trail_structure(edges, std::span<const double>(gamma).subspan(c * M, M), 0.1, st[c]);
  }
  std::vector<double> heights(J * (M + 1)), mx(J * (K + 1)), my(mx.size()), mz(mx.size());
  for (std::size_t n = 0; n < heights.size(); ++n) heights[n] = 0.01 * std::sin(0.3 * n);
  for (int j = 0; j < J; ++j)
    for (int k = 0; k <= K; ++k) {
      const double psi = (j - k) * g.step, rho = st[((j - k) % J + J) % J].node[M];
      const std::size_t o = j * (K + 1) + k;
      mx[o] = rho * std::cos(psi) + 0.2 * k * g.step;
      my[o] = rho * std::sin(psi);
      mz[o] = -0.03 * k * g.step + 0.002 * std::sin(k);
    }
  std::vector<double> core(K, 0.01), edge_heights(heights.size());
  for (std::size_t n = 0; n < edge_heights.size(); ++n) edge_heights[n] = 0.01 * std::sin(0.3 * n + 0.1);
  int dips = 0;
  for (const TrailStructure& t : st)
    for (int i = 0; i < M; ++i) dips += t.envelope[i] != i;
  EXPECT_GT(dips, 0);  // the dip rings are part of what is checked
  WakeShape shape{&g,  s.blades, st,   heights, mx,   my,    mz,          0.2,
                  0.0, -0.01,    0.03, core,    0.05, edges, edge_heights};
  // The rolled-up far wake, and the far wake with the inboard sheet kept (wake.far_wake_trailers).
  for (int pass = 0; pass < 2 * J; pass += 5) {
    const int j = pass % J;
    shape.far_trailers = pass < J ? 0 : 3;
    WakeLattice lattice;
    lattice.build(shape, j, kWholeWake);
    lattice.strengths(gamma);
    const auto seg = lattice.segments();
    std::map<std::tuple<double, double, double>, double> balance;
    for (std::size_t n = 0; n < seg.count; ++n) {
      balance[{seg.ax[n], seg.ay[n], seg.az[n]}] -= seg.gamma[n];
      balance[{seg.bx[n], seg.by[n], seg.bz[n]}] += seg.gamma[n];
    }
    // The far end of the wake and the blades' root and tip (where the bound vortex turns into the
    // trailers) balance too: the rings are closed everywhere.
    for (const auto& [p, b] : balance)
      EXPECT_NEAR(b, 0.0, 1e-12) << "step " << j << ", far-wake trailers " << shape.far_trailers;
  }
}

// The wake is a continuous function of the circulation where two outboard maxima trade places: with
// Gamma_b = Gamma_a -/+ eps the peak station jumps from a to b, and the induced field moves by O(eps),
// not by the depth of the dip between them. Reference: continuity (the field of the limit eps -> 0 is
// the same from both sides). The blade is a straight line in every step (heights linear in radius),
// so vortex lines split at other nodes along it are the same lines. Before the roll-up of the
// outboard envelope, the dip rolled up with the peak at b and the field moved by ~10 % of its size.
TEST(WakeLattice, FieldIsContinuousWhenTwoMaximaTradePlaces) {
  WakeSetup s = bo105_setup();
  s.wake.azimuth_step_deg = 30.0;
  s.wake.turns = 1;
  s.wake.near_wake_deg = 60.0;
  const WakeGrid g = wake_grid(s);
  const int J = g.J, K = g.K, M = g.M, a = 15, b = 10;
  std::vector<double> edges(M + 1);
  edges[0] = 0.2, edges[M] = 1.0;
  for (int i = 1; i < M; ++i) edges[i] = 0.5 * (s.stations[i - 1] + s.stations[i]);
  auto field = [&](double eps, int& peak) {
    std::vector<double> gamma(J * M);
    std::vector<TrailStructure> st(J);
    for (int c = 0; c < J; ++c) {
      for (int i = 0; i < M; ++i)  // maxima at stations b and a, a dip of ~30 % between them
        gamma[c * M + i] =
            0.01 * (1.0 + 0.1 * std::sin(c)) *
            (std::exp(-0.5 * std::pow((i - b) / 1.5, 2)) + std::exp(-0.5 * std::pow((i - a) / 1.5, 2)) + 0.2);
      gamma[c * M + b] = gamma[c * M + a] * (1.0 + eps);
      trail_structure(edges, std::span<const double>(gamma).subspan(c * M, M), 0.5, st[c]);
    }
    peak = st[0].peak;
    auto height = [&](int c, double r) { return 0.02 + 0.01 * r * std::cos(0.7 * c); };
    std::vector<double> nh(J * (M + 1)), eh(J * (M + 1)), mx(J * (K + 1)), my(mx.size()), mz(mx.size());
    for (int c = 0; c < J; ++c)
      for (int m = 0; m <= M; ++m) {
        nh[c * (M + 1) + m] = height(c, st[c].node[m]);
        eh[c * (M + 1) + m] = height(c, edges[m]);
      }
    for (int j = 0; j < J; ++j)
      for (int k = 0; k <= K; ++k) {
        const int c = ((j - k) % J + J) % J;
        const double psi = c * g.step, rho = st[c].node[M];
        const std::size_t o = j * (K + 1) + k;
        mx[o] = rho * std::cos(psi) + 0.2 * k * g.step;
        my[o] = rho * std::sin(psi);
        mz[o] = height(c, rho) - 0.03 * k * g.step;
      }
    std::vector<double> core(K, 0.03);
    const WakeShape shape{&g, s.blades, st, nh, mx, my, mz, 0.2, 0.0, 0.0, 0.03, core, 0.03, edges, eh};
    std::vector<double> out;
    for (int j : {0, 4, 9}) {
      WakeLattice lattice;
      lattice.build(shape, j, kWholeWake);
      lattice.strengths(gamma);
      std::vector<double> px, py, pz;
      for (int i = 0; i < M; ++i)  // just above the reference blade's own lattice
        for (double dz : {0.01, 0.05}) {
          px.push_back(s.stations[i] * std::cos(j * g.step) - 0.03);
          py.push_back(s.stations[i] * std::sin(j * g.step));
          pz.push_back(height(j, s.stations[i]) + dz);
        }
      std::vector<double> u(px.size(), 0.0), v(u), w(u);
      rs::kernels::induced_velocity_scalar(rs::kernels::VortexCore::vatistas, lattice.segments(),
                                           {px.size(), px.data(), py.data(), pz.data()},
                                           {u.data(), v.data(), w.data()});
      out.insert(out.end(), u.begin(), u.end());
      out.insert(out.end(), v.begin(), v.end());
      out.insert(out.end(), w.begin(), w.end());
    }
    return out;
  };
  const double eps = 1e-9;
  int below = -1, above = -1;
  const std::vector<double> fa = field(-eps, below), fb = field(eps, above);
  ASSERT_EQ(below, a);  // the peak station jumps...
  ASSERT_EQ(above, b);
  double scale = 0.0, diff = 0.0;
  for (std::size_t n = 0; n < fa.size(); ++n) {
    scale = std::max(scale, std::abs(fa[n]));
    diff = std::max(diff, std::abs(fa[n] - fb[n]));
  }
  EXPECT_LT(diff, 1e-6 * scale);  // ...and the field does not
}

// The state a case starts from when nothing better is known: it carries the weight, and its
// circulation has one definite peak near the tip, where the tip vortex is released. (A span-wise
// constant start made the first trim's tip vortex carry the trimmed root circulation: in a coupled
// hover case its wake induced 0.021 against momentum theory's 0.050.)
TEST(FreeWake, InitialStateCarriesTheWeightWithAPeakNearTheTip) {
  constexpr double CW = 0.005;
  const WakeSetup setup = bo105_setup(0.5);
  FreeWakeInflow wake(setup);
  const int J = wake.grid().J, M = wake.grid().M;
  std::vector<double> st(wake.state_size());
  wake.initial_state(CW, st.data());
  // Kutta-Joukowski: C_T = N_b / pi int Gamma r dr at every wake step.
  for (int j = 0; j < J; ++j) {
    double ct = 0.0;
    for (int i = 0; i < M; ++i) ct += st[j * M + i] * setup.stations[i] * setup.station_weights[i];
    EXPECT_NEAR(ct * setup.blades / std::numbers::pi, CW, 1e-12 * CW) << j;
  }
  // Gamma ~ r F(r) with Prandtl's F at lambda = sqrt(C_W / 2) = 0.05, N_b = 4: by hand its maximum is
  // at r = 0.92 (r F = 0.896 there, 0.889 at 0.90, 0.868 at 0.95).
  wake.update({0.0, 0.0}, st.data());
  const FreeWakeState e = wake.export_state();
  for (int j = 0; j < J; ++j) {
    const TrailStructure& t = e.structure[j];
    EXPECT_FALSE(t.dual);
    EXPECT_NEAR(setup.stations[t.peak], 0.92, 0.03) << j;
    EXPECT_GT(t.node[M], setup.stations[t.peak]) << j;  // released outboard of the peak
  }
  // The first wake (undistorted, descending at the momentum inflow) induces that inflow.
  EXPECT_NEAR(wake.lambda_induced_mean(), std::sqrt(CW / 2.0), 0.1 * std::sqrt(CW / 2.0));
}

double landgrebe_radius(double CT, double age) {
  const double A = 0.78, L = 0.145 + 27.0 * CT;
  return A + (1.0 - A) * std::exp(-L * age);
}

// Hover, constant circulation (the ideal rotor of momentum theory), relaxed to convergence. One
// relaxed wake serves all the checks below (one test: ctest runs each test in its own process).
TEST(HoverWake, MatchesMomentumTheoryAndLandgrebe) {
  constexpr double CT = 0.005;
  const WakeSetup setup = bo105_setup(0.5);
  FreeWakeInflow wake(setup);
  {
    // Constant circulation carrying C_T = N_b / pi int Gamma r dr, blades at their precone height.
    const int J = wake.grid().J, M = wake.grid().M;
    double rdr = 0.0;
    for (int i = 0; i < M; ++i) rdr += setup.stations[i] * setup.station_weights[i];
    std::vector<double> st(wake.state_size());
    for (int j = 0; j < J; ++j)
      for (int i = 0; i < M; ++i) {
        st[j * M + i] = std::numbers::pi * CT / (setup.blades * rdr);
        st[J * M + j * M + i] = setup.stations[i] * std::sin(setup.precone);
      }
    wake.update({0.0, 0.0}, st.data());
  }
  GeometryStep last;
  for (int it = 0; it < 40; ++it) last = wake.relax_geometry({0.0, 0.0});
  EXPECT_LT(last.change, 1e-4);

  // Momentum theory for the constant-circulation rotor: lambda = sqrt(C_T / 2) = 0.05. The wake is a
  // tip and a root vortex per blade, so there is no tip loss beyond the contraction; measured
  // 0.0514 (2.8 % above), tolerance 5 %.
  EXPECT_NEAR(wake.lambda_induced_mean(), std::sqrt(CT / 2.0), 0.05 * std::sqrt(CT / 2.0));

  // Landgrebe's contraction r/R = A + (1 - A) exp(-Lambda psi_w): measured 0.821 against 0.818 at one
  // revolution and 0.779 against 0.787 at two; tolerance 0.02 R.
  const int J = wake.grid().J, K = wake.grid().K;
  for (int rev = 1; rev <= 2; ++rev) {
    double r = 0.0;
    for (int j = 0; j < J; ++j) {
      const std::size_t o = static_cast<std::size_t>(j) * (K + 1) + rev * J;
      r += std::hypot(wake.marker_x()[o], wake.marker_y()[o]) / J;
    }
    EXPECT_NEAR(r, landgrebe_radius(CT, 2.0 * std::numbers::pi * rev), 0.02) << rev << " rev";
  }

  // Landgrebe: k2 = -(1.41 + 0.0141 theta_tw) sqrt(C_T / 2) per radian after the first blade passage
  // (theta_tw = -8 deg: -0.0649). Measured between one and two revolutions: -0.044 (32 % slower), so
  // the tolerance is 40 %. Before the first passage Landgrebe has a slow descent
  // (k1 = -0.25 (C_T / sigma + 0.001 theta_tw) = -0.016); this wake rises instead (+0.025), see the
  // README ("Free wake: what is measured"). Started from Landgrebe's geometry, the relaxation comes
  // back to this wake, and on his geometry this wake's induction lifts the young vortex.
  const double k2 = -(1.41 + 0.0141 * -8.0) * std::sqrt(CT / 2.0);
  double z1 = 0.0, z2 = 0.0;
  for (int j = 0; j < J; ++j) {
    z1 += wake.marker_z()[static_cast<std::size_t>(j) * (K + 1) + J] / J;
    z2 += wake.marker_z()[static_cast<std::size_t>(j) * (K + 1) + 2 * J] / J;
  }
  const double rate = (z2 - z1) / (2.0 * std::numbers::pi);
  EXPECT_LT(rate, 0.0);
  EXPECT_NEAR(rate, k2, 0.4 * std::abs(k2));

  // induced() interpolates the wake steps, and its rate is the derivative of the interpolant
  // (central difference, h = 1e-6).
  const int M = wake.grid().M;
  const auto stations = wake.stations();
  std::vector<double> n(M), nr(M), x(M), xr(M), y(M), yr(M), hi(M), lo(M), d(M);
  const InducedVelocity out{n.data(), nr.data(), x.data(), xr.data(), y.data(), yr.data()};
  for (int j : {0, 7, 35}) {
    wake.induced(j * wake.grid().step, stations, out);
    for (int i = 0; i < M; ++i) EXPECT_NEAR(n[i], wake.normal()[j * M + i], 1e-14);
  }
  const double psi = 1.234, h = 1e-6;
  wake.induced(psi, stations, out);
  wake.induced(psi + h, stations, {hi.data(), d.data(), x.data(), xr.data(), y.data(), yr.data()});
  wake.induced(psi - h, stations, {lo.data(), d.data(), x.data(), xr.data(), y.data(), yr.data()});
  for (int i = 0; i < M; ++i) EXPECT_NEAR(nr[i], (hi[i] - lo[i]) / (2 * h), 1e-7);
}

// The far wake's inboard sheet (wake.far_wake_trailers). Reference: the vortex-cylinder theory of
// an actuator disk (Joukowsky's rotor; Branlard & Gaunaa, Wind Energy 2015): a hover wake of N_b
// helical trailers per radius, pitch h = 2 pi d per revolution (d the descent per radian), is a
// set of nested semi-infinite cylinders of circumferential vorticity N_b dGamma / h, and at the
// disk a cylinder induces gamma / 2 inside itself and nothing outside. So a station at r sees
// lambda(r) = N_b Gamma(r) / (4 pi d), whatever the circulation outboard of it. The wake here is the
// undistorted one of the first update (no contraction), 20 turns long (the missing far end: < 1 %).
std::vector<double> hover_sheet_inflow(const std::vector<double>& gamma_of_station, int far_trailers,
                                       double* descent) {
  WakeSetup s = bo105_setup(0.5);
  s.wake.azimuth_step_deg = 30.0;
  s.wake.turns = 20;
  s.wake.far_wake_trailers = far_trailers;
  FreeWakeInflow wake(s);
  const int J = wake.grid().J, M = wake.grid().M;
  std::vector<double> st(wake.state_size(), 0.0);
  for (int j = 0; j < J; ++j)
    for (int i = 0; i < M; ++i) st[j * M + i] = gamma_of_station[i];
  wake.update({0.0, 0.0}, st.data());
  *descent = wake.export_state().descent;
  std::vector<double> lambda(M, 0.0);
  for (int j = 0; j < J; ++j)
    for (int i = 0; i < M; ++i) lambda[i] += wake.normal()[j * M + i] / J;
  return lambda;
}

TEST(FarWakeSheet, HoverInflowFollowsTheLocalCirculation) {
  constexpr double CT = 0.005;
  const WakeSetup s = bo105_setup(0.5);
  const int M = static_cast<int>(s.stations.size());
  // Gamma = Gamma_0 r carrying C_T = N_b / pi int Gamma r dr.
  double r2 = 0.0;
  for (int i = 0; i < M; ++i) r2 += s.stations[i] * s.stations[i] * s.station_weights[i];
  const double g0 = std::numbers::pi * CT / (s.blades * r2);
  std::vector<double> gamma(M);
  for (int i = 0; i < M; ++i) gamma[i] = g0 * s.stations[i];
  double d16 = 0.0, d0 = 0.0;
  const std::vector<double> spread = hover_sheet_inflow(gamma, 16, &d16);
  const std::vector<double> lumped = hover_sheet_inflow(gamma, 0, &d0);
  ASSERT_GT(d16, 0.0);
  EXPECT_EQ(d16, d0);  // the same first geometry: the descent is momentum theory's for this C_T
  // Stations between 0.4 and 0.8 R, away from the root vortex and the tip. Measured with 16
  // trailers: within -2.5 ... +1.5 % of the cylinders' value; tolerance 5 %. Lumped into the root
  // vortex (0 trailers) every station sees nearly the tip's value: +23 % at 0.77 R, +106 % at 0.43 R.
  int checked = 0;
  for (int i = 0; i < M; ++i) {
    const double r = s.stations[i];
    if (r < 0.4 || r > 0.8) continue;
    const double theory = s.blades * gamma[i] / (4.0 * std::numbers::pi * d16);
    EXPECT_NEAR(spread[i], theory, 0.05 * theory) << "r = " << r;
    EXPECT_GT(lumped[i], 1.2 * theory) << "r = " << r;
    ++checked;
  }
  EXPECT_GE(checked, 8);
}

// Seed 4.34 assembled (influence coefficients, their columns and signs, the matrix-vector product)
// against the direct Biot-Savart sum of the same segments with their strengths (the scalar reference
// kernel), at forward flight with a circulation that varies over the disk and a relaxed geometry.
TEST(FreeWake, InfluenceCoefficientsEqualTheDirectSum) {
  WakeSetup s = bo105_setup(0.5);
  s.wake.turns = 2;
  FreeWakeInflow w(s);
  const int J = w.grid().J, M = w.grid().M;
  std::vector<double> st(w.state_size());
  w.initial_state(0.005, st.data());
  for (int n = 0; n < J * M; ++n) st[n] *= 1.0 + 0.4 * std::sin(0.37 * n) + 0.2 * std::cos(0.05 * n);
  for (int n = J * M; n < 2 * J * M; ++n) st[n] += 0.01 * std::sin(0.11 * n);
  const FlightState flight{0.3, 0.08};
  w.update(flight, st.data());
  w.relax_geometry(flight);
  w.relax_geometry(flight);
  const FreeWakeState e = w.export_state();
  const WakeGrid g = w.grid();
  // The wake's own view of its geometry (structure, heights, markers, cores, flight); what is
  // checked is the assembly of C and q = C Gamma against the direct sum over the same segments.
  const WakeShape shape = w.current_shape();
  const std::span<const double> gamma = std::span<const double>(e.state).first(J * M);
  double scale = 0.0;
  for (double v : w.normal()) scale = std::max(scale, std::abs(v));
  for (int j : {0, 5, 17, 30}) {
    WakeLattice lattice;
    lattice.build(shape, j, {.bound = false, .near_shed = s.wake.own_shed_wake});
    lattice.strengths(gamma);
    std::vector<double> px(M), py(M), pz(M), u(M, 0.0), v(M, 0.0), wz(M, 0.0);
    for (int i = 0; i < M; ++i) {
      px[i] = s.stations[i] * std::cos(j * g.step);
      py[i] = s.stations[i] * std::sin(j * g.step);
      pz[i] = e.geo_state[J * M + j * M + i];
    }
    rs::kernels::induced_velocity_scalar(rs::kernels::VortexCore::vatistas, lattice.segments(),
                                         {static_cast<std::size_t>(M), px.data(), py.data(), pz.data()},
                                         {u.data(), v.data(), wz.data()});
    for (int i = 0; i < M; ++i) {
      EXPECT_NEAR(w.normal()[j * M + i], -wz[i], 1e-11 * scale) << j << " " << i;
      EXPECT_NEAR(w.inplane_x()[j * M + i], u[i], 1e-11 * scale) << j << " " << i;
      EXPECT_NEAR(w.inplane_y()[j * M + i], v[i], 1e-11 * scale) << j << " " << i;
    }
  }
}

// The blade's own near-wake shed vorticity (wake.own_shed_wake, wake_lattice.hpp). References:
// Kelvin's theorem, that a bound circulation constant in time sheds nothing: the segments the option
// leaves out then carry nothing, so it must change nothing (to round-off; leaving out a trailer or
// the sheet's last row would); and the sign of the shed vorticity, opposite to the bound
// circulation's change, which behind a growing circulation induces a downwash at the lifting line
// (the 2-D shed wake that Wagner's function describes, the one the section model already has).
TEST(WakeLattice, OwnNearShedRowsCarryOnlyTheChangeOfTheCirculation) {
  const WakeSetup s = bo105_setup();
  const int M = static_cast<int>(s.stations.size());
  auto normal_at_stations = [&](double pulse, int j, bool near_shed) {
    FreeWakeInflow w(s);
    const int J = w.grid().J;
    std::vector<double> st(w.state_size());
    w.initial_state(0.005, st.data());
    for (int c = 0; c < J; ++c)
      for (int i = 0; i < M; ++i) st[c * M + i] *= 1.0 + pulse * std::sin(c * w.grid().step);
    w.update({0.3, 0.08}, st.data());
    const WakeShape shape = w.current_shape();
    WakeLattice lattice;
    lattice.build(shape, j, {.bound = false, .near_shed = near_shed});
    lattice.strengths(std::span<const double>(st).first(static_cast<std::size_t>(J) * M));
    std::vector<double> px(M), py(M), pz(M), u(M, 0.0), v(M, 0.0), wz(M, 0.0);
    for (int i = 0; i < M; ++i) {
      px[i] = s.stations[i] * std::cos(j * w.grid().step);
      py[i] = s.stations[i] * std::sin(j * w.grid().step);
      pz[i] = st[J * M + j * M + i];
    }
    rs::kernels::induced_velocity_scalar(rs::kernels::VortexCore::vatistas, lattice.segments(),
                                         {static_cast<std::size_t>(M), px.data(), py.data(), pz.data()},
                                         {u.data(), v.data(), wz.data()});
    for (double& x : wz) x = -x;  // lambda_i, positive down
    return wz;
  };
  const int J = wake_grid(s).J;
  for (int j : {1, J / 2 + 1}) {
    const auto with = normal_at_stations(0.0, j, true), without = normal_at_stations(0.0, j, false);
    double scale = 0.0;
    for (double x : with) scale = std::max(scale, std::abs(x));
    for (int i = 0; i < M; ++i) EXPECT_NEAR(with[i], without[i], 1e-13 * scale) << j << " " << i;
  }
  // Around psi = 0 the circulation grows (sin), around psi = 180 deg it falls.
  const int mid = M / 2;  // ~0.6 R, away from the root and tip vortices
  const auto grow_with = normal_at_stations(0.3, 1, true), grow_without = normal_at_stations(0.3, 1, false);
  const auto fall_with = normal_at_stations(0.3, J / 2 + 1, true),
             fall_without = normal_at_stations(0.3, J / 2 + 1, false);
  EXPECT_GT(grow_with[mid] - grow_without[mid], 1e-3 * std::abs(grow_with[mid]));
  EXPECT_LT(fall_with[mid] - fall_without[mid], -1e-3 * std::abs(fall_with[mid]));
}

// A case is a pure function of its configuration: the steps are split over threads, each writes its
// own rows, so one thread and many give the same bits.
// The rotor model's aerodynamic stations are Gauss points, tip first. The wake's strips run from the
// root cutout to the tip, so it must give the same answers per station for any order of the stations
// it is handed (before this test the wake took them as ascending and built its lattice inside out).
// Reference: the same wake built with the stations ascending.
TEST(FreeWake, StationOrderDoesNotMatter) {
  const WakeSetup up = bo105_setup(0.5);
  WakeSetup down = up;
  std::reverse(down.stations.begin(), down.stations.end());
  std::reverse(down.station_weights.begin(), down.station_weights.end());
  const int M = static_cast<int>(up.stations.size());
  auto run = [&](const WakeSetup& s, bool reversed) {
    FreeWakeInflow w(s);
    const int J = w.grid().J;
    // One revolution's record in the caller's station order: a circulation that rises outboard and
    // falls to the tip, and a coned blade.
    std::vector<double> gam(static_cast<std::size_t>(J) * M), z(gam.size());
    for (int j = 0; j < J; ++j)
      for (int i = 0; i < M; ++i) {
        const double r = s.stations[i];
        gam[j * M + i] = 0.02 * r * std::sqrt(1.0 - r * r) * (1.0 + 0.2 * std::sin(j * w.grid().step));
        z[j * M + i] = 0.04 * r;
      }
    RevolutionRecord rec;
    rec.samples = J;
    rec.circulation = gam;
    rec.height = z;
    std::vector<double> st(w.state_size());
    w.state_from(rec, st.data());
    w.update({0.3, 0.08}, st.data());
    w.relax_geometry({0.3, 0.08});
    std::vector<double> n(M), nr(M), x(M), xr(M), y(M), yr(M);
    std::vector<double> out;
    for (double psi : {0.0, 1.0, 2.5, 4.0}) {
      w.induced(psi, s.stations, {n.data(), nr.data(), x.data(), xr.data(), y.data(), yr.data()});
      for (int i = 0; i < M; ++i) {
        const int k = reversed ? M - 1 - i : i;  // the ascending station of caller's station k
        out.push_back(n[k]), out.push_back(nr[k]), out.push_back(x[k]), out.push_back(y[k]);
      }
    }
    out.insert(out.end(), w.marker_z().begin(), w.marker_z().end());
    return out;
  };
  const auto a = run(up, false), b = run(down, true);
  ASSERT_EQ(a.size(), b.size());
  double scale = 0.0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  for (std::size_t n = 0; n < a.size(); ++n) EXPECT_NEAR(a[n], b[n], 1e-12 * scale) << n;
}

// For both solutions of the geometry (wake.geometry): the relaxation splits its steps over the
// threads, the marching each step's markers in fixed chunks.
TEST(FreeWake, SameBitsForAnyThreadCount) {
  for (const rs::WakeGeometry geometry : {rs::WakeGeometry::relaxation, rs::WakeGeometry::time_marching}) {
    auto run = [geometry](int threads) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      WakeSetup s = rs::test::bo105_wake_setup(0.5, geometry);
      s.wake.turns = 2;
      FreeWakeInflow w(s);
      std::vector<double> st(w.state_size());
      w.initial_state(0.005, st.data());
      for (int n = 0; n < w.grid().J * w.grid().M; ++n) st[n] *= 1.0 + 0.3 * std::sin(0.1 * n);
      w.update({0.3, 0.08}, st.data());
      for (int it = 0; it < 3; ++it) w.relax_geometry({0.3, 0.08});
      std::vector<double> out(w.marker_x().begin(), w.marker_x().end());
      out.insert(out.end(), w.marker_z().begin(), w.marker_z().end());
      out.insert(out.end(), w.normal().begin(), w.normal().end());
      return out;
    };
    const auto a = run(1), b = run(2);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t n = 0; n < a.size(); ++n) ASSERT_EQ(a[n], b[n]) << n;
  }
}

}  // namespace
