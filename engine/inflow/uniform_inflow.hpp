#pragma once
// Uniform momentum inflow (Glauert): one lambda_i over the whole disk, from the thrust coefficient of
// the model's state.
#include "engine/inflow/thrust_state.hpp"

namespace rs::inflow {

class UniformInflow final : public ThrustStateInflow {
 public:
  void update(const FlightState& flight, const double* state) override;
  void induced(double psi, std::span<const double> r, const InducedVelocity& out) const override;
  double lambda_mean() const override { return lambda_; }
  double lambda_induced_mean() const override { return lambda_i_; }

 private:
  double lambda_ = 0.0;
  double lambda_i_ = 0.0;
};

}  // namespace rs::inflow
