#pragma once
// What a sensitivity study runs per point (docs/sweep-spec.md "Sensitivity studies"): the finite-
// difference points of engine/control about the point's base control, from its configuration. The
// plan counts them; the runner runs them.
#include <Eigen/Core>
#include <cstddef>

#include "engine/config/case_config.hpp"
#include "engine/control/sensitivity_fd.hpp"

namespace rs::sweep {

// control.fd_stencil and control.fd_step (the same step for every input); forward differences run
// the half steps too, for the linearity diagnostic (central has it from its own runs).
control::FdOptions fd_options(const CaseConfig& cfg);
// The base control u0: actuator.u2c ... u5s (seed 5.24 order).
Eigen::VectorXd base_control(const CaseConfig& cfg);
// Perturbed runs per point: the finite-difference points but the first (u0, the trimmed point).
std::size_t sensitivity_runs(const CaseConfig& cfg);

}  // namespace rs::sweep
