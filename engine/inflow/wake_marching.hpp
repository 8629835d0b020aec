#pragma once
// Time marching of the tip vortices over one revolution (wake.geometry = "time_marching"): the
// alternative to Bagai & Leishman's relaxation where the relaxed map has no fixed point it reaches
// (README, "Free wake"). Seed 4.31-4.32: the distortion D is the integral of the induced velocity
// along the marker's path; here it is integrated in time, not solved as a periodic field.
//
// One time step is one wake step h (Omega = 1): the element of age k at step j moves to age k + 1
// at step j + 1, along dX/dt = V(X, t), with Heun's predictor-corrector (second order):
//   X*(j + 1, k + 1)  = X(j, k) + h V_j(X(j, k))
//   X (j + 1, k + 1)  = X(j, k) + h/2 [V_j(X(j, k)) + V_{j+1}(X*(j + 1, k + 1))],
// V_j the free stream plus every segment of every blade's wake at step j (wake_lattice.hpp, the
// blades' bound vortices included). The marker of age 0 stays at its release point (4.33).
//
// Blade periodicity makes the time history a rolling buffer of the periodic rows: blade b at time n
// is the reference blade at time n - (N_b - b) J / N_b, row (j + b J / N_b) mod J, which is the row
// the lattice reads for it. Marching row j + 1 from row j overwrites the reference blade's row of
// one revolution before, which no blade reads at step j + 1. Starting from any blade-periodic
// geometry, one march of rows 1, 2, ..., J - 1, 0 is one revolution of the time-accurate wake; its
// fixed point is the periodic wake (the relaxation's, up to the two schemes' truncation errors).
// The circulation is held at its periodic value, as it is during a relaxation.
//
// Each marker's velocity is a sum over segments in a fixed order, computed in fixed chunks of
// markers that run in parallel (oneTBB, isolated): the same bits for any thread count.
#include <span>
#include <vector>

#include "engine/inflow/wake_lattice.hpp"
#include "kernels/biot_savart.hpp"

namespace rs::inflow {

// The scheme itself, for any velocity field: velocity(j, first, count, u, v, w) writes the velocity
// at the count markers of row j from age first on, with the wake (x, y, z) as it stands at step j.
// (Tested on a field with a closed-form flow, tests/unit/inflow_wake_marching.cpp.)
template <class Velocity>
void march_markers(const WakeGrid& g, Velocity&& velocity, std::span<double> x, std::span<double> y,
                   std::span<double> z) {
  const int J = g.J, K = g.K;
  const double h = g.step;
  std::vector<double> u0(K), v0(K), w0(K), u1(K), v1(K), w1(K);
  for (int j = 0; j < J; ++j) {
    const int j1 = (j + 1) % J;
    const std::size_t o = static_cast<std::size_t>(j) * (K + 1), o1 = static_cast<std::size_t>(j1) * (K + 1);
    velocity(j, 0, K, u0.data(), v0.data(), w0.data());
    for (int k = 0; k < K; ++k) {  // predictor; the marker of age 0 stays at its release point
      x[o1 + k + 1] = x[o + k] + h * u0[k];
      y[o1 + k + 1] = y[o + k] + h * v0[k];
      z[o1 + k + 1] = z[o + k] + h * w0[k];
    }
    velocity(j1, 1, K, u1.data(), v1.data(), w1.data());
    for (int k = 0; k < K; ++k) {  // corrector
      x[o1 + k + 1] = x[o + k] + 0.5 * h * (u0[k] + u1[k]);
      y[o1 + k + 1] = y[o + k] + 0.5 * h * (v0[k] + v1[k]);
      z[o1 + k + 1] = z[o + k] + 0.5 * h * (w0[k] + w1[k]);
    }
  }
}

// Marches the markers of shape (whose mx, my, mz must view the same arrays as x, y, z) by one
// revolution at the station circulations gamma[c * M + i]; curved: with the tip vortex's curvature
// induction (add_tip_vortex_curvature, wake.self_induction = "curved").
void march_tip_vortices(const WakeShape& shape, std::span<const double> gamma, kernels::VortexCore core,
                        bool curved, std::span<double> x, std::span<double> y, std::span<double> z);

}  // namespace rs::inflow
