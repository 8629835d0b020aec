// The blade's own near wake as a lifting line (wake.lifting_line_core_chords) and the Newton update
// of the circulation (wake.circulation_update = newton; free_wake.hpp, wake_lattice.hpp).
// References: Helmholtz's theorem (the own lattice is built from closed rings); the fixed-point
// equation of a linear section-wake loop, Gamma = Gamma_0 - S lambda(Gamma), which one Newton step
// with the exact Jacobian solves to round-off. The physics (the tip loss in hover against Prandtl's
// tip-loss factor, the induced power against momentum theory) is checked in tests/cli/free_wake.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>
#include <vector>

#include "engine/inflow/free_wake.hpp"
#include "engine/inflow/wake_lattice.hpp"
#include "kernels/biot_savart.hpp"
#include "tests/support/bo105_wake_setup.hpp"

namespace {

using namespace rs::inflow;

// A wake after two relaxations at mu = 0.3, with a circulation that varies over azimuth and span.
struct Built {
  FreeWakeInflow wake;
  std::vector<double> state;
};

Built built_wake(const WakeSetup& s, const FlightState& flight) {
  Built b{FreeWakeInflow(s), {}};
  const int J = b.wake.grid().J, M = b.wake.grid().M;
  b.state.resize(b.wake.state_size());
  b.wake.initial_state(0.005, b.state.data());
  for (int n = 0; n < J * M; ++n) b.state[n] *= 1.0 + 0.3 * std::sin(0.37 * n);
  b.wake.update(flight, b.state.data());
  b.wake.relax_geometry(flight);
  b.wake.update(flight, b.state.data());
  return b;
}

// The own view with every segment held (bound vortex and shed rows included) is a set of closed
// rings, so at every node the circulation in equals the circulation out: with the bound vortex of
// Gamma_i between the strip edges, each edge trails Gamma_(i-1) - Gamma_i, the lifting line's
// trailed vorticity.
TEST(LiftingLineOwnWake, VortexLinesDoNotEnd) {
  WakeSetup s = rs::test::bo105_wake_setup(0.5);
  s.wake.turns = 2;
  const FlightState flight{0.3, 0.08};
  const Built b = built_wake(s, flight);
  const WakeShape shape = b.wake.current_shape();
  const int J = b.wake.grid().J, M = b.wake.grid().M;
  for (int j : {0, 7, 22}) {
    WakeLattice lattice;
    lattice.build(shape, j, {.bound = true, .near_shed = true, .lifting_line_core = 0.002});
    lattice.strengths(std::span<const double>(b.state).first(static_cast<std::size_t>(J) * M));
    const auto seg = lattice.segments();
    std::map<std::tuple<double, double, double>, double> balance;
    for (std::size_t n = 0; n < seg.count; ++n) {
      balance[{seg.ax[n], seg.ay[n], seg.az[n]}] -= seg.gamma[n];
      balance[{seg.bx[n], seg.by[n], seg.bz[n]}] += seg.gamma[n];
    }
    for (const auto& [p, v] : balance) EXPECT_NEAR(v, 0.0, 1e-12) << "step " << j;
  }
}

// A linear section, Gamma = Gamma_0 - S lambda, with the Jacobian the Newton update assumes: one
// Newton step from any circulation lands on the loop's fixed point. The plain update does not.
TEST(CirculationNewton, OneStepSolvesALinearSectionWakeLoop) {
  for (const auto update : {rs::CirculationUpdate::newton, rs::CirculationUpdate::fixed_point}) {
    WakeSetup s = rs::test::bo105_wake_setup(0.5);
    s.wake.turns = 2;
    s.wake.circulation_update = update;
    s.wake.lifting_line_core_chords = 0.05;
    s.tip_mach = 0.64;
    const FlightState flight{0.3, 0.08};
    Built b = built_wake(s, flight);
    const int J = b.wake.grid().J, M = b.wake.grid().M;
    const double step = 2.0 * std::numbers::pi / J;
    // S = 2 pi b / sqrt(1 - M^2) at U_T = r + mu sin psi, 0 in reverse flow (free_wake.hpp).
    auto slope = [&](int j, int i) {
      const double ut = s.stations[i] + flight.mu * std::sin(j * step);
      const double m = std::min(0.95, s.tip_mach * ut);
      return ut > 0.0 ? std::numbers::pi * s.chord / std::sqrt(1.0 - m * m) : 0.0;
    };
    std::vector<double> gamma0(static_cast<std::size_t>(J) * M);
    for (int n = 0; n < J * M; ++n) gamma0[n] = 0.02 * (1.0 + 0.5 * std::cos(0.21 * n));
    // The revolution at the circulation the wake was updated with.
    std::vector<double> circulation(static_cast<std::size_t>(J) * M), height(circulation.size());
    for (int j = 0; j < J; ++j)
      for (int i = 0; i < M; ++i) {
        const int n = j * M + i;
        circulation[n] = gamma0[n] - slope(j, i) * b.wake.normal()[n];
        height[n] = b.state[J * M + n];
      }
    RevolutionRecord rec;
    rec.samples = J;
    rec.r = s.stations;
    rec.circulation = circulation;
    rec.height = height;
    std::vector<double> next(b.wake.state_size());
    b.wake.state_from(rec, next.data());
    b.wake.update(flight, next.data());
    double worst = 0.0, scale = 0.0;
    for (int j = 0; j < J; ++j)
      for (int i = 0; i < M; ++i) {
        const int n = j * M + i;
        worst = std::max(worst, std::abs(next[n] - (gamma0[n] - slope(j, i) * b.wake.normal()[n])));
        scale = std::max(scale, std::abs(next[n]));
      }
    if (update == rs::CirculationUpdate::newton)
      EXPECT_LT(worst, 1e-11 * scale);
    else
      EXPECT_GT(worst, 1e-2 * scale);  // the loop's gain near the tip: far from its fixed point
  }
}

}  // namespace
