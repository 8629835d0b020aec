// Jet power and C_mu bookkeeping against the closed forms of physics-defaults.md "AFC": P = 3.6 kW per
// blade at full strength, P ~ u^3 (0.45 kW at u = 0.5); C_mu = 0.005 (0.5 / M)^2 u^2.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/actuators/afc_signal.hpp"
#include "engine/actuators/afc_summary.hpp"
#include "engine/config/config_loader.hpp"

namespace {

rs::CaseConfig afc(const std::vector<std::string>& sets) {
  std::vector<std::string> all{"actuator.kind=afc"};
  all.insert(all.end(), sets.begin(), sets.end());
  return rs::load_case_config("", all);
}

TEST(ActuationSummary, SquareWaveJetPowerIsTheCubeLaw) {
  // A square wave always has one jet on at the amplitude (except inside the switching ramps).
  const auto s = rs::actuators::summarize_actuation(afc({"actuator.amplitude=0.5", "actuator.switch_deg=0"}));
  ASSERT_TRUE(s.active);
  EXPECT_NEAR(s.jet_power_kw, 4 * 0.45, 1e-9);  // 4 blades x 3.6 kW x 0.5^3
  EXPECT_NEAR(s.duty, 1.0, 1e-12);
}

TEST(ActuationSummary, MomentumCoefficientFollowsTheFixedJetVelocityLaw) {
  const rs::ActuatorConfig a = afc({}).actuator;
  EXPECT_NEAR(rs::actuators::jet_momentum_coefficient(a, 0.5, 1.0), 0.005, 1e-15);
  EXPECT_NEAR(rs::actuators::jet_momentum_coefficient(a, 0.25, -0.5), 0.005 * 4.0 * 0.25, 1e-15);
  EXPECT_EQ(rs::actuators::jet_momentum_coefficient(a, 0.5, 0.009), 0.0);  // below the 1 % threshold
  // In hover (mu = 0) the segment centre moves at 0.75 M_tip everywhere: C_mu,avg is the closed form.
  const auto cfg = afc({"flight.mu=0", "actuator.amplitude=1", "actuator.switch_deg=0"});
  const double M = 0.75 * cfg.rotor.omega * cfg.rotor.radius / cfg.flight.speed_of_sound;
  EXPECT_NEAR(rs::actuators::summarize_actuation(cfg).cmu_avg, 0.005 * std::pow(0.5 / M, 2), 1e-12);
}

TEST(ActuationSummary, ZeroSignalIsNoActuator) {
  EXPECT_FALSE(rs::actuators::summarize_actuation(afc({"actuator.amplitude=0"})).active);
  EXPECT_FALSE(rs::actuators::summarize_actuation(afc({"actuator.signal=harmonic"})).active);
  EXPECT_FALSE(rs::actuators::summarize_actuation(rs::load_case_config("", {})).active);
}

TEST(AfcSignal, JetMappingAndThreshold) {
  using rs::actuators::jet_inputs;
  EXPECT_EQ(jet_inputs(0.5).ss, 0.5);
  EXPECT_EQ(jet_inputs(0.5).ps, 0.0);
  EXPECT_EQ(jet_inputs(-0.3).ps, 0.3);
  EXPECT_EQ(jet_inputs(-0.3).ss, 0.0);
  EXPECT_EQ(jet_inputs(0.005).ss + jet_inputs(0.005).ps, 0.0);
  // Square wave: sgn(cos(N psi - phase)) times the amplitude away from the switches.
  const rs::ActuatorConfig a = afc({"actuator.harmonic=3", "actuator.phase_offset_deg=30"}).actuator;
  const double deg = M_PI / 180.0;
  EXPECT_NEAR(rs::actuators::afc_signal(a, 10.0 * deg), 0.5, 1e-9);   // cos(0) > 0
  EXPECT_NEAR(rs::actuators::afc_signal(a, 70.0 * deg), -0.5, 1e-9);  // cos(180 deg) < 0
  // Harmonic: seed 5.23, clipped to [-1, 1].
  const rs::ActuatorConfig h =
      afc({"actuator.signal=harmonic", "actuator.u3c=0.4", "actuator.u5s=0.8"}).actuator;
  EXPECT_NEAR(rs::actuators::afc_signal(h, 0.0), 0.4, 1e-15);
  EXPECT_NEAR(rs::actuators::afc_signal(h, 0.5), 0.4 * std::cos(1.5) + 0.8 * std::sin(2.5), 1e-15);
  EXPECT_EQ(rs::actuators::afc_signal(h, 0.3), 1.0);  // 0.4 cos 0.9 + 0.8 sin 1.5 = 1.047: clipped
}

}  // namespace
