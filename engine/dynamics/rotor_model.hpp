#pragma once
// The immutable parameters of the coupled aeroelastic blade (DESIGN.md §3 "Params"): everything the
// right-hand side needs that does not change during a case, built once from the resolved
// configuration. Internally nondimensional like the seed: length R, mass per length m0, time 1/Omega.
#include <vector>

#include "engine/actuators/afc_model.hpp"
#include "engine/actuators/microflap_model.hpp"
#include "engine/aero/section_model.hpp"
#include "engine/config/case_config.hpp"
#include "engine/structure/blade_modes.hpp"

namespace rs::dynamics {

// Mode shapes and foreshortening integrals tabulated at quadrature points, station-major:
// entry (mode j, point i) at [j * n + i].
struct ModeTable {
  int n = 0;
  std::vector<double> x, weight;  // span coordinate from the blade root, quadrature weight
  std::vector<double> W, W1, W2;  // flap modes: value, slope, curvature
  std::vector<double> V, V1, V2;  // lag modes
  std::vector<double> P, P1;      // torsion modes: value, slope
  // Foreshortening u(x) = -1/2 int_0^x (v'^2 + w'^2) (inextensible blade, seed app. B assumption 8):
  // Cw[(j * nw + k) * n + i] = int_0^{x_i} W_j' W_k' dxi, likewise Cv.
  std::vector<double> Cw, Cv;
};

struct RotorModel {
  CaseConfig config;
  int blades = 4;
  int nw = 3, nv = 2, np = 2, nq = 7;  // modal coordinates: flap, lag, torsion
  double e = 0.0;                      // root offset / R
  double length = 1.0;                 // blade length / R
  double precone = 0.0;                // rad
  double twist = 0.0;                  // rad, linear root to tip
  double semichord = 0.0;              // b / R
  double rho = 0.0;                    // rho R^2 / m0 (from the Lock number)
  double gravity = 0.0;                // g / (Omega^2 R)
  double tip_mach = 0.0;               // Omega R / a
  double km_sq = 0.0;                  // polar mass radius of gyration squared / R^2
  double propeller_sq = 0.0;           // k_m2^2 - k_m1^2 (thin section: k_m^2)
  double mass_per_length = 0.0;        // m0, kg/m
  double flap_stiffness = 0.0, lag_stiffness = 0.0, torsion_stiffness = 0.0;  // / (m0 Omega^2 R^4)
  // EI_flap, EI_lag, GJ at the structural quadrature points (the span means above times
  // blade.stiffness_table's shape; constant for a uniform blade).
  std::vector<double> flap_stiffness_at, lag_stiffness_at, torsion_stiffness_at;
  // Mass per length (by m0) at the structural quadrature points (blade.mass_table's, 1 for a uniform
  // blade), and the blade's mass int m dx (by m0 R; the length for a uniform blade).
  std::vector<double> mass_at;
  double blade_mass = 1.0;
  double min_section_speed = 0.02;  // U = sqrt(U_T^2 + this^2) in the section model (/ Omega R)
  double min_section_mach = 0.05;   // smooth floor on the Mach number given to the section model
  structure::BladeModes modes;
  ModeTable structure;          // Gauss points over the whole blade
  ModeTable aero;               // the aerodynamic stations: Gauss points over [cutout, tip]
  std::vector<double> mass;     // diagonal generalized mass (orthonormal modes)
  std::vector<double> damping;  // modal viscous damping 2 zeta omega M
  aero::SectionParams section;
  int aero_states_per_station = 0;
  // cos and sin of precone (make_rotor_model): every station of every right-hand side needs them.
  double cos_precone = 1.0, sin_precone = 0.0;
  // The actuator: at most one of the two is active (one actuator.kind per case).
  actuators::AfcModel afc;              // inactive unless actuator.kind = afc with a nonzero signal
  actuators::MicroflapModel microflap;  // inactive unless actuator.kind = microflap and it deploys
  // State: q, dq/dpsi, the section states (station-major SoA), then the actuator's states (the jet ROM
  // or the microflap lag), starting at actuator_offset().
  int actuator_offset() const { return 2 * nq + aero_states_per_station * aero.n; }
  int actuator_state_size() const { return afc.state_size() + microflap.state_size(); }
  int state_size() const { return actuator_offset() + actuator_state_size(); }

  // Dimensional scales for what a person sees.
  double force_scale() const;               // N per unit nondimensional force (m0 Omega^2 R^2)
  double moment_scale() const;              // N m per unit nondimensional moment (m0 Omega^2 R^3)
  double thrust_coefficient_scale() const;  // C_T per unit nondimensional force: 1 / (rho pi)
  double blade_weight() const { return gravity * blade_mass; }  // one blade, nondimensional force
};

// tables: the sweep's loaded actuator tables to share (null: each model loads its own).
RotorModel make_rotor_model(const CaseConfig& cfg, actuators::TableCache* tables = nullptr);

}  // namespace rs::dynamics
