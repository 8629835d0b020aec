#pragma once
// Jet power and the AFC saturation limit (seed §5.2, eq. 5.26; reference/physics-defaults.md, "AFC").
// The jets blow at a fixed fraction u of the full jet velocity, so the ideal jet power
// P_jet = 1/2 mdot U_jet^2 (5.26) with mdot proportional to U_jet grows as u^3:
//   P_jet(u) = P_full |u|^3,   P_full = 3.6 kW per blade (seed §5.2).
// A power limit P_lim per blade therefore caps the continuous signal at
//   u_lim = min(1, (P_lim / P_full)^(1/3))
// (1.2 kW -> 0.693, 2.7 kW -> 0.909, 0.45 kW -> 0.5; u = 1 is full strength, the ROM's training level).
#include <Eigen/Core>

#include "engine/control/harmonic_limit.hpp"

namespace rs::control {

inline constexpr double kFullJetPowerKw = 3.6;  // per blade, seed §5.2

// Throws std::invalid_argument for P_lim < 0, P_full <= 0 or non-finite values.
double afc_amplitude_limit(double power_limit_kw, double full_power_kw = kFullJetPowerKw);

// P_full |u|^3 for one jet strength u (|u| <= 1 expected; larger values are not clamped).
double jet_power_kw(double u, double full_power_kw = kFullJetPowerKw);

// The jet power of a harmonic control u over one revolution (grid of `points` azimuths), with the
// continuous signal u_cont of limit (c0 = 0 for AFC): the peak P_full max|u_cont|^3, which is what the
// saturation limit bounds, and the revolution average P_full mean|u_cont|^3.
struct JetPower {
  double peak_kw = 0.0;
  double mean_kw = 0.0;
};
JetPower harmonic_jet_power(const HarmonicLimit& limit, const Eigen::VectorXd& u, int points = 3600,
                            double full_power_kw = kFullJetPowerKw);

}  // namespace rs::control
