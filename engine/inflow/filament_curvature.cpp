#include "engine/inflow/filament_curvature.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace rs::inflow {
namespace {

constexpr double kInv4Pi = 0.25 / std::numbers::pi;

using Vec = Eigen::Vector3d;
Vec at(const FilamentLine& l, std::size_t k) {
  return {l.x[k], l.y[k], l.z[k]};
}

// Rosenhead-Moore's delta that moves a thin ring at Saffman's speed for the core (header).
double moore_delta(kernels::VortexCore core, double a) {
  return core == kernels::VortexCore::vatistas ? a * std::exp(-0.5) : a;
}

// G(S) of one side of the arc (header): the regularised small-arc integral, and the circle's
// ln(tan q / q), q = kappa S / 4 <= pi / 4 since S is at most half the circle.
double arc_side(double S, double kappa, double delta) {
  const double q = 0.25 * kappa * S;
  const double circle = q > 1e-6 ? std::log(std::tan(q) / q) : q * q / 3.0;
  return std::asinh(S / delta) - S / std::hypot(S, delta) + circle;
}

// Segment s of the filament at P: the perpendicular distance of P from its line, and the
// Rosenhead-Moore velocity less the segment law's (kernels/biot_savart.hpp), both per Gamma_s.
struct Replaced {
  double h;
  Vec du;
};
Replaced replace(kernels::VortexCore core, const FilamentLine& l, std::size_t s, const Vec& P) {
  const Vec A = at(l, s), B = at(l, s + 1);
  const Vec r1 = P - A, r2 = P - B, r0 = B - A;
  const Vec c = r1.cross(r2);
  const double l2 = r0.dot(r0), c2 = c.dot(c);
  const double d = moore_delta(core, l.core[s]), d2 = d * d;
  const double f = kInv4Pi *
                   (r0.dot(r1) / std::sqrt(r1.dot(r1) + d2) - r0.dot(r2) / std::sqrt(r2.dot(r2) + d2)) /
                   (c2 + d2 * l2);
  double u = 0.0, v = 0.0, w = 0.0;
  const double one = 1.0;
  const kernels::SegmentSet seg{1,           l.x + s,     l.y + s, l.z + s,   l.x + s + 1,
                                l.y + s + 1, l.z + s + 1, &one,    l.core + s};
  kernels::induced_velocity_scalar(core, seg, {1, &P.x(), &P.y(), &P.z()}, {&u, &v, &w});
  return {std::sqrt(c2 / l2), f * c - Vec(u, v, w)};
}

}  // namespace

void add_curvature_induction(kernels::VortexCore core, const FilamentLine& line, std::size_t first,
                             std::size_t count, double* u, double* v, double* w) {
  const std::size_t K = line.segments;
  for (std::size_t n = 0; n < count; ++n) {
    const std::size_t k = first + n;
    if (k == 0 || k >= K) continue;
    const Vec P = at(line, k);
    Vec du = Vec::Zero();
    // The arc through the point and its neighbours, in place of the two segments that meet there
    // (which induce nothing at their common end).
    const Vec a = P - at(line, k - 1), b = at(line, k + 1) - P;
    const Vec ab = a.cross(b);
    const double s = ab.norm(), la = a.norm(), lb = b.norm();
    if (s > 0.0 && la > 0.0 && lb > 0.0) {
      const double kappa = 2.0 * s / (la * lb * (a + b).norm());
      auto arc = [&](double chord) { return 2.0 / kappa * std::asin(std::min(1.0, 0.5 * kappa * chord)); };
      const double gamma = 0.5 * (line.gamma[k - 1] + line.gamma[k]);
      const double delta = moore_delta(core, 0.5 * (line.core[k - 1] + line.core[k]));
      const double m = gamma * kappa * 0.5 * kInv4Pi *
                       (arc_side(arc(la), kappa, delta) + arc_side(arc(lb), kappa, delta)) / s;
      du = m * ab;
    }
    // The near segments on either side, out to the first whose line passes beyond kFarCores radii.
    auto near = [&](std::size_t seg) {
      const Replaced r = replace(core, line, seg, P);
      if (!(r.h <= kFarCores * line.core[seg])) return false;
      du += line.gamma[seg] * r.du;
      return true;
    };
    std::size_t seg = k + 1;
    while (seg < K && near(seg)) ++seg;
    seg = k - 1;
    while (seg > 0 && near(seg - 1)) --seg;
    u[n] += du.x(), v[n] += du.y(), w[n] += du.z();
  }
}

}  // namespace rs::inflow
