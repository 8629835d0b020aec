#pragma once
// Linear (Drees) inflow: the uniform momentum value lambda_0 tilted fore-aft and laterally,
//   lambda_i(r, psi) = lambda_0 (1 + kappa_x r cos psi + kappa_y r sin psi),
// with its exact azimuth rate. The disk mean (area-weighted) of the linear terms is zero, so the mean
// induced inflow equals the uniform value.
#include "engine/inflow/drees.hpp"
#include "engine/inflow/thrust_state.hpp"

namespace rs::inflow {

class LinearInflow final : public ThrustStateInflow {
 public:
  void update(const FlightState& flight, const double* state) override;
  void induced(double psi, std::span<const double> r, const InducedVelocity& out) const override;
  double lambda_mean() const override { return lambda_; }
  double lambda_induced_mean() const override { return lambda_0_; }
  const DreesCoefficients& coefficients() const { return drees_; }

 private:
  double lambda_ = 0.0;
  double lambda_0_ = 0.0;
  DreesCoefficients drees_;
};

}  // namespace rs::inflow
