#pragma once
// Free-vortex wake inflow (seed §4.2.3, 4.31-4.34; CAMRAD/JA's wake analysis with Scully's free tip
// vortices, here relaxed in the manner of Bagai & Leishman).
//
// State (what the inflow is built from, mixed by the periodic solve): the bound circulation
// Gamma(psi_j, r_i) and the elastic axis height z(psi_j, r_i) of the reference blade at the J wake
// steps. Geometry: the reference blade's tip-vortex markers X(psi_j, phi_k), periodic in psi,
// phase-shifted for the other blades (wake_lattice.hpp), held fixed during a periodic solve.
//  - update(): the induced velocity at the stations at every wake step is a matrix-vector product
//    q = C Gamma with the influence coefficients of the current geometry (4.34); between steps it is
//    the trigonometric interpolant of the steps (smooth, exact rate).
//  - state_from(): the revolution's circulation Gamma_rev, or, with wake.circulation_update =
//    "newton", a Newton step from the circulation Gamma the revolution flew with,
//    Gamma + (I + S C_n)^-1 (Gamma_rev - Gamma). The quasi-steady lifting line's Jacobian: a section
//    whose downwash grows by d lambda loses d Gamma = -S d lambda of circulation, S = 2 pi b / beta
//    (lift slope 2 pi / beta, beta = sqrt(1 - M^2) at the section's U_T = r + mu sin psi; 0 in
//    reverse flow). The loop Gamma -> lambda -> Gamma has a gain of ~S Gamma-coefficient of the
//    nearest trailer, ~S / (4 pi d) at a distance d inside no core: 5 - 10 at the tip station with
//    cores below its spacing, which no mixing of the plain update holds. The fixed point is the same.
//  - relax_geometry(): one relaxation of the tip vortices for the circulation of the last update.
//    The marker velocities (free stream + every segment of every blade's wake, bound vortices
//    included) are integrated in wake age with the five-point central difference of Bagai & Leishman
//    (the age and azimuth derivatives averaged over a cell), X(j, 0) at the release point (4.33), or,
//    with wake.geometry = "time_marching", X_new is one revolution of the time-accurate wake marched
//    from X (wake_marching.hpp); either is relaxed: X <- X + omega (X_new - X). Then the structure of
//    the trailed circulation (single or dual peak, release radii) and C are rebuilt.
// The marker velocities and C are computed per wake step in parallel (oneTBB, isolated: a case in a
// sweep does not take other cases' work); each step writes only its own rows, so the result is the
// same for any thread count.
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <vector>

#include "engine/inflow/inflow.hpp"
#include "engine/inflow/wake_lattice.hpp"
#include "engine/inflow/wake_setup.hpp"
#include "engine/inflow/wake_structure.hpp"

namespace rs::inflow {

struct WakeDiagnostics {
  int iterations = 0;                           // geometry relaxations
  double last_change = 0.0;                     // RMS marker change of the last one, by R
  double tip_gamma_min = 0, tip_gamma_max = 0;  // tip-vortex circulation over azimuth, by Omega R^2
  int dual_peak_steps = 0;                      // wake steps where the dual-peak model applies
  double miss_distance = 0;         // closest approach of a tip vortex to the reference blade, by R
  double miss_psi = 0, miss_r = 0;  // where: blade azimuth (rad) and station radius (by R)
  long segments = 0;                // vortex segments of all blades at one step
};

// Everything a converged wake is, to start another case from (a sweep's shared prerequisite). The
// influence coefficients are not kept: they are rebuilt for the importing case's flight condition.
struct FreeWakeState {
  int J = 0, K = 0, M = 0, blades = 0;
  std::vector<double> state, geo_state, mx, my, mz, node_height;
  std::vector<TrailStructure> structure;
  int relaxations = 0;          // in all, the prerequisite's included (wake.structure_iterations counts them)
  bool structure_held = false;  // the trailed structure is held (wake.structure_tolerance reached)
  double descent = 0.0;
};

class FreeWakeInflow final : public Inflow {
 public:
  explicit FreeWakeInflow(WakeSetup setup);

  int state_size() const override { return 2 * grid_.J * grid_.M; }
  void initial_state(double CW, double* state) const override;
  bool needs_circulation() const override { return true; }
  void state_from(const RevolutionRecord& record, double* state) const override;
  void update(const FlightState& flight, const double* state) override;
  void induced(double psi, std::span<const double> r, const InducedVelocity& out) const override;
  bool has_inplane() const override { return true; }
  bool has_geometry() const override { return true; }
  GeometryStep relax_geometry(const FlightState& flight) override;
  double lambda_mean() const override { return lambda_free_ + lambda_i_mean_; }
  double lambda_induced_mean() const override { return lambda_i_mean_; }

