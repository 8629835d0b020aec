#pragma once
// The HHC loop of seed §5.1: at each control update k the plant's steady response z_k to the applied control
// u_k is measured, and the next control follows from the linear model.
//  - classical (seed 5.7-5.9): T fixed (identified off-line);
//  - adaptive (seed 5.10-5.15): before each update T is re-estimated by recursive least squares from the
//    increments (z_k - z_{k-1}, u_k - u_{k-1}) (rls_sensitivity.hpp), then used in the same law (5.15).
// With a saturation limit the law is the constrained optimum (saturated_optimum.hpp), else 5.7 / 5.9.
//
// Linearisation point. 5.9 linearises about the latest measurement (z_k, u_k); 5.15 as printed about the
// baseline (z_0, u_0). On a linear plant with the true T both give the same control. Latest is the default
// for both versions: T_LS is identified from local increments, so the latest point is where it is valid;
// Baseline reproduces 5.15 literally.
//
// Excitation. T converges to the true sensitivity only if the increments du span the control space
// (persistent excitation): closed-loop increments alone need not (after one update of classical HHC they
// vanish). Without it, on random 12 x 8 linear plants started from a T with 30 % error, adaptive HHC settles
// within ~10 updates at a fixed point 0.04-1.5 % from the optimal control (J 0-0.1 % above the optimum) with
// T still 0.1-10 % off. The seed describes no excitation; probe_amplitude > 0 adds a_k e_{k mod nu} (a unit
// vector of the control space, cycled) to the first probe_updates controls, so nu consecutive probed updates
// excite every input. Default: none, as in the seed. The probe is added after the law and is not checked
// against a saturation limit: keep it inside the limit's margin.
//
// The loop stopping rule belongs to the caller (the sweep); converged() offers one: the change the last
// step asked for, |u_next - u_applied|_inf, below du_tol (in the units of u).
#include <Eigen/Core>
#include <optional>

#include "engine/control/harmonic_limit.hpp"
#include "engine/control/hhc_classical.hpp"
#include "engine/control/rls_sensitivity.hpp"
#include "engine/control/saturated_optimum.hpp"

namespace rs::control {

enum class HhcVersion { Classical, Adaptive };
enum class Linearisation { Latest, Baseline };

struct HhcOptions {
  HhcVersion version = HhcVersion::Classical;
  HhcWeights weights;
  Linearisation linearisation = Linearisation::Latest;
  std::optional<HarmonicLimit> limit;  // saturation (seed §5.2); none: unconstrained
  SaturationOptions saturation;
  // Adaptive only (rls_sensitivity.hpp).
  double rls_p0 = 1e6;
  double rls_forgetting = 1.0;
  // Identification excitation (see above).
  double probe_amplitude = 0.0;
  int probe_updates = 0;
};

struct HhcStep {
  Eigen::VectorXd u;            // the control to apply next (probe included)
  Eigen::VectorXd z_predicted;  // the model's z at u without the probe
  double J_predicted = 0.0;
  bool saturated = false;    // the limit binds
  bool rls_updated = false;  // adaptive: T was re-estimated before this step
  QpStatus status = QpStatus::Optimal;
};

class HhcController {
 public:
  // T0: the off-line sensitivity (nz x nu). Throws std::invalid_argument on malformed options.
  HhcController(Eigen::MatrixXd T0, HhcOptions options);

  // Control update: u_applied is the control the plant ran with, z_measured its steady response. The first
  // call is the baseline (z_0, u_0, seed 5.3-5.4); later calls also feed the RLS (adaptive version).
  // Returns the next control.
  HhcStep step(const Eigen::VectorXd& u_applied, const Eigen::VectorXd& z_measured);

  const Eigen::MatrixXd& T() const { return version_ == HhcVersion::Adaptive ? rls_->T() : T_; }
  int updates() const { return updates_; }
  bool converged(double du_tol) const;

 private:
  Eigen::MatrixXd T_;
  HhcVersion version_;
  HhcOptions opt_;
  std::optional<RlsSensitivity> rls_;
  Eigen::VectorXd u0_, z0_, u_prev_, z_prev_, last_change_;
  int updates_ = 0;
};

}  // namespace rs::control
