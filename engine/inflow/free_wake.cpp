#include "engine/inflow/free_wake.hpp"

#include <tbb/task_arena.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/inflow/momentum.hpp"
#include "engine/inflow/update_checks.hpp"
#include "engine/inflow/wake_lattice.hpp"
#include "engine/inflow/wake_marching.hpp"
#include "engine/parallel_loop.hpp"

namespace rs::inflow {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kLambOseen = 1.25643;  // alpha of the Lamb-Oseen / Squire core growth
constexpr int kMaxHarmonics = 90;       // J / 2 at the smallest wake.azimuth_step_deg (2 deg)

kernels::VortexCore kernel_core(WakeCore c) {
  return c == WakeCore::scully ? kernels::VortexCore::scully : kernels::VortexCore::vatistas;
}

// Linear interpolation (extrapolation at the ends) of station values f at radius x.
double at_radius(std::span<const double> r, const double* f, double x) {
  const std::size_t n = r.size();
  std::size_t i = 1;
  while (i + 1 < n && r[i] < x) ++i;
  const double t = (x - r[i - 1]) / (r[i] - r[i - 1]);
  return f[i - 1] + t * (f[i] - f[i - 1]);
}

// The wake's steps are independent (each writes only its own rows: the same bits for any thread
// count, tests/unit/inflow_free_wake.cpp); isolated, so that a case in a sweep does not take other
// cases' work while it waits.
template <class F>
void for_each_step(int J, F&& f) {
  tbb::this_task_arena::isolate([&] { parallel_loop(0, J, f); });
}

WakeSetup ascending_stations(WakeSetup s, std::vector<int>& order) {
  // The lattice's strips run from the root cutout to the tip; the rotor model's stations are Gauss
  // points in whatever order the quadrature gives them (tip first): the wake keeps its own ascending
  // order and maps to the caller's at its two boundaries (state_from and induced).
  const std::size_t M = s.stations.size();
  if (s.station_weights.size() != M)
    throw std::invalid_argument("free wake: one spanwise weight per station is needed");
  order.resize(M);
  for (std::size_t i = 0; i < M; ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return s.stations[a] < s.stations[b]; });
  WakeSetup sorted = s;
  for (std::size_t i = 0; i < M; ++i) {
    sorted.stations[i] = s.stations[order[i]];
    sorted.station_weights[i] = s.station_weights[order[i]];
    if (i > 0 && !(sorted.stations[i] > sorted.stations[i - 1]))
      throw std::invalid_argument("free wake: two aerodynamic stations at the same radius");
  }
  if (M > 0 && !(sorted.stations[0] > s.root_cutout && sorted.stations[M - 1] < 1.0))
    throw std::invalid_argument("free wake: the stations must lie between the root cutout and the tip");
  return sorted;
}

}  // namespace

WakeGrid wake_grid(const WakeSetup& s) {
  WakeGrid g;
  g.J = static_cast<int>(std::lround(360.0 / s.wake.azimuth_step_deg));
  g.K = g.J * s.wake.turns;
  g.K_near =
      std::clamp(static_cast<int>(std::lround(s.wake.near_wake_deg / s.wake.azimuth_step_deg)), 1, g.K - 1);
  g.M = static_cast<int>(s.stations.size());
  g.step = kTwoPi / g.J;
  return g;
}

