#pragma once
// Biot-Savart velocity of straight vortex segments with a regularised core (Leishman, "Principles of
// Helicopter Aerodynamics", 2nd ed., ch. 10; Vatistas et al. 1991; the seed's free wake, 4.32-4.34).
// For a segment from A to B of circulation Gamma and a point P, with r1 = P - A, r2 = P - B,
// r0 = B - A, the singular segment law (Katz & Plotkin 2.68)
//   u = Gamma / (4 pi) (r1 x r2) / |r1 x r2|^2 r0 . (r1 / |r1| - r2 / |r2|)
// is regularised by the core factor h^2 / (rc^(2n) + h^(2n))^(1/n), h = |r1 x r2| / |r0| the distance
// from the segment's line, rc the core radius: n = 1 is Scully's core, n = 2 Vatistas'. Multiplied
// out, with c = r1 x r2 and L = |r0|:
//   Scully:    u = Gamma / (4 pi) c (r0 . e) / (|c|^2 + rc^2 L^2)
//   Vatistas:  u = Gamma / (4 pi) c (r0 . e) / sqrt(|c|^4 + rc^4 L^4),   e = r1 / |r1| - r2 / |r2|,
// which is finite everywhere for rc > 0: zero on the segment's line (c = 0) and at its end points.
// Both are evaluated as f = [(r0 . r1) |r2| - (r0 . r2) |r1|] / (|r1| |r2| D) with explicit fused
// multiply-adds: three square roots and one division per interaction.
// The same velocity is linear in Gamma, so an influence coefficient is the velocity at Gamma = 1.
//
// Layout: struct of arrays, one array per coordinate. Velocities are accumulated (+=), so several
// segment sets can be summed into one target set. Units are the caller's (consistent lengths,
// velocity = Gamma / length).
#include <cstddef>

namespace rs::kernels {

enum class VortexCore { scully, vatistas };

struct SegmentSet {
  std::size_t count = 0;
  const double *ax = nullptr, *ay = nullptr, *az = nullptr;  // start points
  const double *bx = nullptr, *by = nullptr, *bz = nullptr;  // end points (vorticity from A to B)
  const double* gamma = nullptr;                             // circulation, right-handed about A -> B
  const double* core = nullptr;                              // core radius rc > 0
};

struct PointSet {
  std::size_t count = 0;
  const double *x = nullptr, *y = nullptr, *z = nullptr;
};

struct VelocitySet {
  double *u = nullptr, *v = nullptr, *w = nullptr;  // per point, accumulated
};

// Plain double loops over points and segments: the reference the vector versions are tested against.
void induced_velocity_scalar(VortexCore core, const SegmentSet& segments, const PointSet& points,
                             const VelocitySet& out);
// xsimd batches over segments for each point: every interaction is computed with the scalar
// version's operations (so each equals it bit for bit); the sum over segments runs per lane and is
// reduced at the end, so the totals differ from the scalar ones by round-off only.
void induced_velocity_simd(VortexCore core, const SegmentSet& segments, const PointSet& points,
                           const VelocitySet& out);

// Influence coefficients: the velocity at point i of segment j at unit circulation, written (not
// accumulated) to cx/cy/cz[i * segments.count + j]; segments.gamma is not read.
void influence_coefficients_scalar(VortexCore core, const SegmentSet& segments, const PointSet& points,
                                   double* cx, double* cy, double* cz);
void influence_coefficients_simd(VortexCore core, const SegmentSet& segments, const PointSet& points,
                                 double* cx, double* cy, double* cz);

}  // namespace rs::kernels
