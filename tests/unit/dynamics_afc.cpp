// The pulsed-jet ROM inside the coupled blade, at fixed controls (an open-loop case without
// re-trim). References: the seed's sign convention (pressure-side blowing raises the normal force,
// suction-side lowers it, seed §2.3.1), the linearity of the ROM in its input (seed 3.5-3.9:
// halving u halves every change, up to the blade's response to it), and the identity of a zero
// signal with no actuator at all.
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

TEST(AfcInTheBlade, ZeroSignalIsTheBaselineBitForBit) {
  const Response base = respond({});
  const Response zero = respond({"actuator.kind=afc", "actuator.amplitude=0"});
  const Response zero_h = respond({"actuator.kind=afc", "actuator.signal=harmonic"});
  for (const Response* r : {&zero, &zero_h}) {
    ASSERT_TRUE(r->actuated.empty());
    EXPECT_EQ(r->periodic.revolutions, base.periodic.revolutions);
    for (int k = 0; k < 12; ++k) EXPECT_EQ(r->periodic.hub.harmonics[k], base.periodic.hub.harmonics[k]) << k;
    for (int k = 0; k < 6; ++k) EXPECT_EQ(r->periodic.hub.mean[k], base.periodic.hub.mean[k]) << k;
  }
}

// Square wave at 1/rev, phase 0: the suction-side jet blows for cos psi > 0 (psi around 0), the
// pressure-side jet around psi = 180 deg. Mid-interval the ROM has settled (tau_l ~ 4 semichords is
// ~10 deg of azimuth at 0.75 R), so the section lift there must move the seed's way.
TEST(AfcInTheBlade, PressureSideRaisesAndSuctionSideLowersTheLift) {
  const Response base = respond({});
  const Response afc = respond({"actuator.kind=afc", "actuator.signal=square", "actuator.harmonic=1",
                                "actuator.amplitude=0.5", "actuator.phase_offset_deg=0"});
  ASSERT_TRUE(afc.periodic.converged) << afc.periodic.message;
  ASSERT_FALSE(afc.actuated.empty());
  const int n = afc.map.samples, ns = afc.map.stations;
  const int k_ss = 0, k_ps = n / 2;  // psi = 0 and 180 deg
  // The blade's response (flapping and twist at fixed controls) moves every station; the jets' own
  // increment is the change on the segment against the change just outside it.
  const int outside = afc.actuated.front() - 2;
  ASSERT_GE(outside, 0);
  auto change = [&](int k, int i) { return afc.map.cl[k * ns + i] - base.map.cl[k * ns + i]; };
  for (int i : afc.actuated) {
    EXPECT_LT(change(k_ss, i) - change(k_ss, outside), -0.02) << "station " << i;
    EXPECT_GT(change(k_ps, i) - change(k_ps, outside), 0.02) << "station " << i;
  }
}

// The ROM is linear in u and the blade's response to a small change nearly so: halving a small
// amplitude halves the change of the 4/rev hub loads, within 5 % of that change.
TEST(AfcInTheBlade, HalvingASmallAmplitudeHalvesTheVibratoryChange) {
  const Response base = respond({});
  auto change = [&](const char* amplitude) {
    const Response r =
        respond({"actuator.kind=afc", "actuator.harmonic=4", "actuator.phase_offset_deg=90", amplitude});
    EXPECT_TRUE(r.periodic.converged) << r.periodic.message;
    return (r.periodic.hub.harmonics - base.periodic.hub.harmonics).eval();
  };
  const auto d1 = change("actuator.amplitude=0.1");
  const auto d2 = change("actuator.amplitude=0.05");
  ASSERT_GT(d1.norm(), 10.0 * base.periodic.hub.harmonics.norm() * 1e-3);  // a real change
  EXPECT_LT((d1 - 2.0 * d2).norm(), 0.05 * d1.norm()) << "d1 " << d1.transpose() << "\nd2 " << d2.transpose();
}

}  // namespace
