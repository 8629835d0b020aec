#include "engine/control/hhc_classical.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <stdexcept>
#include <string>

namespace rs::control {

namespace {

void check_weight(const Eigen::MatrixXd& M, Eigen::Index n, const char* name) {
  if (M.size() == 0) return;
  if (M.rows() != n || M.cols() != n)
    throw std::invalid_argument(std::string("HHC: weight ") + name + " must be " + std::to_string(n) + " x " +
                                std::to_string(n));
  if (!M.allFinite()) throw std::invalid_argument(std::string("HHC: weight ") + name + " must be finite");
  const double scale = M.cwiseAbs().maxCoeff();
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw std::invalid_argument(std::string("HHC: weight ") + name + " must be symmetric");
}

}  // namespace

HhcQuadratic hhc_quadratic(const Eigen::MatrixXd& T, const Eigen::VectorXd& z_k, const Eigen::VectorXd& u_k,
                           const HhcWeights& w) {
  const Eigen::Index nz = T.rows(), nu = T.cols();
  if (nz == 0 || nu == 0) throw std::invalid_argument("HHC: T is empty");
  if (z_k.size() != nz)
    throw std::invalid_argument("HHC: z has " + std::to_string(z_k.size()) + " entries, T has " +
                                std::to_string(nz) + " rows");
  if (u_k.size() != nu)
    throw std::invalid_argument("HHC: u has " + std::to_string(u_k.size()) + " entries, T has " +
                                std::to_string(nu) + " columns");
  if (!T.allFinite() || !z_k.allFinite() || !u_k.allFinite())
    throw std::invalid_argument("HHC: T, z and u must be finite");
  check_weight(w.Q, nz, "Q");
  check_weight(w.R, nu, "R");

  // The disturbance-only output z_k - T u_k (seed 5.4 with u = 0): what the plant would give uncontrolled.
  const Eigen::VectorXd zd = z_k - T * u_k;
  HhcQuadratic q;
  if (w.Q.size() == 0) {
    q.H = T.transpose() * T;
    q.g = T.transpose() * zd;
    q.c = zd.squaredNorm();
  } else {
    const Eigen::MatrixXd QT = w.Q * T;
    q.H = T.transpose() * QT;
    q.g = QT.transpose() * zd;
    q.c = zd.dot(w.Q * zd);
  }
  if (w.R.size() != 0) q.H += w.R;
  q.H = 0.5 * (q.H + q.H.transpose());  // exact symmetry for the factorisations
  return q;
}

HhcSolution hhc_optimal_control(const Eigen::MatrixXd& T, const Eigen::VectorXd& z_k,
                                const Eigen::VectorXd& u_k, const HhcWeights& w, double rcond_min) {
  const HhcQuadratic q = hhc_quadratic(T, z_k, u_k, w);
  HhcSolution s;
  // dJ/du = 2 (H u + g) = 0 (seed 5.6) gives 5.7 / 5.9.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(q.H);
  if (ldlt.info() == Eigen::Success && ldlt.rcond() >= rcond_min) {
    s.u = -ldlt.solve(q.g);
    s.rank = static_cast<int>(q.H.rows());
  } else {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(q.H);
    cod.setThreshold(rcond_min);
    s.u = -cod.solve(q.g);
    s.rank = static_cast<int>(cod.rank());
    s.rank_deficient = true;
  }
  s.z = z_k + T * (s.u - u_k);
  s.J = hhc_objective(s.z, s.u, w);
  return s;
}

double hhc_objective(const Eigen::VectorXd& z, const Eigen::VectorXd& u, const HhcWeights& w) {
  const double Jz = w.Q.size() == 0 ? z.squaredNorm() : z.dot(w.Q * z);
  const double Ju = w.R.size() == 0 ? 0.0 : u.dot(w.R * u);
  return Jz + Ju;
}

}  // namespace rs::control
