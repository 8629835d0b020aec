// The inflow interface in the blade's periodic solve (engine/inflow/inflow.hpp).
// References: the interface's former evaluation (a central-difference azimuth rate, h = 1e-6, kept
// here as a wrapper), and the loads map of the same revolution (an independent path to C_l and U).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "engine/config/config_loader.hpp"
#include "engine/dynamics/periodic_response.hpp"
#include "engine/inflow/inflow.hpp"
#include "tests/support/fixed_controls_response.hpp"

namespace {
using namespace rs::inflow;

// A model's field with its azimuth rate taken by central difference, as the right-hand side did before
// the interface had rates (the error of that rate: truncation ~ h^2 = 1e-12 relative, round-off
// ~ 1e-16 / h = 1e-10 relative).
class CentralDifferenceRate final : public Inflow {
 public:
  explicit CentralDifferenceRate(std::unique_ptr<Inflow> inner) : inner_(std::move(inner)) {}
  int state_size() const override { return inner_->state_size(); }
  void initial_state(double CW, double* s) const override { inner_->initial_state(CW, s); }
  void state_from(const RevolutionRecord& r, double* s) const override { inner_->state_from(r, s); }
  void update(const FlightState& f, const double* s) override { inner_->update(f, s); }
  void induced(double psi, std::span<const double> r, const InducedVelocity& out) const override {
    const double h = 1e-6;
    std::vector<double>&a = plus_, &b = minus_, &rate = scratch_;
    a.resize(r.size());
    b.resize(r.size());
    rate.resize(r.size());
    inner_->induced(psi + h, r, {a.data(), rate.data()});
    inner_->induced(psi - h, r, {b.data(), rate.data()});
    inner_->induced(psi, r, {out.normal, rate.data()});
    for (std::size_t i = 0; i < r.size(); ++i) out.normal_rate[i] = (a[i] - b[i]) / (2.0 * h);
  }
  double lambda_mean() const override { return inner_->lambda_mean(); }
  double lambda_induced_mean() const override { return inner_->lambda_induced_mean(); }

 private:
  std::unique_ptr<Inflow> inner_;
  mutable std::vector<double> plus_, minus_, scratch_;
};

// Uniform inflow that also asks for the circulation and keeps the last record it was given.
class RecordingInflow final : public Inflow {
 public:
  RecordingInflow() : inner_(make_inflow(rs::InflowModel::uniform)) {}
  int state_size() const override { return 1; }
  void initial_state(double CW, double* s) const override { inner_->initial_state(CW, s); }
  bool needs_circulation() const override { return true; }
  void state_from(const RevolutionRecord& r, double* s) const override {
    samples = r.samples;
    stations.assign(r.r.begin(), r.r.end());
    circulation.assign(r.circulation.begin(), r.circulation.end());
    inner_->state_from(r, s);
  }
  void update(const FlightState& f, const double* s) override { inner_->update(f, s); }
  void induced(double psi, std::span<const double> r, const InducedVelocity& out) const override {
    inner_->induced(psi, r, out);
  }
  double lambda_mean() const override { return inner_->lambda_mean(); }
  double lambda_induced_mean() const override { return inner_->lambda_induced_mean(); }
  mutable int samples = 0;
  mutable std::vector<double> stations, circulation;

