// Floquet stability (engine/dynamics/floquet.hpp) against the closed form it must reduce to: in vacuum
// (Lock number 1e-6, no precone or twist, hover, zero controls) the blade modes are uncoupled
// oscillators q'' + 2 zeta omega q' + omega^2 q = 0 with omega the Rayleigh-Ritz rotating frequencies
// (an independent energy formulation, engine/structure) and zeta = blade.damping_ratio, whose
// multipliers over one revolution are exactly exp(2 pi (-zeta omega +- i omega sqrt(1 - zeta^2))).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <oneapi/tbb/task_arena.h>

#include "engine/config/config_loader.hpp"
#include "engine/dynamics/floquet.hpp"
#include "engine/dynamics/rotor_inflow.hpp"
#include "tests/support/scratch_path.hpp"

namespace {

// The vacuum check for one configuration: every blade mode's Floquet frequency, damping ratio and
// multiplier against the oscillator with the Ritz frequency.
void check_vacuum(std::vector<std::string> sets) {
  const double zeta = 0.02;
  for (const char* s : {"rotor.lock_number=1e-6", "rotor.precone_deg=0", "rotor.twist_deg=0",
                        "blade.damping_ratio=0.02", "flight.mu=0"})
    sets.push_back(s);
  const auto cfg = rs::load_case_config("", sets);
  const auto m = rs::dynamics::make_rotor_model(cfg);
  auto inflow = rs::dynamics::make_rotor_inflow(m);
  std::vector<double> s(static_cast<std::size_t>(inflow->state_size()), 0.0);
  inflow->update({0.0, 0.0}, s.data());
  rs::dynamics::CoupledRhs rhs(m, *inflow);
  rhs.set_controls({});
  std::vector<double> y(m.state_size(), 0.0);
  rhs.initial_state(0.0, y.data());
  const auto f = rs::dynamics::floquet_analysis(m, *inflow, {}, y);
  EXPECT_EQ(f.states, m.state_size());
  ASSERT_GE(static_cast<int>(f.modes.size()), m.nq);
  for (std::size_t k = 1; k < f.modes.size(); ++k)
    EXPECT_GE(f.modes[k - 1].multiplier, f.modes[k].multiplier);
  const char* names[] = {"flap 1", "flap 2", "flap 3", "lag 1", "lag 2", "torsion 1", "torsion 2"};
  double slowest = 0.0;
  for (int j = 0; j < m.nq; ++j) {
    const double w = j < m.nw          ? m.modes.flap.frequency(j)
                     : j < m.nw + m.nv ? m.modes.lag.frequency(j - m.nw)
                                       : m.modes.torsion.frequency(j - m.nw - m.nv);
    const double expected = std::exp(-2.0 * std::numbers::pi * zeta * w);
    slowest = std::max(slowest, expected);
    int found = 0;
    for (const auto& md : f.modes) {
      if (md.mode != names[j]) continue;
      ++found;
      EXPECT_NEAR(md.frequency, w * std::sqrt(1.0 - zeta * zeta), 2e-4 * w) << md.mode;
      EXPECT_NEAR(md.damping, zeta, 2e-4) << md.mode;
      EXPECT_NEAR(md.multiplier, expected, 1e-4) << md.mode;
      EXPECT_GT(md.participation, 0.95) << md.mode;  // uncoupled in vacuum (measured >= 0.98)
    }
    EXPECT_EQ(found, 1) << names[j];
  }
  // The least damped is the blade mode with the smallest zeta omega: lag 1.
  EXPECT_NEAR(f.largest_multiplier, slowest, 1e-4);
  EXPECT_EQ(f.largest_mode, "lag 1");
  EXPECT_EQ(f.revolutions, 2L * m.state_size());
}

TEST(Floquet, VacuumModesHaveTheirFrequencyAndDampingRatio) {
  check_vacuum({});
}

// With a spanwise mass table the coupled right-hand side's inertial loads (per structural point, times
// m(x)) must give the frequencies the Ritz modes found with the same m(x): two formulations again, now
// of the mass distribution (engine/structure/mass_distribution.hpp).
TEST(Floquet, VacuumModesWithAMassTableHaveTheRitzFrequencies) {
  const auto path = rs::test::scratch_path("mass.csv");
  std::ofstream(path) << "r_over_R,mass\n0,3\n0.2,3\n0.22,1\n0.9,1\n0.92,2\n1.0,2\n";
  check_vacuum({"blade.mass_table=" + path.string(), "blade.gauss_points=24"});
}

// The columns run in parallel, each from a fresh CVODE: one thread or two give the same bits (a
// trimmed-like state in air, so that the section states take part).
TEST(Floquet, OneThreadOrTwoGiveTheSameBits) {
  const auto cfg = rs::load_case_config("", {"aero.stations=6", "flight.mu=0.2"});
  const auto m = rs::dynamics::make_rotor_model(cfg);
  auto inflow = rs::dynamics::make_rotor_inflow(m);
  std::vector<double> s(static_cast<std::size_t>(inflow->state_size()), 0.005);
  inflow->update({0.2, 0.05}, s.data());
  rs::dynamics::Controls c;
  c.theta0 = 0.14, c.theta1s = -0.06, c.alpha_R = 0.05, c.mu = 0.2;
  rs::dynamics::CoupledRhs rhs(m, *inflow);
  rhs.set_controls(c);
  std::vector<double> y(m.state_size(), 0.0);
  rhs.initial_state(0.0, y.data());
  rs::dynamics::FloquetResult one, two;
  oneapi::tbb::task_arena(1).execute([&] { one = rs::dynamics::floquet_analysis(m, *inflow, c, y); });
  oneapi::tbb::task_arena(2).execute([&] { two = rs::dynamics::floquet_analysis(m, *inflow, c, y); });
  ASSERT_EQ(one.modes.size(), two.modes.size());
  EXPECT_EQ(one.largest_multiplier, two.largest_multiplier);
  for (std::size_t k = 0; k < one.modes.size(); ++k) {
    EXPECT_EQ(one.modes[k].multiplier, two.modes[k].multiplier) << k;
    EXPECT_EQ(one.modes[k].frequency, two.modes[k].frequency) << k;
    EXPECT_EQ(one.modes[k].mode, two.modes[k].mode) << k;
  }
}

}  // namespace
