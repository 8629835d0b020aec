#include "engine/dynamics/periodic_response.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "engine/dynamics/blade_kinematics.hpp"
#include "engine/dynamics/response_growth.hpp"

namespace rs::dynamics {

PeriodicSolver::PeriodicSolver(const RotorModel& model, inflow::Inflow& inflow, double rtol, double atol)
    : m_(model),
      inflow_(inflow),
      rhs_(model, inflow),
      cvode_(
          model.state_size(),
          [this](double t, const double* y, double* yd) { return rhs_.derivatives(t, y, yd); }, rtol, atol),
      inflow_state_(inflow.state_size()) {
  inflow_.initial_state(model.config.flight.CW, inflow_state_.data());
}

std::vector<double> PeriodicSolver::rest_state(const Controls& controls) {
  std::vector<double> y(m_.state_size(), 0.0);
  rhs_.set_controls(controls);
  rhs_.initial_state(0.0, y.data());
  return y;
}

PeriodicResult PeriodicSolver::solve(const Controls& controls, std::vector<double>& y,
                                     const PeriodicOptions& opt, LoadsMap* map) {
  PeriodicResult res;
  rhs_.set_controls(controls);
  const inflow::FlightState flight{controls.mu, controls.alpha_R};
  inflow_.update(flight, inflow_state_.data());
  // A solve that does not converge leaves the inflow state as it found it (restored at the end): the
  // caller restarts from a blade state it kept, and the revolutions of a diverged response (a free
  // wake's circulation 10^2 times its size) would otherwise start the next solve too, which then
  // diverged in its first revolution (a trim's line search failed that way at mu = 0.10).
  const std::vector<double> entry_state = inflow_state_;
  const int n = opt.samples_per_rev;
  const int nq = m_.nq;
  const double two_pi = 2.0 * std::numbers::pi;
  res.root.n = n;
  res.root.psi.resize(n);
  for (auto& f : res.root.frame2) f.assign(n, 0.0);
  for (int k = 0; k < n; ++k) res.root.psi[k] = two_pi * k / n;
  std::vector<double> tip(nq, 0.0);
  for (int j = 0; j < m_.nw; ++j) {
    double f1, f2;
    m_.modes.flap.eval(j, m_.length, tip[j], f1, f2);
  }
  // Tip values of the lag and torsion modes too: a failed response says how far the blade moved.
  std::vector<double> vtip(nq, 0.0), ptip(nq, 0.0);
  for (int j = 0; j < m_.nv; ++j) {
    double f1, f2;
    m_.modes.lag.eval(j, m_.length, vtip[m_.nw + j], f1, f2);
  }
  for (int j = 0; j < m_.np; ++j) {
    double f1, f2;
    m_.modes.torsion.eval(j, m_.length, ptip[m_.nw + m_.nv + j], f1, f2);
  }
  ResponseGrowth growth;
  auto tip_motion = [&](const std::vector<double>& x) {
    std::array<double, 3> t{0.0, 0.0, 0.0};  // twist, flap, lag
    for (int j = 0; j < nq; ++j) t[0] += ptip[j] * x[j], t[1] += tip[j] * x[j], t[2] += vtip[j] * x[j];
    return t;
  };
  auto sample_growth = [&] {
    const auto t = tip_motion(y);
    growth.sample(t[0], t[1], t[2]);
  };
  std::vector<double> wtip(n);
  if (map) {
    map->samples = n;
    map->stations = m_.aero.n;
    map->psi = res.root.psi;
    map->r.resize(m_.aero.n);
    for (int i = 0; i < m_.aero.n; ++i) map->r[i] = m_.e + m_.aero.x[i];
    for (auto* v : {&map->alpha_eff, &map->mach, &map->cl, &map->cm, &map->cd, &map->ut, &map->up,
                    &map->cl_circulatory})
      v->assign(static_cast<std::size_t>(n) * m_.aero.n, 0.0);
  }

  // The circulation the inflow model asks for, sampled with the root loads (Gamma = U b C_l, the
  // Kutta-Joukowski lift rho U Gamma of the section, of its circulatory lift only).
  const int na = m_.aero.n;
  std::vector<double> circulation, height;
  if (inflow_.needs_circulation()) {
    circulation.assign(static_cast<std::size_t>(n) * na, 0.0);
    height.assign(static_cast<std::size_t>(n) * na, 0.0);
  }
  std::vector<double> stations(na);
  for (int i = 0; i < na; ++i) stations[i] = m_.e + m_.aero.x[i];

  // Blocks scaled together in the acceleration: q, dq, then each aerodynamic state component.
  // The last block is the inflow model's state (uniform, linear: the thrust coefficient it was
  // updated with): the revolution map acts on (blade state, inflow state), and the once-per-revolution
  // inflow update alone can oscillate (near zero thrust dlambda/dC_T is unbounded), so the mixing
  // includes it.
  const int ny = m_.state_size();
  std::vector<std::pair<int, int>> blocks{{0, nq}, {nq, 2 * nq}};
  for (int k = 0; k < m_.aero_states_per_station; ++k)
    blocks.push_back({2 * nq + k * m_.aero.n, 2 * nq + (k + 1) * m_.aero.n});
  const int xa = m_.actuator_offset();
  for (int k = 0; k < kernels::kAfcStates && m_.afc.active(); ++k)
    blocks.push_back({xa + k * m_.afc.count(), xa + (k + 1) * m_.afc.count()});
  if (m_.microflap.active()) blocks.push_back({xa, xa + m_.microflap.count()});  // the flap deflections
  const int ni = inflow_.state_size();
  blocks.push_back({ny, ny + ni});
  std::vector<double> ext_start(ny + ni), ext_end(ny + ni);
  std::vector<double> inflow_next(ni);
  AndersonMixer mixer(opt.acceleration_depth, blocks);
  std::vector<double> y_start;
  Eigen::Matrix<double, 19, 1> prev = Eigen::Matrix<double, 19, 1>::Constant(NAN);
  long steps_acc = 0, evals_acc = 0;
  for (int rev = 0; rev < opt.max_revolutions; ++rev) {
    y_start = y;
    cvode_.reinit(0.0, y.data());
    const long s0 = cvode_.steps(), e0 = cvode_.rhs_evaluations();
    bool ok = true;
    growth.start_revolution();
    for (int k = 0; k < n && ok; ++k) {
      sample_growth();
      const RootLoads rl = rhs_.root_loads(res.root.psi[k], y.data());
      for (int c = 0; c < 6; ++c) res.root.frame2[c][k] = rl[c];
      double w = 0.0;
      for (int j = 0; j < m_.nw; ++j) w += tip[j] * y[j];
      wtip[k] = w;
      if (!circulation.empty()) {
        const SectionSnapshot& s = rhs_.snapshot();
        double* g = circulation.data() + static_cast<std::size_t>(k) * na;
        for (int i = 0; i < na; ++i) g[i] = s.u[i] * m_.semichord * s.cl_circulatory[i];
        // The deformed elastic axis the wake is released from (its height above the hub plane).
        double* z = height.data() + static_cast<std::size_t>(k) * na;
        for (int i = 0; i < na; ++i) {
          ElasticAxisState<double> e;
          elastic_axis_state(m_, m_.aero, i, y.data(), y.data() + nq, e);
          z[i] = e.R[2];
        }
      }
      if (map) {
        const SectionSnapshot& s = rhs_.snapshot();
        const std::size_t o = static_cast<std::size_t>(k) * m_.aero.n;
        std::copy(s.alpha_eff.begin(), s.alpha_eff.end(), map->alpha_eff.begin() + o);
        std::copy(s.mach.begin(), s.mach.end(), map->mach.begin() + o);
        std::copy(s.cl.begin(), s.cl.end(), map->cl.begin() + o);
        std::copy(s.cl_circulatory.begin(), s.cl_circulatory.end(), map->cl_circulatory.begin() + o);
        std::copy(s.cm.begin(), s.cm.end(), map->cm.begin() + o);
        std::copy(s.cd.begin(), s.cd.end(), map->cd.begin() + o);
        std::copy(s.ut.begin(), s.ut.end(), map->ut.begin() + o);
        std::copy(s.up.begin(), s.up.end(), map->up.begin() + o);
      }
      ok = cvode_.advance(two_pi * (k + 1) / n, y.data());
    }
    steps_acc += cvode_.steps() - s0;
    evals_acc += cvode_.rhs_evaluations() - e0;
    res.revolutions = rev + 1;
    bool finite = true;
    for (double v : y) finite = finite && std::isfinite(v);
    if (finite) sample_growth();
    if (!ok || !finite) {
      res.message = !ok ? cvode_.error() : "the blade response diverged (non-finite state)";
      if (!ok) {
        std::vector<double> at(y.size());
        const double t = cvode_.reached(at.data());
        const auto m = tip_motion(at);
        // The induced velocity the blade saw there: a periodic iteration whose circulation-inflow
        // loop diverged drives any blade off, and then the blade is not what is unstable.
        std::vector<double> q(6 * static_cast<std::size_t>(na));
        double* b = q.data();
        inflow_.induced(t, stations, {b, b + na, b + 2 * na, b + 3 * na, b + 4 * na, b + 5 * na});
        double inflow_max = 0.0;
        for (int i = 0; i < na; ++i) inflow_max = std::max(inflow_max, std::abs(b[i]));
        growth.failed_at(t, m[0], m[1], m[2], inflow_max);
      }
      if (const std::string why = growth.diagnosis(); !why.empty()) res.message += "; " + why;
      break;
    }
    res.hub = hub::sum_blades(res.root, m_.blades);
    // The hub carries the blades' weight too; the thrust is the aerodynamic part.
    res.CT = (res.hub.mean[2] + m_.blades * m_.blade_weight() * std::cos(controls.alpha_R)) *
             m_.thrust_coefficient_scale();
    res.lambda_mean = inflow_.lambda_mean();
    inflow_.state_from({res.CT, n, stations, circulation, height}, inflow_next.data());
    hub::harmonic(wtip, 1, res.tip_flap_1c, res.tip_flap_1s);

    Eigen::Matrix<double, 19, 1> z;
    z << res.hub.mean, res.hub.harmonics, res.lambda_mean / m_.thrust_coefficient_scale();
    // Relative to the thrust, but never to less than the design weight (a rotor near zero thrust).
    const double scale =
        std::max(std::abs(res.hub.mean[2]), m_.config.flight.CW / m_.thrust_coefficient_scale());
    // The N_b/rev harmonics are the vibration outputs and much smaller than the mean loads: they are
    // held to the same tolerance relative to their own size (floored at 1 % of the thrust scale).
    const double hscale = std::max(res.hub.harmonics.cwiseAbs().maxCoeff(), 1e-2 * scale);
    const Eigen::Matrix<double, 19, 1> dz = (z - prev).cwiseAbs();
    res.last_change = std::max(dz.head<6>().maxCoeff() / scale, dz[18] / scale);
    if (opt.check_harmonics)
      res.last_change = std::max(res.last_change, dz.segment<12>(6).maxCoeff() / hscale);
    // An under-relaxed inflow moves by beta of its residual per revolution, and the loads with it:
    // the change is measured as if unrelaxed, so the tolerance means what it means at beta = 1.
    if (opt.inflow_relaxation != 1.0) res.last_change /= opt.inflow_relaxation;
    prev = z;
    if (rev + 1 >= opt.min_revolutions && res.last_change < opt.tolerance) {
      res.converged = true;
      break;
    }
    // The circulation-inflow loop of a free wake with small cores has a gain the mixing does not hold
    // (solver.inflow_relaxation): the inflow state is under-relaxed first. Its fixed point is the same.
    if (opt.inflow_relaxation != 1.0)
      for (int i = 0; i < ni; ++i)
        inflow_next[i] = inflow_state_[i] + opt.inflow_relaxation * (inflow_next[i] - inflow_state_[i]);
    // The next revolution starts from the mixed state (not after the first revolution: from a cold
    // start its transient would dominate the history).
    if (rev >= 1) {
      std::copy(y_start.begin(), y_start.end(), ext_start.begin());
      std::copy(y.begin(), y.end(), ext_end.begin());
      std::copy(inflow_state_.begin(), inflow_state_.end(), ext_start.begin() + ny);
      std::copy(inflow_next.begin(), inflow_next.end(), ext_end.begin() + ny);
      mixer.mix(ext_start, ext_end);
      std::copy(ext_end.begin(), ext_end.begin() + ny, y.begin());
      std::copy(ext_end.begin() + ny, ext_end.end(), inflow_next.begin());
    }
    inflow_state_ = inflow_next;
    inflow_.update(flight, inflow_state_.data());
  }
  if (!res.converged && res.message.empty())
    res.message = "no periodic steady state within " + std::to_string(opt.max_revolutions) +
                  " revolutions (last change " + std::to_string(res.last_change) + ")";
  if (!res.converged) {
    inflow_state_ = entry_state;
    inflow_.update(flight, inflow_state_.data());
  }
  res.steps = steps_acc;
  res.rhs_evaluations = evals_acc;
  return res;
}

}  // namespace rs::dynamics
