// Classical HHC (seed 5.7, 5.9) on a synthetic linear plant z = z0 + T u. References, computed without the
// normal equations the code solves: the least-squares solution of the stacked system
// [Q^{1/2} T; R^{1/2}] u = -[Q^{1/2} (z_k - T u_k); 0] by Eigen's JacobiSVD (minimum-norm when
// rank-deficient), which minimises J exactly.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>
#include <stdexcept>

#include "engine/control/control_layout.hpp"
#include "engine/control/hhc_classical.hpp"

namespace {

using rs::control::hhc_optimal_control;
using rs::control::HhcWeights;

Eigen::MatrixXd random_matrix(std::mt19937& rng, int r, int c) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = n(rng);
  return M;
}

Eigen::VectorXd svd_reference(const Eigen::MatrixXd& T, const Eigen::VectorXd& zd,
                              const Eigen::VectorXd& q_diag, const Eigen::VectorXd& r_diag) {
  const Eigen::Index nz = T.rows(), nu = T.cols();
  Eigen::MatrixXd A(nz + nu, nu);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nz + nu);
  A.topRows(nz) = q_diag.cwiseSqrt().asDiagonal() * T;
  A.bottomRows(nu) = r_diag.cwiseSqrt().asDiagonal();
  rhs.head(nz) = -(q_diag.cwiseSqrt().asDiagonal() * zd);
  return A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(rhs);
}

TEST(ControlHhcClassical, ReachesTheLeastSquaresOptimumInOneUpdate) {
  std::mt19937 rng(20240501);
  const Eigen::MatrixXd T = random_matrix(rng, rs::control::kHubOutputs, rs::control::kControlInputs);
  const Eigen::VectorXd z0 = random_matrix(rng, 12, 1);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(8);
  const auto plant = [&](const Eigen::VectorXd& u) -> Eigen::VectorXd { return z0 + T * u; };

  const Eigen::VectorXd ref = svd_reference(T, z0, Eigen::VectorXd::Ones(12), Eigen::VectorXd::Zero(8));
  const auto s1 = hhc_optimal_control(T, plant(u0), u0);  // 5.7
  EXPECT_FALSE(s1.rank_deficient);
  EXPECT_LE((s1.u - ref).norm(), 1e-12 * ref.norm());
  EXPECT_NEAR(s1.J, (plant(ref)).squaredNorm(), 1e-12 * z0.squaredNorm());
  EXPECT_LT(s1.J, z0.squaredNorm());

  // The recursive form 5.9 about the new point keeps the control: one-step convergence (seed after 5.9).
  const auto s2 = hhc_optimal_control(T, plant(s1.u), s1.u);
  EXPECT_LE((s2.u - s1.u).norm(), 1e-12 * ref.norm());
  // About any other point of the same linear plant: the same optimum.
  const Eigen::VectorXd u_other = random_matrix(rng, 8, 1);
  EXPECT_LE((hhc_optimal_control(T, plant(u_other), u_other).u - ref).norm(), 1e-12 * ref.norm());
}

TEST(ControlHhcClassical, WeightedWithControlPenaltyMatchesTheClosedForm) {
  std::mt19937 rng(7);
  const Eigen::MatrixXd T = random_matrix(rng, 12, 8);
  const Eigen::VectorXd z0 = random_matrix(rng, 12, 1);
  Eigen::VectorXd q(12), r(8);
  for (int i = 0; i < 12; ++i) q(i) = 0.5 + 0.1 * i;
  for (int i = 0; i < 8; ++i) r(i) = 0.2 + 0.05 * i;
  HhcWeights w{q.asDiagonal().toDenseMatrix(), r.asDiagonal().toDenseMatrix()};
  const Eigen::VectorXd uk = random_matrix(rng, 8, 1);
  const Eigen::VectorXd zk = z0 + T * uk;
  const auto s = hhc_optimal_control(T, zk, uk, w);
  const Eigen::VectorXd ref = svd_reference(T, z0, q, r);  // R penalises the absolute u (5.7)
  EXPECT_LE((s.u - ref).norm(), 1e-12 * ref.norm());
  // dJ/du = 2 (T^T Q z + R u) = 0 at the optimum (5.6).
  const Eigen::VectorXd grad = T.transpose() * (q.asDiagonal() * s.z) + r.asDiagonal() * s.u;
  EXPECT_LE(grad.norm(), 1e-12 * (T.norm() * z0.norm()));
  // The penalty shrinks the control compared with R = 0.
  EXPECT_LT(s.u.norm(), hhc_optimal_control(T, zk, uk, HhcWeights{w.Q, {}}).u.norm());
}

TEST(ControlHhcClassical, RankDeficientTakesTheMinimumNormOptimum) {
  std::mt19937 rng(11);
  Eigen::MatrixXd T = random_matrix(rng, 12, 8);
  T.col(5) = T.col(4);  // u4c and u4s act identically: a line of optimal controls
  const Eigen::VectorXd z0 = random_matrix(rng, 12, 1);
  const auto s = hhc_optimal_control(T, z0, Eigen::VectorXd::Zero(8));
  EXPECT_TRUE(s.rank_deficient);
  EXPECT_EQ(s.rank, 7);
  const Eigen::VectorXd ref = svd_reference(T, z0, Eigen::VectorXd::Ones(12), Eigen::VectorXd::Zero(8));
  EXPECT_LE((s.u - ref).norm(), 1e-9 * ref.norm());
  EXPECT_NEAR(s.u(4), s.u(5), 1e-9 * ref.norm());  // minimum norm splits the work equally
}

TEST(ControlHhcClassical, BadInputThrows) {
  const Eigen::MatrixXd T = Eigen::MatrixXd::Identity(4, 2);
  EXPECT_THROW(hhc_optimal_control(T, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
  EXPECT_THROW(hhc_optimal_control(T, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(4, 4);
  Q(0, 1) = 1.0;
  EXPECT_THROW(hhc_optimal_control(T, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(2), HhcWeights{Q, {}}),
               std::invalid_argument);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(4);
  z(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(hhc_optimal_control(T, z, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
