#include "engine/structure/blade_modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rs::structure {
namespace {

const char* name(Direction d) {
  switch (d) {
    case Direction::flap:
      return "flap";
    case Direction::lag:
      return "lag";
    case Direction::torsion:
      return "torsion";
  }
  return "?";
}

void check(const BladeModeInput& in) {
  auto bad = [](const std::string& m) { throw std::invalid_argument("blade modes: " + m); };
  if (!(in.root_offset >= 0 && in.root_offset < 1)) bad("root offset e/R must be in [0, 1)");
  if (in.ritz_functions < 1 || in.ritz_functions > 60) bad("ritz_functions must be in 1..60");
  if (!(in.omega_ratio >= 0)) bad("omega_ratio must be >= 0");
  if (!(in.km_sq > 0)) bad("torsional radius of gyration k_m^2 must be positive");
  if (in.flap_modes < 0 || in.lag_modes < 0 || in.torsion_modes < 0) bad("mode counts must be >= 0");
  if (in.flap_modes > in.ritz_functions || in.lag_modes > in.ritz_functions ||
      in.torsion_modes > in.ritz_functions)
    bad("cannot ask for more modes than Ritz functions");
}

// K(s) = s * stiff + omega_ratio^2 * rot, against mass: the Ritz matrices of one direction on the
// cantilever basis, s being EI or GJ (seed app. C: spanwise integrals by Gaussian quadrature).
struct Ritz {
  Eigen::MatrixXd mass, stiff, rot;
};

// The tables' stations inside (0, L), as span coordinates, with 0 and L, sorted.
std::vector<double> table_cuts(const BladeModeInput& in, double L) {
  std::vector<double> cuts{0.0, L};
  for (const std::vector<double>* nodes :
       {in.distribution ? &in.distribution->nodes() : nullptr, in.mass ? &in.mass->nodes() : nullptr})
    if (nodes)
      for (double r : *nodes)
        if (r - in.root_offset > 0.0 && r - in.root_offset < L) cuts.push_back(r - in.root_offset);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  return cuts;
}

// 16-point Gauss-Legendre panels over [0, L], split at the stiffness and mass tables' stations: their
// piecewise-linear values have kinks there, which a panel across one integrates only to ~1e-4 (the
// modes' mass orthonormality, measured), a panel between them to round-off.
Quadrature span_quadrature(const BladeModeInput& in, double L, int panels) {
  const std::vector<double> cuts = table_cuts(in, L);
  if (cuts.size() == 2) return gauss_legendre(16, 0.0, L, panels);
  Quadrature q;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    const int p = std::max(1, static_cast<int>(std::ceil(panels * (b - a) / L)));
    const Quadrature part = gauss_legendre(16, a, b, p);
    q.x.insert(q.x.end(), part.x.begin(), part.x.end());
    q.w.insert(q.w.end(), part.w.begin(), part.w.end());
  }
  return q;
}

Ritz ritz_matrices(const BladeModeInput& in, Direction d, const CantileverBasis& basis) {
  const int n = basis.size();
  const double e = in.root_offset, L = basis.length();
  // 16-point panels, at least one per basis function: the product of two modes of wavenumber beta_n
  // has ~beta_n L / pi half-waves, well resolved this way (tested by refining).
  const int panels = in.quadrature_panels > 0 ? in.quadrature_panels : std::max(4, n);
  const Quadrature q = span_quadrature(in, L, panels);
  Ritz r{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  Eigen::VectorXd f(n), d1(n), d2(n);
  for (std::size_t k = 0; k < q.x.size(); ++k) {
    const double x = q.x[k], w = q.w[k];
    for (int j = 0; j < n; ++j) {
      if (d == Direction::torsion)
        basis.torsion(j, x, f[j], d1[j], d2[j]);
      else
        basis.bending(j, x, f[j], d1[j], d2[j]);
    }
    const double wm = in.mass ? w * in.mass->at(e + x) : w;
    r.mass.noalias() += wm * f * f.transpose();
    const double ws = in.distribution ? w * relative_stiffness(in, d, x) : w;
    if (d == Direction::torsion) {
      r.stiff.noalias() += (ws / in.km_sq) * d1 * d1.transpose();
    } else {
      // Centrifugal tension at unit rotor speed: T = int_x^L m (e + xi) dxi.
      const double T = in.mass ? in.mass->tension(e + x) : e * (L - x) + 0.5 * (L * L - x * x);
      r.stiff.noalias() += ws * d2 * d2.transpose();
      r.rot.noalias() += (w * T) * d1 * d1.transpose();
    }
  }
  if (d == Direction::lag) r.rot -= r.mass;  // -Omega^2 v^2: in-plane centrifugal softening
  if (d == Direction::torsion) r.rot = ((in.km2_sq - in.km1_sq) / in.km_sq) * r.mass;  // propeller moment
  return r;
}

double stiffness_of(const BladeModeInput& in, Direction d) {
  switch (d) {
    case Direction::flap:
      return in.flap_stiffness;
    case Direction::lag:
      return in.lag_stiffness;
    case Direction::torsion:
      return in.torsion_stiffness;
  }
  return 0;
}

Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solve(const Ritz& r, double s, double omega_ratio) {
  const Eigen::MatrixXd K = s * r.stiff + (omega_ratio * omega_ratio) * r.rot;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, r.mass);
  if (es.info() != Eigen::Success) throw std::runtime_error("blade modes: eigen solve failed");
  return es;
}

