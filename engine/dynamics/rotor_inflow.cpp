#include "engine/dynamics/rotor_inflow.hpp"

namespace rs::dynamics {

inflow::WakeSetup wake_setup(const RotorModel& m) {
  inflow::WakeSetup s;
  const CaseConfig& c = m.config;
  s.blades = m.blades;
  s.stations.resize(m.aero.n);
  for (int i = 0; i < m.aero.n; ++i) s.stations[i] = m.e + m.aero.x[i];
  s.station_weights = m.aero.weight;
  s.root_cutout = c.aero.root_cutout;
  s.precone = m.precone;
  s.chord = 2.0 * m.semichord;
  s.viscosity = c.wake.kinematic_viscosity / (c.rotor.omega * c.rotor.radius * c.rotor.radius);
  s.tip_mach = m.tip_mach;
  s.wake = c.wake;
  return s;
}

std::unique_ptr<inflow::Inflow> make_rotor_inflow(const RotorModel& m) {
  if (m.config.inflow.model != InflowModel::free_wake) return inflow::make_inflow(m.config.inflow.model);
  const inflow::WakeSetup s = wake_setup(m);
  return inflow::make_inflow(m.config.inflow.model, &s);
}

}  // namespace rs::dynamics
