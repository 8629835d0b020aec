#include "engine/actuators/afc_signal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rs::actuators {

double afc_signal(const ActuatorConfig& a, double psi) {
  if (a.signal == ActuationSignal::square) {
    const double N = a.harmonic;
    const double c = std::cos(N * psi - a.phase_offset_deg * std::numbers::pi / 180.0);
    if (a.switch_deg <= 0.0) return c > 0.0 ? a.amplitude : (c < 0.0 ? -a.amplitude : 0.0);
    // Near a zero of cos(N psi - phase), cos ~ +-N dpsi: tanh(cos / w) with w = N * ramp / 2 rises
    // from -0.76 to +0.76 of the amplitude within the ramp of switch_deg around the switch.
    const double w = 0.5 * N * a.switch_deg * std::numbers::pi / 180.0;
    return a.amplitude * std::tanh(c / w);
  }
  const double uc[4] = {a.u2c, a.u3c, a.u4c, a.u5c}, us[4] = {a.u2s, a.u3s, a.u4s, a.u5s};
  double u = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double N = k + 2;
    u += uc[k] * std::cos(N * psi) + us[k] * std::sin(N * psi);
  }
  return std::clamp(u, -1.0, 1.0);
}

bool afc_signal_is_zero(const ActuatorConfig& a) {
  return a.kind == ActuatorKind::none || actuation_signal_is_zero(a);
}

double jet_momentum_coefficient(const ActuatorConfig& a, double mach, double u_cont) {
  const JetInputs j = jet_inputs(u_cont);
  const double u = std::max(j.ss, j.ps);
  const double r = a.cmu_mach / mach;
  return a.cmu_full * r * r * u * u;
}

double jet_power_kw(const ActuatorConfig& a, double u_cont) {
  const JetInputs j = jet_inputs(u_cont);
  const double u = std::max(j.ss, j.ps);
  return a.jet_power_full_kw * u * u * u;
}

}  // namespace rs::actuators
