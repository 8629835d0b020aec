#pragma once
// Uncoupled rotating flap, lag and torsion modes of a hingeless blade (uniform, or with spanwise
// stiffness and mass tables), each by Rayleigh-Ritz on
// the exact nonrotating cantilever modes (seed app. C, eqs. C.1-C.3). Nondimensional like the seed:
// R = 1, mass per length m0 = 1, time 1/Omega_nom; the span coordinate x runs from the root offset e
// (x = 0, clamped) to the tip (x = L = 1 - e).
//   flap    int EI_f w''^2 + T w'^2              against int w^2
//   lag     int EI_l v''^2 + T v'^2 - Om^2 v^2   against int v^2       (centrifugal softening in plane)
//   torsion int GJ phi'^2 + Om^2 (km2^2 - km1^2) phi^2 against int km^2 phi^2  (propeller moment)
// with T(x) = Om^2 int_x^L (e + xi) dxi and Om = omega_ratio = Omega / Omega_nom.
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "engine/config/case_config.hpp"
#include "engine/structure/cantilever_basis.hpp"
#include "engine/structure/mass_distribution.hpp"
#include "engine/structure/stiffness_distribution.hpp"

namespace rs::structure {

enum class Direction { flap, lag, torsion };

// One mode shape as coefficients on the cantilever basis (bending basis for flap/lag, torsion basis
// for torsion). Normalised int_0^L f^2 dx = 1, tip value positive.
struct ModeShape1D {
  Eigen::VectorXd coefficients;
};

// The modes of one direction.
class ModeSet {
 public:
  ModeSet() : basis_(1, 1.0) {}
  ModeSet(Direction direction, CantileverBasis basis, std::vector<ModeShape1D> shapes,
          std::vector<double> frequencies);

  int count() const { return static_cast<int>(shapes_.size()); }
  // Rotating natural frequency of mode j in units of the nominal rotor speed (= per rev when
  // omega_ratio = 1).
  double frequency(int j) const { return frequencies_.at(j); }
  // Mode j at x in [0, L]: value, slope, curvature.
  void eval(int j, double x, double& f, double& d1, double& d2) const;
  double length() const { return basis_.length(); }
  Direction direction() const { return direction_; }
  const ModeShape1D& shape(int j) const { return shapes_.at(j); }
  const CantileverBasis& basis() const { return basis_; }

 private:
  Direction direction_ = Direction::flap;
  CantileverBasis basis_;
  std::vector<ModeShape1D> shapes_;
  std::vector<double> frequencies_;
};

struct BladeModeInput {
  double root_offset = 0;  // e/R
  // EI/(m0 Omega_nom^2 R^4), GJ/(m0 Omega_nom^2 R^4)
  double flap_stiffness = 0.01, lag_stiffness = 0.01, torsion_stiffness = 0.001;
  // Mass radii of gyration squared, /R^2; km_sq = km1_sq + km2_sq. Default thin section (km1 = 0) with
  // the default rotor: k_m = 0.25 chord, chord/R = 0.27/4.91.
  double km1_sq = 0, km2_sq = 1.8897e-4, km_sq = 1.8897e-4;
  double omega_ratio = 1.0;  // Omega / Omega_nom; 0 switches rotation off
  int ritz_functions = 9;
  int flap_modes = 3, lag_modes = 2, torsion_modes = 2;
  int quadrature_panels = 0;  // 16-point Gauss-Legendre panels over the span; 0: max(4, ritz_functions)
  // Spanwise shape of EI_flap, EI_lag, GJ (mean 1 over the blade; the stiffnesses above are then the
  // span means); null: uniform.
  std::shared_ptr<const StiffnessDistribution> distribution;
  // Spanwise mass per length (by m0; blade.mass_table, scaled to the uniform blade's flap inertia about
  // the hub): it weighs the Ritz mass integrals (k_m^2 m for torsion) and sets the centrifugal tension
  // T = Om^2 int_x^L m (e + xi) dxi; the modes are then normalised int m f^2 = 1. Null: uniform.
  std::shared_ptr<const MassDistribution> mass;
};

struct BladeModes {
  ModeSet flap, lag, torsion;
  double flap_stiffness, lag_stiffness, torsion_stiffness;
};

BladeModes compute_blade_modes(const BladeModeInput&);

// The relative stiffness of direction d at span coordinate x (from the root offset): 1 for a uniform
// blade.
double relative_stiffness(const BladeModeInput& in, Direction d, double x);
// The mass per length (by m0) at span coordinate x: 1 for a uniform blade.
double relative_mass(const BladeModeInput& in, double x);

// Gauss-Legendre points over the span [0, L] for the coupled blade's structural integrals: `points`
// of them in one panel for a uniform blade; with stiffness or mass tables, split at the tables'
// stations (their kinks), max(3, points x length / L) in each piece, so that the right-hand side's
// integrals agree with the modes' (measured: 1e-3 in the vacuum frequencies of a kinked mass table
// with 24 points in one panel, 2e-4 split).
Quadrature structural_quadrature(const BladeModeInput& in, double L, int points);

// Modes of one direction only; `count` modes from in.ritz_functions basis functions.
ModeSet compute_modes(const BladeModeInput& in, Direction d, int count);

// Lowest frequency (per nominal rev) the first mode of direction d can have as its stiffness goes to
// zero, for this model and discretisation. Targets at or below it are unreachable.
double zero_stiffness_frequency(const BladeModeInput& in, Direction d);

// The stiffness (of direction d; the other fields of `in` are kept) for which the first rotating mode
// has frequency target_per_rev. Throws std::invalid_argument when the target cannot be reached.
double stiffness_for_frequency(const BladeModeInput& in, Direction d, double target_per_rev);

// Build the input from the case config: uses blade.*_stiffness when given, else solves each stiffness so
// the first rotating mode hits blade.*_frequency. k_m = radius_of_gyration * chord / R.
BladeModeInput blade_mode_input(const rs::CaseConfig&);

// Frequencies (per NOMINAL rev) at several Omega/Omega_nom for fixed dimensional stiffness.
struct FanPoint {
  double omega_ratio;
  std::vector<double> flap, lag, torsion;
};
std::vector<FanPoint> fan_plot(const BladeModeInput& nominal, const std::vector<double>& omega_ratios);

}  // namespace rs::structure
