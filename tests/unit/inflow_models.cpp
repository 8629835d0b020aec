// Uniform (Glauert) and linear (Drees) inflow: analytic limits, the momentum residual, hand-computed
// Drees coefficients and the disk mean of the linear model.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "engine/inflow/drees.hpp"
#include "engine/inflow/inflow.hpp"
#include "engine/inflow/linear_inflow.hpp"
#include "engine/inflow/momentum.hpp"

using namespace rs::inflow;
constexpr double pi = std::numbers::pi;

TEST(Momentum, HoverIsSqrtHalfCT) {
  const auto m = solve_momentum_inflow(0.0, 0.0, 0.005);
  EXPECT_NEAR(m.lambda, std::sqrt(0.0025), 1e-14);
  EXPECT_NEAR(m.lambda_induced, m.lambda, 0.0);
}

TEST(Momentum, HighAdvanceRatioTendsToGlauertLimit) {
  // lambda_i -> C_T / (2 mu) as mu grows (lambda^2 << mu^2).
  for (double mu : {1.0, 3.0, 10.0}) {
    const auto m = solve_momentum_inflow(mu, 0.0, 0.005);
    EXPECT_NEAR(m.lambda_induced * 2.0 * mu / 0.005, 1.0, 1e-5 / mu) << "mu = " << mu;
  }
}

TEST(Momentum, ResidualBelowTolAcrossAdvanceRatioAndTilt) {
  for (double mu : {0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.6}) {
    for (double alpha : {-0.1, -0.02, 0.0, 0.05, 0.15}) {
      for (double CT : {0.001, 0.005, 0.012}) {
        const double lc = mu * std::tan(alpha);
        const auto m = solve_momentum_inflow(mu, lc, CT);
        const double r = m.lambda - lc - CT / (2.0 * std::hypot(mu, m.lambda));
        EXPECT_LE(std::abs(r), 1e-12) << mu << " " << alpha << " " << CT;
        EXPECT_GT(m.lambda_induced, 0.0);
        EXPECT_LT(m.iterations, 60);
      }
    }
  }
}

TEST(Momentum, ZeroAndNegativeThrustAreSignPreserving) {
  EXPECT_EQ(solve_momentum_inflow(0.2, 0.01, 0.0).lambda_induced, 0.0);
  EXPECT_EQ(solve_momentum_inflow(0.2, 0.01, 0.0).lambda, 0.01);
  const auto neg = solve_momentum_inflow(0.0, 0.0, -0.005);
  EXPECT_NEAR(neg.lambda_induced, -std::sqrt(0.0025), 1e-14);
  const auto p = solve_momentum_inflow(0.3, 0.0, 0.004);
  const auto n = solve_momentum_inflow(0.3, 0.0, -0.004);
  EXPECT_NEAR(n.lambda_induced, -p.lambda_induced, 1e-15);
  EXPECT_THROW(solve_momentum_inflow(-0.1, 0.0, 0.005), std::invalid_argument);
  EXPECT_THROW(solve_momentum_inflow(0.1, NAN, 0.005), std::invalid_argument);
}

// The induced field at stations r, psi (Inflow::induced, batched).
struct Field {
  std::vector<double> normal, rate, x, xr, y, yr;
  explicit Field(std::size_t n) : normal(n), rate(n), x(n), xr(n), y(n), yr(n) {}
  InducedVelocity out() { return {normal.data(), rate.data(), x.data(), xr.data(), y.data(), yr.data()}; }
};
double induced_at(const Inflow& m, double r, double psi) {
  Field f(1);
  const double rr[1] = {r};
  m.induced(psi, rr, f.out());
  return f.normal[0];
}
void update(Inflow& m, double mu, double alpha_R, double CT) {
  m.update({mu, alpha_R}, &CT);
}

TEST(UniformInflow, MatchesMomentumAndIsUniform) {
  auto model = make_inflow(rs::InflowModel::uniform);
  EXPECT_EQ(model->lambda_mean(), 0.0);  // before the first update
  update(*model, 0.3, 0.05, 0.005);
  const auto m = solve_momentum_inflow(0.3, 0.3 * std::tan(0.05), 0.005);
  EXPECT_DOUBLE_EQ(model->lambda_mean(), m.lambda);
  EXPECT_DOUBLE_EQ(model->lambda_induced_mean(), m.lambda_induced);
  EXPECT_DOUBLE_EQ(induced_at(*model, 0.3, 1.0), m.lambda_induced);
  EXPECT_DOUBLE_EQ(induced_at(*model, 1.0, 4.0), m.lambda_induced);
  EXPECT_FALSE(model->has_inplane());
  EXPECT_THROW(update(*model, 0.3, 2.0, 0.005), std::invalid_argument);
  EXPECT_THROW(update(*model, -0.3, 0.0, 0.005), std::invalid_argument);
}

