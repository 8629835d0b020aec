#pragma once
// Equilibrium of the helicopter in steady level flight (seed app. C.1.2, eqs. C.13-C.20), written as
// residuals of the six force and moment equations in the nonrotating hub frame "1", nondimensional
// by the weight W and W R. Trim vector order (what `case --json` reports):
// theta0, theta1c, theta1s, theta0t, alpha_R, phi_R.
#include <Eigen/Core>

#include "engine/dynamics/rotor_model.hpp"

namespace rs::trimeq {

using TrimVector = Eigen::Matrix<double, 6, 1>;

struct Airframe {
  double weight = 0.0;           // nondimensional (m0 Omega^2 R^2 units): C_W rho pi
  double airframe_weight = 0.0;  // the weight less the blades (whose weight is in the hub loads)
  double drag = 0.0;             // fuselage drag at the flight speed (C.13), same units
  double tail_thrust = 0.0;      // tail rotor thrust, same units
  double tail_power_w = 0.0;     // W
};

// Helicopter weight, fuselage drag and tail-rotor thrust for trim vector t (flight speed from mu).
Airframe airframe_loads(const dynamics::RotorModel& m, double mu, const TrimVector& t);

// The six residuals (C.15-C.20): rotor mean hub loads (frame 1, nondimensional) + weight + fuselage drag
// + tail rotor = 0, moments about the hub centre.
Eigen::Matrix<double, 6, 1> propulsive_residuals(const dynamics::RotorModel& m, double mu,
                                                 const TrimVector& t,
                                                 const Eigen::Matrix<double, 6, 1>& hub_mean);

// A starting point from blade-element momentum estimates of a rigid rotor.
TrimVector initial_trim_guess(const dynamics::RotorModel& m, double mu);

}  // namespace rs::trimeq
