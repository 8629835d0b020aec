// A failed periodic response says whether the blade's motion grew before it (response_growth.hpp):
// a motion that grows past its limits by more than the growth factor is reported with its numbers, a
// bounded one (however large) or a decaying one is not; so is the state where the integrator stopped
// when it is beyond the limits. References: the samples fed in.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/dynamics/response_growth.hpp"

namespace {
using rs::dynamics::ResponseGrowth;
constexpr double kDeg = 3.141592653589793 / 180.0;

// rev revolutions of a tip twist amplitude a0 * g^rev (rad), flap and lag at the given constants.
ResponseGrowth revolutions(int revs, double a0, double g, double flap = 0.01, double lag = 0.005) {
  ResponseGrowth r;
  for (int k = 0; k < revs; ++k) {
    r.start_revolution();
    for (int s = 0; s < 72; ++s) {
      const double phase = std::sin(2.0 * 3.141592653589793 * 3.17 * s / 72.0);
      r.sample(a0 * std::pow(g, k) * phase, flap * phase, lag);
    }
  }
  return r;
}

TEST(ResponseGrowth, AGrowingTwistIsReportedWithItsSizes) {
  // 5 deg growing 4x per revolution: 320 deg in the fourth.
  const std::string d = revolutions(4, 5.0 * kDeg, 4.0).diagnosis();
  EXPECT_NE(d.find("elastic tip twist grew from"), std::string::npos) << d;
  EXPECT_NE(d.find("in revolution 4"), std::string::npos) << d;
  EXPECT_NE(d.find("unstable"), std::string::npos) << d;
  EXPECT_EQ(d.find("flap"), std::string::npos) << d;  // the flap stayed at 0.01 R
}

TEST(ResponseGrowth, BoundedOrDecayingMotionIsNotReported) {
  EXPECT_EQ(revolutions(10, 40.0 * kDeg, 1.0).diagnosis(), "");  // large but steady
  EXPECT_EQ(revolutions(10, 20.0 * kDeg, 0.7).diagnosis(), "");  // decaying
  EXPECT_EQ(revolutions(3, 5.0 * kDeg, 2.0).diagnosis(), "");    // grew, but to 20 deg only
  EXPECT_EQ(revolutions(1, 50.0 * kDeg, 1.0).diagnosis(), "");   // one revolution: nothing to compare
  EXPECT_EQ(ResponseGrowth().diagnosis(), "");
}

TEST(ResponseGrowth, FlapAndLagGrowthAreReportedToo) {
  ResponseGrowth r;
  for (int k = 0; k < 3; ++k) {
    r.start_revolution();
    r.sample(0.0, 0.05 * std::pow(5.0, k), 0.02 * std::pow(5.0, k));
  }
  const std::string d = r.diagnosis();
  EXPECT_NE(d.find("tip flap deflection grew from 0.05 R in revolution 1 to 1.25 R in revolution 3"),
            std::string::npos)
      << d;
  EXPECT_NE(d.find("tip lag deflection grew from 0.02 R"), std::string::npos) << d;
}

TEST(ResponseGrowth, AMotionThatDivergesWithinOneRevolutionIsReportedWhereItStopped) {
  // The first revolution's samples reach 3 deg; the integrator stops at psi = 250 deg with 2,850 deg
  // of twist (the size the marched free wake's mu = 0.10 case reached: README).
  ResponseGrowth r = revolutions(1, 3.0 * kDeg, 1.0);
  r.failed_at(250.0 * kDeg, 2850.0 * kDeg, 0.02, 0.005);
  const std::string d = r.diagnosis();
  EXPECT_NE(d.find("the elastic tip twist was 2.85e+03 deg where the integration stopped (psi = 250 deg of "
                   "revolution 1)"),
            std::string::npos)
      << d;
  EXPECT_NE(d.find("unstable"), std::string::npos) << d;
  EXPECT_EQ(d.find("flap"), std::string::npos) << d;
  // With an induced velocity no rotor has, the inflow's iteration diverged: said instead.
  ResponseGrowth driven = revolutions(1, 3.0 * kDeg, 1.0);
  driven.failed_at(250.0 * kDeg, 2850.0 * kDeg, 0.02, 0.005, 90.0);
  const std::string dd = driven.diagnosis();
  EXPECT_NE(dd.find("the induced velocity at the blade was 90 Omega R"), std::string::npos) << dd;
  EXPECT_NE(dd.find("circulation-inflow loop of the periodic iteration diverged"), std::string::npos) << dd;
  EXPECT_EQ(dd.find("unstable"), std::string::npos) << dd;
  // A failure with the motion still small is the solver's, not the blade's: not reported.
  ResponseGrowth quiet = revolutions(1, 3.0 * kDeg, 1.0);
  quiet.failed_at(1.0, 4.0 * kDeg, 0.02, 0.005);
  EXPECT_EQ(quiet.diagnosis(), "");
}

}  // namespace
