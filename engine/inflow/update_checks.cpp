#include "engine/inflow/update_checks.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rs::inflow {

void check_update(const FlightState& f, double CT) {
  if (!std::isfinite(f.mu) || !std::isfinite(f.alpha_R) || !std::isfinite(CT)) {
    throw std::invalid_argument("inflow update: mu, alpha_R and CT must be finite");
  }
  if (f.mu < 0.0) throw std::invalid_argument("inflow update: advance ratio mu must be >= 0");
  if (std::abs(f.alpha_R) >= 0.5 * std::numbers::pi) {
    throw std::invalid_argument("inflow update: shaft tilt alpha_R must lie in (-pi/2, pi/2) rad");
  }
}

}  // namespace rs::inflow
