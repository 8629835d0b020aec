#include "engine/case/trim_equations.hpp"

#include <cmath>
#include <numbers>

#include "engine/trim/tail_rotor.hpp"

namespace rs::trimeq {

Airframe airframe_loads(const dynamics::RotorModel& m, double mu, const TrimVector& t) {
  const CaseConfig& cfg = m.config;
  Airframe a;
  a.weight = cfg.flight.CW * m.rho * std::numbers::pi;
  // The blades' weight reaches the airframe through the hub loads (their gravity is in the blade
  // model), so the rest of the helicopter weighs W less the blades.
  a.airframe_weight = a.weight - m.blades * m.blade_weight();
  const double V = mu / std::cos(t[4]);  // flight speed / (Omega R) (seed 4.42)
  a.drag = 0.5 * m.rho * V * V * cfg.fuselage.drag_coefficient * std::numbers::pi;  // C.13
  const double V_si = V * cfg.rotor.omega * cfg.rotor.radius;
  const auto tr = trim::tail_rotor(cfg.tail_rotor, t[3], V_si, cfg.flight.density);
  a.tail_thrust = tr.thrust / m.force_scale();
  a.tail_power_w = tr.power;
  return a;
}

Eigen::Matrix<double, 6, 1> propulsive_residuals(const dynamics::RotorModel& m, double mu,
                                                 const TrimVector& t,
                                                 const Eigen::Matrix<double, 6, 1>& hub) {
  const CaseConfig& cfg = m.config;
  const Airframe a = airframe_loads(m, mu, t);
  const double al = t[4], ph = t[5];
  // Frame "1" is the shaft frame pitched forward by alpha_R and rolled by phi_R from the level frame
  // "0" (x0 aft, z0 up, seed B.1): the weight and the drag (along +x0) in "1" components.
  const double down[3] = {-std::sin(al), -std::cos(al) * std::sin(ph), -std::cos(al) * std::cos(ph)};
  const double aft[3] = {std::cos(al), -std::sin(al) * std::sin(ph), -std::sin(al) * std::cos(ph)};
  double G[3], D[3];
  for (int k = 0; k < 3; ++k) G[k] = a.airframe_weight * down[k], D[k] = a.drag * aft[k];
  const double T[3] = {0.0, a.tail_thrust, 0.0};
  const double r_cg[3] = {cfg.fuselage.x_cg, 0.0, -cfg.fuselage.z_cg};
  const double r_ac[3] = {cfg.fuselage.x_ac, 0.0, -cfg.fuselage.z_ac};
  const double r_tr[3] = {cfg.tail_rotor.x_hub, 0.0, cfg.tail_rotor.z_hub};
  auto cross = [](const double* u, const double* v, int k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    return u[i] * v[j] - u[j] * v[i];
  };
  Eigen::Matrix<double, 6, 1> r;
  for (int k = 0; k < 3; ++k) {
    r[k] = (hub[k] + G[k] + D[k] + T[k]) / a.weight;
    r[3 + k] = (hub[3 + k] + cross(r_cg, G, k) + cross(r_ac, D, k) + cross(r_tr, T, k)) / a.weight;
  }
  return r;
}

TrimVector initial_trim_guess(const dynamics::RotorModel& m, double mu) {
  const CaseConfig& cfg = m.config;
  const double sigma = cfg.rotor.blades * cfg.rotor.chord / (std::numbers::pi * cfg.rotor.radius);
  const double a = 5.73;
  const double CT = cfg.flight.CW;
  const double alpha = 0.5 * mu * mu * cfg.fuselage.drag_coefficient / CT;  // D/W
  // Glauert inflow at this thrust and tilt.
  double lam = std::sqrt(CT / 2.0);
  for (int i = 0; i < 50; ++i) lam = mu * std::tan(alpha) + CT / (2.0 * std::sqrt(mu * mu + lam * lam));
  const double theta0 = (2.0 * CT / (sigma * a) + 0.5 * lam) / (1.0 / 3.0 + 0.5 * mu * mu);
  const double theta1s = -(8.0 / 3.0) * mu * theta0 / (1.0 + 1.5 * mu * mu);
  TrimVector t;
  t << theta0, 0.0, theta1s, 8.0 * std::numbers::pi / 180.0, alpha, 0.0;
  return t;
}

}  // namespace rs::trimeq
