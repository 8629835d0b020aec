#include "engine/actuators/afc_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/actuators/afc_signal.hpp"
#include "engine/actuators/microflap_model.hpp"

namespace rs::actuators {

ActuationSummary summarize_actuation(const CaseConfig& cfg) {
  ActuationSummary s;
  const ActuatorConfig& a = cfg.actuator;
  // 1/2 degree samples resolve the switches of a 12/rev square wave and the 2-5/rev harmonics.
  constexpr int kSamples = 720;
  if (a.kind == ActuatorKind::microflap) {
    if (microflap_is_zero(a)) return s;
    s.active = true;
    double delta = 0.0;
    for (int k = 0; k < kSamples; ++k) delta += microflap_command(a, 2.0 * std::numbers::pi * k / kSamples);
    s.mean_deflection = delta / kSamples;
    return s;
  }
  if (a.kind == ActuatorKind::none || afc_signal_is_zero(a)) return s;
  s.active = true;
  const double tip_mach = cfg.rotor.omega * cfg.rotor.radius / cfg.flight.speed_of_sound;
  double power = 0.0, cmu = 0.0, on = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double psi = 2.0 * std::numbers::pi * k / kSamples;
    const double u = afc_signal(a, psi);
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