// Signed square root: a negative omega^2 (possible only for a lag mode with nothing holding it)
// comes out as a negative frequency rather than NaN.
double freq(double lambda) {
  return lambda >= 0 ? std::sqrt(lambda) : -std::sqrt(-lambda);
}

}  // namespace

ModeSet::ModeSet(Direction direction, CantileverBasis basis, std::vector<ModeShape1D> shapes,
                 std::vector<double> frequencies)
    : direction_(direction),
      basis_(std::move(basis)),
      shapes_(std::move(shapes)),
      frequencies_(std::move(frequencies)) {}

void ModeSet::eval(int j, double x, double& f, double& d1, double& d2) const {
  const Eigen::VectorXd& c = shapes_.at(j).coefficients;
  f = d1 = d2 = 0;
  for (int i = 0; i < c.size(); ++i) {
    double g, g1, g2;
    if (direction_ == Direction::torsion)
      basis_.torsion(i, x, g, g1, g2);
    else
      basis_.bending(i, x, g, g1, g2);
    f += c[i] * g;
    d1 += c[i] * g1;
    d2 += c[i] * g2;
  }
}

ModeSet compute_modes(const BladeModeInput& in, Direction d, int count) {
  check(in);
  const double s = stiffness_of(in, d);
  if (!(s >= 0))
    throw std::invalid_argument(std::string("blade modes: ") + name(d) + " stiffness must be >= 0");
  CantileverBasis basis(in.ritz_functions, 1.0 - in.root_offset);
  const Ritz r = ritz_matrices(in, d, basis);
  const auto es = solve(r, s, in.omega_ratio);
  std::vector<ModeShape1D> shapes;
  std::vector<double> freqs;
  for (int j = 0; j < count; ++j) {
    // Eigen returns eigenvalues ascending with q^T M q = 1, i.e. int m f^2 = 1 already.
    Eigen::VectorXd c = es.eigenvectors().col(j);
    double tip = 0;
    for (int i = 0; i < c.size(); ++i) {
      double g, g1, g2;
      if (d == Direction::torsion)
        basis.torsion(i, basis.length(), g, g1, g2);
      else
        basis.bending(i, basis.length(), g, g1, g2);
      tip += c[i] * g;
    }
    if (tip < 0) c = -c;
    shapes.push_back({c});
    freqs.push_back(freq(es.eigenvalues()[j]));
  }
  return ModeSet(d, std::move(basis), std::move(shapes), std::move(freqs));
}

double relative_stiffness(const BladeModeInput& in, Direction d, double x) {
  return in.distribution ? in.distribution->at(d, in.root_offset + x) : 1.0;
}

double relative_mass(const BladeModeInput& in, double x) {
  return in.mass ? in.mass->at(in.root_offset + x) : 1.0;
}

Quadrature structural_quadrature(const BladeModeInput& in, double L, int points) {
  const std::vector<double> cuts = table_cuts(in, L);
  if (cuts.size() == 2) return gauss_legendre(points, 0.0, L);
  Quadrature q;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    const int n = std::max(3, static_cast<int>(std::lround(points * (b - a) / L)));
    const Quadrature part = gauss_legendre(n, a, b);
    q.x.insert(q.x.end(), part.x.begin(), part.x.end());
    q.w.insert(q.w.end(), part.w.begin(), part.w.end());
  }
  return q;
}

BladeModes compute_blade_modes(const BladeModeInput& in) {
  return {compute_modes(in, Direction::flap, in.flap_modes),
          compute_modes(in, Direction::lag, in.lag_modes),
          compute_modes(in, Direction::torsion, in.torsion_modes),
          in.flap_stiffness,
          in.lag_stiffness,
          in.torsion_stiffness};
}

double zero_stiffness_frequency(const BladeModeInput& in, Direction d) {
  check(in);
  CantileverBasis basis(in.ritz_functions, 1.0 - in.root_offset);
  return freq(solve(ritz_matrices(in, d, basis), 0.0, in.omega_ratio).eigenvalues()[0]);
}

