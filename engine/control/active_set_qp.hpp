#pragma once
// A small dense strictly convex quadratic programme, solved exactly by the dual active-set method of
// Goldfarb and Idnani (D. Goldfarb, A. Idnani, "A numerically stable dual method for solving strictly
// convex quadratic programs", Math. Programming 27 (1983) 1-33, their Algorithm 1):
//
//   minimise  1/2 x^T H x + g^T x   subject to   A x <= b        (H symmetric positive definite)
//
// The dual method starts at the unconstrained minimum x = -H^{-1} g and adds one violated constraint at a
// time (the most violated, measured in the H^{-1} metric), dropping active ones whose multiplier would turn
// negative; every iterate is optimal for the constraints active so far, so the method ends after finitely
// many steps at the exact optimum (up to round-off), or proves the constraints infeasible. This suits HHC
// saturation: few of the many discretised azimuth constraints end up active, and a limit that does not
// bind costs one pass over the constraints.
//
// Written for our sizes (n <= a few tens of variables, m up to ~10^4 constraints): the factorisation of the
// active set, L^{-1} N = Q R with H = L L^T (the paper's J = L^{-T} Q), is recomputed from scratch at each
// step rather than updated by Givens rotations — O(n^3) per step, negligible here, and simpler to trust.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rs::control {

enum class QpStatus {
  Optimal,         // x is the optimum; multipliers and active set are the KKT certificate
  Infeasible,      // no x satisfies A x <= b (the dual is unbounded); x is the last iterate
  IterationLimit,  // stopped after max_iterations steps (does not happen for well-posed problems)
};

struct QpOptions {
  // A constraint counts as violated when b_j - a_j x < -feasibility_tol * (|b_j| + |a_j| |x|): round-off
  // of evaluating the constraint is ~1e-16 of that scale.
  double feasibility_tol = 1e-12;
  // A new normal counts as linearly dependent on the active ones when its part outside their span,
  // in the H^{-1} metric, is below dependence_tol of its length.
  double dependence_tol = 1e-12;
  int max_iterations = 0;  // 0: 10 (n + m) + 100
};

struct QpResult {
  QpStatus status = QpStatus::Optimal;
  Eigen::VectorXd x;
  double objective = 0.0;       // 1/2 x^T H x + g^T x
  std::vector<int> active;      // rows of A active at x (linearly independent normals)
  Eigen::VectorXd multipliers;  // lambda_j >= 0 for each active row: H x + g + A_active^T lambda = 0
  int iterations = 0;           // constraints added or dropped
  double max_violation = 0.0;   // max_j (a_j x - b_j), <= 0 when feasible
  std::string message;          // for a status other than Optimal: what happened
};

// Throws std::invalid_argument for mismatched sizes, non-finite entries, or an H that is not symmetric
// positive definite (the dual method needs strict convexity; add a ridge to a semi-definite H first).
QpResult solve_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
                  const Eigen::VectorXd& b, const QpOptions& options = {});

const char* to_string(QpStatus s);

}  // namespace rs::control
