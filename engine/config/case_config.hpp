#pragma once
// The resolved configuration of one case. Every field is a named configuration key (see
// engine/config/config_registry.cpp, which holds the key names, units, ranges and descriptions);
// dimensional values are SI, angles in the keys are degrees. Defaults and where they come from:
// ../shared/reference/physics-defaults.md (S sourced, C commonly quoted, E estimate).
#include <optional>
#include <string>

namespace rs {

enum class TrimMode { propulsive, windtunnel };
enum class InflowModel { uniform, linear, free_wake };
enum class WakeCore { vatistas, scully };
enum class WakeGeometry { relaxation, time_marching };
enum class WakeSelfInduction { segments, curved };
enum class CirculationUpdate { fixed_point, newton };
enum class IndicialSet { leishman_nguyen, jones };
enum class ActuatorKind { none, afc, microflap };
enum class ActuationSignal { square, harmonic };
enum class HhcMode { none, classical, adaptive };
enum class FdStencil { forward, central };

struct RotorConfig {
  int blades = 4;                 // S
  double radius = 4.91;           // m, S
  double omega = 44.4;            // rad/s, S
  double chord = 0.27;            // m, S/C
  double twist_deg = -8.0;        // linear pretwist root to tip, S
  double precone_deg = 2.5;       // E
  double root_offset = 0.0;       // e/R, E
  double lock_number = 5.5;       // C; sets the blade mass per length with lock_lift_slope
  double lock_lift_slope = 5.73;  // 1/rad, lift slope used in the Lock number definition, E
};

struct BladeConfig {
  double flap_frequency = 1.12;     // first rotating flap mode, /rev, C
  double lag_frequency = 0.73;      // first rotating lag mode, /rev, C
  double torsion_frequency = 3.17;  // first rotating torsion mode, /rev, C
  // When given, these replace the frequency targets (EI or GJ over m0 Omega^2 R^4).
  std::optional<double> flap_stiffness;
  std::optional<double> lag_stiffness;
  std::optional<double> torsion_stiffness;
  double radius_of_gyration = 0.25;  // polar mass radius of gyration k_m / chord, E
  double damping_ratio = 0.01;       // structural damping, fraction of critical per mode, E
  int ritz_functions = 9;            // nonrotating cantilever modes per direction, S (seed app. C)
  int flap_modes = 3;                // S
  int lag_modes = 2;                 // S
  int torsion_modes = 2;             // S
  int gauss_points = 24;             // structural quadrature points over the span
  // Optional CSV of the relative spanwise EI_flap, EI_lag, GJ (engine/structure/stiffness_distribution.hpp);
  // empty: a uniform blade.
  std::string stiffness_table;
  // Optional CSV of the relative spanwise mass per length (engine/structure/mass_distribution.hpp);
  // empty: a uniform blade.
  std::string mass_table;
};

struct AeroConfig {
  int stations = 19;         // S (seed Fig. 3.1)
  double root_cutout = 0.2;  // r/R inboard of which there are no airloads, S
  IndicialSet indicial = IndicialSet::leishman_nguyen;
  std::string rfa_table;  // optional CSV of RFA coefficients on an (M, alpha) grid
  double cd0 = 0.0074, cd1 = 0.00961, cd2 = 0.29395;  // profile drag polar, alpha in rad, S
  double cm0 = 0.0;                                   // E
  bool dynamic_stall = true;
  bool reverse_flow = true;
  // Replace the non-circulatory indicial lags (they decay in a few c/a, about a millisecond) by their
  // low-frequency limit, an apparent-mass term: otherwise they make the rotor's ODE stiff.
  bool quasi_steady_noncirculatory = true;
  double onera_a0 = 0.3, onera_a2 = 0.2, onera_r0 = 0.2, onera_r2 = 0.2, onera_e2 = -2.86;  // C
  double onera_tau_lift = 8.0, onera_tau_moment = 2.0, onera_tau_drag = 2.0;                // semichords, S
  double alpha_critical_deg = 15.0;  // alpha_cr = this * (1 - M^2), S
  // Optional C81 table of static C_l, C_d, C_m (engine/aero/static_airfoil.hpp): it replaces the lift
  // slope 2 pi / beta, the drag polar, cm0 and the ONERA closed forms; its linear part is fitted over
  // [airfoil_fit_min_deg, airfoil_fit_max_deg], E.
  std::string airfoil_table;
  double airfoil_fit_min_deg = -2.0, airfoil_fit_max_deg = 2.0;
};

struct FlightConfig {
  double mu = 0.30;
  double CW = 0.005;  // S
  TrimMode trim = TrimMode::propulsive;
  double shaft_angle_deg = 0.0;   // alpha_R for wind-tunnel trim (positive forward tilt)
  double density = 1.225;         // kg/m^3, E (ISA sea level)
  double speed_of_sound = 340.3;  // m/s, E
  double gravity = 9.80665;       // m/s^2
};

struct InflowConfig {
  InflowModel model = InflowModel::uniform;
};

// The free-vortex wake (seed 4.31-4.34; engine/inflow/free_wake.hpp). Used when inflow.model =
// "free_wake". Core and growth defaults are estimates (physics-defaults.md, "Free wake").
struct WakeConfig {
  double azimuth_step_deg = 10.0;  // geometry and influence-coefficient step; 360 / it is a whole number
  int turns = 4;                   // wake revolutions kept behind each blade
  double near_wake_deg = 30.0;     // extent of the inboard trailed and shed sheet (K_NW steps)
  WakeCore core = WakeCore::vatistas;
  double core_radius_chords = 1.0;        // initial tip-vortex core radius r_c0 / c, E
  double eddy_viscosity_factor = 50;      // delta of the Squire core growth, E
  double kinematic_viscosity = 1.46e-5;   // m^2/s (ISA sea level), E
  double sheet_core_chords = 1.0;         // core of the near-wake sheet, root and bound vortices / c, E
  int far_wake_trailers = 0;              // inboard sheet trailers kept in the far wake (0: rolled up, seed)
  double lifting_line_core_chords = 0.0;  // own near wake unrolled with this core / c (0: rolled up, seed)
  bool own_shed_wake = false;  // a blade's stations see its own near-wake shed vorticity (wake_lattice.hpp)
  WakeGeometry geometry = WakeGeometry::relaxation;  // how each geometry update is solved
  // The tip vortices' own curvature induction: the straight segments' (seed) or a curved filament's
  // (engine/inflow/filament_curvature.hpp).
  WakeSelfInduction self_induction = WakeSelfInduction::segments;
  // How each revolution's circulation updates the wake's (free_wake.hpp, state_from).
  CirculationUpdate circulation_update = CirculationUpdate::fixed_point;
  double relaxation = 0.75;  // omega of the geometry relaxation
  double tolerance = 1e-3;   // RMS change of the tip-vortex markers over the disk per relaxation, / R
  int max_iterations = 60;   // geometry relaxations (each followed by a periodic solve)
  double structure_tolerance = 2e-3;  // with dual-peak steps: structure held below this change, / R
  int structure_iterations = 500;     // relaxations that may rebuild the trailed structure (500: all)
  double dual_peak_threshold = 0.5;   // outboard negative peak / inboard peak above which: dual, E
};

struct FuselageConfig {
  double drag_coefficient = 0.01;  // C_df of D_f = 1/2 rho V^2 C_df pi R^2 (seed C.13), C
  double x_cg = 0.0;               // X_FC / R, S/E
  double z_cg = 0.30;              // Z_FC / R (hub above c.g.), S/E
  double x_ac = 0.0;               // X_FA / R
  double z_ac = 0.30;              // Z_FA / R
};

struct TailRotorConfig {
  double radius = 0.95;  // m
  int blades = 2;
  double chord = 0.18;      // m
  double omega = 232.5;     // rad/s
  double lift_slope = 5.7;  // 1/rad
  double cd0 = 0.008;
  double x_hub = 1.24;  // distance aft of the main hub, / R
  double z_hub = 0.0;   // height above the main hub, / R
};

struct SolverConfig {
  double rtol = 1e-5;
  double atol = 1e-7;
  int steps_per_rev = 72;      // output azimuth samples per revolution (hub loads, maps)
  int max_revolutions = 40;    // cap on revolutions per periodic response
  double periodic_tol = 1e-4;  // rev-to-rev change of hub-load harmonics (relative)
  double trim_tol = 1e-4;      // trim residual norm (nondimensional)
  int max_trim_iterations = 30;
  double max_case_seconds = 0.0;   // wall-clock limit of one case, s (0: none); past it the case fails
  double trim_relaxation = 1.0;    // seed C.37
  double inflow_relaxation = 1.0;  // under-relaxation of the inflow state between revolutions
};

// Trailing-edge actuation on a blade segment (seed ch. 3, 5.3, 5.4, 6.3): pulsed jets (afc) or a
// microflap, both driven by the same signal u_cont(psi). A jet actuator whose signal is zero everywhere
// (amplitude 0, or all harmonic amplitudes 0) is no actuator: the case is the baseline, bit for bit.
// A microflap with a zero signal still has its static deflection microflap_delta0 (seed 5.18), so it
// is the baseline only when microflap_delta0 = 0 too.
struct ActuatorConfig {
  ActuatorKind kind = ActuatorKind::none;
  double segment_center = 0.75;  // r/R, S (seed: 0.69 R - 0.81 R)
  double segment_length = 0.12;  // / R, S
  ActuationSignal signal = ActuationSignal::square;
  // square: u_cont = amplitude sgn(cos(N psi - phase_offset)) (our reading of the lost seed 6.1)
  double amplitude = 0.5;  // fraction of full jet strength, S (seed 6.3: half strength)
  int harmonic = 4;        // N, /rev
  double phase_offset_deg = 0.0;
  double switch_deg = 2.0;  // azimuth over which a square-wave jet switches (valve time), E
  // harmonic: u_cont = sum_{N=2..5} u_Nc cos N psi + u_Ns sin N psi (seed 5.23), clipped to [-1, 1]
  double u2c = 0.0, u2s = 0.0, u3c = 0.0, u3s = 0.0, u4c = 0.0, u4s = 0.0, u5c = 0.0, u5s = 0.0;
  // Discrete jets (seed §5.4): the signal delta-modulated into -1/0/+1 levels at this strength
  // (unset: the continuous signal's peak |u_cont|).
  bool discrete = false;
  std::optional<double> discrete_strength;
  double discrete_clock_deg = 1.0;  // azimuth between the modulator's decisions, E
  double discrete_mach = 0.45;      // the flow condition of the modulator's standalone ROM (seed §5.4), S
  double discrete_alpha_deg = 5.0;
  std::string afc_table;  // CSV of identified process models; empty: built-in reconstruction
  // Factors on the table's gains K (afc_gain_scaling.hpp): every gain, and the suction side's on top;
  // settings for sensitivity studies, not estimates (1: the table as it is).
  double afc_gain_scale = 1.0;
  double afc_ss_gain_scale = 1.0;
  double cmu_full = 0.005;         // C_mu at full strength at cmu_mach, S
  double cmu_mach = 0.5;           // S
  double jet_power_full_kw = 3.6;  // jet power per blade at full strength, S (P ~ u^3)
  // Microflap (seed 5.3, 5.18-5.19): deflection command clip(delta0 + (max / 2) u_cont, 0, max), in
  // fractions of the chord; its increments at full deployment come from microflap_table (E).
  double microflap_delta0 = 0.0075;  // static deflection delta_0 / c, S (seed: 0.75 %c)
  double microflap_max = 0.015;      // full deployment / c, S (seed: 1.5 %c)
  std::string microflap_table;       // CSV of increments at full deployment on M; empty: built-in estimate
  double microflap_lag = 2.0;        // first-order lag time constant, semichords, E
};

// The actuation signal is zero at every azimuth: square wave at amplitude 0, or every harmonic
// amplitude 0.
inline bool actuation_signal_is_zero(const ActuatorConfig& a) {
  if (a.signal == ActuationSignal::square) return a.amplitude == 0.0;
  return a.u2c == 0.0 && a.u2s == 0.0 && a.u3c == 0.0 && a.u3s == 0.0 && a.u4c == 0.0 && a.u4s == 0.0 &&
         a.u5c == 0.0 && a.u5s == 0.0;
}

// An actuator that changes nothing: none, pulsed jets whose signal is zero, or a microflap with no
// static deflection and a zero signal (such a case is run as the baseline, no actuator states at all,
// so bit for bit the same). A microflap at its static deflection is on.
inline bool actuator_is_off(const ActuatorConfig& a) {
  switch (a.kind) {
    case ActuatorKind::none:
      return true;
    case ActuatorKind::afc:
      return actuation_signal_is_zero(a);
    case ActuatorKind::microflap:
      return a.microflap_delta0 == 0.0 && actuation_signal_is_zero(a);
  }
  return false;
}

// Higher-harmonic control of the actuator's harmonics u2c ... u5s (seed ch. 5, 6.4-6.5) and the
// finite-difference sensitivity T = dz/du it starts from. The weights are Q = diag(q_fx ... q_mz) on
// the 12 N_b/rev hub loads (default I) and R = control_weight I on the 8 harmonics (seed 5.4).
struct ControlConfig {
  HhcMode hhc = HhcMode::none;
  FdStencil fd_stencil = FdStencil::central;
  double fd_step = 0.1;                       // perturbation of each harmonic, fraction of full strength
  std::optional<double> saturation_power_kw;  // jet-power limit per blade (unset: full strength, 3.6 kW)
  double control_weight = 0.0;                // R = control_weight I
  // Q = diag of these weights on each component's N_b/rev cosine and sine (default 1: Q = I)
  double q_fx = 1.0, q_fy = 1.0, q_fz = 1.0, q_mx = 1.0, q_my = 1.0, q_mz = 1.0;
  int max_updates = 20;        // control updates before the loop gives up
  double update_tol = 1e-3;    // stop when |du| < update_tol (fraction of full strength)
  bool retrim = true;          // trim again with the final control on (seed 5.1.2)
  bool discrete_rerun = true;  // AFC: run the final control again as discrete jets (5.4)
};

struct CaseConfig {
  RotorConfig rotor;
  BladeConfig blade;
  AeroConfig aero;
  FlightConfig flight;
  InflowConfig inflow;
  WakeConfig wake;
  FuselageConfig fuselage;
  TailRotorConfig tail_rotor;
  ActuatorConfig actuator;
  ControlConfig control;
  SolverConfig solver;
};

}  // namespace rs