FreeWakeInflow::FreeWakeInflow(WakeSetup setup)
    : setup_(ascending_stations(std::move(setup), order_)), grid_(wake_grid(setup_)) {
  const int J = grid_.J, K = grid_.K, M = grid_.M;
  omega_ = setup_.wake.relaxation;
  if (M < 2 || J % setup_.blades != 0 || K < 2 || J > 2 * kMaxHarmonics)
    throw std::invalid_argument(
        "free wake: needs >= 2 stations and 360 / step a multiple of the blades, step >= 2 deg");
  const auto& r = setup_.stations;
  edges_.resize(M + 1);
  edges_[0] = setup_.root_cutout;
  for (int i = 1; i < M; ++i) edges_[i] = 0.5 * (r[i - 1] + r[i]);
  edges_[M] = 1.0;
  state_.assign(2 * J * M, 0.0);
  structure_.resize(J);
  node_height_.assign(static_cast<std::size_t>(J) * (M + 1), 0.0);
  edge_height_.assign(node_height_.size(), 0.0);
  const std::size_t nm = static_cast<std::size_t>(J) * (K + 1);
  mx_.assign(nm, 0.0), my_.assign(nm, 0.0), mz_.assign(nm, 0.0);
  // Squire's growth r_c^2 = r_c0^2 + 4 alpha delta nu t, t = age / Omega, at the middle of each segment.
  const double rc0 = setup_.wake.core_radius_chords * setup_.chord;
  tip_core_.resize(K);
  for (int k = 0; k < K; ++k)
    tip_core_[k] = std::sqrt(rc0 * rc0 + 4.0 * kLambOseen * setup_.wake.eddy_viscosity_factor *
                                             setup_.viscosity * (k + 0.5) * grid_.step);
  const std::size_t nc = static_cast<std::size_t>(J) * M;
  cn_.assign(nc * nc, 0.0), cx_.assign(nc * nc, 0.0), cy_.assign(nc * nc, 0.0);
  qn_.assign(nc, 0.0), qx_.assign(nc, 0.0), qy_.assign(nc, 0.0);
  fourier_.assign(static_cast<std::size_t>(3) * (J / 2 + 1) * 2 * M, 0.0);
}

void FreeWakeInflow::initial_state(double CW, double* state) const {
  // Once built (updated, or imported from another case), the state is the one it was built from: a
  // periodic solver constructed after the first update starts from it.
  if (built_) {
    std::copy(state_.begin(), state_.end(), state);
    return;
  }
  // A circulation carrying the weight, C_T = N_b / pi int Gamma r dr (Kutta-Joukowski), of the
  // shape Gamma ~ r F(r) (a blade at constant angle of attack, with Prandtl's tip loss F at the
  // hover inflow sqrt(C_T / 2)). The shape matters: the first trim's wake is built from it, and a
  // span-wise constant circulation has no definite peak (trail_structure takes the first of equal
  // ones, the root station), so its tip vortex would carry the trimmed blade's root circulation. In
  // hover that wake induced 0.021 against momentum theory's 0.050, and the first relaxation's jump to
  // the true structure left a periodic response CVODE could not find.
  const int J = grid_.J, M = grid_.M;
  const double lambda_h = std::sqrt(std::max(CW, 1e-6) / 2.0);
  std::vector<double> shape(M);
  double moment = 0.0;
  for (int i = 0; i < M; ++i) {
    const double r = setup_.stations[i];
    const double f = setup_.blades * (1.0 - r) / (2.0 * lambda_h);
    shape[i] = r * (2.0 / std::numbers::pi) * std::acos(std::exp(-f));
    moment += shape[i] * r * setup_.station_weights[i];
  }
  const double g0 = std::numbers::pi * CW / (setup_.blades * moment);
  for (int j = 0; j < J; ++j)
    for (int i = 0; i < M; ++i) {
      state[j * M + i] = g0 * shape[i];
      state[J * M + j * M + i] = setup_.stations[i] * std::sin(setup_.precone);
    }
}

