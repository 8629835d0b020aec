#include "engine/control/jet_power.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rs::control {

double afc_amplitude_limit(double power_limit_kw, double full_power_kw) {
  if (!std::isfinite(power_limit_kw) || power_limit_kw < 0.0)
    throw std::invalid_argument("afc_amplitude_limit: the jet-power limit must be finite and >= 0 kW");
  if (!std::isfinite(full_power_kw) || full_power_kw <= 0.0)
    throw std::invalid_argument("afc_amplitude_limit: the full-strength jet power must be finite and > 0 kW");
  return std::min(1.0, std::cbrt(power_limit_kw / full_power_kw));
}

double jet_power_kw(double u, double full_power_kw) {
  const double a = std::abs(u);
  return full_power_kw * a * a * a;
}

JetPower harmonic_jet_power(const HarmonicLimit& limit, const Eigen::VectorXd& u, int points,
                            double full_power_kw) {
  if (points <= 0) throw std::invalid_argument("harmonic_jet_power: points must be > 0");
  JetPower p;
  double sum = 0.0;
  for (int i = 0; i < points; ++i) {
    const double w =
        jet_power_kw(harmonic_signal(limit, u, 2.0 * std::numbers::pi * i / points), full_power_kw);
    p.peak_kw = std::max(p.peak_kw, w);
    sum += w;
  }
  p.mean_kw = sum / points;
  return p;
}

}  // namespace rs::control
