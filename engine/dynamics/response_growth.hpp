#pragma once
// Why a periodic response failed, in the blade's terms. CVODE stops with "too much work" when the
// blade's motion has grown without bound (its steps shrink with the motion's rates), which reads as a
// solver problem unless the growth is shown: the largest elastic tip twist, flap and lag deflection
// of every revolution are kept, and a failure whose last revolution is several times its first and
// beyond a plausible size says so; so does the state where the integrator stopped, for a motion
// that diverges within one revolution, and the induced velocity the blade saw there: at mu = 0.10
// with the free wake marched, the twist reaches thousands of degrees within the first revolution of
// a response, at an induced velocity of 5 Omega R, the circulation-inflow loop of the periodic
// iteration having diverged (README, "Free wake: time marching"). Measured (README, "Which estimates
// matter"): a soft torsion mode with dynamic stall on, k_m/c = 0.205 and C_m0 = -0.017 at mu = 0.30, twists
// the tip by over 100 deg in its second revolution, from the rest state or from a quasi-static one; with
// stall off it converges.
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
    if (!started_) first_ = {v[0], v[1], v[2]}, started_ = true;
    for (int c = 0; c < 3; ++c)
      if (v[c] > m[c]) m[c] = v[c];
  }
  // The state where the integration stopped (CvodeSolver::reached), at azimuth psi (rad) of the
  // current revolution: a motion that diverges within one revolution shows only there.
  // inflow: the largest |lambda_i| at the blade there (by Omega R).
  void failed_at(double psi, double twist, double flap, double lag, double inflow = 0.0) {
    failure_ = {std::abs(twist) * 180.0 / 3.141592653589793, std::abs(flap), std::abs(lag)};
    failure_psi_deg_ = psi * 180.0 / 3.141592653589793;
    failure_inflow_ = inflow;
    failed_ = true;
  }
  // An induced velocity above this (by Omega R) is no rotor's: hover's mean is ~0.05, and converged
  // free-wake cases, their closest blade-vortex passes included, reach at most 0.07 - 0.12 (measured
  // at mu = 0.10 - 0.20, 2026-12-24).
  static constexpr double kInflow = 0.5;
  // "" when the motion did not grow; else what grew, from when to when.
  std::string diagnosis() const {
    static constexpr const char* what[3] = {"elastic tip twist", "tip flap deflection", "tip lag deflection"};
    static constexpr const char* unit[3] = {" deg", " R", " R"};
    const double limit[3] = {kTwistDeg, kFlap, kLag};
    if (max_.empty()) return "";
    const auto& a = max_.front();
    std::string out;
    if (max_.size() >= 2) {
      const auto& b = max_.back();
      for (int c = 0; c < 3; ++c) {
        if (!(b[c] > limit[c]) || !(b[c] > kGrowth * a[c])) continue;
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "%sthe %s grew from %.3g%s in revolution 1 to %.3g%s in revolution %zu",
                      out.empty() ? "" : ", ", what[c], a[c], unit[c], b[c], unit[c], max_.size());
        out += buf;
      }
    }
    if (failed_) {  // where the integrator stopped, against the first revolution's motion (the
                    // start's, when it stopped in the first revolution)
      const auto& base = max_.size() >= 2 ? a : first_;
      std::string at;
      for (int c = 0; c < 3; ++c) {
        if (!(failure_[c] > limit[c]) || !(failure_[c] > kGrowth * base[c])) continue;
        char buf[256];
        std::snprintf(buf, sizeof buf, "%sthe %s was %.3g%s", at.empty() ? "" : ", ", what[c], failure_[c],
                      unit[c]);
        at += buf;
      }
      if (!at.empty()) {
        char buf[128];
        std::snprintf(buf, sizeof buf, " where the integration stopped (psi = %.0f deg of revolution %zu)",
                      failure_psi_deg_, max_.size());
        out += (out.empty() ? "" : "; ") + at + buf;
      }
    }
    if (failed_ && failure_inflow_ > kInflow) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "%sthe induced velocity at the blade was %.3g Omega R where the integration stopped "
                    "(psi = %.0f deg): the circulation-inflow loop of the periodic iteration diverged, and "
                    "the blade with it",
                    out.empty() ? "" : "; ", failure_inflow_, failure_psi_deg_);
      return out + buf;
    }
    if (out.empty()) return "";
    return out +
           ": the blade's response is unstable here (an aeroelastic instability of the model at these "
           "inputs, e.g. stall flutter of a soft torsion mode; README, \"Which estimates matter\")";
  }

 private:
  std::vector<std::array<double, 3>> max_;  // per revolution: twist (deg), flap, lag (by R)
  std::array<double, 3> first_{};           // the first sample (the response's start)
  bool started_ = false;
  std::array<double, 3> failure_{};  // where the integration stopped, if it failed
  double failure_psi_deg_ = 0.0, failure_inflow_ = 0.0;
  bool failed_ = false;
};

}  // namespace rs::dynamics