void FreeWakeInflow::state_from(const RevolutionRecord& rec, double* state) const {
  const int J = grid_.J, M = grid_.M;
  if (rec.samples % J != 0 || rec.circulation.size() != static_cast<std::size_t>(rec.samples) * M ||
      rec.height.size() != rec.circulation.size())
    throw std::invalid_argument(
        "free wake: the revolution record does not match the wake's steps and stations");
  const int stride = rec.samples / J;
  for (int j = 0; j < J; ++j)
    for (int i = 0; i < M; ++i) {
      const std::size_t o = static_cast<std::size_t>(j * stride) * M + order_[i];
      state[j * M + i] = rec.circulation[o];
      state[J * M + j * M + i] = rec.height[o];
    }
  if (setup_.wake.circulation_update != CirculationUpdate::newton) return;
  const Eigen::Index nc = static_cast<Eigen::Index>(J) * M;
  Eigen::Map<Eigen::VectorXd> next(state, nc);
  const Eigen::Map<const Eigen::VectorXd> used(state_.data(), nc);
  const Eigen::VectorXd step = newton_.solve(next - used);
  next = used + step;
}

void FreeWakeInflow::factor_newton() {
  const int J = grid_.J, M = grid_.M;
  const Eigen::Index nc = static_cast<Eigen::Index>(J) * M;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::MatrixXd a = Eigen::Map<const Mat>(cn_.data(), nc, nc);
  const double semichord = 0.5 * setup_.chord;
  for (int j = 0; j < J; ++j)
    for (int i = 0; i < M; ++i) {
      const double ut = setup_.stations[i] + vx_ * std::sin(j * grid_.step);
      const double mach = std::min(0.95, setup_.tip_mach * ut);
      const double s = ut > 0.0 ? 2.0 * std::numbers::pi * semichord / std::sqrt(1.0 - mach * mach) : 0.0;
      a.row(j * M + i) *= s;
    }
  a.diagonal().array() += 1.0;
  newton_.compute(a);
  newton_mu_ = vx_;
}

void FreeWakeInflow::set_flight(const FlightState& f) {
  check_update(f, 0.0);
  vx_ = f.mu;
  vy_ = 0.0;
  lambda_free_ = f.mu * std::tan(f.alpha_R);
  vz_ = -lambda_free_;
}

void FreeWakeInflow::update(const FlightState& flight, const double* state) {
  for (int n = 0; n < state_size(); ++n)
    if (!std::isfinite(state[n]))
      throw std::invalid_argument("free wake update: non-finite circulation or height");
  set_flight(flight);
  std::copy(state, state + state_size(), state_.begin());
  if (imported_) {
    rebuild_influence();
    imported_ = false;
  }
  if (!built_) {
    geo_state_ = state_;
    rebuild_structure();
    initial_geometry();
    rebuild_influence();
    built_ = true;
  }
  if (setup_.wake.circulation_update == CirculationUpdate::newton && !(newton_mu_ == vx_)) factor_newton();
  apply_influence();
}

void FreeWakeInflow::rebuild_structure() {
  const int J = grid_.J, M = grid_.M;
  const std::span<const double> r = setup_.stations;
  for (int c = 0; c < J; ++c) {
    const bool before = !structure_[c].node.empty();
    const double release = before ? structure_[c].node[M] : -1.0;
    trail_structure(edges_, std::span<const double>(geo_state_).subspan(c * M, M),
                    setup_.wake.dual_peak_threshold, structure_[c]);
    // The release radius is relaxed too: where two maxima of the circulation compete, the peak
    // station, and with it the trailed centroid, jumps from one trim to the next.
    if (release > 0.0)
      move_release(edges_, release + omega_ * (structure_[c].node[M] - release), structure_[c]);
    const double* z = geo_state_.data() + J * M + c * M;
    for (int m = 0; m <= M; ++m)
      node_height_[static_cast<std::size_t>(c) * (M + 1) + m] = at_radius(r, z, structure_[c].node[m]);
  }
  rebuild_edge_heights();
  // The tip vortex is released where its circulation is centred (4.33: no distortion at age 0).
  for (int j = 0; j < J; ++j) {
    const double rho = structure_[j].node[M], psi = j * grid_.step;
    const std::size_t o = static_cast<std::size_t>(j) * (grid_.K + 1);
    mx_[o] = rho * std::cos(psi);
    my_[o] = rho * std::sin(psi);
    mz_[o] = node_height_[static_cast<std::size_t>(j) * (M + 1) + M];
  }
}

