#pragma once
// The straight vortex segments of all blades' wakes at one azimuth step of the reference blade (seed
// 4.31-4.34, Figs. 4.4-4.5), as struct-of-arrays for the Biot-Savart kernels.
//
// Blade periodicity: at step j, blade b stands where the reference blade stands at step
// j_b = j + b J / N_b, and its wake is the reference blade's wake at j_b. A wake element of age k
// steps was released at creation step c = j_b - k with that step's circulation.
//  - Near wake (ages 0 .. K_near): a lattice of vortex rings behind the strips of the M stations
//    (wake_structure.hpp), prescribed geometry (released from the deformed blade, convected by the
//    free stream and a uniform descent), except the tip node, which is the free tip vortex.
//    Its first spanwise row is the blade's bound vortex. Outboard of the peak, where the circulation
//    dips below its outboard envelope, closed dip rings between the strips' own edges carry the dip.
//  - Far wake (ages K_near .. K): the rolled-up wake, two rings per age between the root, middle and
//    tip trailers: the tip vortex (free), the inboard vortex of the dual-peak model (or, single peak,
//    a zero-strength middle line), the root vortex (prescribed), and the shed vorticity between them.
//    With far_trailers = N > 0 the root-middle ring is split into N + 1 bands of equal width, each
//    carrying the circulation of the station at its centre, so the inboard sheet's trailed vorticity
//    stays spread over the span instead of lumped at the root. Lumped, every station inside the
//    contracted tip vortex sees the whole tube's inflow, N_b Gamma_max / (2 pitch), however little it
//    trails itself; spread, a station at r sees about N_b Gamma(r) / (2 pitch), the blade-element
//    momentum result. The sheet's lines are prescribed: released like the root vortex, plus the tip
//    vortex's distortion D (seed 4.31) in proportion to radius (ramped in over the far wake's first
//    K_near ages), so in hover they contract with it. The middle line is then part of the sheet
//    (its core the sheet's) unless it is the dual peak's inboard vortex, which takes D too.
// Every segment's circulation is a signed sum of at most two station circulations Gamma(c, i), the
// columns c M + i of the influence matrix: the lattice is built from closed rings, so the wake is
// divergence free at every node (the whole wake; the blade's own view of it leaves out what OwnWake
// says, below).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/inflow/wake_setup.hpp"
#include "engine/inflow/wake_structure.hpp"
#include "kernels/biot_savart.hpp"

