#pragma once
// The self-induced velocity of a curved vortex filament that straight segments miss
// (wake.self_induction = "curved").
//
// A point of a curved filament moves along the binormal at about (Gamma kappa / 4 pi) ln(1 / (kappa a)):
// the local induction of the filament's own curvature (a thin ring moves at Saffman's speed, below).
// Straight segments lose most of it, twice over:
//  - the two segments that meet at a marker induce nothing there (it lies on both their lines);
//  - the regularised segment law (kernels/biot_savart.hpp) takes its core factor from the distance h
//    between the point and the segment's line, which along a curved filament is only kappa s^2 / 2 at
//    arc distance s. So every segment within s ~ sqrt(2 a / kappa) of the marker is damped as if it
//    passed through the core, however far along the filament it is.
// A ring of 36 to 288 segments then moves at 0.41-0.64 of Saffman's speed, the same for any number of
// segments (tests/unit/inflow_filament_curvature.cpp): the straight-segment wake's tip vortices
// descend and convect too slowly by their own induction, at any resolution.
//
// The correction replaces, at each interior point of one filament, the part of that filament near it:
//  - the two segments that meet there by the circular arc through the point and its two neighbours
//    (curvature kappa, binormal b), with Rosenhead-Moore's regularisation |r|^2 + delta^2 (Moore,
//    Proc. R. Soc. A 1972): per side of arc length S, (Gamma kappa / 8 pi) G(S) along b with
//      G(S) = asinh(S / delta) - S / sqrt(S^2 + delta^2) + ln(tan(kappa S / 4) / (kappa S / 4)),
//    the small-arc integral plus the circle's own correction far from the core;
//  - the next segments on either side, out to the first whose line passes more than kFarCores core
//    radii from the point, by the same straight segments with Rosenhead-Moore's regularisation,
//      u = Gamma / (4 pi) c [r0.r1 / sqrt(|r1|^2 + delta^2) - r0.r2 / sqrt(|r2|^2 + delta^2)]
//          / (|c|^2 + delta^2 |r0|^2),   c = r1 x r2,
//    (the Biot-Savart integral of Rosenhead-Moore's kernel along the segment, regular along the
//    filament as well as across it), in place of the segment law's value there. Beyond them the
//    segment law's core factor is within 0.2 % of 1, and the kernel's sum stands.
// delta is chosen so that a thin ring moves at Saffman's speed for the core's own swirl v(r)
// (Saffman, "Vortex Dynamics", 1992, §10.3; without axial flow):
//   U = Gamma / (4 pi R) [ln(8 R / a) - 1/2 + A],  A = lim_r [(4 pi^2 / Gamma^2) int_0^r v^2 s ds - ln(r /
//   a)],
// A = 1/4 for Rankine's core (Kelvin's -1/4), 0 for Vatistas n = 2 (v ~ r / sqrt(r^4 + a^4)) and -1/2
// for Scully's n = 1 (v ~ r / (r^2 + a^2)). Rosenhead-Moore's ring moves at ln(8 R / delta) - 1, so
// delta = a e^(-1/2) for Vatistas' core and delta = a for Scully's. The polygon and the arc then give
// Saffman's speed within 1.6 % from 36 segments per turn, for cores of 0.002-0.1 R (the test).
//
// Everything here is per unit circulation times each segment's own Gamma; the arc takes the mean of
// its two segments' circulations and cores. No allocation; serial, so the bits do not depend on the
// threads.
#include <cstddef>

#include "kernels/biot_savart.hpp"

namespace rs::inflow {

// One filament: K segments through K + 1 points, segment k from point k to point k + 1 (its
// vorticity along that direction, circulation gamma[k], core radius core[k] > 0).
struct FilamentLine {
  std::size_t segments = 0;
  const double *x = nullptr, *y = nullptr, *z = nullptr;  // K + 1 points
  const double* gamma = nullptr;                          // K
  const double* core = nullptr;                           // K
};

// The segment-law core factor below which a segment of the same filament is taken as "near" (its
// line within kFarCores core radii of the point): at 4 radii Vatistas' factor is 0.998.
inline constexpr double kFarCores = 4.0;

// Adds the correction above to (u, v, w)[n] for the points first + n, n < count, of the filament
// (velocities accumulated like the kernels'); the end points 0 and K have none.
void add_curvature_induction(kernels::VortexCore core, const FilamentLine& line, std::size_t first,
                             std::size_t count, double* u, double* v, double* w);

}  // namespace rs::inflow
