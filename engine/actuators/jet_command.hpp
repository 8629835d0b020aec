#pragma once
// The jets' command u_cont(psi) in [-1, 1] of one case (-1 full pressure side, +1 full suction side):
// the configured continuous signal (afc_signal), or, with actuator.discrete, its discrete version by
// delta modulation (seed §5.4: levels -1, 0, +1 chosen on the standalone ROM at M = 0.45, alpha =
// 5 deg), times the discrete jets' strength, each level held over one tick of the modulator's clock
// (actuator.discrete_clock_deg). A jet switches over actuator.switch_deg from the tick on (at most one
// tick), as the square wave's do.
#include <vector>

#include "engine/actuators/afc_schedule.hpp"
#include "engine/config/case_config.hpp"

namespace rs::actuators {

class JetCommand {
 public:
  JetCommand() = default;                                  // zero everywhere
  explicit JetCommand(const ActuatorConfig& a) : a_(a) {}  // the continuous signal, whatever a.discrete
  // schedule: the ROM table the modulator's standalone ROM uses (only read with actuator.discrete).
  JetCommand(const CaseConfig& cfg, const AfcSchedule& schedule);

  double operator()(double psi) const;  // blade azimuth, rad, any value (periodic)
  bool discrete() const { return !levels_.empty(); }
  // Discrete: the level of each modulator sample from psi = 0 and the jets' strength.
  const std::vector<int>& levels() const { return levels_; }
  double strength() const { return strength_; }

 private:
  ActuatorConfig a_;
  std::vector<int> levels_;
  double strength_ = 0.0;
  double ramp_ = 1.0;  // the switching ramp in ticks: min(1, actuator.switch_deg / clock)
};

// The discrete jets' strength: actuator.discrete_strength, or, unset, the peak |u_cont| of the
// continuous signal over a revolution (0.1 deg samples), so the jets never blow harder than the
// continuous command does.
double discrete_jet_strength(const ActuatorConfig& a);

}  // namespace rs::actuators
