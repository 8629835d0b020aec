#include "engine/inflow/wake_lattice.hpp"

#include <algorithm>
#include <cmath>

#include "engine/inflow/filament_curvature.hpp"

namespace rs::inflow {

void WakeLattice::add(const double* a, const double* b, double core, int col0, int sign0, int col1,
                      int sign1) {
  if (sign0 == 0 && sign1 == 0) return;
  if (sign0 != 0 && sign1 != 0 && col0 == col1 && sign0 == -sign1) return;  // cancels identically
  ax_.push_back(a[0]), ay_.push_back(a[1]), az_.push_back(a[2]);
  bx_.push_back(b[0]), by_.push_back(b[1]), bz_.push_back(b[2]);
  core_.push_back(core);
  col_.push_back({col0, col1});
  sgn_.push_back({static_cast<std::int8_t>(sign0), static_cast<std::int8_t>(sign1)});
}

void WakeLattice::build(const WakeShape& w, int j, const OwnWake& own) {
  const WakeGrid& g = *w.grid;
  const int J = g.J, K = g.K, Kn = g.K_near, M = g.M;
  ax_.clear(), ay_.clear(), az_.clear(), bx_.clear(), by_.clear(), bz_.clear();
  core_.clear(), col_.clear(), sgn_.clear();
  const double h = g.step;
  for (int b = 0; b < w.blades; ++b) {
    const int jb = (j + b * (J / w.blades)) % J;
    auto creation = [&](int k) { return ((jb - k) % J + J) % J; };
    // A point of the row of age k released from the blade at radius rho and height z at its creation
    // step, convected by the free stream and the prescribed descent (seed 4.31, D = 0).
    auto released = [&](int k, double rho, double z, double* p) {
      const double psi = creation(k) * h, age = k * h;
      p[0] = rho * std::cos(psi) + w.vx * age;
      p[1] = rho * std::sin(psi) + w.vy * age;
      p[2] = z + (w.vz - w.descent) * age;
    };
    // Node m of the row of age k: the free marker for the tip, else released at the structure's node.
    auto node = [&](int k, int m, double* p) {
      if (m == M) {
        const std::size_t o = static_cast<std::size_t>(jb) * (K + 1) + k;
        p[0] = w.mx[o], p[1] = w.my[o], p[2] = w.mz[o];
        return;
      }
      const int c = creation(k);
      released(k, w.structure[c].node[m], w.node_height[static_cast<std::size_t>(c) * (M + 1) + m], p);
    };
    auto col = [&](int k, int i) { return creation(k) * M + w.structure[creation(k)].src[i]; };
    double pa[3], pb[3];
    // Whether the spanwise segments at age k of blade b's near wake are held (OwnWake); the last row
    // (age K_near), where the sheet joins the far wake, always is.
    auto spanwise = [&](int k) {
      if (b != 0) return true;
      if (k == 0) return own.bound;
      return own.near_shed || k >= Kn;
    };
    auto edge_node = [&](int k, int m, double* p) {  // released at strip edge m (needs edges)
      released(k, w.edges[m], w.edge_height[static_cast<std::size_t>(creation(k)) * (M + 1) + m], p);
    };
    // The reference blade's own near wake as a lifting line (OwnWake): rings of Gamma(c, i) between
    // the strip edges, the small core on the first step of the trailers outboard of the peak.
    const bool lifting_line = b == 0 && own.lifting_line_core > 0.0 && !w.edges.empty();
    const int peak = w.structure[creation(0)].peak;
    auto near_node = [&](int k, int m, double* p) { lifting_line ? edge_node(k, m, p) : node(k, m, p); };
    auto near_col = [&](int k, int i) { return lifting_line ? creation(k) * M + i : col(k, i); };
    auto trailer_core = [&](int k, int m) {
      if (lifting_line) return k == 0 && m > peak ? own.lifting_line_core : w.sheet_core;
      return m == M ? w.tip_core[k] : w.sheet_core;
    };
    // Near wake: spanwise rows (the first is the bound vortex) and trailers.
    for (int k = 0; k <= Kn; ++k) {
      if (!spanwise(k)) continue;
      for (int i = 0; i < M; ++i) {
        near_node(k, i, pa);
        near_node(k, i + 1, pb);
        add(pa, pb, w.sheet_core, k < Kn ? near_col(k, i) : 0, k < Kn ? 1 : 0,
            k >= 1 ? near_col(k - 1, i) : 0, k >= 1 ? -1 : 0);
      }
    }
    for (int k = 0; k < Kn; ++k) {
      for (int m = 0; m <= M; ++m) {
        near_node(k, m, pa);
        near_node(k + 1, m, pb);
        add(pa, pb, trailer_core(k, m), m >= 1 ? near_col(k, m - 1) : 0, m >= 1 ? 1 : 0,
            m < M ? near_col(k, m) : 0, m < M ? -1 : 0);
      }
    }
    // Near-wake dip rings (wake_structure.hpp): behind a strip outboard of the peak whose circulation
    // lies below the outboard envelope, a closed ring of Gamma_i - Gamma_envelope[i] between the
    // strip's own edges, released from the blade like the sheet (the lifting line has its own rings).
    if (!w.edges.empty() && !lifting_line) {
      double qa[3], qb[3], qc[3], qd[3];
      for (int k = 0; k < Kn; ++k) {
        const TrailStructure& st = w.structure[creation(k)];
        if (st.envelope.empty()) continue;
        for (int i = st.peak + 1; i < M; ++i) {
          if (st.envelope[i] == i) continue;
          const int self = creation(k) * M + i, env = creation(k) * M + st.envelope[i];
          edge_node(k, i, qa), edge_node(k, i + 1, qb), edge_node(k + 1, i + 1, qc), edge_node(k + 1, i, qd);
          // a -> b -> c -> d -> a with +(Gamma_i - Gamma_env), as the sheet's rings run.
          if (spanwise(k)) add(qa, qb, w.sheet_core, self, 1, env, -1);
          add(qb, qc, w.sheet_core, self, 1, env, -1);
          if (spanwise(k + 1)) add(qd, qc, w.sheet_core, self, -1, env, 1);
          add(qa, qd, w.sheet_core, self, -1, env, 1);
        }
      }
    }
    if (w.far_trailers > 0 && !w.edges.empty()) {
      // Far wake with the inboard sheet spread over N + 1 bands between the root and the middle
      // node (header); the middle-tip ring as below.
      const int N = std::min(w.far_trailers, kMaxFarTrailers);
      // Line a (0: root, N + 1: middle) of row k: released at its radius and the blade's height
      // there, plus the share f of the tip vortex's distortion D of that row (proportion to radius,
      // ramped in over the first K_near ages of the far wake so that its first row is the near
      // wake's last).
      auto line = [&](int k, int a, const double* D, double* p) {
        const int c = creation(k);
        const TrailStructure& st = w.structure[c];
        const double* zn = w.node_height.data() + static_cast<std::size_t>(c) * (M + 1);
        const double r0 = st.node[0], r1 = st.node[st.mid];
        const double rho = r0 + (r1 - r0) * a / (N + 1);
        int m = 0;
        while (m + 1 < st.mid && st.node[m + 1] < rho) ++m;
        const double span = st.node[m + 1] - st.node[m];
        const double t = span > 0.0 ? std::clamp((rho - st.node[m]) / span, 0.0, 1.0) : 0.0;
        released(k, rho, zn[m] + t * (zn[m + 1] - zn[m]), p);
        const double f = rho / st.node[M] * std::min(1.0, static_cast<double>(k - Kn) / Kn);
        for (int d = 0; d < 3; ++d) p[d] += f * D[d];
      };
      // Column of band a of row k: the station whose strip holds the band's centre, at most the
      // inner ring's station.
      auto band = [&](int k, int a) {
        const int c = creation(k);
        const TrailStructure& st = w.structure[c];
        const double centre = st.node[0] + (st.node[st.mid] - st.node[0]) * (a + 0.5) / (N + 1);
        int i = 0;
        while (i + 1 < M && w.edges[i + 1] <= centre) ++i;
        return c * M + std::min(i, st.src_inner);
      };
      auto outer = [&](int k) { return col(k, M - 1); };
      std::array<double, 2 * 3 * (kMaxFarTrailers + 3)> rows;
      double* row = rows.data();                 // lines 0 .. N + 1 and the tip of row k
      double* next = rows.data() + 3 * (N + 3);  // the same of row k + 1
      auto fill = [&](int k, double* r) {
        double* tip = r + 3 * (N + 2);
        node(k, M, tip);
        double undistorted[3], D[3];
        released(k, w.structure[creation(k)].node[M],
                 w.node_height[static_cast<std::size_t>(creation(k)) * (M + 1) + M], undistorted);
        for (int d = 0; d < 3; ++d) D[d] = tip[d] - undistorted[d];
        for (int a = 0; a <= N + 1; ++a) line(k, a, D, r + 3 * a);
      };
      fill(Kn, row);
      for (int k = Kn; k <= K; ++k) {
        for (int a = 0; a <= N; ++a)
          add(row + 3 * a, row + 3 * (a + 1), w.sheet_core, k < K ? band(k, a) : 0, k < K ? 1 : 0,
              k > Kn ? band(k - 1, a) : 0, k > Kn ? -1 : 0);
        add(row + 3 * (N + 1), row + 3 * (N + 2), w.sheet_core, k < K ? outer(k) : 0, k < K ? 1 : 0,
            k > Kn ? outer(k - 1) : 0, k > Kn ? -1 : 0);
        if (k == K) break;
        fill(k + 1, next);
        add(row, next, w.sheet_core, band(k, 0), -1, 0, 0);
        for (int a = 1; a <= N; ++a)
          add(row + 3 * a, next + 3 * a, w.sheet_core, band(k, a - 1), 1, band(k, a), -1);
        // The middle line is the dual peak's inboard vortex, else part of the sheet.
        add(row + 3 * (N + 1), next + 3 * (N + 1),
            w.structure[creation(k)].dual ? w.tip_core[k] : w.sheet_core, band(k, N), 1, outer(k), -1);
        add(row + 3 * (N + 2), next + 3 * (N + 2), w.tip_core[k], outer(k), 1, 0, 0);
        std::swap(row, next);
      }
      continue;
    }
    // Far wake: rings root-mid (inner) and mid-tip (outer) per age.
    auto inner = [&](int k) { return creation(k) * M + w.structure[creation(k)].src_inner; };
    auto outer = [&](int k) { return col(k, M - 1); };
    auto mid = [&](int k) { return w.structure[creation(k)].mid; };
    double pr[3], pm[3], pt[3], qr[3], qm[3], qt[3];
    for (int k = Kn; k <= K; ++k) {
      node(k, 0, pr);
      node(k, mid(k), pm);
      node(k, M, pt);
      add(pr, pm, w.sheet_core, k < K ? inner(k) : 0, k < K ? 1 : 0, k > Kn ? inner(k - 1) : 0,
          k > Kn ? -1 : 0);
      add(pm, pt, w.sheet_core, k < K ? outer(k) : 0, k < K ? 1 : 0, k > Kn ? outer(k - 1) : 0,
          k > Kn ? -1 : 0);
      if (k == K) break;
      // Ring k's trailers run to the nodes of row k + 1 (a quad mesh: every ring stays closed even
      // where the middle node moves from one creation step to the next).
      node(k + 1, 0, qr);
      node(k + 1, mid(k + 1), qm);
      node(k + 1, M, qt);
      add(pr, qr, w.sheet_core, inner(k), -1, 0, 0);
      add(pm, qm, w.tip_core[k], inner(k), 1, outer(k), -1);
      add(pt, qt, w.tip_core[k], outer(k), 1, 0, 0);
    }
  }
  gamma_.assign(ax_.size(), 0.0);
}

void add_tip_vortex_curvature(const WakeShape& w, std::span<const double> gamma, kernels::VortexCore core,
                              int j, int first, int count, std::vector<double>& line_gamma, double* u,
                              double* v, double* wz) {
  const WakeGrid& g = *w.grid;
  const int J = g.J, K = g.K, M = g.M;
  line_gamma.resize(K);
  for (int k = 0; k < K; ++k) {
    const int c = ((j - k) % J + J) % J;
    line_gamma[k] = gamma[static_cast<std::size_t>(c) * M + w.structure[c].src[M - 1]];
  }
  const std::size_t o = static_cast<std::size_t>(j) * (K + 1);
  const FilamentLine line{static_cast<std::size_t>(K), w.mx.data() + o,  w.my.data() + o, w.mz.data() + o,
                          line_gamma.data(),           w.tip_core.data()};
  add_curvature_induction(core, line, static_cast<std::size_t>(first), static_cast<std::size_t>(count), u, v,
                          wz);
}

kernels::SegmentSet WakeLattice::segments() const {
  return {ax_.size(), ax_.data(), ay_.data(),    az_.data(),  bx_.data(),
          by_.data(), bz_.data(), gamma_.data(), core_.data()};
}

void WakeLattice::strengths(std::span<const double> gamma) {
  for (std::size_t s = 0; s < gamma_.size(); ++s) {
    double v = 0.0;
    for (int t = 0; t < 2; ++t)
      if (sgn_[s][t] != 0) v += sgn_[s][t] * gamma[col_[s][t]];
    gamma_[s] = v;
  }
}

}  // namespace rs::inflow
