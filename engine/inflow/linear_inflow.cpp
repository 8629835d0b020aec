#include "engine/inflow/linear_inflow.hpp"

#include <cmath>

#include "engine/inflow/momentum.hpp"
#include "engine/inflow/update_checks.hpp"

namespace rs::inflow {

void LinearInflow::update(const FlightState& f, const double* state) {
  check_update(f, state[0]);
  const MomentumSolution m = solve_momentum_inflow(f.mu, f.mu * std::tan(f.alpha_R), state[0]);
  lambda_ = m.lambda;
  lambda_0_ = m.lambda_induced;
  // The wake skew uses the total inflow (tan chi = mu / lambda).
  drees_ = drees_coefficients(f.mu, m.lambda);
}

void LinearInflow::induced(double psi, std::span<const double> r, const InducedVelocity& out) const {
  const double c = std::cos(psi), s = std::sin(psi);
  const double gx = lambda_0_ * drees_.kappa_x, gy = lambda_0_ * drees_.kappa_y;
  for (std::size_t i = 0; i < r.size(); ++i) {
    out.normal[i] = lambda_0_ * (1.0 + drees_.kappa_x * r[i] * c + drees_.kappa_y * r[i] * s);
    out.normal_rate[i] = r[i] * (gy * c - gx * s);
  }
}

}  // namespace rs::inflow
