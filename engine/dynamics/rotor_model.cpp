#include "engine/dynamics/rotor_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/structure/cantilever_basis.hpp"

namespace rs::dynamics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void tabulate(const structure::BladeModes& modes, const std::vector<double>& x, const std::vector<double>& w,
              ModeTable& t) {
  const int n = static_cast<int>(x.size());
  const int nw = modes.flap.count(), nv = modes.lag.count(), np = modes.torsion.count();
  t.n = n;
  t.x = x;
  t.weight = w;
  t.W.assign(nw * n, 0.0), t.W1.assign(nw * n, 0.0), t.W2.assign(nw * n, 0.0);
  t.V.assign(nv * n, 0.0), t.V1.assign(nv * n, 0.0), t.V2.assign(nv * n, 0.0);
  t.P.assign(np * n, 0.0), t.P1.assign(np * n, 0.0);
  double d2 = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < nw; ++j) modes.flap.eval(j, x[i], t.W[j * n + i], t.W1[j * n + i], t.W2[j * n + i]);
    for (int j = 0; j < nv; ++j) modes.lag.eval(j, x[i], t.V[j * n + i], t.V1[j * n + i], t.V2[j * n + i]);
    for (int j = 0; j < np; ++j) modes.torsion.eval(j, x[i], t.P[j * n + i], t.P1[j * n + i], d2);
  }
  // Foreshortening integrals int_0^x f_j' f_k' by a 24-point rule on [0, x_i]: the integrands are
  // smooth (products of cantilever-mode slopes), so this is exact to round-off for 3 modes.
  auto fill = [&](const structure::ModeSet& set, std::vector<double>& c) {
    const int m = set.count();
    c.assign(m * m * n, 0.0);
    for (int i = 0; i < n; ++i) {
      const structure::Quadrature gq = structure::gauss_legendre(24, 0.0, x[i]);
      for (std::size_t g = 0; g < gq.x.size(); ++g) {
        double f[8], s[8], dd;
        for (int j = 0; j < m; ++j) set.eval(j, gq.x[g], f[j], s[j], dd);
        for (int j = 0; j < m; ++j)
          for (int k = 0; k < m; ++k) c[(j * m + k) * n + i] += gq.w[g] * s[j] * s[k];
      }
    }
  };
  fill(modes.flap, t.Cw);
  fill(modes.lag, t.Cv);
}

}  // namespace

double RotorModel::force_scale() const {
  return mass_per_length * config.rotor.omega * config.rotor.omega * config.rotor.radius *
         config.rotor.radius;
}
double RotorModel::moment_scale() const {
  return force_scale() * config.rotor.radius;
}
double RotorModel::thrust_coefficient_scale() const {
  return 1.0 / (rho * std::numbers::pi);
}

RotorModel make_rotor_model(const CaseConfig& cfg, actuators::TableCache* tables) {
  RotorModel m;
  m.config = cfg;
  const auto& r = cfg.rotor;
  m.blades = r.blades;
  m.e = r.root_offset;
  m.length = 1.0 - r.root_offset;
  m.precone = r.precone_deg * kDeg;
  m.cos_precone = std::cos(m.precone);
  m.sin_precone = std::sin(m.precone);
  m.twist = r.twist_deg * kDeg;
  const double chord = r.chord / r.radius;
  m.semichord = 0.5 * chord;
  // Lock number gamma = rho a c R^4 / I_b with I_b = m0 R^3 / 3 (uniform blade) fixes m0.
  m.mass_per_length = 3.0 * cfg.flight.density * r.lock_lift_slope * r.chord * r.radius / r.lock_number;
  m.rho = cfg.flight.density * r.radius * r.radius / m.mass_per_length;
  m.gravity = cfg.flight.gravity / (r.omega * r.omega * r.radius);
  m.tip_mach = r.omega * r.radius / cfg.flight.speed_of_sound;
  const double km = cfg.blade.radius_of_gyration * chord;
  m.km_sq = km * km;
  m.propeller_sq = m.km_sq;  // thin section: k_m1 = 0, k_m2 = k_m

  const structure::BladeModeInput in = structure::blade_mode_input(cfg);
  m.modes = structure::compute_blade_modes(in);
  m.flap_stiffness = m.modes.flap_stiffness;
  m.lag_stiffness = m.modes.lag_stiffness;
  m.torsion_stiffness = m.modes.torsion_stiffness;
  m.nw = m.modes.flap.count();
  m.nv = m.modes.lag.count();
  m.np = m.modes.torsion.count();
  m.nq = m.nw + m.nv + m.np;
  if (m.nw > 8 || m.nv > 8 || m.np > 8) throw std::invalid_argument("at most 8 modes per direction");

  const structure::Quadrature qs = structure::structural_quadrature(in, m.length, cfg.blade.gauss_points);
  tabulate(m.modes, qs.x, qs.w, m.structure);
  for (double x : qs.x) {
    m.flap_stiffness_at.push_back(m.flap_stiffness *
                                  structure::relative_stiffness(in, structure::Direction::flap, x));
    m.lag_stiffness_at.push_back(m.lag_stiffness *
                                 structure::relative_stiffness(in, structure::Direction::lag, x));
    m.torsion_stiffness_at.push_back(m.torsion_stiffness *
                                     structure::relative_stiffness(in, structure::Direction::torsion, x));
    m.mass_at.push_back(structure::relative_mass(in, x));
  }
  m.blade_mass = in.mass ? in.mass->total() : m.length;
  // Aerodynamic stations are Gauss points over [cutout, tip] so the airload projection on the modes
  // is a Gauss quadrature of its own (no airloads inboard of the cutout, seed Fig. 3.1).
  const double x_cut = cfg.aero.root_cutout - m.e;
  if (x_cut < 0.0) throw std::invalid_argument("aero.root_cutout lies inboard of the root offset");
  const structure::Quadrature qa = structure::gauss_legendre(cfg.aero.stations, x_cut, m.length);
  tabulate(m.modes, qa.x, qa.w, m.aero);

  m.mass.assign(m.nq, 1.0);
  for (int j = 0; j < m.np; ++j) m.mass[m.nw + m.nv + j] = m.km_sq;  // int k_m^2 Phi_j^2 = k_m^2
  m.damping.assign(m.nq, 0.0);
  const double zeta = cfg.blade.damping_ratio;
  for (int j = 0; j < m.nw; ++j) m.damping[j] = 2.0 * zeta * m.modes.flap.frequency(j) * m.mass[j];
  for (int j = 0; j < m.nv; ++j)
    m.damping[m.nw + j] = 2.0 * zeta * m.modes.lag.frequency(j) * m.mass[m.nw + j];
  for (int j = 0; j < m.np; ++j)
    m.damping[m.nw + m.nv + j] = 2.0 * zeta * m.modes.torsion.frequency(j) * m.mass[m.nw + m.nv + j];

  m.section = aero::make_section_params(cfg.aero, m.semichord, m.aero.n);
  m.aero_states_per_station = aero::states_per_station(m.section);
  std::vector<double> station_r(m.aero.n);
  for (int i = 0; i < m.aero.n; ++i) station_r[i] = m.e + m.aero.x[i];
  m.afc = actuators::AfcModel(cfg, station_r, m.semichord, cfg.rotor.omega * cfg.rotor.radius, tables);
  m.microflap = actuators::MicroflapModel(cfg.actuator, station_r, m.semichord, tables);
  return m;
}

}  // namespace rs::dynamics
