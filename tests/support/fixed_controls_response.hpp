// A periodic blade response at fixed, plausible mu = 0.3 controls (an open-loop case without re-trim):
// the shared fixture of the actuator-in-the-blade tests. The controls are inputs, not expected values.
#pragma once

#include <numbers>
#include <string>
#include <vector>

#include "engine/config/config_loader.hpp"
#include "engine/dynamics/periodic_response.hpp"
#include "engine/inflow/inflow.hpp"

namespace rs::test {

struct FixedControlsResponse {
  rs::dynamics::PeriodicResult periodic;
  rs::dynamics::LoadsMap map;
  std::vector<int> actuated;  // aerodynamic stations of the active actuator (jets or microflap)
  int actuator_states = 0;
};

// Plausible trimmed-looking controls at mu = 0.3 (inputs, not expected values).
inline rs::dynamics::Controls mu30_controls() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  rs::dynamics::Controls c;
  c.theta0 = 8.5 * kDeg;
  c.theta1c = 0.1 * kDeg;
  c.theta1s = -4.5 * kDeg;
  c.alpha_R = 5.3 * kDeg;
  c.phi_R = 2.1 * kDeg;
  c.mu = 0.3;
  return c;
}

inline FixedControlsResponse respond_at_fixed_controls(std::vector<std::string> sets) {
  sets.insert(sets.begin(), {"flight.mu=0.3", "solver.steps_per_rev=72"});
  const rs::CaseConfig cfg = rs::load_case_config("", sets);
  const auto m = rs::dynamics::make_rotor_model(cfg);
  auto inflow = rs::inflow::make_inflow(cfg.inflow.model);
  rs::dynamics::PeriodicSolver solver(m, *inflow, cfg.solver.rtol, cfg.solver.atol);
  const rs::dynamics::Controls c = mu30_controls();
  std::vector<double> y = solver.rest_state(c);
  rs::dynamics::PeriodicOptions po;
  po.samples_per_rev = cfg.solver.steps_per_rev;
  po.tolerance = 1e-4;  // the default of solver.periodic_tol
  po.max_revolutions = 60;
  FixedControlsResponse r;
  r.periodic = solver.solve(c, y, po, &r.map);
  r.actuated = m.afc.active() ? m.afc.stations() : m.microflap.stations();
  r.actuator_states = m.actuator_state_size();
  return r;
}

}  // namespace rs::test
