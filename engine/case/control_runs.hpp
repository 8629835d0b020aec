#pragma once
// The plant of the closed loop (seed §5.1, 5.23-5.24): one case per control vector u = (u2c u2s u3c u3s
// u4c u4s u5c u5s) of the actuator's harmonic signal, and the actuator's limit on u (seed §5.2). Each
// run is independent once the baseline is known, so a sweep can schedule them (the finite-difference
// columns of T, seed 5.2 and §6.4) as cases of their own.
//
// A run at a control holds the baseline's trim (CaseOptions::hold_trim) and starts from a given blade
// state: the seed applies each control update and waits 6 revolutions for the steady response (§5.1.1,
// §6.4); we integrate until run_case's periodicity criterion (solver.periodic_tol) holds instead.
#include <Eigen/Core>
#include <optional>

#include "engine/case/run_case.hpp"
#include "engine/control/harmonic_limit.hpp"

namespace rs {

// u of the actuator's harmonic signal (its keys u2c ... u5s, DESIGN §4 order).
Eigen::VectorXd control_vector(const ActuatorConfig& a);

// cfg with the actuator driven by the harmonic signal u (actuator.signal = harmonic, u2c ... u5s = u)
// and, when discrete is set, by its delta-modulated jets (actuator.discrete = true). Throws
// std::invalid_argument for u of a size other than 8 or non-finite entries.
CaseConfig with_control(const CaseConfig& cfg, const Eigen::VectorXd& u, bool discrete = false);

// Where a case run from `from` starts: its trim vector (radians), trim Jacobian and final blade state.
CaseStart start_from(const CaseResult& from);

// One held-trim case at control u, from `from`'s trim and state (run_case with hold_trim).
CaseResult run_at_control(const CaseConfig& cfg, const CaseResult& from, const Eigen::VectorXd& u,
                          bool discrete = false);

// z(u): the N_b/rev hub loads (CaseResult::hub_harmonics_nd) of run_at_control from the baseline.
// Throws std::runtime_error when that case does not reach a periodic response.
Eigen::VectorXd z_of_control(const CaseConfig& cfg, const CaseResult& baseline, const Eigen::VectorXd& u);

// The saturation limit on u (seed §5.2) for cfg's actuator, in the units of u (fractions of full
// strength of u_cont):
//  - afc: |u_cont(psi)| <= u_lim, u_lim = afc_amplitude_limit(control.saturation_power_kw,
//    actuator.jet_power_full_kw) (P_jet ~ u^3, seed 5.26); unset power: full strength, u_lim = 1;
//  - microflap: delta = delta0 + (max/2) u_cont within [0, max] (seed 5.18, the map of
//    engine/actuators/microflap_model.cpp), i.e. u_cont in [-2 delta0/max, 2 (max - delta0)/max],
//    intersected with [-1, 1] (afc_signal clips u_cont there).
// Throws std::invalid_argument for actuator.kind = none.
control::HarmonicLimit actuator_limit(const CaseConfig& cfg);

}  // namespace rs
