#include "engine/dynamics/floquet.hpp"

#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/task_arena.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "engine/dynamics/cvode_solver.hpp"
#include "engine/parallel_loop.hpp"

namespace rs::dynamics {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Perturbations are relative to the state's own size, floored: a state at zero (an unstalled section's
// stall states) is perturbed by kFloor * perturbation, above the integration's absolute tolerance.
constexpr double kFloor = 1e-3;

std::string mode_name(const RotorModel& m, int j) {
  if (j < m.nw) return "flap " + std::to_string(j + 1);
  if (j < m.nw + m.nv) return "lag " + std::to_string(j - m.nw + 1);
  return "torsion " + std::to_string(j - m.nw - m.nv + 1);
}

double mode_frequency(const RotorModel& m, int j) {
  if (j < m.nw) return m.modes.flap.frequency(j);
  if (j < m.nw + m.nv) return m.modes.lag.frequency(j - m.nw);
  return m.modes.torsion.frequency(j - m.nw - m.nv);
}

}  // namespace

FloquetResult floquet_analysis(const RotorModel& m, const inflow::Inflow& inflow, const Controls& c,
                               const std::vector<double>& y0, const FloquetOptions& opt) {
  const int n = m.state_size(), nq = m.nq;
  if (static_cast<int>(y0.size()) != n)
    throw std::invalid_argument("floquet_analysis: state of the wrong size");
  FloquetResult res;
  res.states = n;
  // The columns are independent: each is two revolutions from y0 +- h e_k by a CVODE started afresh
  // (reinit), so the same bits whichever worker computes it, for any thread count. One right-hand side
  // and one CVODE per worker thread; isolated, so a caller's other tasks do not run inside.
  struct Worker {
    CoupledRhs rhs;
    CvodeSolver cvode;
    std::vector<double> plus, minus;
    Worker(const RotorModel& m, const inflow::Inflow& inflow, const Controls& c, const FloquetOptions& o)
        : rhs(m, inflow),
          cvode(
              m.state_size(),
              [this](double t, const double* y, double* yd) { return rhs.derivatives(t, y, yd); }, o.rtol,
              o.atol),
          plus(m.state_size()),
          minus(m.state_size()) {
      rhs.set_controls(c);
    }
  };
  oneapi::tbb::enumerable_thread_specific<std::unique_ptr<Worker>> workers(
      [&] { return std::make_unique<Worker>(m, inflow, c, opt); });
  Eigen::MatrixXd phi(n, n);
  std::vector<std::string> failures(n);
  auto revolution = [&](Worker& w, std::vector<double>& state, int k) {
    w.cvode.reinit(0.0, state.data());
    for (int s = 0; s < opt.samples_per_rev; ++s)
      if (!w.cvode.advance(kTwoPi * (s + 1) / opt.samples_per_rev, state.data())) {
        failures[k] = w.cvode.error();
        return false;
      }
    return true;
  };
  oneapi::tbb::this_task_arena::isolate([&] {
    parallel_loop(0, n, [&](int k) {
      Worker& w = *workers.local();
      const double h = opt.perturbation * std::max(std::abs(y0[k]), kFloor);
      w.plus = y0;
      w.plus[k] += h;
      w.minus = y0;
      w.minus[k] -= h;
      if (!revolution(w, w.plus, k) || !revolution(w, w.minus, k)) return;
      for (int i = 0; i < n; ++i) phi(i, k) = (w.plus[i] - w.minus[i]) / (2.0 * h);
    });
  });
  for (int k = 0; k < n; ++k)
    if (!failures[k].empty())
      throw std::runtime_error("Floquet analysis: a perturbed revolution failed (" + failures[k] + ")");
  res.revolutions = 2L * n;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(phi);
  if (es.info() != Eigen::Success) throw std::runtime_error("Floquet analysis: the eigenvalue solve failed");
  const Eigen::VectorXcd lambda = es.eigenvalues();
  const Eigen::MatrixXcd vec = es.eigenvectors();

  // Structural participation of mode j in eigenvector k: |q_j|^2 omega_j^2 + |qdot_j|^2 (twice the
  // mode's energy per unit generalized mass), as a share of the eigenvector's structural part.
  std::vector<double> omega(nq);
  for (int j = 0; j < nq; ++j) omega[j] = mode_frequency(m, j);
  Eigen::MatrixXd share(nq, n);
  for (int k = 0; k < n; ++k) {
    double s = 0.0;
    for (int j = 0; j < nq; ++j) {
      share(j, k) = std::norm(vec(j, k)) * omega[j] * omega[j] + std::norm(vec(nq + j, k));
      s += share(j, k);
    }
    if (s > 0.0) share.col(k) /= s;
  }
  // Every eigenvalue of one of each conjugate pair above opt.smallest, largest first, labelled with the
  // blade mode that dominates its eigenvector's structural part; its frequency is the alias nearest that
  // mode's rotating frequency (a real multiplier: 0 or 1/2 + an integer).
  int kmax = 0;
  for (int k = 1; k < n; ++k)
    if (std::abs(lambda[k]) > std::abs(lambda[kmax])) kmax = k;
  res.largest_multiplier = std::abs(lambda[kmax]);
  std::vector<int> order;
  for (int k = 0; k < n; ++k)
    if (lambda[k].imag() >= 0.0 && std::abs(lambda[k]) > opt.smallest) order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(lambda[a]) > std::abs(lambda[b]); });
  if (static_cast<int>(order.size()) > opt.max_modes) order.resize(opt.max_modes);
  for (int k : order) {
    int j;
    share.col(k).maxCoeff(&j);
    const std::complex<double> eta = std::log(lambda[k]) / kTwoPi;
    double freq = 0.0, miss = INFINITY;
    for (int sign : {1, -1})
      for (int a = 0; a <= static_cast<int>(omega[j]) + 2; ++a) {
        const double w = sign * eta.imag() + a;
        if (w >= 0.0 && std::abs(w - omega[j]) < miss) miss = std::abs(w - omega[j]), freq = w;
      }
    FloquetMode f;
    // A real positive multiplier is an aperiodic decay: the section (or actuator) states' lags, which
    // every blade mode drives; its structural part names no mode.
    const bool aperiodic = lambda[k].real() > 0.0 && std::abs(lambda[k].imag()) <= 1e-9 * std::abs(lambda[k]);
    f.mode = aperiodic ? "aero" : mode_name(m, j);
    if (aperiodic) freq = 0.0;
    f.frequency = freq;
    f.decay = -eta.real();
    f.damping = freq > 0.0 || eta.real() != 0.0 ? f.decay / std::hypot(eta.real(), freq) : 0.0;
    f.multiplier = std::abs(lambda[k]);
    f.participation = share(j, k);
    res.modes.push_back(f);
  }
  res.largest_mode = res.modes.empty() ? "" : res.modes.front().mode;
  return res;
}

}  // namespace rs::dynamics
