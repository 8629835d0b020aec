#include "sweeps/spec/sensitivity_points.hpp"

#include "engine/control/control_layout.hpp"

namespace rs::sweep {

control::FdOptions fd_options(const CaseConfig& cfg) {
  control::FdOptions o;
  o.stencil = cfg.control.fd_stencil == FdStencil::central ? control::FdStencil::Central
                                                           : control::FdStencil::Forward;
  o.steps = Eigen::VectorXd::Constant(1, cfg.control.fd_step);
  o.linearity_check = true;
  return o;
}

Eigen::VectorXd base_control(const CaseConfig& cfg) {
  const ActuatorConfig& a = cfg.actuator;
  Eigen::VectorXd u(control::kControlInputs);
  u << a.u2c, a.u2s, a.u3c, a.u3s, a.u4c, a.u4s, a.u5c, a.u5s;
  return u;
}

std::size_t sensitivity_runs(const CaseConfig& cfg) {
  return control::fd_points(base_control(cfg), fd_options(cfg)).size() - 1;
}

}  // namespace rs::sweep