 private:
  std::unique_ptr<Inflow> inner_;
};

rs::dynamics::PeriodicResult respond(const rs::dynamics::RotorModel& m, Inflow& inflow,
                                     rs::dynamics::LoadsMap* map = nullptr) {
  rs::dynamics::PeriodicSolver solver(m, inflow, 1e-7, 1e-9);
  const auto c = rs::test::mu30_controls();
  std::vector<double> y = solver.rest_state(c);
  rs::dynamics::PeriodicOptions po;
  po.tolerance = 1e-7;
  po.max_revolutions = 80;
  return solver.solve(c, y, po, map);
}

// Linear inflow with its exact azimuth rate against the former central-difference rate: the periodic
// response at fixed controls agrees to the integration's accuracy (tolerances 1e-7, periodicity 1e-7):
// the 4/rev hub loads to 1e-4 of their size, the mean loads to 1e-6 of the thrust.
TEST(InflowInterface, LinearExactRateMatchesTheCentralDifference) {
  const auto cfg = rs::load_case_config("", {"flight.mu=0.3", "inflow.model=linear"});
  const auto m = rs::dynamics::make_rotor_model(cfg);
  auto exact = make_inflow(rs::InflowModel::linear);
  CentralDifferenceRate fd(make_inflow(rs::InflowModel::linear));
  const auto a = respond(m, *exact);
  const auto b = respond(m, fd);
  ASSERT_TRUE(a.converged && b.converged) << a.message << " / " << b.message;
  const double hsize = a.hub.harmonics.cwiseAbs().maxCoeff();
  EXPECT_LT((a.hub.harmonics - b.hub.harmonics).cwiseAbs().maxCoeff(), 1e-4 * hsize);
  EXPECT_LT((a.hub.mean - b.hub.mean).cwiseAbs().maxCoeff(), 1e-6 * std::abs(a.hub.mean[2]));
  EXPECT_NEAR(a.CT, b.CT, 1e-6 * a.CT);
}

// A model that asks for the circulation gets Gamma = U b C_l,circ of the revolution just integrated,
// at the stations and azimuths of the loads map (U = sqrt(U_T^2 + U_min^2), the smoothed section
// speed; C_l,circ the circulatory lift).
TEST(InflowInterface, CirculationIsRecordedWhenAskedFor) {
  const auto cfg = rs::load_case_config("", {"flight.mu=0.3"});
  const auto m = rs::dynamics::make_rotor_model(cfg);
  RecordingInflow inflow;
  rs::dynamics::LoadsMap map;
  const auto res = respond(m, inflow, &map);
  ASSERT_TRUE(res.converged) << res.message;
  ASSERT_EQ(inflow.samples, map.samples);
  ASSERT_EQ(inflow.stations.size(), static_cast<std::size_t>(map.stations));
  ASSERT_EQ(inflow.circulation.size(), static_cast<std::size_t>(map.samples * map.stations));
  // Gamma = U b C_l of the circulatory lift (Kutta-Joukowski); the non-circulatory part of the lift
  // (here Leishman-Nguyen's impulsive lags: the set's C1 lift row is zero) has no circulation
  // (aero/section_model.hpp). The bounds are measured, not theory: in level flight at mu = 0.3 it is
  // 1-2 % of the lift outboard, and it dominates next to the reverse-flow region (cl -8.8, of which
  // -12.1 non-circulatory, at 0.20 R, psi = 220 deg, U_T = 0.011).
  double peak = 0.0, lift = 0.0, noncirculatory = 0.0, worst_inboard = 0.0;
  for (int k = 0; k < map.samples; ++k)
    for (int i = 0; i < map.stations; ++i) {
      const std::size_t o = static_cast<std::size_t>(k) * map.stations + i;
      const double U = std::hypot(map.ut[o], m.min_section_speed);
      EXPECT_NEAR(inflow.circulation[o], U * m.semichord * map.cl_circulatory[o], 1e-15) << k << " " << i;
      peak = std::max(peak, inflow.circulation[o]);
      const double nc = std::abs(map.cl[o] - map.cl_circulatory[o]);
      if (map.r[i] >= 0.5) {
        lift += std::abs(map.cl[o]);
        noncirculatory += nc;
      } else if (map.ut[o] > 0.0 && map.ut[o] < 0.1 && map.cl_circulatory[o] != 0.0) {
        worst_inboard = std::max(worst_inboard, nc / std::abs(map.cl_circulatory[o]));
      }
    }
  EXPECT_GT(noncirculatory, 0.0);
  EXPECT_LT(noncirculatory, 0.05 * lift);
  EXPECT_GT(worst_inboard, 1.0);
  EXPECT_DOUBLE_EQ(inflow.stations.front(), map.r.front());
  // Plausible size: Gamma / (Omega R^2) ~ C_T / (sigma ...) ~ 0.01 for a loaded rotor.
  EXPECT_GT(peak, 0.003);
  EXPECT_LT(peak, 0.05);
}

// A solve that does not converge leaves the inflow state as it found it, so the next solve's answer
// is the one a fresh solver gives (reference: a second, fresh solver on the same start; bit for bit).
// The failed solve stops after 3 revolutions, by which time its C_T has left the initial C_W.
TEST(InflowInterface, AFailedSolveLeavesTheInflowStateAsItFoundIt) {
  const auto cfg = rs::load_case_config("", {"flight.mu=0.3"});
  const auto m = rs::dynamics::make_rotor_model(cfg);
  const auto c = rs::test::mu30_controls();
  auto used = make_inflow(rs::InflowModel::uniform);
  auto fresh = make_inflow(rs::InflowModel::uniform);
  rs::dynamics::PeriodicSolver a(m, *used, 1e-7, 1e-9), b(m, *fresh, 1e-7, 1e-9);
  const std::vector<double> entry = a.inflow_state();
  rs::dynamics::PeriodicOptions po;
  po.tolerance = 1e-7;
  po.max_revolutions = 80;
  rs::dynamics::PeriodicOptions short_po = po;
  short_po.max_revolutions = 3;
  // The rest state depends on the model's inflow (its quasi-steady airloads): take it before any solve.
  const std::vector<double> rest = a.rest_state(c);
  ASSERT_EQ(rest, b.rest_state(c));
  std::vector<double> y = rest;
  const auto failed = a.solve(c, y, short_po);
  ASSERT_FALSE(failed.converged);
  ASSERT_NE(failed.CT, entry[0]);  // the revolutions moved C_T: the restore is what is tested
  EXPECT_EQ(a.inflow_state(), entry);
  y = rest;
  std::vector<double> z = rest;
  const auto ra = a.solve(c, y, po);
  const auto rb = b.solve(c, z, po);
  ASSERT_TRUE(ra.converged && rb.converged) << ra.message << " / " << rb.message;
  EXPECT_EQ(ra.revolutions, rb.revolutions);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(ra.hub.harmonics[k], rb.hub.harmonics[k]) << k;
  EXPECT_EQ(ra.CT, rb.CT);
  // A converged solve keeps its state: the next one starts from it.
  EXPECT_NE(a.inflow_state(), entry);
}

}  // namespace
