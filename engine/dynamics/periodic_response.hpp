#pragma once
// Periodic steady state of the coupled blade, revolution by revolution (DESIGN.md §3): integrate one
// revolution with CVODE Adams, sample the root loads, sum the phase-shifted blades into hub loads,
// update the inflow (once per revolution, outside the integrator) and stop when the hub loads repeat.
#include <cmath>
#include <string>
#include <vector>

#include "engine/dynamics/anderson.hpp"
#include "engine/dynamics/coupled_rhs.hpp"
#include "engine/dynamics/cvode_solver.hpp"
#include "engine/hub/harmonics.hpp"
#include "engine/hub/hub_loads.hpp"

namespace rs::dynamics {

struct PeriodicOptions {
  int samples_per_rev = 72;  // azimuth samples per revolution (a multiple of the blade count)
  int max_revolutions = 40;
  int min_revolutions = 2;
  // Convergence: the largest change from one revolution to the next of the mean hub loads, their
  // N_b/rev harmonics and the mean inflow, relative to the mean thrust or, if larger, the weight
  // (moments: the same times R).
  double tolerance = 1e-4;
  // Also hold the N_b/rev harmonics to the tolerance. A trim iteration needs only the mean loads;
  // the reported response needs the harmonics too.
  bool check_harmonics = true;
  // Anderson acceleration of the revolution map (0 = plain revolution-by-revolution iteration).
  int acceleration_depth = 6;
  // Under-relaxation beta of the inflow state from one revolution to the next, before the mixing:
  // s <- s + beta (s_new - s); 1: none (solver.inflow_relaxation).
  double inflow_relaxation = 1.0;
};

// Azimuth x station fields over the last revolution, row-major [sample * stations + station].
struct LoadsMap {
  int samples = 0, stations = 0;
  std::vector<double> psi, r;
  std::vector<double> alpha_eff, mach, cl, cm, cd, ut, up;
  std::vector<double> cl_circulatory;  // cl of the bound circulation (SectionSnapshot), not written to files
};

struct PeriodicResult {
  bool converged = false;
  std::string message;
  int revolutions = 0;        // integrated in this call
  double last_change = 0.0;   // the convergence measure of the last revolution
  hub::HubLoads hub;          // nondimensional, frame 1
  hub::RootLoadHistory root;  // the reference blade, frame 2
  // Not a number until a revolution is integrated (a solve that fails in CVODE reports none).
  double CT = NAN;           // mean thrust coefficient
  double lambda_mean = NAN;  // mean total inflow ratio
  // Tip flap displacement harmonics of the last revolution (wind-tunnel trim: zero 1/rev flapping).
  double tip_flap_1c = NAN, tip_flap_1s = NAN;
  long steps = 0, rhs_evaluations = 0;
};

class PeriodicSolver {
 public:
  PeriodicSolver(const RotorModel& model, inflow::Inflow& inflow, double rtol, double atol);
  // Starts from y (the state at psi = 0; on return the state after the last revolution) and from the
  // inflow state the last converged solve ended with (the model's initial state before any). A solve
  // that does not converge leaves the inflow state and the model as it found them.
  PeriodicResult solve(const Controls& controls, std::vector<double>& y, const PeriodicOptions& opt,
                       LoadsMap* map = nullptr);
  // A state to start from when nothing better is known: undeformed blade, quasi-steady airloads.
  std::vector<double> rest_state(const Controls& controls);
  CoupledRhs& rhs() { return rhs_; }
  const std::vector<double>& inflow_state() const { return inflow_state_; }

 private:
  const RotorModel& m_;
  inflow::Inflow& inflow_;
  CoupledRhs rhs_;
  CvodeSolver cvode_;
  std::vector<double> inflow_state_;  // the state the inflow model was last updated with (inflow.hpp)
};

}  // namespace rs::dynamics
