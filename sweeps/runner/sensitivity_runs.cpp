#include "sweeps/runner/sensitivity_runs.hpp"

#include <chrono>
#include <exception>

#include "engine/case/run_case.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/control/control_layout.hpp"
#include "sweeps/runner/wall_clock.hpp"

namespace rs::runner {
namespace {

void set_control(ActuatorConfig& a, const Eigen::VectorXd& u) {
  double* h[control::kControlInputs] = {&a.u2c, &a.u2s, &a.u3c, &a.u3s, &a.u4c, &a.u4s, &a.u5c, &a.u5s};
  for (int j = 0; j < control::kControlInputs; ++j) *h[j] = u[j];
}

}  // namespace

RunOutcome compute_sensitivity_run(std::size_t case_id, const Prerequisite& p, std::size_t run,
                                   actuators::TableCache* tables) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome o;
  o.run = run;
  if (!p.error.empty() || !p.result) {
    o.error = "its trim at the base control failed: " + p.error;
    return o;
  }
  // The point's configuration is its prerequisite's (every axis applies).
  CaseConfig cfg = p.config.config;
  const auto points = control::fd_points(sweep::base_control(cfg), sweep::fd_options(cfg));
  set_control(cfg.actuator, points.at(run + 1));
  try {
    validate(cfg);
    CaseOptions opt;
    opt.start = CaseStart{p.result->trim_rad, p.result->trim_jacobian, p.result->periodic_state,
                          p.result->wake_state};
    opt.hold_trim = true;
    opt.tables = tables;
    const CaseResult r = run_case(cfg, opt);
    o.revolutions = r.revolutions;
    if (!r.converged) {
      o.error = r.reason;
    } else {
      o.z = r.hub_harmonics_nd;
      o.ok = true;
    }
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  if (!o.ok)
    o.error =
        "perturbed run " + std::to_string(run + 1) + " of case " + std::to_string(case_id) + ": " + o.error;
  o.wall_s = seconds_since(t0);
  return o;
}

void SensitivityPoint::add(RunOutcome o) {
  revolutions_ += o.revolutions;
  wall_s_ += o.wall_s;
  if (!o.ok && errors_.empty()) errors_.push_back(o.error);
  z_.at(o.run) = std::move(o.z);
  ++received_;
}

SensitivityPoint::Assembled SensitivityPoint::assemble(const CaseConfig& cfg,
                                                       const CaseResult* prerequisite) const {
  Assembled a;
  a.revolutions = revolutions_;
  a.wall_s = wall_s_;
  if (!errors_.empty()) {
    a.error = errors_.front();
    return a;
  }
  if (!prerequisite || !prerequisite->converged) {
    a.error = "its trim at the base control failed";
    return a;
  }
  std::vector<Eigen::VectorXd> z;
  z.reserve(z_.size() + 1);
  z.push_back(prerequisite->hub_harmonics_nd);
  for (const auto& v : z_) z.push_back(v);
  try {
    a.fd = control::fd_assemble(sweep::base_control(cfg), sweep::fd_options(cfg), z);
    a.determinants = control::block_determinants(a.fd.T);
    a.ok = true;
  } catch (const std::exception& e) {
    a.error = std::string("assembling T: ") + e.what();
  }
  return a;
}

}  // namespace rs::runner
