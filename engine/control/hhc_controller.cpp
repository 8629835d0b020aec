#include "engine/control/hhc_controller.hpp"

#include <stdexcept>
#include <utility>

namespace rs::control {

HhcController::HhcController(Eigen::MatrixXd T0, HhcOptions options)
    : T_(std::move(T0)), version_(options.version), opt_(std::move(options)) {
  if (T_.size() == 0 || !T_.allFinite()) throw std::invalid_argument("HHC: T0 must be non-empty and finite");
  if (opt_.probe_updates < 0 || !(opt_.probe_amplitude >= 0.0))
    throw std::invalid_argument("HHC: probe_updates and probe_amplitude must be >= 0");
  if (opt_.limit) {
    check_limit(*opt_.limit);
    if (T_.cols() != 2 * static_cast<Eigen::Index>(opt_.limit->harmonics.size()))
      throw std::invalid_argument("HHC: T's columns do not match the limit's harmonics");
  }
  if (version_ == HhcVersion::Adaptive) rls_.emplace(T_, opt_.rls_p0, opt_.rls_forgetting);
}

HhcStep HhcController::step(const Eigen::VectorXd& u_applied, const Eigen::VectorXd& z_measured) {
  if (u_applied.size() != T_.cols() || z_measured.size() != T_.rows())
    throw std::invalid_argument("HHC: u and z must match T's columns and rows");
  HhcStep out;
  if (updates_ == 0) {
    u0_ = u_applied;
    z0_ = z_measured;
  } else {
    if (rls_) out.rls_updated = rls_->update(z_measured - z_prev_, u_applied - u_prev_);  // 5.10-5.14
  }
  u_prev_ = u_applied;
  z_prev_ = z_measured;

  const Eigen::MatrixXd& T = this->T();
  const bool baseline = opt_.linearisation == Linearisation::Baseline;
  const Eigen::VectorXd& zk = baseline ? z0_ : z_measured;
  const Eigen::VectorXd& uk = baseline ? u0_ : u_applied;
  if (opt_.limit) {
    const SaturatedSolution s =
        saturated_optimal_control(T, zk, uk, *opt_.limit, opt_.weights, opt_.saturation);
    out.u = s.u;
    out.z_predicted = s.z;
    out.J_predicted = s.J;
    out.saturated = s.saturated;
    out.status = s.status;
  } else {
    const HhcSolution s = hhc_optimal_control(T, zk, uk, opt_.weights);  // 5.7 / 5.9 / 5.15
    out.u = s.u;
    out.z_predicted = s.z;
    out.J_predicted = s.J;
  }
  if (updates_ < opt_.probe_updates && opt_.probe_amplitude > 0.0)
    out.u(updates_ % out.u.size()) += opt_.probe_amplitude;
  last_change_ = out.u - u_applied;
  ++updates_;
  return out;
}

bool HhcController::converged(double du_tol) const {
  return last_change_.size() > 0 && last_change_.lpNorm<Eigen::Infinity>() <= du_tol;
}

}  // namespace rs::control
