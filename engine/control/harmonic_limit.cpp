#include "engine/control/harmonic_limit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rs::control {

namespace {

int max_harmonic(const HarmonicLimit& l) {
  return *std::max_element(l.harmonics.begin(), l.harmonics.end());
}

void check_u(const HarmonicLimit& l, const Eigen::VectorXd& u) {
  if (u.size() != 2 * static_cast<Eigen::Index>(l.harmonics.size()))
    throw std::invalid_argument("harmonic limit: u has " + std::to_string(u.size()) + " entries, the limit " +
                                std::to_string(2 * l.harmonics.size()));
}

}  // namespace

HarmonicLimit afc_limit(double u_lim) {
  HarmonicLimit l;
  l.c0 = 0.0;
  l.lo = -u_lim;
  l.hi = u_lim;
  return l;
}

HarmonicLimit microflap_limit(double delta0, double delta_max) {
  HarmonicLimit l;
  l.c0 = delta0;
  l.lo = 0.0;
  l.hi = delta_max;
  return l;
}

void check_limit(const HarmonicLimit& l) {
  if (l.harmonics.empty()) throw std::invalid_argument("harmonic limit: no harmonics");
  for (int N : l.harmonics)
    if (N <= 0) throw std::invalid_argument("harmonic limit: harmonics must be >= 1");
  if (!std::isfinite(l.c0) || !std::isfinite(l.lo) || !std::isfinite(l.hi))
    throw std::invalid_argument("harmonic limit: c0, lo and hi must be finite");
  if (l.lo > l.hi) throw std::invalid_argument("harmonic limit: lo > hi");
  if (l.c0 < l.lo || l.c0 > l.hi)
    throw std::invalid_argument(
        "harmonic limit: the static part c0 lies outside [lo, hi]; a signal without mean cannot stay inside");
  if (l.grid_points < 8 * max_harmonic(l))
    throw std::invalid_argument(
        "harmonic limit: grid_points must be >= 8 per period of the highest harmonic (" +
        std::to_string(8 * max_harmonic(l)) + ")");
}

double grid_overshoot_fraction(const HarmonicLimit& l) {
  const double K = max_harmonic(l);
  const double h = 2.0 * std::numbers::pi / l.grid_points;
  return K * K * h * h / 8.0;
}

double grid_margin(const HarmonicLimit& l) {
  if (!l.tighten) return 0.0;
  const double eps = grid_overshoot_fraction(l);
  return eps / (1.0 - eps) * std::max(l.hi - l.c0, l.c0 - l.lo);
}

double harmonic_signal(const HarmonicLimit& l, const Eigen::VectorXd& u, double psi) {
  check_u(l, u);
  double v = l.c0;
  for (std::size_t i = 0; i < l.harmonics.size(); ++i) {
    const double a = l.harmonics[i] * psi;
    v += u(2 * i) * std::cos(a) + u(2 * i + 1) * std::sin(a);
  }
  return v;
}

void limit_constraints(const HarmonicLimit& l, Eigen::MatrixXd& A, Eigen::VectorXd& b) {
  check_limit(l);
  const int M = l.grid_points;
  const Eigen::Index n = 2 * static_cast<Eigen::Index>(l.harmonics.size());
  const double delta = grid_margin(l);
  A.resize(2 * M, n);
  b.resize(2 * M);
  for (int i = 0; i < M; ++i) {
    const double psi = 2.0 * std::numbers::pi * i / M;
    for (std::size_t k = 0; k < l.harmonics.size(); ++k) {
      const double a = l.harmonics[k] * psi;
      A(i, 2 * k) = std::cos(a);
      A(i, 2 * k + 1) = std::sin(a);
    }
    A.row(M + i) = -A.row(i);
    b(i) = l.hi - l.c0 - delta;
    b(M + i) = l.c0 - l.lo - delta;
  }
}

LimitCheck check_on_grid(const HarmonicLimit& l, const Eigen::VectorXd& u, int points) {
  check_u(l, u);
  if (points <= 0) throw std::invalid_argument("check_on_grid: points must be > 0");
  LimitCheck c;
  c.max_excess = -std::numeric_limits<double>::infinity();
  c.max_signal = -std::numeric_limits<double>::infinity();
  c.min_signal = std::numeric_limits<double>::infinity();
  for (int i = 0; i < points; ++i) {
    const double psi = 2.0 * std::numbers::pi * i / points;
    const double v = harmonic_signal(l, u, psi);
    c.max_signal = std::max(c.max_signal, v);
    c.min_signal = std::min(c.min_signal, v);
    const double excess = std::max(v - l.hi, l.lo - v);
    if (excess > c.max_excess) {
      c.max_excess = excess;
      c.psi = psi;
    }
  }
  return c;
}

}  // namespace rs::control