void FreeWakeInflow::rebuild_edge_heights() {
  const int J = grid_.J, M = grid_.M;
  for (int c = 0; c < J; ++c) {
    const double* z = geo_state_.data() + J * M + c * M;
    for (int m = 0; m <= M; ++m)
      edge_height_[static_cast<std::size_t>(c) * (M + 1) + m] = at_radius(setup_.stations, z, edges_[m]);
  }
}

void FreeWakeInflow::rebuild_heights() {
  rebuild_edge_heights();
  const int J = grid_.J, M = grid_.M;
  const std::span<const double> r = setup_.stations;
  for (int c = 0; c < J; ++c) {
    const double* z = geo_state_.data() + J * M + c * M;
    for (int m = 0; m <= M; ++m)
      node_height_[static_cast<std::size_t>(c) * (M + 1) + m] = at_radius(r, z, structure_[c].node[m]);
    mz_[static_cast<std::size_t>(c) * (grid_.K + 1)] =
        node_height_[static_cast<std::size_t>(c) * (M + 1) + M];
  }
}

void FreeWakeInflow::initial_geometry() {
  // Undistorted wake (4.31 with D = 0) descending at the momentum inflow of the circulation's thrust.
  const int J = grid_.J, K = grid_.K, M = grid_.M;
  double CT = 0.0;
  for (int j = 0; j < J; ++j)
    for (int i = 0; i < M; ++i) CT += state_[j * M + i] * setup_.stations[i] * setup_.station_weights[i];
  CT *= setup_.blades / (std::numbers::pi * J);
  lambda_i_mean_ = solve_momentum_inflow(vx_, lambda_free_, CT).lambda_induced;
  descent_ = std::max(0.0, lambda_i_mean_);
  for (int j = 0; j < J; ++j)
    for (int k = 1; k <= K; ++k) {
      const int c = ((j - k) % J + J) % J;
      const std::size_t o0 = static_cast<std::size_t>(c) * (K + 1),
                        o = static_cast<std::size_t>(j) * (K + 1) + k;
      const double age = k * grid_.step;
      mx_[o] = mx_[o0] + vx_ * age;
      my_[o] = my_[o0] + vy_ * age;
      mz_[o] = mz_[o0] + (vz_ - descent_) * age;
    }
}

void FreeWakeInflow::rebuild_influence() {
  const int J = grid_.J, M = grid_.M;
  const std::size_t nc = static_cast<std::size_t>(J) * M;
  const WakeShape shape = current_shape();
  const kernels::VortexCore core = kernel_core(setup_.wake.core);
  for_each_step(J, [&](int j) {
    WakeLattice lattice;
    lattice.build(shape, j,
                  {.bound = false,
                   .near_shed = setup_.wake.own_shed_wake,
                   .lifting_line_core = setup_.wake.lifting_line_core_chords * setup_.chord});
    const std::size_t S = lattice.size();
    std::vector<double> px(M), py(M), pz(M), cx(M * S), cy(M * S), cz(M * S);
    const double psi = j * grid_.step;
    for (int i = 0; i < M; ++i) {
      px[i] = setup_.stations[i] * std::cos(psi);
      py[i] = setup_.stations[i] * std::sin(psi);
      pz[i] = geo_state_[J * M + j * M + i];
    }
    kernels::influence_coefficients_simd(core, lattice.segments(),
                                         {static_cast<std::size_t>(M), px.data(), py.data(), pz.data()},
                                         cx.data(), cy.data(), cz.data());
    for (int i = 0; i < M; ++i) {
      const std::size_t row = (static_cast<std::size_t>(j) * M + i) * nc;
      std::fill_n(cn_.begin() + row, nc, 0.0);
      std::fill_n(cx_.begin() + row, nc, 0.0);
      std::fill_n(cy_.begin() + row, nc, 0.0);
      for (std::size_t s = 0; s < S; ++s) {
        const std::size_t o = i * S + s;
        for (int t = 0; t < 2; ++t) {
          const int sg = lattice.signs(s)[t];
          if (sg == 0) continue;
          const std::size_t col = row + lattice.columns(s)[t];
          cn_[col] -= sg * cz[o];  // lambda_i is positive down
          cx_[col] += sg * cx[o];
          cy_[col] += sg * cy[o];
        }
      }
    }
  });
  newton_mu_ = NAN;
}