// The momentum models' state is the thrust coefficient: C_W before any revolution, then each
// revolution's C_T; the circulation is not asked for.
TEST(UniformInflow, StateIsTheThrustCoefficient) {
  for (const auto kind : {rs::InflowModel::uniform, rs::InflowModel::linear}) {
    auto model = make_inflow(kind);
    ASSERT_EQ(model->state_size(), 1);
    EXPECT_FALSE(model->needs_circulation());
    double s = 0.0;
    model->initial_state(0.0061, &s);
    EXPECT_EQ(s, 0.0061);
    RevolutionRecord rec;
    rec.CT = 0.0048;
    model->state_from(rec, &s);
    EXPECT_EQ(s, 0.0048);
  }
}

TEST(Drees, CoefficientsMatchHandValues) {
  // Hand values from the Drees formula, tan chi = mu / lambda.
  const auto a = drees_coefficients(0.3, 0.05);
  EXPECT_NEAR(a.chi, 1.4056476493802699, 1e-14);
  EXPECT_NEAR(a.kappa_x, 0.9105233334199796, 1e-13);
  EXPECT_DOUBLE_EQ(a.kappa_y, -0.6);
  const auto b = drees_coefficients(0.1, 0.04);
  EXPECT_NEAR(b.chi, 1.1902899496825317, 1e-14);
  EXPECT_NEAR(b.kappa_x, 0.8768618241616221, 1e-13);
  EXPECT_DOUBLE_EQ(b.kappa_y, -0.2);
  const auto hover = drees_coefficients(0.0, 0.05);
  EXPECT_EQ(hover.chi, 0.0);
  EXPECT_EQ(hover.kappa_x, 0.0);
  EXPECT_EQ(hover.kappa_y, 0.0);
}

TEST(LinearInflow, MoreInflowAtTheRearAndOnTheRetreatingSide) {
  auto model = make_inflow(rs::InflowModel::linear);
  update(*model, 0.3, 0.05, 0.005);
  // psi = 0 is over the tail (aft), psi = pi/2 the advancing (starboard) side.
  EXPECT_GT(induced_at(*model, 0.8, 0.0), induced_at(*model, 0.8, pi));
  EXPECT_LT(induced_at(*model, 0.8, 0.5 * pi), induced_at(*model, 0.8, 1.5 * pi));
  EXPECT_DOUBLE_EQ(induced_at(*model, 0.0, 1.234), model->lambda_induced_mean());
}

TEST(LinearInflow, DiskMeanEqualsUniformValue) {
  auto linear = make_inflow(rs::InflowModel::linear);
  auto uniform = make_inflow(rs::InflowModel::uniform);
  for (double mu : {0.0, 0.1, 0.3}) {
    update(*linear, mu, 0.04, 0.006);
    update(*uniform, mu, 0.04, 0.006);
    EXPECT_DOUBLE_EQ(linear->lambda_induced_mean(), uniform->lambda_induced_mean());
    EXPECT_DOUBLE_EQ(linear->lambda_mean(), uniform->lambda_mean());
    // Area-weighted mean (1/pi) int int lambda_i r dr dpsi: Gauss-Legendre (3 points, exact for the
    // quadratic r * (1 + k r)) in r, equally spaced samples (exact for 1/rev) in psi.
    const double xg[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
    const double wg[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    double sum = 0.0;
    const int m = 16;
    for (int i = 0; i < 3; ++i) {
      const double r = 0.5 * (1.0 + xg[i]);
      for (int j = 0; j < m; ++j)
        sum += 0.5 * wg[i] * r * (2.0 * pi / m) * induced_at(*linear, r, 2.0 * pi * j / m);
    }
    EXPECT_NEAR(sum / pi, uniform->lambda_induced_mean(), 1e-15) << "mu = " << mu;
  }
}

// The batched answer at many stations equals the field at each, and its azimuth rate equals a central
// difference of the field (h = 1e-5: truncation ~ h^2 lambda = 1e-12, round-off ~ 1e-16 / h = 1e-11).
TEST(LinearInflow, BatchedFieldAndExactRate) {
  auto model = make_inflow(rs::InflowModel::linear);
  update(*model, 0.25, 0.03, 0.006);
  const std::vector<double> r = {0.2, 0.35, 0.5, 0.75, 0.9, 1.0};
  Field f(r.size());
  for (double psi : {0.0, 0.7, 2.1, 3.9, 5.5}) {
    model->induced(psi, r, f.out());
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_DOUBLE_EQ(f.normal[i], induced_at(*model, r[i], psi));
      const double h = 1e-5;
      const double fd = (induced_at(*model, r[i], psi + h) - induced_at(*model, r[i], psi - h)) / (2.0 * h);
      EXPECT_NEAR(f.rate[i], fd, 1e-10) << r[i] << " " << psi;
    }
  }
}
