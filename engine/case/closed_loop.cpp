#include "engine/case/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/actuators/jet_command.hpp"
#include "engine/case/control_runs.hpp"
#include "engine/control/hhc_controller.hpp"
#include "engine/control/jet_power.hpp"

namespace rs {
namespace {

control::FdOptions fd_options(const ControlConfig& c) {
  control::FdOptions o;
  o.stencil = c.fd_stencil == FdStencil::central ? control::FdStencil::Central : control::FdStencil::Forward;
  o.steps = Eigen::VectorXd::Constant(1, c.fd_step);
  return o;
}

void add_power(ClosedLoopResult& r, const CaseResult& c, double& reduction, double& jet, double& drag,
               double& act) {
  const double Jb = r.baseline.vibration_objective_nd, Pb = r.baseline.power_kw;
  reduction = 100.0 * (1.0 - c.vibration_objective_nd / Jb);
  jet = c.jet_power_kw;
  drag = 100.0 * (c.power_kw - Pb) / Pb;
  act = 100.0 * c.jet_power_kw / Pb;
}

}  // namespace

ClosedLoopResult run_closed_loop(const CaseConfig& cfg_in, const ClosedLoopOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (cfg_in.control.hhc == HhcMode::none)
    throw std::invalid_argument("closed loop: control.hhc is none (classical or adaptive runs the loop)");
  ClosedLoopResult res;
  res.limit = actuator_limit(cfg_in);  // throws without an actuator
  res.u_limit = res.limit.hi;
  const Eigen::VectorXd u0 = control_vector(cfg_in.actuator);
  const CaseConfig cfg = with_control(cfg_in, u0);  // the harmonic signal throughout
  const ControlConfig& cc = cfg.control;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto fail = [&](const std::string& why) {
    res.ok = false;
    res.reason = why;
    res.wall_time_s = elapsed();
    return res;
  };

  // 1. Baseline: trimmed at u0.
  if (opt.baseline) {
    res.baseline = *opt.baseline;
  } else {
    res.baseline = run_case(cfg);
    res.revolutions += res.baseline.revolutions;
  }
  if (!res.baseline.converged) return fail("baseline: " + res.baseline.reason);
  const Eigen::VectorXd z0 = res.baseline.hub_harmonics_nd;

  // 2. T about u0; the stencil's centre is the baseline itself (the held run at u0 from the baseline's
  // own state would repeat it).
  if (opt.sensitivity) {
    res.sensitivity = *opt.sensitivity;
  } else {
    const control::FdOptions fo = fd_options(cc);
    const std::vector<Eigen::VectorXd> pts = control::fd_points(u0, fo);
    std::vector<Eigen::VectorXd> z{z0};
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const CaseResult r = run_at_control(cfg, res.baseline, pts[i]);
      res.revolutions += r.revolutions;
      res.identification_revolutions += r.revolutions;
      if (!r.converged) return fail("sensitivity run " + std::to_string(i) + ": " + r.reason);
      z.push_back(r.hub_harmonics_nd);
    }
    res.sensitivity = control::fd_assemble(u0, fo, z);
  }
  res.block_determinants = control::block_determinants(res.sensitivity.T);

  // 3. The loop.
  control::HhcOptions ho;
  ho.version = cc.hhc == HhcMode::adaptive ? control::HhcVersion::Adaptive : control::HhcVersion::Classical;
  ho.weights.R = cc.control_weight * Eigen::MatrixXd::Identity(8, 8);
  const double q[6] = {cc.q_fx, cc.q_fy, cc.q_fz, cc.q_mx, cc.q_my, cc.q_mz};
  Eigen::VectorXd qd(12);
  for (int k = 0; k < 12; ++k) qd[k] = q[k / 2];
  ho.weights.Q = qd.asDiagonal();
  ho.limit = res.limit;
  control::HhcController ctrl(res.sensitivity.T, ho);
  CaseResult last = res.baseline;
  Eigen::VectorXd u = u0;
  res.u_history.push_back(u);
  res.J_history.push_back(res.baseline.vibration_objective_nd);
  for (;;) {
    const control::HhcStep s = ctrl.step(u, last.hub_harmonics_nd);
    res.saturated = s.saturated;
    if (ctrl.converged(cc.update_tol)) {
      res.converged = true;
      break;
    }
    if (res.updates >= cc.max_updates) break;
    CaseResult r = run_at_control(cfg, last, s.u);
    res.revolutions += r.revolutions;
    if (!r.converged) return fail("control update " + std::to_string(res.updates + 1) + ": " + r.reason);
    ++res.updates;
    u = s.u;
    last = std::move(r);
    res.u_history.push_back(u);
    res.J_history.push_back(last.vibration_objective_nd);
    res.J_predicted.push_back(s.J_predicted);
  }
  res.T_final = ctrl.T();
  res.limit_check_excess = control::check_on_grid(res.limit, u).max_excess;
  if (cfg.actuator.kind == ActuatorKind::afc)
    res.jet_power_peak_per_blade_kw =
        control::harmonic_jet_power(res.limit, u, 3600, cfg.actuator.jet_power_full_kw).peak_kw;

  // 4. Retrim with the final control on, from the last update.
  if (cc.retrim) {
    CaseOptions o;
    o.start = start_from(last);
    o.start->jacobian = res.baseline.trim_jacobian;
    res.final = run_case(with_control(cfg, u), o);
    res.revolutions += res.final.revolutions;
    if (!res.final.converged) return fail("retrim with the final control: " + res.final.reason);
  } else {
    res.final = last;
  }
  add_power(res, res.final, res.vibration_reduction_pct, res.jet_power_kw, res.power_penalty_drag_pct,
            res.power_penalty_actuation_pct);

  {
    const actuators::JetCommand command(with_control(cfg, u).actuator);
    for (int k = 0; k < 360; ++k) res.signal.push_back(command(k * std::numbers::pi / 180.0));
  }
  // 5. Discrete jets, held at the final trim from the final state.
  if (cc.discrete_rerun && cfg.actuator.kind == ActuatorKind::afc &&
      !actuation_signal_is_zero(with_control(cfg, u).actuator)) {
    CaseResult d = run_at_control(cfg, res.final, u, true);
    const CaseConfig dc = with_control(cfg, u, true);
    const actuators::JetCommand pulses(dc, actuators::AfcSchedule::load(dc.actuator.afc_table));
    const double tick = dc.actuator.discrete_clock_deg;
    const auto& levels = pulses.levels();
    for (int k = 0; k < 360; ++k) {
      const auto tick_of = static_cast<std::size_t>(std::floor(k / tick));
      res.signal_discrete.push_back(pulses.strength() * levels[std::min(tick_of, levels.size() - 1)]);
    }
    res.revolutions += d.revolutions;
    // Pulsed jets make the response periodic only to about the integrator's tolerance: at the small
    // hub loads HHC leaves, that can stay above solver.periodic_tol. The rerun is then kept, as the
    // last revolution's values, and flagged; the continuous result does not depend on it.
    if (!d.converged) res.discrete_note = "not periodic: " + d.reason + "; the last revolution's values";
    res.discrete_periodic = d.converged;
    res.discrete = std::move(d);
    add_power(res, *res.discrete, res.vibration_reduction_discrete_pct, res.jet_power_discrete_kw,
              res.power_penalty_drag_discrete_pct, res.power_penalty_actuation_discrete_pct);
  }
  res.ok = true;
  res.wall_time_s = elapsed();
  return res;
}

}  // namespace rs
