// Time marching of the tip vortices (engine/inflow/wake_marching.hpp, wake.geometry =
// "time_marching"). References: the exact solution of dX/dt = V for a constant velocity (a wake
// without circulation is carried by the free stream; Heun's scheme is exact for it), and the periodic
// wake of Bagai & Leishman's relaxation (free_wake.cpp), an independent discretisation of the same
// equation (seed 4.32) that the marched wake must approach in forward flight; the closed-form flow of
// a solid-body rotation for the order of the scheme.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/inflow/free_wake.hpp"
#include "engine/inflow/wake_marching.hpp"
#include "tests/support/bo105_wake_setup.hpp"

namespace {

using namespace rs::inflow;

WakeSetup bo105_setup(rs::WakeGeometry geometry, double omega) {
  return rs::test::bo105_wake_setup(omega, geometry);
}

// Constant circulation carrying C_T = N_b / pi int Gamma r dr, the blades in the hub plane.
std::vector<double> constant_circulation(const FreeWakeInflow& w, const WakeSetup& s, double CT) {
  const int J = w.grid().J, M = w.grid().M;
  double rdr = 0.0;
  for (int i = 0; i < M; ++i) rdr += s.stations[i] * s.station_weights[i];
  std::vector<double> st(w.state_size(), 0.0);
  for (int n = 0; n < J * M; ++n) st[n] = std::numbers::pi * CT / (s.blades * rdr);
  return st;
}

// Where the marker of row j, age k, of one march started from: the release point of row j - k if
// it was released within the march, else the start's row 0 marker of age k - steps (row 0 is
// marched last); and how long it has moved.
struct Origin {
  std::size_t index;
  double time;
};
Origin origin(int j, int k, int J, int K, double h) {
  const int steps = j == 0 ? J : j;
  if (k < steps) return {static_cast<std::size_t>((j - k + J) % J) * (K + 1), k * h};
  return {static_cast<std::size_t>(k - steps), steps * h};
}

TEST(WakeMarching, HeunsSchemeIsSecondOrderOnAClosedFormFlow) {
  // V = (-y, x, 0.05): a rotation at the rotor's speed about the shaft and a climb; the exact flow
  // turns every marker by its time of flight t and lifts it by 0.05 t. Heun's global error is
  // O(h^2): halving the step (J = 36 -> 72, one wake revolution) must divide the largest error by
  // 4 (tolerance 3.6 - 4.4). Its size: for a rotation Heun's step misses the exponential by h^3 / 6
  // of the radius, so after J steps a marker at r = 1 is J h^3 / 6 = 0.0319 R off at 10 deg;
  // tolerance 0.030 - 0.034.
  auto worst = [](int J) {
    WakeGrid g;
    g.J = J, g.K = J, g.step = 2.0 * std::numbers::pi / J;
    const int K = g.K;
    const std::size_t n = static_cast<std::size_t>(J) * (K + 1);
    std::vector<double> x(n), y(n), z(n);
    for (int j = 0; j < J; ++j)
      for (int k = 0; k <= K; ++k) {
        const double a = j * g.step - 0.3 * k * g.step, r = 1.0 - 0.2 * k / K;
        const std::size_t o = static_cast<std::size_t>(j) * (K + 1) + k;
        x[o] = r * std::cos(a), y[o] = r * std::sin(a), z[o] = -0.3 * k / K;
      }
    const std::vector<double> x0 = x, y0 = y, z0 = z;
    auto rotation = [&](int j, int first, int count, double* u, double* v, double* w) {
      for (int m = 0; m < count; ++m) {
        const std::size_t o = static_cast<std::size_t>(j) * (K + 1) + first + m;
        u[m] = -y[o], v[m] = x[o], w[m] = 0.05;
      }
    };
    march_markers(g, rotation, x, y, z);
    double err = 0.0;
    for (int j = 0; j < J; ++j)
      for (int k = 0; k <= K; ++k) {
        const Origin from = origin(j, k, J, K, g.step);
        const double c = std::cos(from.time), s = std::sin(from.time);
        const std::size_t o = static_cast<std::size_t>(j) * (K + 1) + k;
        const double ex = c * x0[from.index] - s * y0[from.index],
                     ey = s * x0[from.index] + c * y0[from.index];
        err = std::max({err, std::abs(x[o] - ex), std::abs(y[o] - ey),
                        std::abs(z[o] - (z0[from.index] + 0.05 * from.time))});
      }
    return err;
  };
  const double coarse = worst(36), fine = worst(72);
  const double h = 2.0 * std::numbers::pi / 36;
  EXPECT_NEAR(coarse, 36 * h * h * h / 6.0, 0.002);
  EXPECT_GT(coarse / fine, 3.6);
  EXPECT_LT(coarse / fine, 4.4);
}

TEST(WakeMarching, WithoutCirculationTheMarkersMoveWithTheFreeStream) {
  // From a geometry that is not a convected one (the relaxed wake of a loaded rotor), one march at
  // zero circulation: every marker moves with the free stream from its origin (above): the
  // bookkeeping of the rolling rows, exact for a constant velocity.
  const WakeSetup s = bo105_setup(rs::WakeGeometry::relaxation, 0.5);
  FreeWakeInflow w(s);
  const FlightState flight{0.25, -0.06};
  const std::vector<double> st = constant_circulation(w, s, 0.005);
  w.update(flight, st.data());
  for (int it = 0; it < 3; ++it) w.relax_geometry(flight);
  const int J = w.grid().J, K = w.grid().K;
  const double h = w.grid().step;
  std::vector<double> x(w.marker_x().begin(), w.marker_x().end()),
      y(w.marker_y().begin(), w.marker_y().end()), z(w.marker_z().begin(), w.marker_z().end());
  const std::vector<double> x0 = x, y0 = y, z0 = z;
  WakeShape shape = w.current_shape();
  shape.mx = x, shape.my = y, shape.mz = z;
  const std::vector<double> no_circulation(static_cast<std::size_t>(J) * w.grid().M, 0.0);
  march_tip_vortices(shape, no_circulation, rs::kernels::VortexCore::vatistas, false, x, y, z);
  for (int j = 0; j < J; ++j) {
    for (int k = 0; k <= K; ++k) {
      const std::size_t n = static_cast<std::size_t>(j) * (K + 1) + k;
      const Origin o = origin(j, k, J, K, h);
      const std::size_t from = o.index;
      const double t = o.time;
      ASSERT_NEAR(x[n], x0[from] + shape.vx * t, 1e-12) << j << " " << k;
      ASSERT_NEAR(y[n], y0[from] + shape.vy * t, 1e-12) << j << " " << k;
      ASSERT_NEAR(z[n], z0[from] + shape.vz * t, 1e-12) << j << " " << k;
    }
  }
}

TEST(WakeMarching, ReachesTheRelaxedWakeInForwardFlight) {
  // mu = 0.3, constant circulation at C_T = 0.005. The relaxation's periodic wake (40 relaxations,
  // converged to 1e-7 R) and the marched wake started from it: the marching settles within a few
  // revolutions (measured: change 6e-3, 1.6e-3, 1.1e-4, 1.4e-5, 5e-6 R) to a periodic wake that
  // differs from the relaxed one by 2.2e-2 R RMS over the first wake revolution at 10 deg (1.6e-2 R
  // at 5 deg; at a given wake age the difference falls only 1.4x per halving, growing from 8e-4 R at
  // 10 deg of age: a 10 deg step moves the tip 3 core radii, so neither scheme resolves the flow
  // next to the blade). Tolerances: change below 1e-4 R after 5 revolutions, the two wakes within
  // 0.035 R RMS, their disk-mean inflow within 1 % (measured 0.3 %).
  const FlightState flight{0.3, -0.05};
  const WakeSetup sr = bo105_setup(rs::WakeGeometry::relaxation, 0.5);
  FreeWakeInflow relaxed(sr);
  const std::vector<double> st = constant_circulation(relaxed, sr, 0.005);
  relaxed.update(flight, st.data());
  GeometryStep g;
  for (int it = 0; it < 40; ++it) g = relaxed.relax_geometry(flight);
  ASSERT_LT(g.change, 1e-5);

  FreeWakeInflow marched(bo105_setup(rs::WakeGeometry::time_marching, 1.0));
  ASSERT_TRUE(marched.import_state(relaxed.export_state()));
  marched.update(flight, st.data());
  for (int it = 0; it < 5; ++it) g = marched.relax_geometry(flight);
  EXPECT_LT(g.change, 1e-4);

  const int J = marched.grid().J, K = marched.grid().K;
  double sum = 0.0;
  for (int j = 0; j < J; ++j)
    for (int k = 1; k <= J; ++k) {
      const std::size_t n = static_cast<std::size_t>(j) * (K + 1) + k;
      const double dx = marched.marker_x()[n] - relaxed.marker_x()[n];
      const double dy = marched.marker_y()[n] - relaxed.marker_y()[n];
      const double dz = marched.marker_z()[n] - relaxed.marker_z()[n];
      sum += dx * dx + dy * dy + dz * dz;
    }
  EXPECT_LT(std::sqrt(sum / (J * J)), 0.035);
  EXPECT_NEAR(marched.lambda_induced_mean(), relaxed.lambda_induced_mean(),
              0.01 * relaxed.lambda_induced_mean());
}

// The same bits for any thread count: FreeWake.SameBitsForAnyThreadCount (inflow_free_wake.cpp).

}  // namespace
