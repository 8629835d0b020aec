#include "engine/control/active_set_qp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rs::control {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_inputs(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
                  const Eigen::VectorXd& b) {
  const Eigen::Index n = H.rows();
  if (n == 0 || H.cols() != n) throw std::invalid_argument("solve_qp: H must be square and non-empty");
  if (g.size() != n) throw std::invalid_argument("solve_qp: g must have as many entries as H has rows");
  if (A.rows() != b.size()) throw std::invalid_argument("solve_qp: A and b must have as many rows");
  if (A.rows() > 0 && A.cols() != n)
    throw std::invalid_argument("solve_qp: A must have as many columns as H");
  if (!H.allFinite() || !g.allFinite() || !A.allFinite() || !b.allFinite())
    throw std::invalid_argument("solve_qp: H, g, A and b must be finite");
  const double scale = H.cwiseAbs().maxCoeff();
  if ((H - H.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw std::invalid_argument("solve_qp: H must be symmetric");
}

}  // namespace

const char* to_string(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal:
      return "optimal";
    case QpStatus::Infeasible:
      return "infeasible";
    case QpStatus::IterationLimit:
      return "iteration limit";
  }
  return "?";
}

QpResult solve_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
                  const Eigen::VectorXd& b, const QpOptions& opt) {
  check_inputs(H, g, A, b);
  const Eigen::Index n = H.rows(), m = A.rows();

  // H = L L^T. In y = L^T x the problem is min 1/2 |y|^2 + gt^T y s.t. At y <= b with gt = L^{-1} g and
  // At = A L^{-T}: the paper's J = L^{-T} Q becomes plain orthogonal projections.
  const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (H + H.transpose()));
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument(
        "solve_qp: H is not positive definite (the dual method needs strict convexity)");
  const Eigen::MatrixXd L = llt.matrixL();
  const Eigen::VectorXd dL = L.diagonal();
  if (!(dL.minCoeff() > 1e-8 * dL.maxCoeff()))
    throw std::invalid_argument("solve_qp: H is numerically singular (condition number above ~1e16)");
  const auto Lt = L.triangularView<Eigen::Lower>();
  const Eigen::VectorXd gt = Lt.solve(g);
  const Eigen::MatrixXd At = Lt.solve(A.transpose()).transpose();  // m x n
  const Eigen::VectorXd row_norm = At.rowwise().norm();

  const int max_it = opt.max_iterations > 0 ? opt.max_iterations : static_cast<int>(10 * (n + m) + 100);
  QpResult res;
  Eigen::VectorXd y = -gt;   // step 0: the unconstrained minimum
  std::vector<int> act;      // active rows, in the order they were added
  std::vector<double> mult;  // their multipliers (>= 0)
  std::vector<char> is_active(static_cast<std::size_t>(m), 0);

  auto finish = [&](QpStatus status, std::string message) {
    res.status = status;
    res.message = std::move(message);
    res.x = L.transpose().triangularView<Eigen::Upper>().solve(y);
    res.objective = 0.5 * y.squaredNorm() + gt.dot(y);
    res.active = act;
    res.multipliers = Eigen::Map<const Eigen::VectorXd>(mult.data(), static_cast<Eigen::Index>(mult.size()));
    res.max_violation = m > 0 ? (A * res.x - b).maxCoeff() : -kInf;
    return res;
  };

  while (true) {
    // Step 1: the most violated constraint, by its distance b_j - a_j x in the H^{-1} metric.
    const Eigen::VectorXd s = b - At * y;
    const double ynorm = y.norm();
    int p = -1;
    double worst = 0.0;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (is_active[static_cast<std::size_t>(j)]) continue;
      const double tol = opt.feasibility_tol * (std::abs(b(j)) + row_norm(j) * ynorm);
      if (s(j) >= -tol) continue;
      if (row_norm(j) == 0.0)
        return finish(QpStatus::Infeasible,
                      "row " + std::to_string(j) + " of A is zero and its bound b is negative");
      const double dist = s(j) / row_norm(j);
      if (p < 0 || dist < worst) {
        p = static_cast<int>(j);
        worst = dist;
      }
    }
    if (p < 0) return finish(QpStatus::Optimal, "");

    // Step 2: move towards satisfying constraint p (normal np = -At_p in the paper's n^T y >= b form),
    // keeping the active ones satisfied, until p is satisfied (full step) or an active multiplier reaches
    // zero (partial step: drop that constraint and try again).
    const Eigen::VectorXd np = -At.row(p).transpose();
    double mult_p = 0.0;
    while (true) {
      if (++res.iterations > max_it)
        return finish(QpStatus::IterationLimit,
                      "no optimum after " + std::to_string(max_it) + " active-set changes");
      const Eigen::Index q = static_cast<Eigen::Index>(act.size());
      Eigen::VectorXd z, r(q);
      bool dependent;
      if (q == 0) {
        z = np;
        dependent = np.norm() <= opt.dependence_tol * np.norm();  // only for a zero row
      } else {
        Eigen::MatrixXd N(n, q);
        for (Eigen::Index i = 0; i < q; ++i) N.col(i) = -At.row(act[static_cast<std::size_t>(i)]).transpose();
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(N);
        const Eigen::MatrixXd Qf = qr.householderQ();
        const Eigen::VectorXd d = Qf.transpose() * np;
        const auto R = qr.matrixQR().topLeftCorner(q, q).triangularView<Eigen::Upper>();
        r = R.solve(d.head(q));  // the active multipliers' rate of change: N r = projection of np on span N
        z = Qf.rightCols(n - q) * d.tail(n - q);  // the primal direction: np's part outside span N
        dependent = q == n || d.tail(n - q).norm() <= opt.dependence_tol * np.norm();
      }
      // Partial step length: the first active multiplier to reach zero.
      double t1 = kInf;
      int k = -1;
      for (Eigen::Index i = 0; i < q; ++i)
        if (r(i) > 0.0) {
          const double ti = mult[static_cast<std::size_t>(i)] / r(i);
          if (ti < t1) {
            t1 = ti;
            k = static_cast<int>(i);
          }
        }
      // Full step length: constraint p becomes active.
      const double t2 = dependent ? kInf : (At.row(p).dot(y) - b(p)) / z.squaredNorm();
      if (t1 == kInf && t2 == kInf)
        return finish(QpStatus::Infeasible, "constraint " + std::to_string(p) +
                                                " cannot be satisfied together with the active ones");
      const double t = std::min(t1, t2);
      for (Eigen::Index i = 0; i < q; ++i)
        mult[static_cast<std::size_t>(i)] = std::max(0.0, mult[static_cast<std::size_t>(i)] - t * r(i));
      mult_p += t;
      if (!dependent) y += t * z;
      if (t2 <= t1) {  // full step: add p
        act.push_back(p);
        mult.push_back(mult_p);
        is_active[static_cast<std::size_t>(p)] = 1;
        break;
      }
      // Partial step: drop constraint k (its multiplier is zero now).
      is_active[static_cast<std::size_t>(act[static_cast<std::size_t>(k)])] = 0;
      act.erase(act.begin() + k);
      mult.erase(mult.begin() + k);
    }
  }
}

}  // namespace rs::control
