#pragma once
// Everything one case reports. Nondimensional quantities follow the seed (force m0 Omega^2 R^2,
// moment m0 Omega^2 R^3); SI quantities carry their unit in the name.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/dynamics/floquet.hpp"
#include "engine/dynamics/periodic_response.hpp"
#include "engine/inflow/free_wake.hpp"

namespace rs {

struct CaseResult {
  bool converged = false;
  std::string reason;  // why not, when not converged
  // Trim vector, degrees: theta0 (at 0.75 R), theta1c, theta1s, theta0t, alpha_R, phi_R.
  Eigen::Matrix<double, 6, 1> trim_deg = Eigen::Matrix<double, 6, 1>::Constant(NAN);
  Eigen::VectorXd trim_residual;  // nondimensional residuals of the trim equations
  double trim_residual_norm = NAN;
  int trim_iterations = 0, trim_jacobian_evaluations = 0, trim_residual_evaluations = 0;
  // Hub loads, frame 1: mean and N_b/rev (DESIGN.md §4 order).
  Eigen::Matrix<double, 6, 1> hub_mean_nd = Eigen::Matrix<double, 6, 1>::Constant(NAN),
                              hub_mean_si = Eigen::Matrix<double, 6, 1>::Constant(NAN);  // N, N m
  Eigen::Matrix<double, 12, 1> hub_harmonics_nd = Eigen::Matrix<double, 12, 1>::Constant(NAN),
                               hub_harmonics_si = Eigen::Matrix<double, 12, 1>::Constant(NAN);
  double vibration_objective_nd = NAN;
  double CT = NAN, thrust_n = NAN, torque_nm = NAN, power_kw = NAN, CP = NAN;
  double tail_power_kw = NAN;
  double lambda_mean = NAN;
  // Actuation (zero without an actuator): jet power of all blades and revolution-average C_mu at the
  // segment centre (engine/actuators/afc_summary.hpp), and the ROM schedule queries clamped to its table.
  // A microflap reports jet power 0 (electromechanical, not modelled) and its mean deflection command.
  bool actuated = false;
  double jet_power_kw = 0.0, cmu_avg = 0.0;
  double mean_deflection = 0.0;  // microflap: revolution-average delta_c / chord
  long rom_clamped_queries = 0;
  // The jet ROM schedule's standard error of the lift gains (sqrt(mse) / sigma of its Kriging models,
  // engine/actuators/afc_params.hpp) at the (M, alpha) the actuated stations saw during the final
  // periodic response: the largest where a jet was on, and the jet-weighted mean. 0 without jets.
  double rom_sd_max = 0.0, rom_sd_mean = 0.0;
  int revolutions = 0;           // total revolutions integrated, trim included
  double periodic_change = NAN;  // convergence measure of the final revolution
  double periodic_tolerance = NAN;
  long ode_steps = 0, rhs_evaluations = 0;
  double wall_time_s = 0.0;
  std::vector<double> frequencies_flap, frequencies_lag, frequencies_torsion;  // /rev
  dynamics::LoadsMap loads_map;                                                // filled on request
  // Floquet stability of the final periodic response (CaseOptions::stability; states == 0 if not run).
  dynamics::FloquetResult stability;
  std::string stability_error;  // why the analysis did not finish (a perturbed revolution failed)
  // Free wake (inflow.model = "free_wake"): its diagnostics at the end of the case, and on request
  // (CaseOptions::wake) the tip-vortex geometry and the induced velocity at the wake steps.
  bool free_wake = false;
  inflow::WakeDiagnostics wake;
  std::shared_ptr<const inflow::FreeWakeState> wake_state;  // the converged wake, to start others from
  // The same in SI: tip-vortex circulation range (m^2/s) and the closest miss distance (m).
  double wake_tip_gamma_min_m2_s = NAN, wake_tip_gamma_max_m2_s = NAN, wake_miss_distance_m = NAN;
  struct WakeSnapshot {
    int J = 0, K = 0, M = 0, blades = 0;
    std::vector<double> x, y, z;         // tip-vortex markers [j * (K + 1) + k], by R
    std::vector<double> gamma, core;     // tip-vortex circulation per creation step (J), core per age (K + 1)
    std::vector<double> stations;        // by R
    std::vector<double> normal, ux, uy;  // induced velocity [j * M + i], by Omega R (normal positive down)
  } wake_snapshot;
  // What a case started from this one needs (CaseOptions::start): the trim vector in radians as
  // solved, the trim Jacobian at the end of the solve (n x n, n = 6 propulsive, 3 wind-tunnel; empty
  // when the trim never got one) and the blade state at the end of the final revolution.
  Eigen::Matrix<double, 6, 1> trim_rad = Eigen::Matrix<double, 6, 1>::Constant(NAN);
  Eigen::MatrixXd trim_jacobian;
  std::vector<double> periodic_state;
};

}  // namespace rs
