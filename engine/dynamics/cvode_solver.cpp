#include "engine/dynamics/cvode_solver.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_diag.h>
#include <sundials/sundials_config.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "engine/dynamics/serial_vector_ops.hpp"

namespace rs::dynamics {

CvodeSolver::CvodeSolver(int n, Rhs rhs, double rtol, double atol, Method method, long max_steps)
    : n_(n), rhs_(std::move(rhs)) {
#if SUNDIALS_VERSION_MAJOR >= 7
  if (SUNContext_Create(SUN_COMM_NULL, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
#else
  if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
#endif
  y_ = N_VNew_Serial(n_, ctx_);
  if (y_) install_serial_vector_ops(y_);  // before CVodeInit: its vectors are clones of y_
  std::fill(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, 0.0);
  mem_ = CVodeCreate(method == Method::adams ? CV_ADAMS : CV_BDF, ctx_);
  if (!y_ || !mem_) throw std::runtime_error("CVODE allocation failed");
  if (CVodeInit(mem_, rhs_trampoline, 0.0, y_) != CV_SUCCESS) throw std::runtime_error("CVodeInit failed");
  CVodeSetUserData(mem_, this);
  CVodeSStolerances(mem_, rtol, atol);
  CVodeSetMaxNumSteps(mem_, max_steps);
  CVodeSetMaxOrd(mem_, 12);
  if (method == Method::adams) {
    // Functional (fixed-point) iteration: no Jacobian at all.
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    CVodeSetNonlinearSolver(mem_, static_cast<SUNNonlinearSolver>(nls_));
  } else {
    // Newton with the diagonal Jacobian approximation: one extra right-hand side per Jacobian, never
    // a dense finite-difference Jacobian over the state.
    CVDiag(mem_);
  }
}

CvodeSolver::~CvodeSolver() {
  if (mem_) CVodeFree(&mem_);
  if (nls_) SUNNonlinSolFree(static_cast<SUNNonlinearSolver>(nls_));
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
}

int CvodeSolver::rhs_trampoline(double t, N_Vector y, N_Vector ydot, void* user) {
  auto* self = static_cast<CvodeSolver*>(user);
  return self->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

void CvodeSolver::reinit(double t0, const double* y0) {
  std::copy(y0, y0 + n_, N_VGetArrayPointer(y_));
  CVodeReInit(mem_, t0, y_);
  t_ = t0;
}

bool CvodeSolver::advance(double tout, double* y) {
  // No stop time: CVODE steps past tout and interpolates y(tout) to the integration accuracy, which
  // keeps its step size and order instead of truncating a step at every sample.
  double t = t_;
  const int flag = CVode(mem_, tout, y_, &t, CV_NORMAL);
  if (flag < 0) {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    error_ = std::string("CVODE failed: ") + (name ? name : "unknown flag");
    std::free(name);
    return false;
  }
  t_ = t;
  std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, y);
  return true;
}

double CvodeSolver::reached(double* y) const {
  // On CV_TOO_MUCH_WORK and the other step failures, CVODE leaves yout (y_) at its last internal step.
  double t = t_;
  CVodeGetCurrentTime(mem_, &t);
  std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, y);
  return t;
}

long CvodeSolver::steps() const {
  long s = 0;
  CVodeGetNumSteps(mem_, &s);
  return s;
}

long CvodeSolver::rhs_evaluations() const {
  long s = 0;
  CVodeGetNumRhsEvals(mem_, &s);
  return s;
}

}  // namespace rs::dynamics

namespace rs::dynamics {
std::string CvodeSolver::statistics() const {
  long nst = 0, nfe = 0, nsetups = 0, netf = 0, nni = 0, ncfn = 0;
  int qlast = 0, qcur = 0;
  double h0 = 0, hlast = 0, hcur = 0, tcur = 0;
  CVodeGetIntegratorStats(mem_, &nst, &nfe, &nsetups, &netf, &qlast, &qcur, &h0, &hlast, &hcur, &tcur);
  CVodeGetNonlinSolvStats(mem_, &nni, &ncfn);
  return "steps " + std::to_string(nst) + ", rhs " + std::to_string(nfe) + ", error-test fails " +
         std::to_string(netf) + ", nonlinear iterations " + std::to_string(nni) + ", convergence fails " +
         std::to_string(ncfn) + ", order " + std::to_string(qlast) + ", last step " + std::to_string(hlast);
}
}  // namespace rs::dynamics
