// The microflap module alone (engine/actuators/microflap_model.hpp). References: the command map we
// chose for seed 5.18-5.19 (delta_c = clip(delta_0 + (delta_max / 2) u_cont, 0, delta_max)), the
// increments table itself (steady state: dC = (delta / delta_max) x table), and the analytic step
// response of a first-order lag in reduced time, 1 - exp(-s / tau) with s = U psi / b at constant U.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "engine/actuators/afc_summary.hpp"
#include "engine/actuators/microflap_model.hpp"
#include "engine/config/config_error.hpp"
#include "engine/config/config_loader.hpp"
#include "tests/support/scratch_path.hpp"

namespace {

using rs::actuators::MicroflapEvaluator;
using rs::actuators::MicroflapModel;

constexpr double kDeg = std::numbers::pi / 180.0;

rs::ActuatorConfig flap(const std::vector<std::string>& sets) {
  std::vector<std::string> all{"actuator.kind=microflap"};
  all.insert(all.end(), sets.begin(), sets.end());
  return rs::load_case_config("", all).actuator;
}

// Stations at 0.70, 0.75 and 0.80 R are on the default segment (0.69-0.81 R); 0.5 and 0.9 R are not.
const std::vector<double> kStations{0.5, 0.70, 0.75, 0.80, 0.9};
constexpr double kSemichord = 0.0275;  // b / R of the default rotor (0.135 m / 4.91 m)

TEST(MicroflapCommand, StaticPartPlusHalfTheTravelPerUnitSignal) {
  // amplitude 0: the static deflection delta_0 = 0.75 %c everywhere (seed 5.18).
  const rs::ActuatorConfig s = flap({"actuator.amplitude=0"});
  for (double psi : {0.0, 1.0, 4.0}) EXPECT_EQ(rs::actuators::microflap_command(s, psi), 0.0075);
  // Square wave 0.5 sgn(cos 4 psi), mid-interval (the switch ramp has settled): 0.75 +- 0.375 %c.
  const rs::ActuatorConfig q = flap({"actuator.amplitude=0.5", "actuator.harmonic=4"});
  EXPECT_NEAR(rs::actuators::microflap_command(q, 0.0), 0.0075 + 0.00375, 1e-12);
  EXPECT_NEAR(rs::actuators::microflap_command(q, 45.0 * kDeg), 0.0075 - 0.00375, 1e-12);
  // Harmonic (seed 5.18 with delta_Nc = (delta_max / 2) u_Nc): 0.3 cos 2 psi at psi = 0.
  const rs::ActuatorConfig h = flap({"actuator.signal=harmonic", "actuator.u2c=0.3"});
  EXPECT_NEAR(rs::actuators::microflap_command(h, 0.0), 0.0075 + 0.0075 * 0.3, 1e-15);
  // Off-centre delta_0: clipped to the travel [0, delta_max].
  const rs::ActuatorConfig c =
      flap({"actuator.microflap_delta0=0.012", "actuator.amplitude=1", "actuator.harmonic=1"});
  EXPECT_EQ(rs::actuators::microflap_command(c, 0.0), 0.015);
  EXPECT_NEAR(rs::actuators::microflap_command(c, std::numbers::pi), 0.012 - 0.0075, 1e-15);
}

TEST(MicroflapModel, ActsOnTheSegmentAndIsTheBaselineOnlyWhenItNeverDeploys) {
  const MicroflapModel m(flap({"actuator.amplitude=0"}), kStations, kSemichord);
  ASSERT_TRUE(m.active());  // a zero signal keeps delta_0: not the baseline
  EXPECT_EQ(m.stations(), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(m.state_size(), 3);
  EXPECT_FALSE(
      MicroflapModel(flap({"actuator.amplitude=0", "actuator.microflap_delta0=0"}), kStations, kSemichord)
          .active());
  EXPECT_FALSE(MicroflapModel(flap({"actuator.kind=afc"}), kStations, kSemichord).active());
  EXPECT_THROW(MicroflapModel(flap({"actuator.segment_center=0.6", "actuator.segment_length=0.02"}),
                              kStations, kSemichord),
               rs::ConfigError);
}

TEST(MicroflapModel, ABadTableIsAConfigErrorNamingTheFile) {
  const std::string path = rs::test::scratch_path("bad-flap.csv").string();
  std::ofstream(path) << "mach,dcl_full,dcm_full\n";
  try {
    MicroflapModel(flap({"actuator.microflap_table=\"" + path + "\""}), kStations, kSemichord);
    FAIL() << "no error";
  } catch (const rs::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":1: column 'dcd_full': missing from the header");
  }
}

// At the settled state x = delta_c / delta_max the lag's derivative vanishes and the increments are
// the table's times delta / delta_max; lift and moment carry the reverse-flow factor, drag does not.
TEST(MicroflapModel, SteadyStateIncrementsAreTheTableTimesTheDeflectionFraction) {
  const std::string path = rs::test::scratch_path("flap.csv").string();
  std::ofstream(path) << "mach,dcl_full,dcm_full,dcd_full\n0.3,0.20,-0.04,0.004\n0.5,0.40,-0.08,0.008\n";
  const MicroflapModel m(flap({"actuator.amplitude=0", "actuator.microflap_delta0=0.006",
                               "actuator.microflap_table=\"" + path + "\""}),
                         kStations, kSemichord);
  MicroflapEvaluator ev(m);
  std::vector<double> x(3), xdot(3, 1.0);
  ev.initial_state(0.3, x.data());
  for (double v : x) EXPECT_DOUBLE_EQ(v, 0.4);  // 0.006 / 0.015
  const std::vector<double> U{0.5, 0.7, 0.75, 0.8, 0.9}, mach{0.2, 0.3, 0.4, 0.5, 0.6};
  ev.evaluate(0.3, U.data(), mach.data(), x.data(), xdot.data());
  for (double v : xdot) EXPECT_EQ(v, 0.0);
  const std::vector<double> rlm{1.0, 1.0, 0.5, 1.0, 1.0};
  std::vector<double> cl(5, 0.0), cm(5, 0.0), cd(5, 0.0);
  ev.add_increments(rlm.data(), cl.data(), cm.data(), cd.data());
  // Table rows at M = 0.3 and 0.5, the midpoint at 0.4; times 0.4.
  EXPECT_NEAR(cl[1], 0.4 * 0.20, 1e-15);
  EXPECT_NEAR(cl[2], 0.5 * 0.4 * 0.30, 1e-15);
  EXPECT_NEAR(cm[2], 0.5 * 0.4 * -0.06, 1e-15);
  EXPECT_NEAR(cd[2], 0.4 * 0.006, 1e-15);
  EXPECT_NEAR(cl[3], 0.4 * 0.40, 1e-15);
  EXPECT_NEAR(cd[3], 0.4 * 0.008, 1e-15);
  for (int i : {0, 4}) EXPECT_EQ(cl[i] + cm[i] + cd[i], 0.0) << "station " << i << " is off the segment";
}

// A step of the command from 0 to delta_0 at constant U: x(psi) = x_c (1 - exp(-s / tau)), s = U psi / b
// (reduced time, semichords travelled). Integrated by RK4 from the evaluator's derivatives.
TEST(MicroflapModel, LagStepResponseIsFirstOrderInReducedTime) {
  const double tau = 2.0;  // the default actuator.microflap_lag
  const MicroflapModel m(flap({"actuator.amplitude=0"}), kStations, kSemichord);
  MicroflapEvaluator ev(m);
  const std::vector<double> U(5, 0.75), mach(5, 0.5);
  std::vector<double> x(3, 0.0), k1(3), k2(3), k3(3), k4(3), t(3);
  const double h = 1e-3;  // psi step; s grows by U h / b = 0.027 per step
  auto f = [&](const std::vector<double>& y, std::vector<double>& d) {
    ev.evaluate(0.0, U.data(), mach.data(), y.data(), d.data());
  };
  double max_err = 0.0;
  for (int step = 1; step <= 800; ++step) {
    f(x, k1);
    for (int j = 0; j < 3; ++j) t[j] = x[j] + 0.5 * h * k1[j];
    f(t, k2);
    for (int j = 0; j < 3; ++j) t[j] = x[j] + 0.5 * h * k2[j];
    f(t, k3);
    for (int j = 0; j < 3; ++j) t[j] = x[j] + h * k3[j];
    f(t, k4);
    for (int j = 0; j < 3; ++j) x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    const double s = 0.75 * step * h / kSemichord;
    const double exact = 0.5 * (1.0 - std::exp(-s / tau));
    for (int j = 0; j < 3; ++j) max_err = std::max(max_err, std::abs(x[j] - exact));
  }
  EXPECT_LT(max_err, 1e-9);
  EXPECT_NEAR(x[0], 0.5, 1e-4);  // s = 21.8 semichords = 10.9 tau: settled
}

TEST(MicroflapSummary, NoActuationPowerAndTheMeanCommand) {
  rs::CaseConfig cfg = rs::load_case_config("", {"actuator.kind=microflap", "actuator.amplitude=0.5"});
  const auto s = rs::actuators::summarize_actuation(cfg);
  EXPECT_TRUE(s.active);
  EXPECT_EQ(s.jet_power_kw, 0.0);  // electromechanical: not modelled, reported as 0
  EXPECT_EQ(s.cmu_avg, 0.0);
  // A symmetric square wave about delta_0 averages to delta_0 over whole periods.
  EXPECT_NEAR(s.mean_deflection, 0.0075, 1e-12);
  cfg.actuator.amplitude = 0.0;
  cfg.actuator.microflap_delta0 = 0.0;
  EXPECT_FALSE(rs::actuators::summarize_actuation(cfg).active);
}

}  // namespace
