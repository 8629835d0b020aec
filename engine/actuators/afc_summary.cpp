#include "engine/actuators/afc_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/actuators/afc_signal.hpp"
#include "engine/actuators/microflap_model.hpp"

namespace rs::actuators {

ActuationSummary summarize_actuation(const CaseConfig& cfg) {
  const ActuatorConfig& a = cfg.actuator;
  if (a.kind == ActuatorKind::afc && a.discrete && !afc_signal_is_zero(a))
    return summarize_actuation(cfg, JetCommand(cfg, AfcSchedule::load(a.afc_table)));
  return summarize_actuation(cfg, JetCommand(a));
}

ActuationSummary summarize_actuation(const CaseConfig& cfg, const JetCommand& command) {
  ActuationSummary s;
  const ActuatorConfig& a = cfg.actuator;
  // 1/2 degree samples resolve the switches of a 12/rev square wave and the 2-5/rev harmonics; the
  // discrete jets' levels need their own clock.
  if (a.kind == ActuatorKind::microflap) {
    constexpr int kFlapSamples = 720;
    if (microflap_is_zero(a)) return s;
    s.active = true;
    double delta = 0.0;
    for (int k = 0; k < kFlapSamples; ++k)
      delta += microflap_command(a, 2.0 * std::numbers::pi * k / kFlapSamples);
    s.mean_deflection = delta / kFlapSamples;
    return s;
  }
  if (a.kind == ActuatorKind::none || afc_signal_is_zero(a)) return s;
  s.active = true;
  const int kSamples = command.discrete() ? static_cast<int>(command.levels().size()) : 720;
  const double tip_mach = cfg.rotor.omega * cfg.rotor.radius / cfg.flight.speed_of_sound;
  double power = 0.0, cmu = 0.0, on = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double psi = 2.0 * std::numbers::pi * k / kSamples;
    const double u = command(psi + 1e-9);  // inside sample k, not on its edge
    // Local Mach number at the segment centre; floored where the section barely moves (the retreating
    // side at high mu), where C_mu at a fixed jet velocity is unbounded and meaningless.
    const double mach = std::max(tip_mach * (a.segment_center + cfg.flight.mu * std::sin(psi)), 0.05);
    power += jet_power_kw(a, u);
    cmu += jet_momentum_coefficient(a, mach, u);
    const JetInputs j = jet_inputs(u);
    on += (j.ss > 0.0 || j.ps > 0.0) ? 1.0 : 0.0;
  }
  s.jet_power_kw = cfg.rotor.blades * power / kSamples;
  s.cmu_avg = cmu / kSamples;
  s.duty = on / kSamples;
  return s;
}

}  // namespace rs::actuators
