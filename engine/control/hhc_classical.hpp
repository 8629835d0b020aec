#pragma once
// Classical higher-harmonic control (seed §5.1.1, eqs. 5.1-5.9).
//
// The plant is linear about a point (z_k, u_k) (seed 5.4, 5.8):  z = z_k + T (u - u_k),
// and the objective is (seed 5.5, lost from the text; the standard HHC form of its Ref. [132], with Q_z
// of §5.3 and R of issue 5)
//   J(z, u) = z^T Q z + u^T R u,                 Q = Q_z (default I), R (default 0).
// Note that R weighs the *absolute* control u, not the increment: that is what makes 5.7 read
//   u_opt = -(T^T Q T + R)^{-1} T^T Q (z_0 - T u_0)                                          (5.7)
// i.e. the global form: the optimum itself, not a step. Its recursive form (5.9) is the same law with
// (z_0, u_0) replaced by the latest measurement (z_k, u_k); on a linear plant with the true T both give
// the same u_opt, so classical HHC converges in one update (seed, after 5.9). hhc_optimal_control is
// that law with the linearisation point passed in.
//
// Solving: H = T^T Q T + R is symmetric positive semi-definite. It is factorised by LDLT; when LDLT's
// reciprocal condition estimate is below rcond_min (H singular or nearly so: T rank-deficient and R = 0),
// the minimum-norm solution of H u = -T^T Q (z_k - T u_k) is taken instead (complete orthogonal
// decomposition), i.e. of all the controls that minimise J, the smallest; the result says so.
#include <Eigen/Core>

namespace rs::control {

struct HhcWeights {
  Eigen::MatrixXd Q;  // nz x nz, symmetric positive semi-definite; empty = identity (seed §5.3: Q_z = I)
  Eigen::MatrixXd R;  // nu x nu, symmetric positive semi-definite; empty = zero
};

// The quadratic J(u) = u^T H u + 2 g^T u + c of the linear model about (z_k, u_k):
//   H = T^T Q T + R,  g = T^T Q (z_k - T u_k),  c = (z_k - T u_k)^T Q (z_k - T u_k).
struct HhcQuadratic {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  double c = 0.0;
};

struct HhcSolution {
  Eigen::VectorXd u;            // the optimal control (absolute, seed 5.7 / 5.9)
  Eigen::VectorXd z;            // the model's prediction z_k + T (u - u_k)
  double J = 0.0;               // J(z, u) predicted
  bool rank_deficient = false;  // the minimum-norm branch was taken
  int rank = 0;                 // numerical rank of H
};

inline constexpr double kHhcRcondMin = 1e-12;

// Throws std::invalid_argument on mismatched sizes, non-finite entries, or Q / R that are not symmetric.
HhcQuadratic hhc_quadratic(const Eigen::MatrixXd& T, const Eigen::VectorXd& z_k, const Eigen::VectorXd& u_k,
                           const HhcWeights& w = {});

HhcSolution hhc_optimal_control(const Eigen::MatrixXd& T, const Eigen::VectorXd& z_k,
                                const Eigen::VectorXd& u_k, const HhcWeights& w = {},
                                double rcond_min = kHhcRcondMin);

// J = z^T Q z + u^T R u with the defaults of HhcWeights.
double hhc_objective(const Eigen::VectorXd& z, const Eigen::VectorXd& u, const HhcWeights& w = {});

}  // namespace rs::control