void FreeWakeInflow::apply_influence() {
  const int J = grid_.J, M = grid_.M;
  const Eigen::Index nc = static_cast<Eigen::Index>(J) * M;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const Eigen::VectorXd> g(state_.data(), nc);
  Eigen::Map<Eigen::VectorXd>(qn_.data(), nc).noalias() = Eigen::Map<const Mat>(cn_.data(), nc, nc) * g;
  Eigen::Map<Eigen::VectorXd>(qx_.data(), nc).noalias() = Eigen::Map<const Mat>(cx_.data(), nc, nc) * g;
  Eigen::Map<Eigen::VectorXd>(qy_.data(), nc).noalias() = Eigen::Map<const Mat>(cy_.data(), nc, nc) * g;
  // Area-weighted mean over the lifting part of the disk.
  double num = 0.0, den = 0.0;
  for (int j = 0; j < J; ++j)
    for (int i = 0; i < M; ++i) {
      const double a = setup_.stations[i] * setup_.station_weights[i];
      num += a * qn_[j * M + i];
      den += a;
    }
  lambda_i_mean_ = num / den;
  fit_fourier();
}

void FreeWakeInflow::fit_fourier() {
  // q(psi) = sum_h a_h cos(h psi) + b_h sin(h psi), h = 0 ... J/2, through the J wake steps (the
  // discrete Fourier transform; the J/2 harmonic has its cosine only, at half weight).
  const int J = grid_.J, M = grid_.M, H = J / 2;
  std::fill(fourier_.begin(), fourier_.end(), 0.0);
  const std::vector<double>* q[3] = {&qn_, &qx_, &qy_};
  for (int h = 0; h <= H; ++h) {
    const double weight = (h == 0 || 2 * h == J) ? 1.0 / J : 2.0 / J;
    for (int j = 0; j < J; ++j) {
      const double angle = kTwoPi * static_cast<double>((h * j) % J) / J;
      const double cs = weight * std::cos(angle), sn = 2 * h == J ? 0.0 : weight * std::sin(angle);
      for (int c = 0; c < 3; ++c) {
        double* a = fourier_.data() + (static_cast<std::size_t>(c) * (H + 1) + h) * 2 * M;
        double* b = a + M;
        const double* qj = q[c]->data() + static_cast<std::size_t>(j) * M;
        for (int i = 0; i < M; ++i) {  // stored in the caller's station order, as induced() writes
          a[order_[i]] += cs * qj[i];
          b[order_[i]] += sn * qj[i];
        }
      }
    }
  }
}

WakeShape FreeWakeInflow::current_shape() const {
  WakeShape w{&grid_,
              setup_.blades,
              structure_,
              node_height_,
              mx_,
              my_,
              mz_,
              vx_,
              vy_,
              vz_,
              descent_,
              tip_core_,
              setup_.wake.sheet_core_chords * setup_.chord,
              edges_,
              edge_height_};
  w.far_trailers = setup_.wake.far_wake_trailers;
  return w;
}

