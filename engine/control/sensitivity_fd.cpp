#include "engine/control/sensitivity_fd.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rs::control {

namespace {

Eigen::VectorXd steps_for(const Eigen::VectorXd& u0, const FdOptions& opt) {
  const Eigen::Index nu = u0.size();
  if (nu == 0) throw std::invalid_argument("finite differences: u0 is empty");
  if (!u0.allFinite()) throw std::invalid_argument("finite differences: u0 must be finite");
  Eigen::VectorXd h;
  if (opt.steps.size() == 1)
    h = Eigen::VectorXd::Constant(nu, opt.steps(0));
  else if (opt.steps.size() == nu)
    h = opt.steps;
  else
    throw std::invalid_argument("finite differences: steps must have 1 or " + std::to_string(nu) +
                                " entries");
  for (Eigen::Index j = 0; j < nu; ++j)
    if (!(h(j) > 0.0) || !std::isfinite(h(j)))
      throw std::invalid_argument("finite differences: step " + std::to_string(j) +
                                  " must be finite and > 0");
  return h;
}

int points_per_input(const FdOptions& opt) {
  return opt.stencil == FdStencil::Central || opt.linearity_check ? 2 : 1;
}

double rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& ref) {
  const double d = (a - ref).norm(), r = ref.norm();
  if (d == 0.0) return 0.0;
  return r > 0.0 ? d / r : std::numeric_limits<double>::infinity();
}

}  // namespace

std::vector<Eigen::VectorXd> fd_points(const Eigen::VectorXd& u0, const FdOptions& opt) {
  const Eigen::VectorXd h = steps_for(u0, opt);
  std::vector<Eigen::VectorXd> pts{u0};
  for (Eigen::Index j = 0; j < u0.size(); ++j) {
    Eigen::VectorXd up = u0;
    up(j) += h(j);
    pts.push_back(up);
    if (opt.stencil == FdStencil::Central) {
      Eigen::VectorXd dn = u0;
      dn(j) -= h(j);
      pts.push_back(dn);
    } else if (opt.linearity_check) {
      Eigen::VectorXd half = u0;
      half(j) += 0.5 * h(j);
      pts.push_back(half);
    }
  }
  return pts;
}

FdSensitivity fd_assemble(const Eigen::VectorXd& u0, const FdOptions& opt,
                          const std::vector<Eigen::VectorXd>& z) {
  const Eigen::VectorXd h = steps_for(u0, opt);
  const Eigen::Index nu = u0.size();
  const int per = points_per_input(opt);
  if (static_cast<Eigen::Index>(z.size()) != 1 + per * nu)
    throw std::invalid_argument("finite differences: expected " + std::to_string(1 + per * nu) +
                                " responses, got " + std::to_string(z.size()));
  const Eigen::Index nz = z[0].size();
  if (nz == 0) throw std::invalid_argument("finite differences: empty response");
  for (const auto& zi : z) {
    if (zi.size() != nz) throw std::invalid_argument("finite differences: responses of different sizes");
    if (!zi.allFinite()) throw std::invalid_argument("finite differences: a response is not finite");
  }
  FdSensitivity r;
  r.T.resize(nz, nu);
  r.z0 = z[0];
  r.u0 = u0;
  r.steps = h;
  r.stencil = opt.stencil;
  r.evaluations = static_cast<int>(z.size());
  if (per == 2) r.linearity.resize(nu);
  for (Eigen::Index j = 0; j < nu; ++j) {
    const Eigen::VectorXd& zp = z[1 + per * j];
    const Eigen::VectorXd Dfwd = (zp - r.z0) / h(j);
    if (opt.stencil == FdStencil::Central) {
      const Eigen::VectorXd& zm = z[2 + per * j];
      r.T.col(j) = (zp - zm) / (2.0 * h(j));
      r.linearity(j) = rel_diff(Dfwd, r.T.col(j));
    } else {
      r.T.col(j) = Dfwd;
      if (per == 2) r.linearity(j) = rel_diff((z[2 + per * j] - r.z0) / (0.5 * h(j)), Dfwd);
    }
  }
  return r;
}

FdSensitivity fd_sensitivity(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& z_of_u,
                             const Eigen::VectorXd& u0, const FdOptions& opt) {
  if (!z_of_u) throw std::invalid_argument("finite differences: no response function");
  const std::vector<Eigen::VectorXd> pts = fd_points(u0, opt);
  std::vector<Eigen::VectorXd> z;
  z.reserve(pts.size());
  for (const auto& u : pts) z.push_back(z_of_u(u));
  return fd_assemble(u0, opt, z);
}

Eigen::MatrixXd block_determinants(const Eigen::MatrixXd& T) {
  if (T.rows() % 2 != 0 || T.cols() % 2 != 0 || T.size() == 0)
    throw std::invalid_argument("block_determinants: T must have even, non-zero dimensions");
  Eigen::MatrixXd d(T.cols() / 2, T.rows() / 2);
  for (Eigen::Index h = 0; h < d.rows(); ++h)
    for (Eigen::Index c = 0; c < d.cols(); ++c) {
      const Eigen::Index r0 = 2 * c, c0 = 2 * h;
      d(h, c) = T(r0, c0) * T(r0 + 1, c0 + 1) - T(r0 + 1, c0) * T(r0, c0 + 1);
    }
  return d;
}

}  // namespace rs::control