double stiffness_for_frequency(const BladeModeInput& in, Direction d, double target) {
  check(in);
  CantileverBasis basis(in.ritz_functions, 1.0 - in.root_offset);
  const Ritz r = ritz_matrices(in, d, basis);
  const double goal = target * target;
  // lambda_1(s) is the minimum over shapes of Rayleigh quotients affine in s, so it is increasing
  // (the stiffness matrix is positive definite) and concave; the reachable targets are exactly those
  // above lambda_1(0), the zero-stiffness blade. For e = 0 that limit is 1/rev in flap (the rigid
  // hinged blade w = x is then an exact string mode) and 0 in lag (flap minus Omega^2), and torsion's is
  // the propeller frequency sqrt(km2^2 - km1^2)/km; the Ritz values sit slightly above these because the
  // clamped basis cannot make the root kink of a zero-stiffness blade.
  auto eval = [&](double s, double& lambda, double& slope) {
    const auto es = solve(r, s, in.omega_ratio);
    lambda = es.eigenvalues()[0];
    const Eigen::VectorXd q = es.eigenvectors().col(0);
    slope = q.dot(r.stiff * q);  // Hellmann-Feynman: d lambda/ds = q^T K_s q with q^T M q = 1
  };
  double lambda0, slope0;
  eval(0.0, lambda0, slope0);
  if (!(target > 0) || goal <= lambda0 * (1 + 1e-12) + 1e-300) {
    std::ostringstream m;
    m.precision(6);
    m << "the first " << name(d) << " frequency target " << target
      << "/rev cannot be reached: a zero-stiffness blade already has " << freq(lambda0)
      << "/rev (root offset e/R = " << in.root_offset << ", Omega/Omega_nom = " << in.omega_ratio << ", "
      << in.ritz_functions << " Ritz functions) and stiffness only raises it; give a target above that"
      << " (the continuous-beam floor is lower: 1/rev flap, 0 lag at e = 0; more Ritz functions approach it)";
    throw std::invalid_argument(m.str());
  }
  // Newton from s = 0 approaches the root from below without overshoot for a concave increasing
  // function; the bracket and bisection guard against round-off making that false.
  double lo = 0, hi = std::numeric_limits<double>::infinity(), s = 0, lambda = lambda0, slope = slope0;
  for (int it = 0; it < 200; ++it) {
    const double g = lambda - goal;
    if (std::abs(g) <= 1e-15 * goal) return s;
    if (g < 0)
      lo = s;
    else
      hi = s;
    double next = slope > 0 ? s - g / slope : std::numeric_limits<double>::quiet_NaN();
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : std::max(2 * lo, 1e-6);
    if (next == s) return s;
    s = next;
    eval(s, lambda, slope);
  }
  return s;  // converged to round-off: the loop only ends here when g cannot get below 1e-15
}

BladeModeInput blade_mode_input(const rs::CaseConfig& cfg) {
  if (!(cfg.rotor.radius > 0)) throw std::invalid_argument("blade modes: rotor.radius must be positive");
  if (!(cfg.rotor.chord > 0)) throw std::invalid_argument("blade modes: rotor.chord must be positive");
  if (!(cfg.blade.radius_of_gyration > 0))
    throw std::invalid_argument("blade modes: blade.radius_of_gyration must be positive");
  BladeModeInput in;
  in.root_offset = cfg.rotor.root_offset;
  const double km = cfg.blade.radius_of_gyration * cfg.rotor.chord / cfg.rotor.radius;
  in.km1_sq = 0;  // thin section: all polar inertia about the chordwise axis
  in.km2_sq = in.km_sq = km * km;
  in.omega_ratio = 1.0;
  in.ritz_functions = cfg.blade.ritz_functions;
  in.flap_modes = cfg.blade.flap_modes;
  in.lag_modes = cfg.blade.lag_modes;
  in.torsion_modes = cfg.blade.torsion_modes;
  if (!cfg.blade.stiffness_table.empty())
    in.distribution = std::make_shared<const StiffnessDistribution>(
        StiffnessDistribution::load(cfg.blade.stiffness_table, cfg.rotor.root_offset));
  if (!cfg.blade.mass_table.empty())
    in.mass = std::make_shared<const MassDistribution>(
        MassDistribution::load(cfg.blade.mass_table, cfg.rotor.root_offset));
  in.flap_stiffness = cfg.blade.flap_stiffness
                          ? *cfg.blade.flap_stiffness
                          : stiffness_for_frequency(in, Direction::flap, cfg.blade.flap_frequency);
  in.lag_stiffness = cfg.blade.lag_stiffness
                         ? *cfg.blade.lag_stiffness
                         : stiffness_for_frequency(in, Direction::lag, cfg.blade.lag_frequency);
  in.torsion_stiffness = cfg.blade.torsion_stiffness
                             ? *cfg.blade.torsion_stiffness
                             : stiffness_for_frequency(in, Direction::torsion, cfg.blade.torsion_frequency);
  return in;
}

std::vector<FanPoint> fan_plot(const BladeModeInput& nominal, const std::vector<double>& omega_ratios) {
  // The stiffnesses are per m0 Omega_nom^2 R^4 and time is 1/Omega_nom, so fixed dimensional
  // stiffness means: keep them and only scale the centrifugal terms by (Omega/Omega_nom)^2.
  std::vector<FanPoint> out;
  for (double r : omega_ratios) {
    BladeModeInput in = nominal;
    in.omega_ratio = r;
    const BladeModes m = compute_blade_modes(in);
    FanPoint p{r, {}, {}, {}};
    for (int j = 0; j < m.flap.count(); ++j) p.flap.push_back(m.flap.frequency(j));
    for (int j = 0; j < m.lag.count(); ++j) p.lag.push_back(m.lag.frequency(j));
    for (int j = 0; j < m.torsion.count(); ++j) p.torsion.push_back(m.torsion.frequency(j));
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace rs::structure
