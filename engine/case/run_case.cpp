#include "engine/case/run_case.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "engine/actuators/afc_summary.hpp"
#include "engine/case/trim_equations.hpp"
#include "engine/dynamics/floquet.hpp"
#include "engine/dynamics/rotor_inflow.hpp"
#include "engine/inflow/free_wake.hpp"
#include "engine/inflow/inflow.hpp"
#include "engine/trim/trim_solver.hpp"

namespace rs {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// A trim that stops within this many tolerances is tried once more with tighter responses.
constexpr double kNoiseRetry = 10.0;
// How much looser than solver.trim_tol and solver.periodic_tol the trims and periodic responses between
// free-wake relaxations may be (run_case).
constexpr double kWakeTrimLooseness = 10.0;
// Between relaxations a free-wake case takes chord steps (one response, one Newton step with the kept
// Jacobian) while the trim residual is below this and does not grow by more than kChordGrowth from one
// chord step to the next; otherwise it trims in full.
constexpr double kChordResidual = 0.05;
constexpr double kChordGrowth = 4.0;

dynamics::Controls controls_from(const trimeq::TrimVector& t, double mu) {
  dynamics::Controls c;
  c.theta0 = t[0];
  c.theta1c = t[1];
  c.theta1s = t[2];
  c.alpha_R = t[4];
  c.phi_R = t[5];
  c.mu = mu;
  return c;
}

}  // namespace

