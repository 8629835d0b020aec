// Delta modulation (seed §5.4) against what it must do by definition: only the levels -1, 0, +1,
// the seed's switching rules at every sample, the discrete signal's ROM lift inside the +-10 % band
// around the continuous signal's wherever full-strength jets can hold it (a continuous signal of
// moderate amplitude and slope), and the continuous signal's low harmonics kept.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "engine/actuators/delta_modulation.hpp"
#include "engine/actuators/jet_command.hpp"
#include "engine/config/config_loader.hpp"

namespace {

rs::CaseConfig harmonic_signal(std::vector<std::string> sets) {
  sets.insert(sets.begin(), {"actuator.kind=afc", "actuator.signal=harmonic"});
  return rs::load_case_config("", sets);
}

// The N/rev harmonic of samples x at psi (uniform over one revolution), as a complex amplitude.
std::complex<double> harmonic(const std::vector<double>& psi, const std::vector<double>& x, int N) {
  std::complex<double> a{0.0, 0.0};
  for (std::size_t k = 0; k < x.size(); ++k) a += x[k] * std::polar(1.0, -N * psi[k]);
  return 2.0 * a / static_cast<double>(x.size());
}

// The seed's rules (§5.4, below its Fig. 5.3), sample by sample: below the band the pressure-side jet
// (level -1, which raises the lift) where the continuous lift change is positive, off where it is
// negative; above the band the suction-side jet (+1) where it is negative, off where it is positive;
// inside the band the level of the sample before (across the revolution's end too: the modulator is
// periodic).
TEST(DeltaModulation, FollowsTheSeedsSwitchingRules) {
  const auto cfg = harmonic_signal({"actuator.u2c=0.3", "actuator.u3s=-0.2", "actuator.u4c=0.1"});
  const auto dm = rs::actuators::delta_modulate(cfg, rs::actuators::AfcSchedule::load(""));
  const std::size_t n = dm.level.size();
  int below = 0, above = 0, held = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double e = dm.dcl_disc[k] - dm.dcl_cont[k];
    const int prev = dm.level[(k + n - 1) % n];
    if (e < -dm.band) {
      EXPECT_EQ(dm.level[k], dm.dcl_cont[k] >= 0.0 ? -1 : 0) << k;
      ++below;
    } else if (e > dm.band) {
      EXPECT_EQ(dm.level[k], dm.dcl_cont[k] < 0.0 ? 1 : 0) << k;
      ++above;
    } else {
      EXPECT_EQ(dm.level[k], prev) << k;
      ++held;
    }
  }
  EXPECT_GT(below, 0);
  EXPECT_GT(above, 0);
  EXPECT_GT(held, below + above);
}

// The discrete lift swings across the band about the continuous one, so the continuous signal's
// harmonics survive: at the case's clock (1 deg) and strength (the continuous peak), the error of the
// 2-5/rev harmonics is within 12 % of their norm for three signals (measured 5.5, 7.0 and 6.8 %; the
// reference is the seed's: the discrete output approximates the continuous one, Figs. 5.3-5.5). The
// rule this code had before (off inside the band) left the lift at the band's edge nearer zero, a
// bias against the signal's sign: 27, 29 and 28 %.
TEST(DeltaModulation, KeepsTheContinuousSignalsHarmonics) {
  for (const auto& sets : std::vector<std::vector<std::string>>{
           {"actuator.u4c=0.3"},
           {"actuator.u2c=0.3", "actuator.u3s=-0.2"},
           {"actuator.u2c=0.35", "actuator.u2s=-0.27", "actuator.u3c=0.1", "actuator.u3s=0.08",
            "actuator.u4c=0.04", "actuator.u4s=0.03", "actuator.u5c=0.02"}}) {
    const auto cfg = harmonic_signal(sets);
    rs::actuators::DeltaModulationOptions opt;
    opt.samples_per_rev = 360;
    opt.strength = rs::actuators::discrete_jet_strength(cfg.actuator);
    const auto dm = rs::actuators::delta_modulate(cfg, rs::actuators::AfcSchedule::load(""), opt);
    double cont = 0.0, err = 0.0;
    for (int N = 2; N <= 5; ++N) {
      const auto c = harmonic(dm.psi, dm.dcl_cont, N), d = harmonic(dm.psi, dm.dcl_disc, N);
      cont += std::norm(c);
      err += std::norm(d - c);
    }
    EXPECT_LT(std::sqrt(err / cont), 0.12) << sets.back();
  }
}

TEST(DeltaModulation, OnlyThreeLevelsAndTheLiftStaysInTheBand) {
  const rs::CaseConfig cfg = rs::load_case_config(
      "", {"actuator.kind=afc", "actuator.signal=harmonic", "actuator.u2c=0.3", "actuator.u3s=-0.2"});
  const auto schedule = rs::actuators::AfcSchedule::load("");
  const auto dm = rs::actuators::delta_modulate(cfg, schedule);
  ASSERT_EQ(dm.level.size(), 3600u);
  ASSERT_GT(dm.band, 0.0);
  int inside = 0, on = 0;
  for (std::size_t k = 0; k < dm.level.size(); ++k) {
    EXPECT_TRUE(dm.level[k] == -1 || dm.level[k] == 0 || dm.level[k] == 1) << k;
    on += dm.level[k] != 0;
    // One sample of slack: a correction acts from the next sample on, and a full jet moves C_l by
    // ~13 % of the band per 0.1 deg sample.
    inside += std::abs(dm.dcl_disc[k] - dm.dcl_cont[k]) <= 1.2 * dm.band;
  }
  EXPECT_GE(inside, static_cast<int>(0.97 * dm.level.size())) << "band " << dm.band;
  EXPECT_GT(on, 0);
  EXPECT_LT(on, static_cast<int>(dm.level.size()));  // the jets are off part of the time
  // Both jets are used: the signal changes sign.
  EXPECT_NE(std::count(dm.level.begin(), dm.level.end(), 1), 0);
  EXPECT_NE(std::count(dm.level.begin(), dm.level.end(), -1), 0);
}

// The gain factors act on the modulator's ROM too (afc_gain_scaling.hpp). The ROM is linear in K
// (seed 3.5-3.9), so twice every gain doubles both lift histories and the band, and the modulator
// takes the same decisions. A factor on the suction side alone changes the decisions.
TEST(DeltaModulation, GainFactorsScaleItsRom) {
  const std::vector<std::string> sets = {"actuator.kind=afc", "actuator.signal=harmonic", "actuator.u2c=0.3",
                                         "actuator.u3s=-0.2"};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), sets.begin(), sets.end());
    return rs::actuators::delta_modulate(rs::load_case_config("", more),
                                         rs::actuators::AfcSchedule::load(""));
  };
  const auto base = with({});
  const auto twice = with({"actuator.afc_gain_scale=2"});
  EXPECT_EQ(twice.level, base.level);
  EXPECT_NEAR(twice.band, 2.0 * base.band, 1e-12 * base.band);
  for (std::size_t k = 0; k < base.level.size(); ++k)
    ASSERT_NEAR(twice.dcl_cont[k], 2.0 * base.dcl_cont[k], 1e-12 * base.band) << k;
  EXPECT_NE(with({"actuator.afc_ss_gain_scale=0.5"}).level, base.level);
}

}  // namespace
