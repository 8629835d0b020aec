// The Goldfarb-Idnani dual active-set QP on problems whose solutions are known in closed form (clamping for
// a diagonal H under box constraints, projection on a half-space, a degenerate vertex), a random problem
// certified by its KKT conditions (sufficient for a convex QP), and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "engine/control/active_set_qp.hpp"

namespace {

using namespace rs::control;

TEST(ControlActiveSetQp, BoxConstraintsWithDiagonalHessianClamp) {
  // min sum 1/2 h_i x_i^2 + g_i x_i, lo_i <= x_i <= hi_i: x_i = clamp(-g_i / h_i, lo_i, hi_i).
  const int n = 6;
  Eigen::VectorXd h(n), g(n), lo(n), hi(n);
  h << 1.0, 2.0, 0.5, 4.0, 3.0, 1.5;
  g << -3.0, 1.0, 0.2, -8.0, 0.0, 4.0;
  lo << -1.0, -1.0, -1.0, -1.0, -1.0, -1.0;
  hi << 1.0, 1.0, 1.0, 1.5, 1.0, 1.0;
  Eigen::MatrixXd A(2 * n, n);
  Eigen::VectorXd b(2 * n);
  A << Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
  b << hi, -lo;
  const QpResult r = solve_qp(h.asDiagonal().toDenseMatrix(), g, A, b);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  for (int i = 0; i < n; ++i) EXPECT_NEAR(r.x(i), std::clamp(-g(i) / h(i), lo(i), hi(i)), 1e-14) << i;
  EXPECT_EQ(r.active.size(), 3u);  // x0 = 1, x3 = 1.5, x5 = -1
  // Multipliers of the clamped coordinates: lambda = |h_i x_i + g_i|.
  for (std::size_t k = 0; k < r.active.size(); ++k) {
    const int i = r.active[k] % n;
    EXPECT_NEAR(r.multipliers(static_cast<Eigen::Index>(k)), std::abs(h(i) * r.x(i) + g(i)), 1e-13);
  }
  EXPECT_LE(r.max_violation, 1e-14);
}

TEST(ControlActiveSetQp, ProjectionOnAHalfSpace) {
  // min 1/2 |x - c|^2 s.t. a^T x <= beta: x = c - (a^T c - beta) / |a|^2 a.
  Eigen::VectorXd c(3), a(3);
  c << 1.0, 2.0, 3.0;
  a << 1.0, -1.0, 2.0;
  const double beta = 0.5;
  const QpResult r =
      solve_qp(Eigen::MatrixXd::Identity(3, 3), -c, a.transpose(), Eigen::VectorXd::Constant(1, beta));
  ASSERT_EQ(r.status, QpStatus::Optimal);
  const Eigen::VectorXd ref = c - (a.dot(c) - beta) / a.squaredNorm() * a;
  EXPECT_LE((r.x - ref).norm(), 1e-14);
  EXPECT_NEAR(r.multipliers(0), (a.dot(c) - beta) / a.squaredNorm(), 1e-14);
}

TEST(ControlActiveSetQp, DegenerateVertexAndDuplicateRows) {
  // min 1/2 |x - (2,2)|^2 s.t. x1 <= 1, x2 <= 1, x1 + x2 <= 2, x1 <= 1 again: three constraints (four rows)
  // meet at the optimum (1, 1) with only two independent normals.
  Eigen::MatrixXd A(4, 2);
  A << 1, 0, 0, 1, 1, 1, 1, 0;
  Eigen::VectorXd b(4);
  b << 1, 1, 2, 1;
  Eigen::VectorXd g(2);
  g << -2, -2;
  const QpResult r = solve_qp(Eigen::MatrixXd::Identity(2, 2), g, A, b);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_NEAR(r.x(0), 1.0, 1e-14);
  EXPECT_NEAR(r.x(1), 1.0, 1e-14);
  EXPECT_LE(r.active.size(), 2u);
  // KKT: H x + g + A_act^T lambda = 0 with lambda >= 0.
  Eigen::VectorXd grad = r.x + g;
  for (std::size_t k = 0; k < r.active.size(); ++k)
    grad += r.multipliers(static_cast<Eigen::Index>(k)) * A.row(r.active[k]).transpose();
  EXPECT_LE(grad.norm(), 1e-14);
  EXPECT_GE(r.multipliers.minCoeff(), 0.0);
}

TEST(ControlActiveSetQp, RandomProblemSatisfiesKkt) {
  std::mt19937 rng(42);
  std::normal_distribution<double> nd(0.0, 1.0);
  const int n = 8, m = 200;
  Eigen::MatrixXd M(n, n), A(m, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = nd(rng);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = nd(rng);
  const Eigen::MatrixXd H = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd g(n), b(m);
  for (int i = 0; i < n; ++i) g(i) = 20.0 * nd(rng);           // unconstrained optimum far outside
  for (int i = 0; i < m; ++i) b(i) = 1.0 + std::abs(nd(rng));  // x = 0 feasible
  const QpResult r = solve_qp(H, g, A, b);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  ASSERT_FALSE(r.active.empty());
  EXPECT_LE(r.max_violation, 1e-12);
  EXPECT_GE(r.multipliers.minCoeff(), 0.0);
  Eigen::VectorXd grad = H * r.x + g;
  for (std::size_t k = 0; k < r.active.size(); ++k) {
    const int j = r.active[k];
    grad += r.multipliers(static_cast<Eigen::Index>(k)) * A.row(j).transpose();
    EXPECT_NEAR(A.row(j).dot(r.x), b(j), 1e-12 * b(j));  // complementarity
  }
  EXPECT_LE(grad.norm(), 1e-10 * g.norm());
}

TEST(ControlActiveSetQp, InfeasibleConstraintsAreReported) {
  // x <= 0 and x >= 1.
  Eigen::MatrixXd A(2, 1);
  A << 1, -1;
  Eigen::VectorXd b(2);
  b << 0, -1;
  const QpResult r = solve_qp(Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Zero(1), A, b);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_FALSE(r.message.empty());
  // A zero row with a negative bound: 0 <= -1.
  const QpResult z = solve_qp(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Zero(2),
                              Eigen::MatrixXd::Zero(1, 2), Eigen::VectorXd::Constant(1, -1.0));
  EXPECT_EQ(z.status, QpStatus::Infeasible);
}

TEST(ControlActiveSetQp, BadInputThrows) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(2);
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(2);
  Eigen::MatrixXd indefinite = I;
  indefinite(1, 1) = -1.0;
  EXPECT_THROW(solve_qp(indefinite, g, A, b), std::invalid_argument);
  Eigen::MatrixXd singular = I;
  singular(1, 1) = 0.0;
  EXPECT_THROW(solve_qp(singular, g, A, b), std::invalid_argument);
  Eigen::MatrixXd asym = I;
  asym(0, 1) = 0.5;
  EXPECT_THROW(solve_qp(asym, g, A, b), std::invalid_argument);
  EXPECT_THROW(solve_qp(I, Eigen::VectorXd::Zero(3), A, b), std::invalid_argument);
  EXPECT_THROW(solve_qp(I, g, A, Eigen::VectorXd::Ones(3)), std::invalid_argument);
  Eigen::VectorXd nan_b = b;
  nan_b(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solve_qp(I, g, A, nan_b), std::invalid_argument);
}

}  // namespace
