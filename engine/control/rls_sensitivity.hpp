#pragma once
// Recursive least-squares identification of the sensitivity matrix T (seed §5.1.2, eqs. 5.10-5.14).
//
// Measured increments between control updates, dz_k = z_k - z_{k-1} and du_k = u_k - u_{k-1} (5.10-5.11,
// lost from the text; reconstructed from 5.12), obey dZ_k = T dU_k (5.12) with dZ_k, dU_k the increments
// stacked as columns. The batch least-squares estimate is T_LS = dZ dU^T P with P = (dU dU^T)^{-1}
// (5.13-5.14). Its recursive form, one increment at a time with a forgetting factor lambda in (0, 1]:
//   K = P du / (lambda + du^T P du),   T <- T + (dz - T du) K^T,   P <- (P - K du^T P) / lambda.
// Every output row shares the regressor du, so one P (nu x nu) serves all rows.
//
// Initialisation (the seed gives none): T_0 from the off-line identification and P_0 = p0 I. With lambda = 1
// the recursion minimises sum |dz_i - T du_i|^2 + |T - T_0|_F^2 / p0 exactly, i.e. 5.14 regularised towards
// T_0 with weight 1/p0 (p0 in 1/u^2: large p0 trusts the measurements, small p0 the prior). lambda < 1
// discounts older increments (and the prior) by lambda per update; lambda = 1 is the seed's 5.13.
//
// An increment with du^T P du <= 1e-14 lambda carries no information and is skipped (with lambda < 1 it
// would only inflate P: covariance wind-up).
#include <Eigen/Core>

namespace rs::control {

class RlsSensitivity {
 public:
  // Throws std::invalid_argument for an empty or non-finite T0, p0 <= 0 or lambda outside (0, 1].
  RlsSensitivity(Eigen::MatrixXd T0, double p0, double lambda = 1.0);

  // Returns false (and changes nothing) when the increment is skipped. Throws on wrong sizes / non-finite.
  bool update(const Eigen::VectorXd& dz, const Eigen::VectorXd& du);

  const Eigen::MatrixXd& T() const { return T_; }
  const Eigen::MatrixXd& P() const { return P_; }
  int updates() const { return updates_; }

 private:
  Eigen::MatrixXd T_, P_;
  double lambda_;
  int updates_ = 0;
};

}  // namespace rs::control