void FreeWakeInflow::relaxed_geometry(std::vector<double>& nx, std::vector<double>& ny,
                                      std::vector<double>& nz) const {
  const int J = grid_.J, K = grid_.K;
  const std::size_t nm = static_cast<std::size_t>(J) * (K + 1);
  std::vector<double> ux(nm), uy(nm), uz(nm);
  const WakeShape shape = current_shape();
  const kernels::VortexCore core = kernel_core(setup_.wake.core);
  const std::span<const double> gamma =
      std::span<const double>(state_).first(static_cast<std::size_t>(J) * grid_.M);
  const bool curved = setup_.wake.self_induction == WakeSelfInduction::curved;
  for_each_step(J, [&](int j) {
    WakeLattice lattice;
    lattice.build(shape, j, kWholeWake);
    lattice.strengths(gamma);
    const std::size_t o = static_cast<std::size_t>(j) * (K + 1);
    std::fill_n(ux.begin() + o, K + 1, vx_);
    std::fill_n(uy.begin() + o, K + 1, vy_);
    std::fill_n(uz.begin() + o, K + 1, vz_);
    kernels::induced_velocity_simd(
        core, lattice.segments(),
        {static_cast<std::size_t>(K + 1), mx_.data() + o, my_.data() + o, mz_.data() + o},
        {ux.data() + o, uy.data() + o, uz.data() + o});
    if (curved) {
      std::vector<double> line_gamma;
      add_tip_vortex_curvature(shape, gamma, core, j, 0, K + 1, line_gamma, ux.data() + o, uy.data() + o,
                               uz.data() + o);
    }
  });
  // March in age (Bagai & Leishman's five-point central difference, dX/dpsi + dX/dphi = V at the cell
  // centre): X(j, k) = X(j - 1, k - 1) + h (V(j, k) + V(j - 1, k) + V(j, k - 1) + V(j - 1, k - 1)) / 4.
  nx.resize(nm), ny.resize(nm), nz.resize(nm);
  const double h = grid_.step;
  for (int j = 0; j < J; ++j) {
    const std::size_t o = static_cast<std::size_t>(j) * (K + 1);
    nx[o] = mx_[o], ny[o] = my_[o], nz[o] = mz_[o];
  }
  for (int k = 1; k <= K; ++k)
    for (int j = 0; j < J; ++j) {
      const std::size_t a = static_cast<std::size_t>(j) * (K + 1) + k;
      const std::size_t b = static_cast<std::size_t>((j + J - 1) % J) * (K + 1) + k;
      nx[a] = nx[b - 1] + 0.25 * h * (ux[a] + ux[b] + ux[a - 1] + ux[b - 1]);
      ny[a] = ny[b - 1] + 0.25 * h * (uy[a] + uy[b] + uy[a - 1] + uy[b - 1]);
      nz[a] = nz[b - 1] + 0.25 * h * (uz[a] + uz[b] + uz[a - 1] + uz[b - 1]);
    }
}

void FreeWakeInflow::march_geometry(std::vector<double>& nx, std::vector<double>& ny,
                                    std::vector<double>& nz) const {
  nx = mx_, ny = my_, nz = mz_;
  WakeShape shape = current_shape();
  shape.mx = nx, shape.my = ny, shape.mz = nz;
  march_tip_vortices(
      shape, std::span<const double>(state_).first(static_cast<std::size_t>(grid_.J) * grid_.M),
      kernel_core(setup_.wake.core), setup_.wake.self_induction == WakeSelfInduction::curved, nx, ny, nz);
}

