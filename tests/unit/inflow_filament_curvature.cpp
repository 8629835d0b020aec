// The curved filament's self-induction (engine/inflow/filament_curvature.hpp, wake.self_induction =
// "curved"). Reference: the speed of a thin vortex ring, U = Gamma / (4 pi R) [ln(8 R / a) - 1/2 + A]
// (Saffman, "Vortex Dynamics", 1992, §10.3; Kelvin's -1/4 for Rankine's core), with A computed by hand
// from each core's swirl: A = 0 for Vatistas n = 2, v = Gamma r / (2 pi sqrt(r^4 + a^4)), since
// int_0^r s^3 / (s^4 + a^4) ds = ln(r / a) + O(a^4 / r^4); A = -1/2 for Scully's v = Gamma r / (2 pi
// (r^2 + a^2)), since int_0^r s^3 / (s^2 + a^2)^2 ds = ln(r / a) - 1/2 + O(a^2 / r^2).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/inflow/filament_curvature.hpp"
#include "engine/inflow/free_wake.hpp"
#include "kernels/biot_savart.hpp"
#include "tests/support/bo105_wake_setup.hpp"

namespace {

using rs::inflow::add_curvature_induction;
using rs::inflow::FilamentLine;
using rs::kernels::VortexCore;

struct Line {
  std::vector<double> x, y, z, gamma, core;
  FilamentLine view() const {
    return {gamma.size(), x.data(), y.data(), z.data(), gamma.data(), core.data()};
  }
};

// A helix of radius R and rise `pitch` per radian, counter-clockwise from above, `per_turn` segments
// per turn over `turns` turns (pitch 0: a ring, its last point on its first).
Line helix(double R, double pitch, int per_turn, double turns, double gamma, double core) {
  Line l;
  const int K = static_cast<int>(per_turn * turns);
  for (int k = 0; k <= K; ++k) {
    const double t = 2.0 * std::numbers::pi * k / per_turn;
    l.x.push_back(R * std::cos(t)), l.y.push_back(R * std::sin(t)), l.z.push_back(pitch * t);
  }
  l.gamma.assign(K, gamma), l.core.assign(K, core);
  return l;
}

// The velocity at point k of the line: every segment by the kernel, and the correction if asked.
std::array<double, 3> velocity(VortexCore core, const Line& l, std::size_t k, bool curved) {
  const FilamentLine f = l.view();
  double u = 0.0, v = 0.0, w = 0.0;
  const rs::kernels::SegmentSet s{f.segments, f.x, f.y, f.z, f.x + 1, f.y + 1, f.z + 1, f.gamma, f.core};
  rs::kernels::induced_velocity_scalar(core, s, {1, f.x + k, f.y + k, f.z + k}, {&u, &v, &w});
  if (curved) add_curvature_induction(core, f, k, 1, &u, &v, &w);
  return {u, v, w};
}

double saffman(VortexCore core, double gamma, double R, double a) {
  const double A = core == VortexCore::vatistas ? 0.0 : -0.5;
  return gamma / (4.0 * std::numbers::pi * R) * (std::log(8.0 * R / a) - 0.5 + A);
}

// A ring moves along its axis at Saffman's speed, at any resolution and core; the straight
// segments alone reach only 0.41-0.64 of it (measured), so the test asserts below 0.7 for them.
TEST(FilamentCurvature, RingMovesAtSaffmansSpeed) {
  for (VortexCore core : {VortexCore::vatistas, VortexCore::scully})
    for (double a : {0.002, 0.01, 0.05, 0.1})
      for (int N : {36, 72, 144, 288}) {
        const Line ring = helix(1.0, 0.0, N, 1.0, 1.0, a);
        const double U = saffman(core, 1.0, 1.0, a);
        const auto raw = velocity(core, ring, N / 2, false);
        const auto u = velocity(core, ring, N / 2, true);
        EXPECT_LT(raw[2], 0.7 * U) << a << " " << N;
        EXPECT_NEAR(u[2], U, 0.025 * U) << "core " << static_cast<int>(core) << " a " << a << " N " << N;
        EXPECT_NEAR(u[0], 0.0, 1e-9 * U);  // along the axis only
        EXPECT_NEAR(u[1], 0.0, 1e-9 * U);
      }
}

// Linear in the circulation, and reversed with it (the binormal follows the vorticity).
TEST(FilamentCurvature, FollowsTheCirculation) {
  const Line a = helix(0.9, 0.0, 72, 1.0, 1.0, 0.01), b = helix(0.9, 0.0, 72, 1.0, -2.5, 0.01);
  double ua[3] = {}, ub[3] = {};
  add_curvature_induction(VortexCore::vatistas, a.view(), 36, 1, ua, ua + 1, ua + 2);
  add_curvature_induction(VortexCore::vatistas, b.view(), 36, 1, ub, ub + 1, ub + 2);
  EXPECT_GT(ua[2], 0.0);
  EXPECT_NEAR(ub[2], -2.5 * ua[2], 1e-12 * ua[2]);
}

// A straight filament has no curvature and no correction; the end points have none either.
TEST(FilamentCurvature, NoneOnAStraightLineOrAtTheEnds) {
  Line l;
  for (int k = 0; k <= 20; ++k) l.x.push_back(0.1 * k), l.y.push_back(0.02 * k), l.z.push_back(-0.03 * k);
  l.gamma.assign(20, 1.0), l.core.assign(20, 0.05);
  std::vector<double> u(21, 0.0), v(21, 0.0), w(21, 0.0);
  add_curvature_induction(VortexCore::vatistas, l.view(), 0, 21, u.data(), v.data(), w.data());
  for (int k = 0; k <= 20; ++k)
    EXPECT_LT(std::abs(u[k]) + std::abs(v[k]) + std::abs(w[k]), 1e-12) << k;  // round-off of the points
  const Line ring = helix(1.0, 0.0, 36, 1.0, 1.0, 0.01);
  double e[3] = {};
  add_curvature_induction(VortexCore::vatistas, ring.view(), 0, 1, e, e + 1, e + 2);
  add_curvature_induction(VortexCore::vatistas, ring.view(), 36, 1, e, e + 1, e + 2);
  EXPECT_EQ(std::abs(e[0]) + std::abs(e[1]) + std::abs(e[2]), 0.0);
}

// A hover-like helix (0.9 R, rising 0.05 R per radian, 4 turns, core 0.02 R): the corrected velocity
// of a point in its second turn is the same at 36 and at 288 segments per turn within 1.5 % of its
// size (the arc and the near segments replace what the resolution changes), and it exceeds the
// kernel's by the part the segments miss.
TEST(FilamentCurvature, HelixIndependentOfTheResolution) {
  std::array<double, 3> coarse{}, fine{}, raw{};
  for (int N : {36, 288}) {
    const Line h = helix(0.9, -0.05, N, 4.0, 1.0, 0.02);
    (N == 36 ? coarse : fine) = velocity(VortexCore::vatistas, h, N + N / 4, true);
    if (N == 288) raw = velocity(VortexCore::vatistas, h, N + N / 4, false);
  }
  const double size = std::hypot(fine[0], fine[1], fine[2]);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(coarse[d], fine[d], 0.015 * size) << d;
  EXPECT_GT(fine[2], raw[2]);  // counter-clockwise from above, like the ring: the missing part is along +z
}

// In the wake (wake.self_induction = "curved"): the ideal rotor's hover wake (constant circulation,
// C_T = 0.005) relaxed with and without the correction, by either geometry scheme. Its tip vortex
// after one revolution lies lower by about what the segments miss: the ring's missing speed,
// Saffman's less the kernel's own ring (both computed here at the wake's mean radius over that
// revolution and its core at half a revolution), times 2 pi. The vortices' mutual induction then
// changes too, so the bound is 0.5-2 times that (measured 1.36 relaxed, 1.46 marched).
TEST(CurvedTipVortex, HoverWakeDescendsByWhatTheSegmentsMiss) {
  constexpr double CT = 0.005;
  for (rs::WakeGeometry scheme : {rs::WakeGeometry::relaxation, rs::WakeGeometry::time_marching}) {
    double z[2], radius = 0.0, core = 0.0, gamma = 0.0;
    for (int curved = 0; curved < 2; ++curved) {
      rs::inflow::WakeSetup setup = rs::test::bo105_wake_setup(0.5, scheme);
      setup.wake.self_induction = curved ? rs::WakeSelfInduction::curved : rs::WakeSelfInduction::segments;
      rs::inflow::FreeWakeInflow wake(setup);
      const int J = wake.grid().J, M = wake.grid().M, K = wake.grid().K;
      double rdr = 0.0;
      for (int i = 0; i < M; ++i) rdr += setup.stations[i] * setup.station_weights[i];
      gamma = std::numbers::pi * CT / (setup.blades * rdr);
      std::vector<double> st(wake.state_size());
      for (int j = 0; j < J; ++j)
        for (int i = 0; i < M; ++i) {
          st[j * M + i] = gamma;
          st[J * M + j * M + i] = setup.stations[i] * std::sin(setup.precone);
        }
      wake.update({0.0, 0.0}, st.data());
      for (int it = 0; it < 30; ++it) wake.relax_geometry({0.0, 0.0});
      z[curved] = 0.0, radius = 0.0;
      for (int j = 0; j < J; ++j) {
        const std::size_t o = static_cast<std::size_t>(j) * (K + 1);
        z[curved] += (wake.marker_z()[o + J] - wake.marker_z()[o]) / J;
        for (int k = 0; k <= J; ++k)
          radius += std::hypot(wake.marker_x()[o + k], wake.marker_y()[o + k]) / (J * (J + 1.0));
      }
      core = wake.tip_core(J / 2);
    }
    const Line ring = helix(radius, 0.0, 36, 1.0, gamma, core);
    const double missing = saffman(VortexCore::vatistas, gamma, radius, core) -
                           velocity(VortexCore::vatistas, ring, 18, false)[2];
    const double expected = -2.0 * std::numbers::pi * missing;
    EXPECT_LT(z[1] - z[0], 0.5 * expected) << static_cast<int>(scheme);
    EXPECT_GT(z[1] - z[0], 2.0 * expected) << static_cast<int>(scheme);
  }
}

}  // namespace
