#pragma once
// The actuator limit of HHC saturation (seed §5.2) as a bound on a harmonic signal over one revolution:
//
//   lo <= c0 + p(psi; u) <= hi   for all psi,   p(psi; u) = sum_N [u_Nc cos(N psi) + u_Ns sin(N psi)]
//
// with u ordered (u_Nc, u_Ns) per harmonic N as in DESIGN §4. The two devices of the seed:
//  - AFC (seed 5.23): the continuous jet signal u_cont = p must stay within |u_cont| <= u_lim, u_lim from
//    the jet-power limit (jet_power.hpp): c0 = 0, lo = -u_lim, hi = u_lim;
//  - microflap (seed 5.18): delta = delta0 + p must stay within 0 <= delta <= delta_max
//    (delta0 = 0.75 %c, delta_max = 1.5 %c, seed §5.3): c0 = delta0, lo = 0, hi = delta_max.
//
// The semi-infinite constraint is imposed on a uniform grid psi_i = 2 pi i / M (M = grid_points, default
// 720, 0.5 deg), 2M linear inequalities in u. Between grid points the signal can overshoot a little; the
// grid bounds are tightened so that the *continuous* constraint holds exactly:
//   p is a trigonometric polynomial of degree K (the highest harmonic, 5) without mean. By Bernstein's
//   inequality |p'| <= K max|p| and |p''| <= K^2 max|p| =: K^2 P. At an extremum psi* of p, p'(psi*) = 0,
//   and the nearest grid point is within h/2 (h = 2 pi / M), so by Taylor
//     |p(psi*)| - |p(psi_i)| <= 1/2 K^2 P (h/2)^2 = eps P,   eps = K^2 h^2 / 8.
//   Hence P <= G / (1 - eps) with G the largest |p| on the grid, and if the grid values keep a margin
//     delta = eps / (1 - eps) * B,   B = max(hi - c0, c0 - lo),
//   inside [lo, hi], the continuous signal stays inside [lo, hi]. For K = 5, M = 720: eps = 2.4e-4, so the
//   limit is tightened by 0.024 % of its half-range. (The first-order bound |p'| <= K P would cost 5 h/2
//   = 2.2 %.) tighten = false imposes the bounds at the grid points only.
#include <Eigen/Core>
#include <vector>

namespace rs::control {

struct HarmonicLimit {
  std::vector<int> harmonics{2, 3, 4, 5};  // N of each (cos, sin) pair of u, in order
  double c0 = 0.0;                         // the static part of the signal
  double lo = -1.0, hi = 1.0;              // bounds on c0 + p(psi)
  int grid_points = 720;                   // M
  bool tighten = true;                     // guarantee the continuous bound (see above)
};

// |u_cont(psi)| <= u_lim (seed 5.23, §5.2).
HarmonicLimit afc_limit(double u_lim);
// 0 <= delta0 + p <= delta_max (seed 5.18, §5.3), in the units of u (e.g. %c).
HarmonicLimit microflap_limit(double delta0 = 0.75, double delta_max = 1.5);

// Throws std::invalid_argument when the limit is malformed (no or non-positive harmonics, lo > hi,
// non-finite bounds, too coarse a grid: fewer than 8 points per period of the highest harmonic) or when
// no control can satisfy it (p has zero mean, so c0 must lie within [lo, hi]).
void check_limit(const HarmonicLimit& limit);

// eps = K^2 h^2 / 8 and the margin delta applied to each bound when tighten is set (0 otherwise).
double grid_overshoot_fraction(const HarmonicLimit& limit);
double grid_margin(const HarmonicLimit& limit);

// The signal c0 + p(psi; u).
double harmonic_signal(const HarmonicLimit& limit, const Eigen::VectorXd& u, double psi);

// The discretised constraint A u <= b: rows 0..M-1 are c0 + p(psi_i) <= hi - delta, rows M..2M-1 are
// -(c0 + p(psi_i)) <= -(lo + delta).
void limit_constraints(const HarmonicLimit& limit, Eigen::MatrixXd& A, Eigen::VectorXd& b);

struct LimitCheck {
  double max_excess = 0.0;  // max over the grid of max(c0 + p - hi, lo - c0 - p); <= 0 when satisfied
  double psi = 0.0;         // where (rad)
  double max_signal = 0.0, min_signal = 0.0;  // extremes of c0 + p on the grid
};
// Evaluates the constraint on a uniform grid of `points` azimuths (default 36000: 0.01 deg).
LimitCheck check_on_grid(const HarmonicLimit& limit, const Eigen::VectorXd& u, int points = 36000);

}  // namespace rs::control
