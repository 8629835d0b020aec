#pragma once
// The free-wake tests' rotor: Bo-105-like, 4 blades, 19 stations at the midpoints of equal strips over
// [0.2, 1], its chord and the kinematic viscosity by Omega R^2 (R = 4.91 m, Omega = 44.4 rad/s).
#include "engine/inflow/wake_setup.hpp"

namespace rs::test {

inline inflow::WakeSetup bo105_wake_setup(double relaxation,
                                          WakeGeometry geometry = WakeGeometry::relaxation) {
  inflow::WakeSetup s;
  const int M = 19;
  for (int i = 0; i < M; ++i) {
    s.stations.push_back(0.2 + 0.8 * (i + 0.5) / M);
    s.station_weights.push_back(0.8 / M);
  }
  s.chord = 0.27 / 4.91;
  s.viscosity = 1.46e-5 / (44.4 * 4.91 * 4.91);
  s.wake.relaxation = relaxation;
  s.wake.geometry = geometry;
  return s;
}

}  // namespace rs::test
