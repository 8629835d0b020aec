#include "engine/inflow/uniform_inflow.hpp"

#include <algorithm>
#include <cmath>

#include "engine/inflow/momentum.hpp"
#include "engine/inflow/update_checks.hpp"

namespace rs::inflow {

void UniformInflow::update(const FlightState& f, const double* state) {
  check_update(f, state[0]);
  const MomentumSolution m = solve_momentum_inflow(f.mu, f.mu * std::tan(f.alpha_R), state[0]);
  lambda_ = m.lambda;
  lambda_i_ = m.lambda_induced;
}

void UniformInflow::induced(double /*psi*/, std::span<const double> r, const InducedVelocity& out) const {
  std::fill_n(out.normal, r.size(), lambda_i_);
  std::fill_n(out.normal_rate, r.size(), 0.0);
}

}  // namespace rs::inflow
