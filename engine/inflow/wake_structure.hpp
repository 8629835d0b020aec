#pragma once
// How the bound circulation of one azimuth is trailed into the wake (seed Figs. 4.4-4.5): which part
// rolls up into concentrated vortices, where they are released, and which circulation each panel of
// the wake lattice carries.
//
// The wake behind a blade is a lattice of vortex rings between spanwise nodes (at the edges of the
// stations' strips: the root cutout, midpoints between stations, the tip). A ring behind station i
// carries g_i, one of that azimuth's station circulations Gamma_src(i), so every segment's strength
// is a difference of two circulations and the induced velocity is linear in them (seed 4.34):
//  - single peak (Gamma >= 0 along the span, or a negative tip part too small to matter): the
//    vorticity trailed outboard of the peak station p rolls up into the tip vortex, of strength
//    Gamma_max = Gamma_p, released at the centroid of that trailed vorticity; g_i = Gamma_i inboard of
//    and at the peak, Gamma_p outboard. What rolls up is the outboard envelope
//    Gamma^(r) = max_{s >= r} Gamma(s), which falls monotonically from Gamma_p to the tip; where
//    Gamma dips below it between two outboard maxima, the dip Gamma_i - Gamma^_i stays in the near
//    wake as rings of their own behind those strips (envelope[i] != i). So when two nearly equal
//    maxima trade places the wake's vorticity moves continuously, not by the depth of the dip
//    between them: the seed's model (Figs. 4.4-4.5) is silent there, and a discontinuous choice
//    gave the coupled iteration several fixed points ~10 % apart in the 4/rev loads.
//  - dual peak (a negative outboard peak Gamma_O below -threshold * Gamma_I): the tip vortex carries
//    the outboard peak Gamma_O (negative), released at the centroid of the vorticity trailed outboard
//    of it; the vorticity trailed between the peaks (Gamma_I - Gamma_O) rolls up into an inboard vortex
//    at its centroid; g_i = Gamma_i inboard of the inboard peak, Gamma_O outboard of it.
// Nodes outboard of the peak carry no trailed vorticity and are spread evenly between the peak's
// edge, the inboard vortex (dual) and the tip vortex so that the lattice stays ordered.
#include <span>
#include <vector>

namespace rs::inflow {

struct TrailStructure {
  bool dual = false;
  int peak = 0;  // the (inboard) peak station
  int mid = 1;   // node of the far wake's middle trailer: the inboard vortex (dual), else the peak's edge
  std::vector<int> src;  // g_i = Gamma[src[i]], i < M
  // Single peak: envelope[i] = argmax_{s >= i} Gamma_s outboard of the peak (i > p), else i. A strip
  // with envelope[i] != i carries a near-wake dip ring of Gamma_i - Gamma_envelope[i].
  std::vector<int> envelope;
  int src_inner = 0;         // circulation of the far wake's inner ring (root to mid)
  std::vector<double> node;  // node radii, M + 1; node[M] = tip-vortex release radius
};

// edges: M + 1 strip edges (root cutout, midpoints, tip); gamma: M station circulations. The peak
// is the largest circulation (the first of equal ones); no hysteresis, which made the answer depend
// on the path.
void trail_structure(std::span<const double> edges, std::span<const double> gamma, double dual_threshold,
                     TrailStructure& out);

// Moves the tip-vortex release radius to tip (kept outboard of the middle node), spreading the nodes
// between them again.
void move_release(std::span<const double> edges, double tip, TrailStructure& s);

}  // namespace rs::inflow
