#include "engine/case/control_runs.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/control/jet_power.hpp"

namespace rs {

Eigen::VectorXd control_vector(const ActuatorConfig& a) {
  Eigen::VectorXd u(8);
  u << a.u2c, a.u2s, a.u3c, a.u3s, a.u4c, a.u4s, a.u5c, a.u5s;
  return u;
}

CaseConfig with_control(const CaseConfig& cfg, const Eigen::VectorXd& u, bool discrete) {
  if (u.size() != 8 || !u.allFinite())
    throw std::invalid_argument("closed loop: the control vector must have 8 finite harmonics u2c ... u5s");
  CaseConfig c = cfg;
  ActuatorConfig& a = c.actuator;
  a.signal = ActuationSignal::harmonic;
  a.u2c = u[0], a.u2s = u[1], a.u3c = u[2], a.u3s = u[3];
  a.u4c = u[4], a.u4s = u[5], a.u5c = u[6], a.u5s = u[7];
  a.discrete = discrete;
  return c;
}

CaseStart start_from(const CaseResult& from) {
  return CaseStart{from.trim_rad, from.trim_jacobian, from.periodic_state, from.wake_state};
}

CaseResult run_at_control(const CaseConfig& cfg, const CaseResult& from, const Eigen::VectorXd& u,
                          bool discrete) {
  CaseOptions opt;
  opt.start = start_from(from);
  opt.hold_trim = true;
  return run_case(with_control(cfg, u, discrete), opt);
}

Eigen::VectorXd z_of_control(const CaseConfig& cfg, const CaseResult& baseline, const Eigen::VectorXd& u) {
  const CaseResult r = run_at_control(cfg, baseline, u);
  if (!r.converged) throw std::runtime_error("closed loop: a run at a control did not converge: " + r.reason);
  return r.hub_harmonics_nd;
}

control::HarmonicLimit actuator_limit(const CaseConfig& cfg) {
  const ActuatorConfig& a = cfg.actuator;
  switch (a.kind) {
    case ActuatorKind::afc: {
      const double p = cfg.control.saturation_power_kw.value_or(a.jet_power_full_kw);
      return control::afc_limit(control::afc_amplitude_limit(p, a.jet_power_full_kw));
    }
    case ActuatorKind::microflap: {
      control::HarmonicLimit l;
      l.c0 = 0.0;
      l.lo = std::max(-1.0, -2.0 * a.microflap_delta0 / a.microflap_max);
      l.hi = std::min(1.0, 2.0 * (a.microflap_max - a.microflap_delta0) / a.microflap_max);
      control::check_limit(l);
      return l;
    }
    case ActuatorKind::none:
      break;
  }
  throw std::invalid_argument(
      "closed loop: control.hhc needs an actuator (actuator.kind = afc or microflap)");
}

}  // namespace rs
