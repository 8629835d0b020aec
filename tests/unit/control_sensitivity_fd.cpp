// Finite-difference sensitivity matrices on a known quadratic response
//   z_k(u) = z0_k + T_k. u + 1/2 u^T S_k u     (S_k symmetric)
// whose Jacobian at u0 is J_kj = T_kj + (S_k u0)_j: central differences are exact to round-off (no third
// derivative), forward differences are off by exactly h_j/2 (S_k)_jj. And the 2 x 2 block determinants of
// seed 6.6-6.7 on a T built from blocks with known determinants.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "engine/control/sensitivity_fd.hpp"

namespace {

using namespace rs::control;

struct Quadratic {
  Eigen::VectorXd z0;
  Eigen::MatrixXd T;
  std::vector<Eigen::MatrixXd> S;
  Eigen::VectorXd operator()(const Eigen::VectorXd& u) const {
    Eigen::VectorXd z = z0 + T * u;
    for (std::size_t k = 0; k < S.size(); ++k) z(static_cast<Eigen::Index>(k)) += 0.5 * u.dot(S[k] * u);
    return z;
  }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& u) const {
    Eigen::MatrixXd J = T;
    for (std::size_t k = 0; k < S.size(); ++k) J.row(static_cast<Eigen::Index>(k)) += (S[k] * u).transpose();
    return J;
  }
};

Quadratic make_quadratic(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quadratic q{Eigen::VectorXd(12), Eigen::MatrixXd(12, 8), {}};
  for (int i = 0; i < 12; ++i) {
    q.z0(i) = n(rng);
    for (int j = 0; j < 8; ++j) q.T(i, j) = n(rng);
    Eigen::MatrixXd M(8, 8);
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b) M(a, b) = n(rng);
    q.S.push_back(M + M.transpose());
  }
  return q;
}

Eigen::VectorXd steps() {
  Eigen::VectorXd h(8);
  for (int j = 0; j < 8; ++j) h(j) = 0.05 * (j + 1);
  return h;
}

TEST(ControlSensitivityFd, CentralDifferencesOfAQuadraticAreExact) {
  std::mt19937 rng(1);
  const Quadratic q = make_quadratic(rng);
  Eigen::VectorXd u0(8);
  u0 << 0.1, -0.2, 0.3, 0.0, 0.05, -0.1, 0.2, 0.15;
  FdOptions opt;
  opt.steps = steps();
  const FdSensitivity r = fd_sensitivity(q, u0, opt);
  EXPECT_EQ(r.evaluations, 17);
  // Round-off: ~ eps |z| / h ~ 1e-14.
  EXPECT_LE((r.T - q.jacobian(u0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((r.z0 - q(u0)).norm(), 0.0);
  // Linearity: |D_fwd - D_cen| / |D_cen| with D_fwd - D_cen = h_j/2 (S_k)_jj.
  for (int j = 0; j < 8; ++j) {
    Eigen::VectorXd d(12);
    for (int k = 0; k < 12; ++k) d(k) = 0.5 * opt.steps(j) * q.S[k](j, j);
    EXPECT_NEAR(r.linearity(j), d.norm() / q.jacobian(u0).col(j).norm(), 1e-10) << j;
  }
}

TEST(ControlSensitivityFd, ForwardDifferencesCarryTheSecondDerivativeTerm) {
  std::mt19937 rng(2);
  const Quadratic q = make_quadratic(rng);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(8);
  FdOptions opt;
  opt.stencil = FdStencil::Forward;
  opt.steps = steps();
  const FdSensitivity r = fd_sensitivity(q, u0, opt);
  EXPECT_EQ(r.evaluations, 17);  // with the half steps of the linearity check
  const Eigen::MatrixXd J = q.jacobian(u0);
  for (int j = 0; j < 8; ++j) {
    Eigen::VectorXd d(12);
    for (int k = 0; k < 12; ++k) d(k) = 0.5 * opt.steps(j) * q.S[k](j, j);
    EXPECT_LE((r.T.col(j) - J.col(j) - d).cwiseAbs().maxCoeff(), 1e-12) << j;
    // D_h - D_{h/2} = h/4 (S_k)_jj.
    EXPECT_NEAR(r.linearity(j), 0.5 * d.norm() / r.T.col(j).norm(), 1e-10) << j;
  }
  opt.linearity_check = false;
  EXPECT_EQ(fd_points(u0, opt).size(), 9u);
  EXPECT_EQ(fd_sensitivity(q, u0, opt).linearity.size(), 0);
}

TEST(ControlSensitivityFd, LinearResponseHasZeroLinearityDiagnostic) {
  std::mt19937 rng(3);
  Quadratic q = make_quadratic(rng);
  q.S.clear();
  const FdSensitivity r = fd_sensitivity(q, Eigen::VectorXd::Zero(8));
  EXPECT_LE(r.linearity.maxCoeff(), 1e-13);
  EXPECT_LE((r.T - q.T).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(ControlSensitivityFd, BadInputThrows) {
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(8);
  FdOptions opt;
  opt.steps = Eigen::VectorXd::Constant(3, 0.1);
  EXPECT_THROW(fd_points(u0, opt), std::invalid_argument);
  opt.steps = Eigen::VectorXd::Constant(1, 0.0);
  EXPECT_THROW(fd_points(u0, opt), std::invalid_argument);
  EXPECT_THROW(fd_assemble(u0, FdOptions{}, std::vector<Eigen::VectorXd>(5, Eigen::VectorXd::Zero(12))),
               std::invalid_argument);
}

TEST(ControlSensitivityFd, BlockDeterminantsFollowSeed66) {
  // Block (harmonic h, component c) = rows 2c..2c+1, columns 2h..2h+1 of T. Make it a gain-and-phase block
  // r [cos a, -sin a; sin a, cos a] (amplitude gain r, phase a) with r^2 = 10 h + c + 1: det = r^2,
  // "a measure of the sensitivity between one input harmonic and the magnitude of one hub load" (seed §6.4).
  Eigen::MatrixXd T(12, 8);
  for (int h = 0; h < 4; ++h)
    for (int c = 0; c < 6; ++c) {
      const double r = std::sqrt(10.0 * h + c + 1.0), a = 0.3 * h - 0.2 * c;
      T.block(2 * c, 2 * h, 2, 2) << r * std::cos(a), -r * std::sin(a), r * std::sin(a), r * std::cos(a);
    }
  const Eigen::MatrixXd d = block_determinants(T);
  ASSERT_EQ(d.rows(), 4);
  ASSERT_EQ(d.cols(), 6);
  for (int h = 0; h < 4; ++h)
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(d(h, c), 10.0 * h + c + 1.0, 1e-12) << h << " " << c;
  // A block that maps cos to sin only has determinant -(product).
  T.block(0, 0, 2, 2) << 0.0, 2.0, 3.0, 0.0;
  EXPECT_DOUBLE_EQ(block_determinants(T)(0, 0), -6.0);
  EXPECT_THROW(block_determinants(Eigen::MatrixXd::Zero(3, 8)), std::invalid_argument);
}

}  // namespace
