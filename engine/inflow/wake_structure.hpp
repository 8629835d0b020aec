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
//    and at the peak, Gamma_p outboard.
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
  std::vector<int> src;      // g_i = Gamma[src[i]], i < M
  int src_inner = 0;         // circulation of the far wake's inner ring (root to mid)
  std::vector<double> node;  // node radii, M + 1; node[M] = tip-vortex release radius
};

// The previous peak station stays the peak while its circulation is within this fraction of the
// maximum (trail_structure's previous_peak).
inline constexpr double kPeakHysteresis = 0.05;

// edges: M + 1 strip edges (root cutout, midpoints, tip); gamma: M station circulations;
// previous_peak: the peak station of the last structure at this azimuth (-1: none).
void trail_structure(std::span<const double> edges, std::span<const double> gamma, double dual_threshold,
                     TrailStructure& out, int previous_peak = -1);

// Moves the tip-vortex release radius to tip (kept outboard of the middle node), spreading the nodes
// between them again.
void move_release(std::span<const double> edges, double tip, TrailStructure& s);

}  // namespace rs::inflow
