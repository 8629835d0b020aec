#pragma once
// RAII ownership of one SUNDIALS CVODE instance (Adams, variable order: the analogue of the seed's
// DDEABM, seed §4.3) and its own SUNContext. One per case; nothing global.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <functional>
#include <string>

namespace rs::dynamics {

class CvodeSolver {
 public:
  // rhs(t, y, ydot) with raw arrays of length n; returns 0 on success, >0 recoverable, <0 fatal.
  using Rhs = std::function<int(double, const double*, double*)>;

  enum class Method {
    adams,     // variable-order Adams with fixed-point iteration (non-stiff; the seed's DDEABM)
    bdf_diag,  // BDF with a diagonal difference-quotient Jacobian (CVDiag): the fast aerodynamic
               // lag states are stiff but uncoupled from each other, so their decay is on the diagonal
  };
  // max_steps bounds the steps of one advance() (the periodic solver advances one output sample,
  // 5 deg at 72 samples per revolution, in 4-7 steps). 20 000 is ~3000x that: a sample needing more
  // is a response that does not converge, and failing there costs less than a minute, not ten (the
  // free-wake hover case, README; 200 000 before, with bit-identical converged cases).
  CvodeSolver(int n, Rhs rhs, double rtol, double atol, Method method = Method::adams,
              long max_steps = 20000);
  ~CvodeSolver();
  CvodeSolver(const CvodeSolver&) = delete;
  CvodeSolver& operator=(const CvodeSolver&) = delete;

  // Restart the integration at t0 from y0 (after a discontinuity such as a once-per-revolution
  // inflow update: Adams history across it would be wrong).
  void reinit(double t0, const double* y0);
  // Advance to tout exactly (CV_NORMAL with a stop time so the solver never steps past it).
  // Returns false on failure, with the reason in error().
  bool advance(double tout, double* y);
  long steps() const;
  long rhs_evaluations() const;
  // Counters for diagnostics: steps, error-test failures, nonlinear-solver failures, last order and step.
  std::string statistics() const;
  const std::string& error() const { return error_; }
  // After a failed advance: the time CVODE's last internal step reached and the state there (for a
  // diagnosis of why it failed; the caller's y still holds the last sample that succeeded).
  double reached(double* y) const;
  int size() const { return n_; }

 private:
  static int rhs_trampoline(double t, N_Vector y, N_Vector ydot, void* user);
  int n_;
  Rhs rhs_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
  void* nls_ = nullptr;
  std::string error_;
  double t_ = 0.0;
};

}  // namespace rs::dynamics