GeometryStep FreeWakeInflow::relax_geometry(const FlightState& flight) {
  if (!built_) throw std::logic_error("free wake: relax_geometry before the first update");
  set_flight(flight);
  // The circulation and blade positions the geometry is built from are relaxed like the markers:
  // where the circulation has a broad maximum, its peak station and so the release radius (the
  // trailed centroid) can jump between trims, and a release point that jumps moves the whole vortex.
  for (std::size_t n = 0; n < geo_state_.size(); ++n) geo_state_[n] += omega_ * (state_[n] - geo_state_[n]);
  // The trailed structure follows the circulation; with the outboard envelope it does so
  // continuously, except for the single or dual peak choice. So where a step is dual, the structure
  // is held once a relaxation changes the geometry by less than wake.structure_tolerance (or after
  // wake.structure_iterations relaxations), and only the blade heights follow.
  if (!structure_held_ && iterations_ < setup_.wake.structure_iterations)
    rebuild_structure();
  else
    rebuild_heights();
  descent_ = std::max(0.0, lambda_i_mean_);
  const int J = grid_.J, K = grid_.K;
  std::vector<double> nx, ny, nz;
  if (setup_.wake.geometry == WakeGeometry::time_marching)
    march_geometry(nx, ny, nz);
  else
    relaxed_geometry(nx, ny, nz);
  // The convergence measure covers the markers of the first wake revolution that are over the disk
  // (within 1.25 R of the shaft): the part of the wake that passes the blades. The older far wake
  // downstream keeps rolling up without a fixed point in forward flight and hardly reaches the disk.
  double sum = 0.0;
  long counted = 0;
  const int k_conv = std::min(K, J);
  const double w = omega_;
  for (int j = 0; j < J; ++j)
    for (int k = 1; k <= K; ++k) {
      const std::size_t n = static_cast<std::size_t>(j) * (K + 1) + k;
      const double dx = nx[n] - mx_[n], dy = ny[n] - my_[n], dz = nz[n] - mz_[n];
      if (k <= k_conv && mx_[n] * mx_[n] + my_[n] * my_[n] <= 1.5625) {
        sum += dx * dx + dy * dy + dz * dz;
        ++counted;
      }
      mx_[n] += w * dx, my_[n] += w * dy, mz_[n] += w * dz;
    }
  last_change_ = counted ? std::sqrt(sum / static_cast<double>(counted)) : 0.0;
  if (last_change_ < setup_.wake.structure_tolerance &&
      std::any_of(structure_.begin(), structure_.end(), [](const TrailStructure& t) { return t.dual; }))
    structure_held_ = true;
  ++iterations_;
  ++case_iterations_;
  // A relaxation that stalls (the change not below kStallRatio of two relaxations before: a cycle of
  // the relaxed map) is halved, down to kMinRelaxation of wake.relaxation. The fixed point does not
  // depend on the factor (README), only whether and how fast it is reached.
  if (case_iterations_ > 2 && last_change_ > kStallRatio * change_history_[0])
    omega_ = std::max(0.5 * omega_, kMinRelaxation * setup_.wake.relaxation);
  change_history_[0] = change_history_[1];
  change_history_[1] = last_change_;
  rebuild_influence();
  apply_influence();
  return {last_change_, case_iterations_};
}

void FreeWakeInflow::induced(double psi, std::span<const double> r, const InducedVelocity& out) const {
  // The trigonometric interpolant of the wake steps (fit_fourier, coefficients in the caller's station
  // order): smooth in psi, so the integrator's step is set by the blade and not by kinks between
  // steps, with its exact rate. cos(h psi) and sin(h psi) by the angle-addition recurrence.
  const int M = grid_.M, H = grid_.J / 2;
  assert(r.size() == static_cast<std::size_t>(M));  // the stations the wake was set up with
  const int n = static_cast<int>(std::min<std::size_t>(r.size(), M));
  double* const value[3] = {out.normal, out.x, out.y};
  double* const rate[3] = {out.normal_rate, out.x_rate, out.y_rate};
  // At most 90 harmonics (wake.azimuth_step_deg >= 2), on the stack: no allocation in the RHS.
  std::array<double, kMaxHarmonics + 1> ch, sh;
  assert(H <= kMaxHarmonics);
  const double c1 = std::cos(psi), s1 = std::sin(psi);
  ch[0] = 1.0, sh[0] = 0.0;
  for (int h = 1; h <= H; ++h) {
    ch[h] = ch[h - 1] * c1 - sh[h - 1] * s1;
    sh[h] = sh[h - 1] * c1 + ch[h - 1] * s1;
  }
  for (int c = 0; c < 3; ++c) {
    double* __restrict v = value[c];
    double* __restrict dv = rate[c];
    const double* __restrict base = fourier_.data() + static_cast<std::size_t>(c) * (H + 1) * 2 * M;
    for (int i = 0; i < n; ++i) v[i] = base[i], dv[i] = 0.0;
    for (int h = 1; h <= H; ++h) {
      const double* __restrict a = base + static_cast<std::size_t>(h) * 2 * M;
      const double* __restrict b = a + M;
      const double hc = h * ch[h], hs = h * sh[h];
      for (int i = 0; i < n; ++i) {
        v[i] += a[i] * ch[h] + b[i] * sh[h];
        dv[i] += b[i] * hc - a[i] * hs;
      }
    }
  }
}

