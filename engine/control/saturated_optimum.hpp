#pragma once
// HHC with actuator saturation (seed §5.2): the control law of hhc_classical.hpp restated as a constrained
// optimisation (the seed's 5.16-5.17, lost from the text; the approach of its Ref. [31]):
//
//   minimise J(u) = z^T Q z + u^T R u,  z = z_k + T (u - u_k),   subject to  lo <= c0 + p(psi; u) <= hi
//
// for all psi (harmonic_limit.hpp). J is a convex quadratic in u and the constraint is linear in u for each
// psi, so this is a convex QP with a semi-infinite constraint. It is discretised on the limit's azimuth grid
// (tightened so the continuous constraint holds exactly, harmonic_limit.hpp) and solved exactly by the dual
// active-set method (active_set_qp.hpp). When the unconstrained optimum already satisfies the discrete
// constraint it is returned as it is (bit-identical to hhc_optimal_control).
//
// Accuracy of the discretisation: the solution u_d is feasible for the continuous constraint (to round-off,
// checked on fine_check's grid). The tightened grid set contains the continuous one shrunk by
// m = grid_margin / half-range (2.4e-4 for 720 points and 5/rev), so J(u_d) exceeds the continuous optimum
// J(u*) by at most -m grad J(u*).u* + m^2 u*^T H u* (objective error ~ h^2), and |u_d - u*|^2 <= that gap
// / lambda_min(H) (control error ~ h: a vertex of the grid polygon may sit up to half a grid step in phase
// from u*). tests/unit/control_saturation.cpp checks both bounds.
//
// H = T^T Q T + R must be positive definite for the dual method. When it is not (T rank-deficient and R = 0:
// LDLT's reciprocal condition estimate below kHhcRcondMin), a ridge 1e-10 max(diag H) I is added and the
// result says so; of the many optimal controls this picks one close to the smallest.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/control/active_set_qp.hpp"
#include "engine/control/harmonic_limit.hpp"
#include "engine/control/hhc_classical.hpp"

namespace rs::control {

struct SaturatedSolution {
  Eigen::VectorXd u;
  Eigen::VectorXd z;         // predicted by the linear model
  double J = 0.0;            // predicted
  bool saturated = false;    // the limit binds (the QP was needed)
  bool regularised = false;  // the ridge was added to H
  QpStatus status = QpStatus::Optimal;
  std::string message;             // from the QP when status != Optimal
  std::vector<double> active_psi;  // azimuths (rad) of the active grid constraints
  int qp_iterations = 0;
  LimitCheck fine_check;  // the continuous constraint checked on a fine grid (check_points)
};

struct SaturationOptions {
  int check_points = 36000;  // fine grid for fine_check (0: skip)
  QpOptions qp;
};

// Throws std::invalid_argument for malformed input (see hhc_quadratic, check_limit, and u of the
// limit's size). An infeasible limit cannot occur (u = 0 is feasible once check_limit passes), so
// status != Optimal means the QP hit its iteration limit.
SaturatedSolution saturated_optimal_control(const Eigen::MatrixXd& T, const Eigen::VectorXd& z_k,
                                            const Eigen::VectorXd& u_k, const HarmonicLimit& limit,
                                            const HhcWeights& w = {}, const SaturationOptions& opt = {});

}  // namespace rs::control
