#include "engine/dynamics/anderson.hpp"

#include <algorithm>
#include <cmath>

namespace rs::dynamics {
namespace {
constexpr double kBlockScaleFloor = 1e-3;
}  // namespace

void AndersonMixer::mix(const std::vector<double>& y, std::vector<double>& g) {
  const int n = static_cast<int>(y.size());
  if (depth_ <= 0) return;
  if (scale_.size() != n) {
    scale_ = Eigen::VectorXd::Ones(n);
    for (auto [b, e] : blocks_) {
      double s = 0.0;
      for (int i = b; i < e; ++i) s += g[i] * g[i];
      s = std::sqrt(s / std::max(1, e - b));
      // A block that is (nearly) zero, e.g. the stall states in attached flow, must not get a huge
      // weight that lets round-off, or the first few stalled stations, drive the fit. The states are
      // nondimensional (velocities by Omega R), so 1e-3 is small against every block that carries the
      // response. With a floor of 1e-6 the stall states of a lightly stalled blade took the fit: its
      // residual grew 5x after every mixed step, the history was reset every second revolution, and
      // 3 of 68 sampled baselines of the estimates' ranges (data/estimate_ranges.toml, mu = 0.30 and the
      // default mu and free-wake cases) found no periodic state in 40 revolutions; with 1e-3, 1 of 68,
      // and 8 % fewer revolutions over the converged ones (1e-2 slowed the free-wake cases by 7-20 %).
      s = std::max(s, kBlockScaleFloor);
      for (int i = b; i < e; ++i) scale_[i] = 1.0 / s;
    }
  }
  const Eigen::Map<const Eigen::VectorXd> ym(y.data(), n);
  Eigen::Map<Eigen::VectorXd> gm(g.data(), n);
  Eigen::VectorXd f = (gm - ym).cwiseProduct(scale_);
  const double norm = f.norm();
  // A residual that grew a lot means the history no longer describes the map: start again. "A lot" is
  // against the best so far and the last two residuals: a map with a slowly decaying oscillation (a
  // multiplier near -1) alternates its residual by 3x from one revolution to the next, and against the
  // best alone that reset the history every second revolution, so the mixing never learned the mode
  // (the roll column of a trim's finite-difference Jacobian; 10 of 144 screening baselines failed so).
  double ref = best_norm_;
  const std::size_t k = f_.size();
  if (k >= 2) ref = std::max({best_norm_, f_[k - 1].norm(), f_[k - 2].norm()});
  if (k > 0 && norm > 2.0 * ref) reset();
  if (f_.empty() || norm < best_norm_) best_norm_ = norm;
  last_norm_ = norm;
  f_.push_back(f);
  g_.push_back(gm);
  if (static_cast<int>(f_.size()) > depth_ + 1) {
    f_.pop_front();
    g_.pop_front();
  }
  const int m = static_cast<int>(f_.size()) - 1;
  if (m < 1) return;
  Eigen::MatrixXd dF(n, m), dG(n, m);
  for (int k = 0; k < m; ++k) {
    dF.col(k) = f_[k + 1] - f_[k];
    dG.col(k) = g_[k + 1] - g_[k];
  }
  const Eigen::VectorXd gamma = dF.colPivHouseholderQr().solve(f);
  if (!gamma.allFinite()) return;
  gm -= dG * gamma;
}

}  // namespace rs::dynamics
