#include "engine/control/rls_sensitivity.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace rs::control {

RlsSensitivity::RlsSensitivity(Eigen::MatrixXd T0, double p0, double lambda)
    : T_(std::move(T0)), lambda_(lambda) {
  if (T_.size() == 0 || !T_.allFinite()) throw std::invalid_argument("RLS: T0 must be non-empty and finite");
  if (!(p0 > 0.0) || !std::isfinite(p0)) throw std::invalid_argument("RLS: p0 must be finite and > 0");
  if (!(lambda > 0.0 && lambda <= 1.0))
    throw std::invalid_argument("RLS: the forgetting factor must be in (0, 1]");
  P_ = p0 * Eigen::MatrixXd::Identity(T_.cols(), T_.cols());
}

bool RlsSensitivity::update(const Eigen::VectorXd& dz, const Eigen::VectorXd& du) {
  if (dz.size() != T_.rows() || du.size() != T_.cols())
    throw std::invalid_argument("RLS: dz must have T.rows() entries and du T.cols()");
  if (!dz.allFinite() || !du.allFinite()) throw std::invalid_argument("RLS: dz and du must be finite");
  const Eigen::VectorXd Pu = P_ * du;
  const double info = du.dot(Pu);
  if (!(info > 1e-14 * lambda_)) return false;
  const Eigen::VectorXd K = Pu / (lambda_ + info);
  T_ += (dz - T_ * du) * K.transpose();
  P_ = (P_ - K * Pu.transpose()) / lambda_;
  P_ = 0.5 * (P_ + P_.transpose());  // keep it symmetric against round-off
  ++updates_;
  return true;
}

}  // namespace rs::control
