#pragma once
// Why a periodic response failed, in the blade's terms. CVODE stops with "too much work" when the
// blade's motion has grown without bound (its steps shrink with the motion's rates), which reads as a
// solver problem unless the growth is shown: the largest elastic tip twist, flap and lag deflection
// of every revolution are kept, and a failure whose last revolution is several times its first and
// beyond a plausible size says so. Measured (README, "Which estimates matter"): a soft torsion mode
// with dynamic stall on, k_m/c = 0.205 and C_m0 = -0.017 at mu = 0.30, twists the tip by over 100 deg
// in its second revolution, from the rest state or from a quasi-static one; with stall off it
// converges.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace rs::dynamics {

class ResponseGrowth {
 public:
  // Size of the elastic tip motion above which a grown response is reported.
  static constexpr double kTwistDeg = 30.0, kFlap = 0.2, kLag = 0.1;  // deg, by R, by R
  static constexpr double kGrowth = 3.0;                              // last revolution / first

  void start_revolution() { max_.push_back({0.0, 0.0, 0.0}); }
  // The elastic tip twist (rad), flap and lag deflections (by R) at one sample.
  void sample(double twist, double flap, double lag) {
    if (max_.empty()) start_revolution();
    auto& m = max_.back();
    const double v[3] = {std::abs(twist) * 180.0 / 3.141592653589793, std::abs(flap), std::abs(lag)};
    for (int c = 0; c < 3; ++c)
      if (v[c] > m[c]) m[c] = v[c];
  }
  // "" when the motion did not grow; else what grew, from when to when.
  std::string diagnosis() const {
    if (max_.size() < 2) return "";
    static constexpr const char* what[3] = {"elastic tip twist", "tip flap deflection", "tip lag deflection"};
    static constexpr const char* unit[3] = {" deg", " R", " R"};
    const double limit[3] = {kTwistDeg, kFlap, kLag};
    const auto& a = max_.front();
    const auto& b = max_.back();
    std::string out;
    for (int c = 0; c < 3; ++c) {
      if (!(b[c] > limit[c]) || !(b[c] > kGrowth * a[c])) continue;
      char buf[256];
      std::snprintf(buf, sizeof buf, "%sthe %s grew from %.3g%s in revolution 1 to %.3g%s in revolution %zu",
                    out.empty() ? "" : ", ", what[c], a[c], unit[c], b[c], unit[c], max_.size());
      out += buf;
    }
    if (out.empty()) return "";
    return out +
           ": the blade's response is unstable here (an aeroelastic instability of the model at these "
           "inputs, e.g. stall flutter of a soft torsion mode; README, \"Which estimates matter\")";
  }

 private:
  std::vector<std::array<double, 3>> max_;  // per revolution: twist (deg), flap, lag (by R)
};

}  // namespace rs::dynamics
