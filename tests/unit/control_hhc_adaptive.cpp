// Adaptive HHC (seed 5.10-5.15): the RLS estimate against the batch regularised least squares it must equal,
// and the closed loop on a synthetic linear plant z = z0 + T u started from a wrong T. The optimum of
// reference is the least-squares solution of T u = -z0 by JacobiSVD.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <random>
#include <stdexcept>

#include "engine/control/hhc_controller.hpp"
#include "engine/control/rls_sensitivity.hpp"

namespace {

using namespace rs::control;

Eigen::MatrixXd random_matrix(std::mt19937& rng, int r, int c, double sd = 1.0) {
  std::normal_distribution<double> n(0.0, sd);
  Eigen::MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = n(rng);
  return M;
}

TEST(ControlRlsSensitivity, EqualsBatchRegularisedLeastSquares) {
  // With lambda = 1 and P_0 = p0 I the recursion is exactly
  //   T = (dZ dU^T + T0 / p0) (dU dU^T + I / p0)^{-1}     (5.13-5.14 with the prior).
  std::mt19937 rng(3);
  const Eigen::MatrixXd T = random_matrix(rng, 12, 8), T0 = random_matrix(rng, 12, 8);
  const double p0 = 2.0;
  RlsSensitivity rls(T0, p0);
  const int k = 11;
  const Eigen::MatrixXd dU = random_matrix(rng, 8, k, 0.3);
  const Eigen::MatrixXd dZ = T * dU + random_matrix(rng, 12, k, 0.01);  // noisy: not an exact fit
  for (int i = 0; i < k; ++i) ASSERT_TRUE(rls.update(dZ.col(i), dU.col(i)));
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(8, 8);
  const Eigen::MatrixXd P = (dU * dU.transpose() + I / p0).inverse();
  const Eigen::MatrixXd ref = (dZ * dU.transpose() + T0 / p0) * P;
  EXPECT_LE((rls.T() - ref).norm(), 1e-12 * ref.norm());
  EXPECT_LE((rls.P() - P).norm(), 1e-12 * P.norm());
  EXPECT_EQ(rls.updates(), k);
  // No information, no change.
  EXPECT_FALSE(rls.update(Eigen::VectorXd::Zero(12), Eigen::VectorXd::Zero(8)));
  EXPECT_THROW(RlsSensitivity(T0, 1.0, 1.5), std::invalid_argument);
  EXPECT_THROW(RlsSensitivity(T0, 0.0), std::invalid_argument);
}

struct Plant {
  Eigen::MatrixXd T;
  Eigen::VectorXd z0;
  Eigen::VectorXd operator()(const Eigen::VectorXd& u) const { return z0 + T * u; }
  Eigen::VectorXd optimum() const {
    return T.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(-z0);
  }
};

Plant make_plant(std::mt19937& rng) {
  return {random_matrix(rng, 12, 8), random_matrix(rng, 12, 1)};
}

TEST(ControlHhcController, ClassicalWithTheTrueTConvergesInOneUpdate) {
  std::mt19937 rng(5);
  const Plant plant = make_plant(rng);
  HhcController hhc(plant.T, {});
  Eigen::VectorXd u = Eigen::VectorXd::Zero(8);
  u = hhc.step(u, plant(u)).u;
  const Eigen::VectorXd ref = plant.optimum();
  EXPECT_LE((u - ref).norm(), 1e-12 * ref.norm());
  const Eigen::VectorXd u2 = hhc.step(u, plant(u)).u;
  EXPECT_LE((u2 - u).norm(), 1e-12 * ref.norm());
  EXPECT_TRUE(hhc.converged(1e-12 * ref.norm()));
}

// Started from T0 = T + 30 % error: with probing for the first 16 updates (two cycles through the 8 inputs,
// amplitude 0.05 against an optimum of size ~1) and p0 = 1e10, the estimate and the control reach the truth.
// Tolerance: the prior's bias ~ |T0 - T| / (p0 * 0.05^2) ~ 1e-8 relative, so 1e-6 after 24 updates.
TEST(ControlHhcController, AdaptiveFromAWrongTConvergesToTheOptimumAndTheTrueT) {
  for (Linearisation lin : {Linearisation::Latest, Linearisation::Baseline}) {
    std::mt19937 rng(17);
    const Plant plant = make_plant(rng);
    const Eigen::MatrixXd T0 = plant.T + 0.3 * random_matrix(rng, 12, 8);
    HhcOptions opt;
    opt.version = HhcVersion::Adaptive;
    opt.linearisation = lin;
    opt.rls_p0 = 1e10;
    opt.probe_amplitude = 0.05;
    opt.probe_updates = 16;
    HhcController hhc(T0, opt);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(8);
    const Eigen::VectorXd ref = plant.optimum();
    for (int k = 0; k < 24; ++k) u = hhc.step(u, plant(u)).u;
    EXPECT_LE((hhc.T() - plant.T).norm(), 1e-6 * plant.T.norm()) << static_cast<int>(lin);
    EXPECT_LE((u - ref).norm(), 1e-6 * ref.norm()) << static_cast<int>(lin);
    EXPECT_TRUE(hhc.converged(1e-6)) << static_cast<int>(lin);
  }
}

// The same with the default prior p0 = 1e6 and forgetting 0.8: the prior fades by 0.8 per update while
// probing, so the estimate still ends within 1e-6 (0.8^16 ~ 3e-2 on a bias that starts ~ 1e-4).
TEST(ControlHhcController, ForgettingWashesOutTheWrongPrior) {
  std::mt19937 rng(23);
  const Plant plant = make_plant(rng);
  const Eigen::MatrixXd T0 = plant.T + 0.3 * random_matrix(rng, 12, 8);
  HhcOptions opt;
  opt.version = HhcVersion::Adaptive;
  opt.rls_forgetting = 0.8;
  opt.probe_amplitude = 0.05;
  opt.probe_updates = 40;
  HhcController hhc(T0, opt);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(8);
  for (int k = 0; k < 48; ++k) u = hhc.step(u, plant(u)).u;
  EXPECT_LE((hhc.T() - plant.T).norm(), 1e-6 * plant.T.norm());
  EXPECT_LE((u - plant.optimum()).norm(), 1e-6 * plant.optimum().norm());
}

TEST(ControlHhcController, MalformedOptionsThrow) {
  HhcOptions opt;
  opt.limit = afc_limit(0.5);
  EXPECT_THROW(HhcController(Eigen::MatrixXd::Identity(12, 6), opt), std::invalid_argument);
  HhcController ok(Eigen::MatrixXd::Identity(12, 8), {});
  EXPECT_THROW(ok.step(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(12)), std::invalid_argument);
}

}  // namespace
