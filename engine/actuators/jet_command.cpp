#include "engine/actuators/jet_command.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/actuators/afc_signal.hpp"
#include "engine/actuators/delta_modulation.hpp"

namespace rs::actuators {

double discrete_jet_strength(const ActuatorConfig& a) {
  if (a.discrete_strength) return *a.discrete_strength;
  constexpr int kSamples = 3600;
  double peak = 0.0;
  for (int k = 0; k < kSamples; ++k)
    peak = std::max(peak, std::abs(afc_signal(a, 2.0 * std::numbers::pi * k / kSamples)));
  return peak;
}

JetCommand::JetCommand(const CaseConfig& cfg, const AfcSchedule& schedule) : a_(cfg.actuator) {
  if (!a_.discrete) return;
  DeltaModulationOptions opt;
  opt.strength = discrete_jet_strength(a_);
  opt.mach = a_.discrete_mach;
  opt.alpha_deg = a_.discrete_alpha_deg;
  opt.samples_per_rev = std::max(1, static_cast<int>(std::lround(360.0 / a_.discrete_clock_deg)));
  strength_ = opt.strength;
  levels_ = delta_modulate(cfg, schedule, opt).level;
  ramp_ = a_.switch_deg > 0.0 ? std::min(1.0, a_.switch_deg / a_.discrete_clock_deg) : 1e-9;
}

double JetCommand::operator()(double psi) const {
  if (a_.kind == ActuatorKind::none) return 0.0;
  if (levels_.empty()) return afc_signal(a_, psi);
  const double turns = psi / (2.0 * std::numbers::pi);
  const double frac = turns - std::floor(turns);
  const auto n = levels_.size();
  const double pos = frac * static_cast<double>(n);  // ticks since psi = 0
  const auto k = std::min(static_cast<std::size_t>(pos), n - 1);
  const double to = levels_[k], from = levels_[(k + n - 1) % n];
  // Over the first ramp_ of tick k the jets move from the previous level to this one (smoothstep,
  // continuous in value and slope): a valve's switching time, and what lets the integrator take the
  // same steps through every switch, so the response is periodic (ideal jumps left noise of ~1e-3
  // in the revolution-to-revolution change of the hub loads at a 1 deg clock).
  const double t = std::min(1.0, (pos - static_cast<double>(k)) / ramp_);
  const double w = t * t * (3.0 - 2.0 * t);
  return strength_ * (from + (to - from) * w);
}

}  // namespace rs::actuators