  WakeDiagnostics diagnostics() const;
  FreeWakeState export_state() const;
  // Starts from a converged wake of the same grid (false, and nothing changed, for another grid).
  // initial_state() then returns its circulation and heights. A case started from a converged wake
  // keeps the prerequisite's trailed structure if that was held (dual-peak steps,
  // wake.structure_tolerance); its relaxations count towards wake.structure_iterations.
  bool import_state(const FreeWakeState& w);
  const WakeGrid& grid() const { return grid_; }
  // The lattice's view of the current geometry and flight (spans into this wake's arrays).
  WakeShape current_shape() const;
  // Tip-vortex markers [j * (K + 1) + k] (hub frame: x aft, y starboard, z up; by R) and their
  // circulation (by Omega R^2) and core radius (by R) per age.
  std::span<const double> marker_x() const { return mx_; }
  std::span<const double> marker_y() const { return my_; }
  std::span<const double> marker_z() const { return mz_; }
  double tip_gamma(int creation_step) const;
  double tip_core(int age) const { return age < grid_.K ? tip_core_[age] : tip_core_.back(); }
  // Induced velocity at the stations at the wake steps [j * M + i]: normal (down), x, y.
  std::span<const double> normal() const { return qn_; }
  std::span<const double> inplane_x() const { return qx_; }
  std::span<const double> inplane_y() const { return qy_; }
  std::span<const double> stations() const { return setup_.stations; }

 private:
  void set_flight(const FlightState& f);
  void rebuild_structure();
  void rebuild_heights();
  void rebuild_edge_heights();
  void initial_geometry();
  // The geometry the next relaxation moves towards: Bagai & Leishman's five-point scheme, or one
  // revolution of time marching (wake.geometry, wake_marching.hpp).
  void relaxed_geometry(std::vector<double>& nx, std::vector<double>& ny, std::vector<double>& nz) const;
  void march_geometry(std::vector<double>& nx, std::vector<double>& ny, std::vector<double>& nz) const;
  void rebuild_influence();
  void apply_influence();
  void factor_newton();
  void fit_fourier();

  std::vector<int> order_;  // ascending station i is the caller's station order_[i]
  WakeSetup setup_;         // stations ascending
  WakeGrid grid_;
  std::vector<double> edges_;      // strip edges, M + 1
  std::vector<double> state_;      // Gamma [J * M], then height [J * M]
  std::vector<double> geo_state_;  // the same, relaxed: what the geometry and its structure are built from
  std::vector<TrailStructure> structure_;
  std::vector<double> node_height_;  // [c * (M + 1) + m]
  std::vector<double> edge_height_;  // the blade's height at the strip edges, [c * (M + 1) + m]
  std::vector<double> mx_, my_, mz_;
  std::vector<double> tip_core_;
  std::vector<double> cn_, cx_, cy_;             // influence matrices, rows j * M + i, columns c * M + i
  Eigen::PartialPivLU<Eigen::MatrixXd> newton_;  // of I + S C_n (state_from), for newton_mu_
  double newton_mu_ = NAN;                       // NaN: to be factored (C_n rebuilt)
  std::vector<double> qn_, qx_, qy_;
  std::vector<double> fourier_;  // [(component * (J/2 + 1) + h) * 2 M]: a_h over stations, then b_h
  bool built_ = false;
  bool imported_ = false;        // started from another case's wake: C is rebuilt at the next update
  bool structure_held_ = false;  // wake.structure_tolerance reached with dual-peak steps: not rebuilt
  int iterations_ = 0;           // relaxations in all (an imported wake's included)
  int case_iterations_ = 0;      // relaxations by this model
  double omega_ = 0.0;           // the relaxation factor now: wake.relaxation, halved where it stalls
  std::array<double, 2> change_history_{INFINITY, INFINITY};  // the changes of the last two relaxations
  static constexpr double kStallRatio = 0.9, kMinRelaxation = 0.25;
  double last_change_ = 0.0;
  double vx_ = 0, vy_ = 0, vz_ = 0, lambda_free_ = 0, lambda_i_mean_ = 0;
  double descent_ =
      0;  // prescribed descent of the near wake and root vortex: lambda_i at the last relaxation
};

}  // namespace rs::inflow
