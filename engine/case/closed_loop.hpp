#pragma once
// Closed-loop higher-harmonic control of one case (seed ch. 5, §6.5), on the engine's own cases as the
// plant (control_runs.hpp):
//  1. baseline: the trimmed case with the actuator at u0 = the configured u2c ... u5s (default zero:
//     the jets off; a microflap keeps its static deflection delta0, seed 5.18);
//  2. T = dz/du (seed 5.2, §6.4) by finite differences about u0 (control.fd_stencil, control.fd_step),
//     each point a held-trim run from the baseline's state; the baseline's own z is the stencil's
//     centre. Classical HHC uses it throughout (5.7-5.9), adaptive HHC starts from it (5.10-5.15);
//  3. the loop: the controller (engine/control/hhc_controller.hpp, Q = I, R = control.control_weight I,
//     linearised about the latest measurement) gives u_{k+1} from (u_k, z_k) under the actuator's
//     saturation limit (seed §5.2, 5.16-5.17 restated as a QP; actuator_limit()); each update is a
//     held-trim run from the previous update's state until the response is periodic again (the seed
//     waits 6 revolutions, §5.1.1). Stopping rule: the update the controller asks for changes u by
//     at most control.update_tol in every harmonic (|u_{k+1} - u_k|_inf <= update_tol): the loop has
//     converged and u_k stays. Otherwise it stops after control.max_updates applied updates,
//     not converged. The control in force at the stop is the final control;
//  4. control.retrim: the rotor is trimmed again with the final control on (seed §5.1.2, "after the
//     optimal control input is calculated, the rotor is re-trimmed"), from the last update's trim,
//     Jacobian (the baseline's) and state. The control is not re-optimised after the retrim (the seed
//     describes none): the reported final case is the retrimmed one;
//  5. control.discrete_rerun (AFC only): the final control delta-modulated into discrete jets (seed
//     §5.4; actuator.discrete = true) and run once more, held at the final trim from the final state
//     (our reading: the seed runs the discrete signal "in an open-loop mode" at the controlled
//     condition, Figs. 5.4-5.5, and does not say whether it re-trims; holding isolates the
//     discrete-continuous difference from trim changes). A rerun that stays short of
//     solver.periodic_tol is kept and flagged (discrete_periodic), not a failure of the point.
//
// Power penalty (seed §6.5.3, Fig. 6.18), in % of the baseline's main-rotor shaft power P_base: the
// drag part 100 (P_final - P_base) / P_base (our reading of the seed's "power required to overcome
// in-plane drag forces": the main-rotor shaft power, which the retrim keeps at the same thrust) and
// the actuation part 100 P_jet / P_base, P_jet the jet power of all blades (revolution average).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/case/case_result.hpp"
#include "engine/config/case_config.hpp"
#include "engine/control/harmonic_limit.hpp"
#include "engine/control/sensitivity_fd.hpp"

namespace rs {

struct ClosedLoopOptions {
  // Reuse what a sweep already computed for this flight condition (a shared prerequisite): the
  // trimmed baseline at u0 and/or the sensitivity about it. Null: computed here.
  const CaseResult* baseline = nullptr;
  const control::FdSensitivity* sensitivity = nullptr;
};

struct ClosedLoopResult {
  bool ok = false;     // every run converged (the loop itself may still not have: see converged)
  std::string reason;  // why not ok
  CaseResult baseline;
  CaseResult final;  // at the final control: retrimmed with control.retrim, else the last update's run
  std::optional<CaseResult> discrete;  // the discrete-jet rerun (AFC with control.discrete_rerun)
  bool discrete_periodic = true;       // false: its values are those of its last revolution
  // The jets' command u_cont over one revolution at psi = k deg, k = 0 ... 359 (seed Figs. 6.13, 6.20):
  // of the final control, and of its discrete jets (empty without the rerun): the level of the
  // modulator tick holding psi, times the jets' strength (the value each switching ramp reaches).
  std::vector<double> signal, signal_discrete;
  std::string discrete_note;           // why not periodic
  control::FdSensitivity sensitivity;  // T (12 x 8), z0, steps, stencil, linearity, evaluations
  Eigen::MatrixXd T_final;             // the controller's T at the end (adaptive: the RLS estimate)
  Eigen::MatrixXd block_determinants;  // of the identified T (seed 6.6-6.7): 4 harmonics x 6 components
  control::HarmonicLimit limit;        // the saturation limit used (actuator_limit)
  double u_limit = 0.0;                // AFC: u_lim (fraction of full strength); microflap: its hi bound
  // Control history: u_k and J_k = z_k^T z_k of every applied control, k = 0 the baseline. The last is
  // the final control; J of the retrimmed case is final.vibration_objective_nd.
  std::vector<Eigen::VectorXd> u_history;
  std::vector<double> J_history;
  std::vector<double> J_predicted;       // the linear model's J for u_k, k >= 1
  int updates = 0;                       // control updates applied (runs after the identification)
  bool converged = false;                // the stopping rule held within control.max_updates
  bool saturated = false;                // the limit binds at the final control's update
  double limit_check_excess = 0.0;       // final control on a 36000-point grid: max excess over the limit
  double vibration_reduction_pct = 0.0;  // 100 (1 - J_final / J_base)
  double vibration_reduction_discrete_pct = NAN;  // the same for the discrete rerun
  double jet_power_kw = 0.0;                      // final case, all blades, revolution average
  double jet_power_discrete_kw = NAN;
  double jet_power_peak_per_blade_kw = 0.0;  // P_full max|u_cont|^3 of the final control
  double power_penalty_drag_pct = 0.0;       // 100 (P_final - P_base) / P_base
  double power_penalty_actuation_pct = 0.0;  // 100 P_jet / P_base
  double power_penalty_drag_discrete_pct = NAN, power_penalty_actuation_discrete_pct = NAN;
  int revolutions = 0;  // all runs: baseline, identification, updates, retrim, discrete rerun
  int identification_revolutions = 0;
  double wall_time_s = 0.0;
};

// Throws std::invalid_argument when control.hhc = none or there is no actuator. Failed runs are
// reported in the result (ok = false, reason), with what was reached so far.
ClosedLoopResult run_closed_loop(const CaseConfig& cfg, const ClosedLoopOptions& opt = {});

}  // namespace rs
