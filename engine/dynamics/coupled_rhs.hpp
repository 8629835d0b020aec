#pragma once
// The coupled right-hand side of one blade (seed C.21-C.29): modal structural dynamics (seed app. B-C)
// with the per-station section aerodynamics (seed ch. 4) as states. The state vector is
// [q (nq), dq/dpsi (nq), aerodynamic states (station-major SoA), actuator states (jet ROM or
// microflap lag, from RotorModel::actuator_offset())], the independent variable psi.
// All workspace is allocated in the constructor: evaluating the right-hand side allocates nothing.
#include <array>
#include <vector>

#include "engine/actuators/actuator_evaluator.hpp"
#include "engine/dynamics/rotor_model.hpp"
#include "engine/inflow/inflow.hpp"

namespace rs::dynamics {

inline constexpr int kMaxModal = 24;  // modal coordinates the fixed-capacity workspace holds

// What the trim and the controller set; constant during a revolution.
struct Controls {
  double theta0 = 0.0;   // collective at 0.75 R, rad
  double theta1c = 0.0;  // lateral cyclic, rad (theta = ... + theta1c cos psi + theta1s sin psi)
  double theta1s = 0.0;  // longitudinal cyclic, rad
  double alpha_R = 0.0;  // shaft forward tilt, rad
  double phi_R = 0.0;    // roll of the shaft frame, rad (gravity and free stream only)
  double mu = 0.0;       // advance ratio V cos(alpha_R) / (Omega R) (seed 4.42)
};

// Root loads of the reference blade, "2" frame, about the hub centre (force summation, C.38-C.39).
using RootLoads = std::array<double, 6>;  // Fx Fy Fz Mx My Mz

// Section quantities at the aerodynamic stations from the last evaluation (for loads maps).
struct SectionSnapshot {
  std::vector<double> alpha_eff, mach, cl, cm, cd, ut, up;
  // The lift of the bound circulation, cl without its non-circulatory part (aero/section_model.hpp):
  // a wake's circulation is U b cl_circulatory. Written by root_loads only.
  std::vector<double> cl_circulatory;
  std::vector<double> u;  // the section speed U (by Omega R) the loads use
};

class CoupledRhs {
 public:
  CoupledRhs(const RotorModel& model, const inflow::Inflow& inflow);
  void set_controls(const Controls& c) { controls_ = c; }
  const Controls& controls() const { return controls_; }

  // dy/dpsi. Returns 0, or 1 (recoverable) if the state is not finite.
  int derivatives(double psi, const double* y, double* ydot);
  // Root loads of the blade at psi for state y (evaluates the accelerations first).
  RootLoads root_loads(double psi, const double* y);
  const SectionSnapshot& snapshot() const { return snap_; }
  long afc_clamped() const {
    return actuator_.afc_clamped();
  }  // jet ROM schedule queries clamped to its table
  // The jet ROM schedule's standard error over its queries since the last reset (afc_model.hpp).
  actuators::AfcEvaluator::RomUncertainty afc_rom_uncertainty() const {
    return actuator_.afc_rom_uncertainty();
  }
  void reset_afc_rom_uncertainty() { actuator_.reset_afc_rom_uncertainty(); }
  // Quasi-steady initial aerodynamic states for the rigid, undeformed blade at psi.
  void initial_state(double psi, double* y);

 private:
  void evaluate(double psi, const double* y, double* ydot, RootLoads* loads);

  const RotorModel& m_;
  const inflow::Inflow& inflow_;
  Controls controls_;
  // Workspace (station-major), sized once.
  std::vector<double> qdd_, gen_;
  std::vector<double> U_, mach_, alpha_, W0_, W1_, W0d_, W1d_, rlm_, cl_, cm_, cd_, clnc_;
  std::vector<double> W0f_, W1f_;                  // rates of W0, W1 without the modal accelerations
  std::vector<double> dcl0_, dcl1_, dcm0_, dcm1_;  // apparent-mass sensitivities of C_l, C_m
  std::vector<double> a_, cq_;                     // dW0dot/dqdd and (C q) per station, [station * nq + k]
  std::vector<double> dy_, dz_, v1_, w1_;          // air velocity direction and slopes per station
  std::vector<double> p5y_, p5z_, mx_;             // aerodynamic force and moment per length, "5" frame
  // What the force summation reuses from the loads' pass: per structural point p2 (3), qx and R (3),
  // [point * 7 + ...]; per station R (3), [station * 3 + ...].
  std::vector<double> point_loads_, station_position_;
  std::vector<aero::RfaCoeffs> coeffs_;     // RFA coefficients per station, computed once per evaluation
  std::vector<aero::StaticLinear> linear_;  // with an airfoil table: its linear part per station, likewise
  std::vector<double> r_;                   // the stations' radial positions / R
  // The induced velocity at the stations (normal, in-plane x1, y1) and their azimuth rates.
  std::vector<double> lam_i_, lam_i_rate_, ux_i_, ux_i_rate_, uy_i_, uy_i_rate_;
  inflow::InducedVelocity induced_;
  actuators::ActuatorEvaluator actuator_;  // jet ROM or microflap work space (inactive without one)
  SectionSnapshot snap_;
};

}  // namespace rs::dynamics
