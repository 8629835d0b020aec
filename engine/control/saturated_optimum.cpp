#include "engine/control/saturated_optimum.hpp"

#include <Eigen/Cholesky>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rs::control {

SaturatedSolution saturated_optimal_control(const Eigen::MatrixXd& T, const Eigen::VectorXd& z_k,
                                            const Eigen::VectorXd& u_k, const HarmonicLimit& limit,
                                            const HhcWeights& w, const SaturationOptions& opt) {
  check_limit(limit);
  if (T.cols() != 2 * static_cast<Eigen::Index>(limit.harmonics.size()))
    throw std::invalid_argument("saturated HHC: T has " + std::to_string(T.cols()) +
                                " columns, the limit has " + std::to_string(limit.harmonics.size()) +
                                " harmonics (2 inputs each)");
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  limit_constraints(limit, A, b);

  SaturatedSolution s;
  const HhcSolution free = hhc_optimal_control(T, z_k, u_k, w);
  const double slack = opt.qp.feasibility_tol * (b.cwiseAbs().maxCoeff() + free.u.norm());
  if ((A * free.u - b).maxCoeff() <= slack) {
    s.u = free.u;
  } else {
    HhcQuadratic q = hhc_quadratic(T, z_k, u_k, w);
    // J(u) = u^T H u + 2 g^T u + c has the minimiser of 1/2 u^T H u + g^T u.
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(q.H);
    if (ldlt.info() != Eigen::Success || ldlt.rcond() < kHhcRcondMin) {
      q.H.diagonal().array() += 1e-10 * q.H.diagonal().maxCoeff();
      s.regularised = true;
    }
    const QpResult r = solve_qp(q.H, q.g, A, b, opt.qp);
    s.u = r.x;
    s.status = r.status;
    s.message = r.message;
    s.qp_iterations = r.iterations;
    s.saturated = !r.active.empty();
    for (int j : r.active) {
      const int i = j % limit.grid_points;
      s.active_psi.push_back(2.0 * std::numbers::pi * i / limit.grid_points);
    }
  }
  s.z = z_k + T * (s.u - u_k);
  s.J = hhc_objective(s.z, s.u, w);
  if (opt.check_points > 0) s.fine_check = check_on_grid(limit, s.u, opt.check_points);
  return s;
}

}  // namespace rs::control
