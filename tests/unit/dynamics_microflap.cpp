// The microflap inside the coupled blade, at fixed controls (an open-loop case without re-trim).
// References: the built-in increments (physics-defaults.md "Microflap", ESTIMATES: dC_l = +0.30 at full
// deployment, linear in delta, so +0.15 at the seed's static delta_0 = 0.75 %c = half the travel), and
// the identity of a flap that never deploys with no actuator at all.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "tests/support/fixed_controls_response.hpp"

namespace {

using Response = rs::test::FixedControlsResponse;

Response respond(std::vector<std::string> sets) {
  return rs::test::respond_at_fixed_controls(std::move(sets));
}

TEST(MicroflapInTheBlade, AFlapThatNeverDeploysIsTheBaselineBitForBit) {
  const Response base = respond({});
  const Response zero =
      respond({"actuator.kind=microflap", "actuator.amplitude=0", "actuator.microflap_delta0=0"});
  ASSERT_TRUE(zero.actuated.empty());
  EXPECT_EQ(zero.actuator_states, 0);
  EXPECT_EQ(zero.periodic.revolutions, base.periodic.revolutions);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(zero.periodic.hub.harmonics[k], base.periodic.hub.harmonics[k]) << k;
  for (int k = 0; k < 6; ++k) EXPECT_EQ(zero.periodic.hub.mean[k], base.periodic.hub.mean[k]) << k;
}

// The static deflection alone (amplitude 0; NOT the baseline): the section lift on the segment rises by
// 0.5 x 0.30 = 0.15. The blade's response (more flapping, the flap's nose-down moment twisting the blade)
// moves every station; the flap's own increment is the change on the segment against the change just
// outside it, at azimuths where the segment is in forward flow (no reverse-flow factor). Measured
// 0.153-0.174: the local twist differs a little between the segment and the station outside it, hence
// the band 0.12-0.19.
TEST(MicroflapInTheBlade, StaticDeflectionRaisesTheLiftOnTheSegment) {
  const Response base = respond({});
  const Response flap = respond({"actuator.kind=microflap", "actuator.amplitude=0"});
  ASSERT_TRUE(flap.periodic.converged) << flap.periodic.message;
  ASSERT_FALSE(flap.actuated.empty());
  EXPECT_EQ(flap.actuator_states, static_cast<int>(flap.actuated.size()));  // one lag state per station
  const int n = flap.map.samples, ns = flap.map.stations;
  const int outside = flap.actuated.front() - 2;
  ASSERT_GE(outside, 0);
  auto change = [&](int k, int i) { return flap.map.cl[k * ns + i] - base.map.cl[k * ns + i]; };
  for (int k : {0, n / 4, n / 2, 3 * n / 4}) {  // psi = 0, 90, 180, 270 deg
    for (int i : flap.actuated) {
      const double own = change(k, i) - change(k, outside);
      EXPECT_GT(own, 0.12) << "psi sample " << k << ", station " << i;
      EXPECT_LT(own, 0.19) << "psi sample " << k << ", station " << i;
      // The moment about the quarter chord hardly depends on the blade's motion: the flap's own
      // dC_m = 0.5 x (-0.06), within 10 %.
      EXPECT_NEAR(flap.map.cm[k * ns + i] - base.map.cm[k * ns + i], -0.03, 0.003)
          << "psi sample " << k << ", station " << i;
    }
  }
}

// The same signal as the jets drives the flap: a 4/rev square wave (+-0.375 %c about delta_0) converges
// and changes the 4/rev hub loads against the static deflection alone by a multiple of their size
// (measured 2.8 times the norm; a flap moving at the blade-passage frequency forces them directly).
TEST(MicroflapInTheBlade, ASquareWaveChangesTheVibratoryLoads) {
  const Response stat = respond({"actuator.kind=microflap", "actuator.amplitude=0"});
  const Response wave = respond({"actuator.kind=microflap", "actuator.harmonic=4", "actuator.amplitude=0.5",
                                 "actuator.phase_offset_deg=90"});
  ASSERT_TRUE(wave.periodic.converged) << wave.periodic.message;
  const double d = (wave.periodic.hub.harmonics - stat.periodic.hub.harmonics).norm();
  EXPECT_GT(d, 0.5 * stat.periodic.hub.harmonics.norm())
      << "4/rev flap motion left the 4/rev loads unchanged";
}

}  // namespace
