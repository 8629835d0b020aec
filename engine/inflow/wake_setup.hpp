#pragma once
// What the free wake needs to know of the rotor and of its own resolution, nondimensional like the
// rest of the inflow (R = 1, Omega = 1): built by the case from the rotor model and [wake].
#include <vector>

#include "engine/config/case_config.hpp"

namespace rs::inflow {

struct WakeSetup {
  int blades = 4;
  std::vector<double> stations;         // aerodynamic stations r_i (by R), increasing
  std::vector<double> station_weights;  // their spanwise quadrature weights (by R)
  double root_cutout = 0.2;             // inboard end of the lifting line (by R)
  double precone = 0.0;                 // rad: the undeformed blade's height is r sin(precone)
  double chord = 0.055;                 // by R
  double viscosity = 1.4e-8;            // nu / (Omega R^2)
  double tip_mach = 0.64;               // Omega R / a (wake.circulation_update = newton)
  WakeConfig wake;
};

// Sizes that follow from the setup.
struct WakeGrid {
  int J = 36;       // azimuth steps per revolution (geometry, circulation samples, influence rows)
  int K = 144;      // age steps of the wake, J * turns
  int K_near = 3;   // age steps of the near-wake sheet, >= 1, < K
  int M = 19;       // aerodynamic stations
  double step = 0;  // 2 pi / J
};

WakeGrid wake_grid(const WakeSetup& s);

}  // namespace rs::inflow
