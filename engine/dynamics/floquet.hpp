#pragma once
// Aeroelastic stability of a converged periodic response by Floquet theory (Peters & Hohenemser, JAHS
// 16(2), 1971; the method comprehensive codes use): the monodromy matrix Phi, the one-revolution map of
// small perturbations of the whole state (blade modes and their rates, section lag and stall states,
// actuator states) about the periodic orbit, with the inflow frozen at its converged field (a frozen
// wake). Its eigenvalues, the characteristic multipliers lambda = exp(2 pi eta), say per revolution how a
// perturbation grows (|lambda| > 1: unstable) and turns; eta = ln(lambda) / (2 pi) is the characteristic
// exponent per rev, whose imaginary part (the frequency) is known only modulo 1/rev. Each eigenvalue is
// labelled with the blade mode that dominates its eigenvector's structural part, and its frequency
// taken as the alias nearest that mode's rotating frequency. The label is a reading of the
// eigenvector, not a tracking of the mode: in air the modes couple (lag 1 with torsion 1, say), and a
// heavily damped one (flap 1, aerodynamic damping ~ gamma / 16) carries much of the section states.
//
// Phi is built column by column by central differences of one-revolution integrations (2 n of them, n
// the state size), at tolerances far below the perturbation so that each column is accurate to ~1e-5:
// an opt-in analysis (`rotorsweep case --stability`), a few seconds for the default rotor, the columns
// in parallel in the caller's arena (isolated).
#include <string>
#include <vector>

#include "engine/dynamics/coupled_rhs.hpp"
#include "engine/dynamics/rotor_model.hpp"
#include "engine/inflow/inflow.hpp"

namespace rs::dynamics {

struct FloquetMode {
  std::string mode;            // the dominant blade mode: "flap 1", "lag 2", "torsion 1", ...; "aero" for
                               // an aperiodic decay (a real positive multiplier: section states)
  double frequency = 0.0;      // /rev, the alias nearest that mode's rotating frequency
  double damping = 0.0;        // damping ratio -Re(eta) / |eta| (negative: unstable)
  double decay = 0.0;          // -Re(eta), 1/rev: e-folding of the perturbation per radian of azimuth
  double multiplier = 0.0;     // |lambda|: growth of the perturbation per revolution
  double participation = 0.0;  // that mode's share of the eigenvector's structural part (energy)
};

struct FloquetResult {
  int states = 0;                   // n: the order of the monodromy matrix
  double largest_multiplier = 0.0;  // max |lambda| over all eigenvalues (aerodynamic states included)
  std::string largest_mode;         // the blade mode that dominates its eigenvector
  std::vector<FloquetMode> modes;   // the eigenvalues (one of each pair), largest multiplier first
  long revolutions = 0;             // one-revolution integrations
};

struct FloquetOptions {
  double rtol = 1e-10, atol = 1e-12;  // of the perturbed integrations
  double perturbation = 1e-5;         // relative to each state block's RMS (floored, below)
  int samples_per_rev = 72;           // CVODE output points per revolution (as the periodic solve)
  double smallest = 1e-2;             // multipliers below this are not reported (decayed in a revolution)
  int max_modes = 16;
};

// inflow: frozen, as the periodic solve left it (update() is not called). y0: the periodic state at
// psi = 0 (PeriodicSolver::solve's y at convergence).
FloquetResult floquet_analysis(const RotorModel& m, const inflow::Inflow& inflow, const Controls& c,
                               const std::vector<double>& y0, const FloquetOptions& opt = {});

}  // namespace rs::dynamics
