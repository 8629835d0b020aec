#include "engine/actuators/actuator_evaluator.hpp"

namespace rs::actuators {

void ActuatorEvaluator::evaluate(double psi, const double* U, const double* mach, const double* alpha,
                                 const double* x, double* xdot) {
  afc_.evaluate(psi, U, mach, alpha, x, xdot);
  flap_.evaluate(psi, U, mach, x, xdot);
}

void ActuatorEvaluator::add_increments(const double* rlm, double* cl, double* cm, double* cd) const {
  afc_.add_increments(rlm, cl, cm, cd);
  flap_.add_increments(rlm, cl, cm, cd);
}

void ActuatorEvaluator::initial_state(double psi, const double* U, const double* mach, const double* alpha,
                                      double* x) {
  afc_.initial_state(psi, U, mach, alpha, x);
  flap_.initial_state(psi, x);
}

}  // namespace rs::actuators