namespace rs::inflow {

// What the lattice is built from; all arrays owned by the caller.
struct WakeShape {
  const WakeGrid* grid = nullptr;
  int blades = 4;
  std::span<const TrailStructure> structure;  // per creation step c
  std::span<const double> node_height;        // [c * (M + 1) + m], the released nodes' heights
  // Free tip-vortex markers [j * (K + 1) + k] (position at step j of the element of age k).
  std::span<const double> mx, my, mz;
  double vx = 0.0, vy = 0.0, vz = 0.0;  // free stream (x aft, y starboard, z up), by Omega R
  double descent = 0.0;                 // prescribed induced descent of the near wake and root vortex
  std::span<const double> tip_core;     // core radius of a tip-vortex segment from age k to k + 1, K values
  double sheet_core = 0.0;              // core of all other segments
  // The strip edges (M + 1) and the blade's height there per creation step [c * (M + 1) + m]: the
  // nodes of the near wake's dip rings (wake_structure.hpp, envelope) and of the lifting line's
  // own near wake (OwnWake).
  std::span<const double> edges, edge_height;
  // Trailers of the inboard sheet kept in the far wake between the root and the middle node
  // (wake.far_wake_trailers; needs edges). 0: the rolled-up far wake above, every inboard trailed
  // vorticity in the root vortex (seed Figs. 4.4-4.5).
  int far_trailers = 0;  // at most kMaxFarTrailers
};
inline constexpr int kMaxFarTrailers = 16;  // wake.far_wake_trailers' upper bound

// Which parts of the reference blade's own wake a lattice holds (the struct's defaults: all of it,
// what the wake's markers see). The blade's stations see neither its bound vortex (they lie on it)
// nor, unless wake.own_shed_wake is true (its default is false), the shed vorticity of its near
// wake: the spanwise segments of ages 1 .. K_near - 1, of the sheet and of the dip rings, so that
// its near wake is trailed vorticity only. The section model's unsteady lags (Wagner's function in
// the Leishman-Nguyen and Jones sets, the 2-D airfoil's shed wake in a CFD fit; seed 4.11-4.17)
// already account for the section's own shed wake, and the rows a few semichords behind the lifting
// line count it a second time. Bird & Ramesh's unsteady lifting line with streamwise vorticity only
// in its outer wake leaves the shed wake to its 2-D inner solution in the same way (Theor. Comput.
// Fluid Dyn. 35, 2021; their complete model, after Sclavounos, has shed vorticity in the outer
// wake too).
//
// With a lifting-line core (> 0; wake.lifting_line_core_chords) the reference blade's own near
// wake, as its stations see it, is not rolled up: a ring behind every strip of its own circulation
// Gamma_i between the strips' edges, released from the blade (prescribed, the tip edge included), so
// that each station sees the trailed vorticity Gamma_(i-1) - Gamma_i of each edge where it leaves the
// blade: the tip edge's Gamma_(M-1) 0.003 R outboard of the last station. Rolled up, the tip vortex
// leaves at the centroid of the outboard trailed vorticity, within a core radius of the outer
// stations, and they see little of it: the circulation then peaks at the last station, with no tip
// loss (README, "Free wake: the tip loss"). The small core is that of the first wake step of the
// trailers outboard of the peak, what the seed's model rolls up at release (Weissinger's lifting line
// has none); every other segment keeps the sheet's. Inboard, near the reverse-flow boundary, the
// trailers' first step runs along the span through the stations (U_T ~ 0: the free stream along
// the blade) and a small core there made the circulation-inflow loop singular (mu = 0.25). The far
// wake, the other blades' wakes and the markers' view are unchanged.
struct OwnWake {
  bool bound = true;
  bool near_shed = true;
  double lifting_line_core = 0.0;  // by R; 0: the near wake rolled up as the other blades see it
};
inline constexpr OwnWake kWholeWake{};

class WakeLattice {
 public:
  // Builds the segments at step j, the reference blade's own wake as `own` says.
  void build(const WakeShape& w, int j, const OwnWake& own);
  std::size_t size() const { return ax_.size(); }
  kernels::SegmentSet segments() const;
  // Segment circulations from the station circulations gamma[c * M + i].
  void strengths(std::span<const double> gamma);
  // Terms of segment s: column and sign (sign 0: no term).
  const std::array<int, 2>& columns(std::size_t s) const { return col_[s]; }
  const std::array<std::int8_t, 2>& signs(std::size_t s) const { return sgn_[s]; }

 private:
  void add(const double* a, const double* b, double core, int col0, int sign0, int col1, int sign1);

  std::vector<double> ax_, ay_, az_, bx_, by_, bz_, core_, gamma_;
  std::vector<std::array<int, 2>> col_;
  std::vector<std::array<std::int8_t, 2>> sgn_;
};

// The curved filament's self-induction of the reference blade's tip vortex at step j
// (wake.self_induction = "curved", filament_curvature.hpp), added to the velocities of its markers
// of ages first .. first + count - 1 (the lattice's tip segments: age k to k + 1 carries the tip
// vortex's circulation of its creation step, gamma[c M + src[M - 1]], core tip_core[k]). line_gamma:
// scratch of K values.
void add_tip_vortex_curvature(const WakeShape& w, std::span<const double> gamma, kernels::VortexCore core,
                              int j, int first, int count, std::vector<double>& line_gamma, double* u,
                              double* v, double* wz);

}  // namespace rs::inflow
