// The jets' command of a case, continuous or discrete (seed §5.4). References: the continuous signal's
// own definition (afc_signal), the modulator's levels counted independently of the command, the cube
// law of jet power (physics-defaults.md "AFC": 3.6 kW per blade at full strength), and the analytic
// peak of a single harmonic.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/actuators/afc_signal.hpp"
#include "engine/actuators/afc_summary.hpp"
#include "engine/actuators/delta_modulation.hpp"
#include "engine/actuators/jet_command.hpp"
#include "engine/config/config_loader.hpp"

namespace {

using rs::actuators::JetCommand;
constexpr double kPi = std::numbers::pi;

rs::CaseConfig harmonic(std::vector<std::string> sets) {
  sets.insert(sets.begin(), {"actuator.kind=afc", "actuator.signal=harmonic"});
  return rs::load_case_config("", sets);
}

TEST(JetCommand, ContinuousIsTheSignal) {
  const auto cfg = harmonic({"actuator.u4c=0.4", "actuator.u3s=-0.2"});
  const JetCommand c(cfg.actuator);
  EXPECT_FALSE(c.discrete());
  for (double psi = -7.0; psi < 7.0; psi += 0.37)
    EXPECT_EQ(c(psi), rs::actuators::afc_signal(cfg.actuator, psi));
  EXPECT_EQ(JetCommand{}(1.0), 0.0);  // no actuator
}

TEST(JetCommand, DiscreteStrengthDefaultsToThePeakOfTheContinuousSignal) {
  // u = 0.4 cos 4 psi peaks at 0.4 (psi = 0, a sample of the 0.1 deg search).
  EXPECT_NEAR(rs::actuators::discrete_jet_strength(harmonic({"actuator.u4c=0.4"}).actuator), 0.4, 1e-15);
  EXPECT_EQ(rs::actuators::discrete_jet_strength(
                harmonic({"actuator.u4c=0.4", "actuator.discrete_strength=0.9"}).actuator),
            0.9);
}

TEST(JetCommand, DiscreteLevelsAreTheModulatorsHeldOverEachTick) {
  const auto cfg = harmonic({"actuator.u4c=0.4", "actuator.u3s=0.2", "actuator.discrete=true",
                             "actuator.discrete_clock_deg=1", "actuator.discrete_strength=0.8",
                             "actuator.switch_deg=0.5"});
  const auto schedule = rs::actuators::AfcSchedule::load("");
  const JetCommand c(cfg, schedule);
  ASSERT_TRUE(c.discrete());
  ASSERT_EQ(c.levels().size(), 360u);
  // The same modulator run directly, at the same clock and strength.
  rs::actuators::DeltaModulationOptions opt;
  opt.samples_per_rev = 360;
  opt.strength = 0.8;
  const auto dm = rs::actuators::delta_modulate(cfg, schedule, opt);
  EXPECT_EQ(c.levels(), dm.level);
  int switches = 0;
  for (std::size_t k = 0; k < 360; ++k) {
    // Past the 0.5 deg ramp (half a tick) the command is the level times the strength; one revolution
    // later too.
    const double psi = (k + 0.75) * 2.0 * kPi / 360.0;
    EXPECT_EQ(c(psi), 0.8 * dm.level[k]) << k;
    EXPECT_NEAR(c(psi + 2.0 * kPi), 0.8 * dm.level[k], 1e-12) << k;
    const int prev = dm.level[(k + 359) % 360];
    switches += prev != dm.level[k];
    // Inside the ramp it lies between the two levels.
    const double mid = c((k + 0.25) * 2.0 * kPi / 360.0);
    EXPECT_GE(mid, 0.8 * std::min(prev, dm.level[k]) - 1e-15);
    EXPECT_LE(mid, 0.8 * std::max(prev, dm.level[k]) + 1e-15);
  }
  EXPECT_GT(switches, 8);  // pulses, not a copy of the continuous signal
}

// The modulator's standalone ROM runs at actuator.discrete_mach and discrete_alpha_deg, whose
// defaults are the seed's condition (§5.4: M = 0.45, alpha = 5 deg), DeltaModulationOptions' own.
TEST(JetCommand, TheModulatorsFlowConditionIsConfigured) {
  const rs::CaseConfig defaults;
  const rs::actuators::DeltaModulationOptions seed;
  EXPECT_EQ(defaults.actuator.discrete_mach, seed.mach);
  EXPECT_EQ(defaults.actuator.discrete_alpha_deg, seed.alpha_deg);
  const auto cfg = harmonic({"actuator.u4c=0.4", "actuator.u2s=0.3", "actuator.discrete=true",
                             "actuator.discrete_mach=0.35", "actuator.discrete_alpha_deg=2"});
  const auto schedule = rs::actuators::AfcSchedule::load("");
  const JetCommand c(cfg, schedule);
  rs::actuators::DeltaModulationOptions opt;
  opt.samples_per_rev = 360;
  opt.strength = rs::actuators::discrete_jet_strength(cfg.actuator);
  opt.mach = 0.35;
  opt.alpha_deg = 2.0;
  EXPECT_EQ(c.levels(), rs::actuators::delta_modulate(cfg, schedule, opt).level);
  const JetCommand at_seed(harmonic({"actuator.u4c=0.4", "actuator.u2s=0.3", "actuator.discrete=true"}),
                           schedule);
  EXPECT_NE(c.levels(), at_seed.levels());
}

TEST(JetCommand, DiscreteJetPowerIsTheCubeLawOverTheTicksOn) {
  const auto cfg = harmonic({"actuator.u4c=0.5", "actuator.discrete=true", "actuator.discrete_strength=0.5",
                             "actuator.switch_deg=0"});
  const auto schedule = rs::actuators::AfcSchedule::load("");
  const JetCommand c(cfg, schedule);
  const auto s = rs::actuators::summarize_actuation(cfg, c);
  double on = 0;
  for (const int l : c.levels()) on += l != 0;
  on /= static_cast<double>(c.levels().size());
  ASSERT_GT(on, 0.0);
  EXPECT_NEAR(s.duty, on, 1e-12);
  EXPECT_NEAR(s.jet_power_kw, cfg.rotor.blades * 3.6 * 0.125 * on, 1e-9);
  // The form that builds the command from the configuration gives the same.
  EXPECT_NEAR(rs::actuators::summarize_actuation(cfg).jet_power_kw, s.jet_power_kw, 1e-12);
}

}  // namespace
