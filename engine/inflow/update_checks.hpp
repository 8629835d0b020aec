#pragma once
#include "engine/inflow/inflow.hpp"

namespace rs::inflow {

// Throws std::invalid_argument unless mu, alpha_R, C_T are finite, mu >= 0 and |alpha_R| < pi/2.
void check_update(const FlightState& flight, double CT);

}  // namespace rs::inflow