CaseResult run_case(const CaseConfig& cfg, const CaseOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult res;
  const dynamics::RotorModel m = dynamics::make_rotor_model(cfg, opt.tables);
  for (int j = 0; j < m.nw; ++j) res.frequencies_flap.push_back(m.modes.flap.frequency(j));
  for (int j = 0; j < m.nv; ++j) res.frequencies_lag.push_back(m.modes.lag.frequency(j));
  for (int j = 0; j < m.np; ++j) res.frequencies_torsion.push_back(m.modes.torsion.frequency(j));

  const double mu = cfg.flight.mu;
  const bool windtunnel = cfg.flight.trim == TrimMode::windtunnel;
  const CaseStart* from = opt.start ? &*opt.start : nullptr;
  trimeq::TrimVector t =
      from && from->trim_rad.allFinite() ? from->trim_rad : trimeq::initial_trim_guess(m, mu);
  if (windtunnel) {
    t[3] = 0.0;
    t[4] = cfg.flight.shaft_angle_deg * kDeg;
    t[5] = 0.0;
  }
  auto inflow = dynamics::make_rotor_inflow(m);
  if (auto* wake = dynamic_cast<inflow::FreeWakeInflow*>(inflow.get()); wake && from && from->wake)
    wake->import_state(*from->wake);
  {
    std::vector<double> start(static_cast<std::size_t>(inflow->state_size()));
    inflow->initial_state(cfg.flight.CW, start.data());
    inflow->update({mu, t[4]}, start.data());
  }
  dynamics::PeriodicSolver solver(m, *inflow, cfg.solver.rtol, cfg.solver.atol);
  dynamics::PeriodicOptions po;
  po.samples_per_rev = cfg.solver.steps_per_rev;
  po.max_revolutions = cfg.solver.max_revolutions;
  po.tolerance = cfg.solver.periodic_tol;
  po.inflow_relaxation = cfg.solver.inflow_relaxation;
  res.periodic_tolerance = po.tolerance;
  dynamics::PeriodicOptions po_trim = po;  // trim residuals use mean loads only
  po_trim.check_harmonics = false;
  std::vector<double> y = solver.rest_state(controls_from(t, mu));
  if (from && from->state.size() == y.size()) {
    y = from->state;
  } else if (from && m.actuator_state_size() > 0 &&
             from->state.size() == static_cast<std::size_t>(m.actuator_offset())) {
    // A start without actuator states (the actuator-off baseline of an actuated case): its blade and
    // section states, the actuator's from rest.
    std::copy(from->state.begin(), from->state.end(), y.begin());
  }

  dynamics::PeriodicResult last;
  std::string failure;
  // Every trim evaluation starts from the converged state of the best trim point so far: a
  // finite-difference column then sees one small perturbation, not the previous column's too.
  std::vector<double> y_best = y;
  double best_norm = INFINITY;
  // Between free-wake relaxations the trims and periodic responses are held to tolerances that follow
  // the geometry's change: at most kWakeTrimLooseness x solver.trim_tol and solver.periodic_tol, then
  // those (1 without a wake, and once the geometry has converged).
  double wake_looseness = inflow->has_geometry() ? kWakeTrimLooseness : 1.0;
  // Set to 0.1 for a second trim after the first stopped near its tolerance (below).
  double noise_tightening = 1.0;
  struct TimeLimit {};
  const double limit = cfg.solver.max_case_seconds;
  auto periodic = [&](const trimeq::TrimVector& tv) {
    if (limit > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limit)
      throw TimeLimit{};
    // A Newton step can tilt the shaft past the vertical, where the flight state has no meaning: that
    // is a bad step for the line search to shorten, not a bad input (the inflow update would refuse it).
    if (!(std::abs(tv[4]) < 0.5 * std::numbers::pi)) {
      failure = "a trim step tilted the shaft to alpha_R = " + std::to_string(tv[4] / kDeg) + " deg";
      return false;
    }
    y = y_best;
    // Far from trim the periodic response need not be tight: hold it to a twentieth of the best
    // residual so far (never looser than 1e-3, never tighter than solver.periodic_tol). The
    // finite-difference steps (0.5 deg) are large enough that this noise stays below ~5 % of a column.
    // A free wake is held to the same floor once its geometry has converged, and to a floor that
    // follows the geometry's change before: at mu = 0.30 that moves the 4/rev loads by < 0.1 % and
    // saves 22 % of the revolutions. A tenth of the floor (what the wake with scrambled stations
    // needed) changed the 4/rev loads at mu = 0.2 and 0.3 by < 0.1 % and cost 12-15 % more revolutions.
    const double floor = po.tolerance * wake_looseness * noise_tightening;
    po_trim.tolerance = std::clamp(0.05 * best_norm, floor, std::max(po.tolerance, 1e-3));
    last = solver.solve(controls_from(tv, mu), y, po_trim);
    res.revolutions += last.revolutions;
    res.ode_steps += last.steps;
    res.rhs_evaluations += last.rhs_evaluations;
    if (!last.converged) failure = last.message;
    return last.converged;
  };

  trim::TrimProblem prob;
  Eigen::VectorXd q0;
  // Propulsive trim: the tail-rotor pitch does not reach the main rotor, so a point that differs from
  // an evaluated one only in theta0t (its finite-difference column) reuses that point's hub loads.
  std::vector<std::pair<trimeq::TrimVector, Eigen::Matrix<double, 6, 1>>> evaluated;
  if (windtunnel) {
    // Wind-tunnel trim: C_T = C_W and zero 1/rev tip flapping, with the shaft angle given.
    prob.n = 3;
    q0 = t.head<3>();
    prob.residual = [&](const Eigen::VectorXd& q, Eigen::VectorXd& r) {
      trimeq::TrimVector tv = t;
      tv.head<3>() = q;
      if (!periodic(tv)) return false;
      r.resize(3);
      r << (last.CT - cfg.flight.CW) / cfg.flight.CW, last.tip_flap_1c, last.tip_flap_1s;
      if (r.norm() < best_norm) best_norm = r.norm(), y_best = y;
      return true;
    };
  } else {
    prob.n = 6;
    q0 = t;
    prob.residual = [&](const Eigen::VectorXd& q, Eigen::VectorXd& r) {
      const trimeq::TrimVector tv = q;
      const Eigen::Matrix<double, 6, 1>* hub = nullptr;
      for (const auto& [p, h] : evaluated)
        if (tv[0] == p[0] && tv[1] == p[1] && tv[2] == p[2] && tv[4] == p[4] && tv[5] == p[5]) hub = &h;
      if (hub) {
        r = trimeq::propulsive_residuals(m, mu, tv, *hub);
        return true;
      }
      if (!periodic(tv)) return false;
      evaluated.push_back({tv, last.hub.mean});
      r = trimeq::propulsive_residuals(m, mu, tv, last.hub.mean);
      if (r.norm() < best_norm) best_norm = r.norm(), y_best = y;
      return true;
    };
  }
  prob.fd_step = Eigen::VectorXd::Constant(prob.n, 0.5 * kDeg);
  trim::TrimOptions to;
  to.tol = cfg.solver.trim_tol;
  to.max_iterations = cfg.solver.max_trim_iterations;
  to.relaxation = cfg.solver.trim_relaxation;
  const Eigen::MatrixXd* J0 = nullptr;
  if (from && from->jacobian.rows() == prob.n && from->jacobian.cols() == prob.n &&
      from->jacobian.allFinite())
    J0 = &from->jacobian;
  const bool hold = opt.hold_trim && from && from->trim_rad.allFinite();
  // A free wake's geometry is held during every periodic solve and relaxed between trims (seed
  // §4.2.3, as AVINOR couples its wake): trim at the current geometry, relax it once with the
  // circulation of the trimmed response, trim again from there (the previous trim vector and
  // Jacobian; usually two residual evaluations), until one relaxation moves the tip vortices by less
  // than wake.tolerance; then trim once more at the converged geometry. The trims in between are held
  // to a tolerance that follows the geometry's change (at most kWakeTrimLooseness x solver.trim_tol),
  // the last one to solver.trim_tol. While the residual a relaxation leaves is small, a chord step
  // replaces the trim in between: one periodic response and one Newton step with the kept Jacobian,
  // then the next relaxation. The geometry moves the residual more than a trim could hold it, so a
  // trim's second response there bought nothing (mu = 0.30: 341 revolutions, 224 with both). Held
  // controls (an open-loop study) alternate one periodic solve and one relaxation the same way.
  trim::TrimResult tr;
  std::string wake_failure;
  Eigen::MatrixXd J_wake;
  int trim_counts[3] = {0, 0, 0};  // over every trim of the wake's outer loop
  bool wake_converged = false;
  auto outer_tol = [&] { return to.tol * wake_looseness; };
  double chord_norm = INFINITY;  // the residual of the last chord step; infinite after a full trim
  // One chord step from q0: true if taken (tr then holds the response's residual and the stepped
  // controls in tr.q), false if a full trim must follow (the response failed, or its residual is too
  // large or grew).
  auto chord_step = [&]() {
    Eigen::VectorXd r(prob.n);
    const bool ok = prob.residual(q0, r);
    trim_counts[2] += 1;
    const double norm = ok ? r.norm() : INFINITY;
    if (!(norm <= kChordResidual && norm <= kChordGrowth * chord_norm)) return false;
    chord_norm = norm;
    tr.converged = true;
    tr.residual = r;
    tr.residual_norm = norm;
    tr.jacobian = J_wake;
    tr.q = q0;
    if (norm > outer_tol()) {
      tr.q -= to.relaxation * J_wake.partialPivLu().solve(r);
      trim_counts[0] += 1;
    }
    return true;
  };

  try {
    for (;;) {
      if (hold) {
        tr.q = q0;
        tr.converged = true;
        if (J0) tr.jacobian = *J0;
        if (inflow->has_geometry()) {
          trimeq::TrimVector tv = t;
          if (windtunnel)
            tv.head<3>() = q0;
          else
            tv = q0;
          // As tight as near trim (best_norm is set only by the trim's residuals).
          best_norm = std::min(best_norm, to.tol);
          if (!periodic(tv)) {
            tr.converged = false;
            tr.message = "no periodic response at the held controls (" + failure + ")";
          } else {
            y_best = y;
          }
        }
      } else if (!(inflow->has_geometry() && !wake_converged && J_wake.rows() == prob.n && chord_step())) {
        // (Propulsive trim: a failed chord step's response is reused from `evaluated`.)
        trim::TrimOptions tk = to;
        tk.tol = outer_tol();
        tr = trim::solve_trim(prob, q0, tk, J0);
        trim_counts[0] += tr.iterations;
        trim_counts[1] += tr.jacobian_evaluations;
        trim_counts[2] += tr.residual_evaluations;
        // A trim that stops within a few tolerances of its goal, its line search finding no decrease,
        // is usually stopped by the noise of its residuals: they come from periodic responses converged
        // to solver.periodic_tol, of the size of solver.trim_tol. Once, from where it stopped, trim
        // again with responses ten times tighter. Cases that converge the first time are untouched.
        if (!tr.converged && noise_tightening == 1.0 && tr.residual_norm < kNoiseRetry * tk.tol &&
            tr.q.allFinite() && tr.jacobian.rows() == prob.n && tr.jacobian.allFinite()) {
          noise_tightening = 0.1;
          evaluated.clear();
          const Eigen::MatrixXd J_first = tr.jacobian;
          const std::string first = tr.message;
          tr = trim::solve_trim(prob, tr.q, tk, &J_first);
          trim_counts[0] += tr.iterations;
          trim_counts[1] += tr.jacobian_evaluations;
          trim_counts[2] += tr.residual_evaluations;
          if (!tr.converged)
            tr.message += " (and before, with the responses at solver.periodic_tol: " + first + ")";
        }
        chord_norm = INFINITY;
      }
      if (!inflow->has_geometry() || !tr.converged) break;
      if (wake_converged) break;  // that was the last trim, at full tolerance, at the converged geometry
      q0 = tr.q;
      if (tr.jacobian.rows() == prob.n) {
        J_wake = tr.jacobian;
        J0 = &J_wake;
      }
      const double alpha = windtunnel ? t[4] : tr.q[4];
      const inflow::GeometryStep g = inflow->relax_geometry({mu, alpha});
      // While the geometry is still moving by more than its tolerance, a trim tighter than that
      // motion is wasted: the trim tolerance follows the geometry's change, between
      // kWakeTrimLooseness x solver.trim_tol far from convergence and solver.trim_tol at it.
      wake_converged = g.change < cfg.wake.tolerance;
      wake_looseness =
          wake_converged ? 1.0 : std::clamp(g.change / cfg.wake.tolerance, 1.0, kWakeTrimLooseness);
      // Responses at the old geometry are no longer this rotor's. The best residual is kept (at
      // least the trim tolerance), so the next responses stay as tight as near trim.
      evaluated.clear();
      best_norm = std::max(best_norm, outer_tol());
      if (wake_converged && hold) break;
      if (g.iterations >= cfg.wake.max_iterations) {
        wake_failure = "the free wake did not converge: its last relaxation moved the tip vortices by " +
                       std::to_string(g.change) +
                       " R (RMS) > wake.tolerance = " + std::to_string(cfg.wake.tolerance) + " after " +
                       std::to_string(g.iterations) + " relaxations (wake.max_iterations); " +
                       (cfg.wake.far_wake_trailers == 0
                            ? "with the far wake's inboard sheet (wake.far_wake_trailers = 16) hover, "
                              "mu = 0.05 and 0.15 converge relaxed and mu = 0.10 marched (README, "
                              "\"Free wake: the far wake's inboard sheet\"); "
                            : "") +
                       (cfg.wake.lifting_line_core_chords == 0.0
                            ? "with the lifting line's near wake as well (wake.lifting_line_core_chords = "
                              "0.05, wake.circulation_update = \"newton\") every mu from hover to 0.35 "
                              "converges, mu = 0.10 marched (README, \"Free wake: the tip loss\"); "
                            : "") +
                       (cfg.wake.geometry == WakeGeometry::relaxation
                            ? "a geometry that cycles may converge with wake.geometry = "
                              "\"time_marching\" or at a finer wake.azimuth_step_deg (README, "
                              "\"Free wake: time marching\": mu = 0.15 cycles relaxed at 10 deg and "
                              "converges marched, or relaxed at 5 deg)"
                            : "marched, mu <= 0.10 and hover cycle at the default cores; larger "
                              "tip cores (wake.core_radius_chords = 2) converge at mu = 0.10 (README, "
                              "\"Free wake: time marching\")");
        break;
      }
    }
  } catch (const TimeLimit&) {
    res.reason = "exceeded its time limit of " + std::to_string(limit) + " s (solver.max_case_seconds)";
    res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return res;
  }
  res.trim_iterations = hold ? tr.iterations : trim_counts[0];
  res.trim_jacobian_evaluations = hold ? tr.jacobian_evaluations : trim_counts[1];
  res.trim_residual_evaluations = hold ? tr.residual_evaluations : trim_counts[2];
  res.trim_residual = tr.residual;
  res.trim_residual_norm = tr.residual_norm;
  if (windtunnel)
    t.head<3>() = tr.q;
  else
    t = tr.q;

  // The reported response is a fresh periodic solution at the final trim vector.
  dynamics::LoadsMap* map = opt.loads_map ? &res.loads_map : nullptr;
  y = y_best;
  solver.rhs().reset_afc_rom_uncertainty();
  last = solver.solve(controls_from(t, mu), y, po, map);
  res.revolutions += last.revolutions;
  res.ode_steps += last.steps;
  res.rhs_evaluations += last.rhs_evaluations;
  res.periodic_change = last.last_change;

  if (hold || inflow->has_geometry()) {
    // The residual of the held controls against this case's response: how far the actuation moved
    // the rotor off trim. For a free wake, the residual at its final geometry (the trim's own is from
    // before the last relaxation).
    if (windtunnel) {
      tr.residual.resize(3);
      tr.residual << (last.CT - cfg.flight.CW) / cfg.flight.CW, last.tip_flap_1c, last.tip_flap_1s;
    } else {
      tr.residual = trimeq::propulsive_residuals(m, mu, t, last.hub.mean);
    }
    tr.residual_norm = tr.residual.norm();
    res.trim_residual = tr.residual;
    res.trim_residual_norm = tr.residual_norm;
  }
  res.converged = tr.converged && last.converged && wake_failure.empty();
  if (!wake_failure.empty())
    res.reason = wake_failure;
  else if (!tr.converged && hold)
    res.reason = tr.message;
  else if (!tr.converged)
    res.reason = "trim did not converge: " + tr.message + (failure.empty() ? "" : " (" + failure + ")");
  else if (!last.converged)
    res.reason = last.message;
  // Stability about the response just reported, with the inflow as that response left it (frozen).
  if (opt.stability && last.converged) {
    try {
      res.stability = dynamics::floquet_analysis(m, *inflow, controls_from(t, mu), y);
    } catch (const std::runtime_error& e) {
      res.stability_error = e.what();
    }
  }

  res.trim_deg = t / kDeg;
  res.trim_rad = t;
  res.trim_jacobian = tr.jacobian;
  res.periodic_state = y;
  res.hub_mean_nd = last.hub.mean;
  res.hub_harmonics_nd = last.hub.harmonics;
  res.vibration_objective_nd = last.hub.vibration_objective;
  const double fs = m.force_scale(), ms = m.moment_scale();
  res.hub_mean_si << last.hub.mean.head<3>() * fs, last.hub.mean.tail<3>() * ms;
  res.hub_harmonics_si = last.hub.harmonics;
  res.hub_harmonics_si.head<6>() *= fs;
  res.hub_harmonics_si.tail<6>() *= ms;
  res.CT = last.CT;
  res.thrust_n = res.CT / m.thrust_coefficient_scale() * fs;  // aerodynamic thrust along the shaft
  res.torque_nm = -last.hub.mean[5] * ms;                     // the blades' drag turns the hub backwards
  res.CP = -last.hub.mean[5] * m.thrust_coefficient_scale();
  res.power_kw = res.torque_nm * cfg.rotor.omega / 1000.0;
  if (!windtunnel) res.tail_power_kw = trimeq::airframe_loads(m, mu, t).tail_power_w / 1000.0;
  res.lambda_mean = last.lambda_mean;
  const actuators::ActuationSummary act = actuators::summarize_actuation(cfg, m.afc.command());
  res.actuated = act.active;
  res.jet_power_kw = act.jet_power_kw;
  res.cmu_avg = act.cmu_avg;
  res.mean_deflection = act.mean_deflection;
  res.rom_clamped_queries = solver.rhs().afc_clamped();
  res.rom_sd_max = solver.rhs().afc_rom_uncertainty().max;
  res.rom_sd_mean = solver.rhs().afc_rom_uncertainty().mean;
  if (const auto* wake = dynamic_cast<const inflow::FreeWakeInflow*>(inflow.get())) {
    res.free_wake = true;
    res.wake = wake->diagnostics();
    res.wake_state = std::make_shared<const inflow::FreeWakeState>(wake->export_state());
    const double R = cfg.rotor.radius, OR2 = cfg.rotor.omega * R * R;
    res.wake_tip_gamma_min_m2_s = res.wake.tip_gamma_min * OR2;
    res.wake_tip_gamma_max_m2_s = res.wake.tip_gamma_max * OR2;
    res.wake_miss_distance_m = res.wake.miss_distance * R;
    if (opt.wake) {
      auto& w = res.wake_snapshot;
      const inflow::WakeGrid& g = wake->grid();
      w.J = g.J, w.K = g.K, w.M = g.M, w.blades = m.blades;
      w.x.assign(wake->marker_x().begin(), wake->marker_x().end());
      w.y.assign(wake->marker_y().begin(), wake->marker_y().end());
      w.z.assign(wake->marker_z().begin(), wake->marker_z().end());
      for (int c = 0; c < g.J; ++c) w.gamma.push_back(wake->tip_gamma(c));
      for (int k = 0; k <= g.K; ++k) w.core.push_back(wake->tip_core(k));
      w.stations.assign(wake->stations().begin(), wake->stations().end());
      w.normal.assign(wake->normal().begin(), wake->normal().end());
      w.ux.assign(wake->inplane_x().begin(), wake->inplane_x().end());
      w.uy.assign(wake->inplane_y().begin(), wake->inplane_y().end());
    }
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace rs