double FreeWakeInflow::tip_gamma(int c) const {
  const int M = grid_.M;
  return state_[c * M + structure_[c].src[M - 1]];
}

WakeDiagnostics FreeWakeInflow::diagnostics() const {
  WakeDiagnostics d;
  const int J = grid_.J, K = grid_.K, M = grid_.M, nb = setup_.blades;
  d.iterations = case_iterations_;
  d.last_change = last_change_;
  d.tip_gamma_min = INFINITY, d.tip_gamma_max = -INFINITY;
  for (int c = 0; c < J; ++c) {
    d.tip_gamma_min = std::min(d.tip_gamma_min, tip_gamma(c));
    d.tip_gamma_max = std::max(d.tip_gamma_max, tip_gamma(c));
    d.dual_peak_steps += structure_[c].dual;
  }
  // Closest tip-vortex marker to the reference blade's lifting line, over every step, excluding the
  // blade's own vortex younger than one blade passage.
  d.miss_distance = INFINITY;
  const std::span<const double> r = setup_.stations;
  for (int j = 0; j < J; ++j) {
    const double psi = j * grid_.step, c = std::cos(psi), s = std::sin(psi);
    const double* z = state_.data() + J * M + j * M;
    for (int b = 0; b < nb; ++b) {
      const int jb = (j + b * (J / nb)) % J;
      for (int k = b == 0 ? J / nb : 1; k <= K; ++k) {
        const std::size_t o = static_cast<std::size_t>(jb) * (K + 1) + k;
        const double along = mx_[o] * c + my_[o] * s, side = -mx_[o] * s + my_[o] * c;
        if (along < setup_.root_cutout || along > 1.0) continue;
        const double dz = mz_[o] - at_radius(r, z, along);
        const double dist = std::sqrt(side * side + dz * dz);
        if (dist < d.miss_distance) d.miss_distance = dist, d.miss_psi = psi, d.miss_r = along;
      }
    }
  }
  WakeLattice lattice;
  const WakeShape shape = current_shape();
  lattice.build(shape, 0, kWholeWake);
  d.segments = static_cast<long>(lattice.size());
  return d;
}

FreeWakeState FreeWakeInflow::export_state() const {
  FreeWakeState w{grid_.J, grid_.K, grid_.M, setup_.blades, state_,     geo_state_,
                  mx_,     my_,     mz_,     node_height_,  structure_, iterations_};
  w.structure_held = structure_held_;
  w.descent = descent_;
  return w;
}

bool FreeWakeInflow::import_state(const FreeWakeState& w) {
  if (w.J != grid_.J || w.K != grid_.K || w.M != grid_.M || w.blades != setup_.blades ||
      w.state.size() != state_.size() || w.mx.size() != mx_.size())
    return false;
  state_ = w.state, geo_state_ = w.geo_state;
  mx_ = w.mx, my_ = w.my, mz_ = w.mz;
  node_height_ = w.node_height;
  rebuild_edge_heights();
  structure_ = w.structure;
  iterations_ = w.relaxations;
  structure_held_ = w.structure_held;
  case_iterations_ = 0;
  omega_ = setup_.wake.relaxation;
  change_history_ = {INFINITY, INFINITY};
  descent_ = w.descent;
  built_ = true;
  imported_ = true;
  return true;
}

}  // namespace rs::inflow
