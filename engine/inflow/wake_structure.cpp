#include "engine/inflow/wake_structure.hpp"

#include <algorithm>
#include <cmath>

namespace rs::inflow {
namespace {

// Centroid of the vorticity trailed at edges [first, last] (tau_m = Gamma_{m-1} - Gamma_m, Gamma_M =
// 0), clamped to those edges; the outermost edge when the trailed total has no definite sign.
double trailed_centroid(std::span<const double> edges, std::span<const double> g, int first, int last) {
  const int M = static_cast<int>(g.size());
  double sum = 0.0, moment = 0.0;
  for (int m = first; m <= last; ++m) {
    const double tau = g[m - 1] - (m < M ? g[m] : 0.0);
    sum += tau;
    moment += tau * edges[m];
  }
  const double scale = std::abs(g[first - 1]) + std::abs(last < M ? g[last] : 0.0);
  if (!(std::abs(sum) > 1e-12 * scale) || !(std::abs(sum) > 0.0)) return edges[last];
  return std::clamp(moment / sum, edges[first], edges[last]);
}

// Nodes (first, last) spread linearly in the edges' spacing between node[first] and node[last].
void spread(std::span<const double> edges, std::vector<double>& node, int first, int last) {
  const double e0 = edges[first], e1 = edges[last];
  for (int m = first + 1; m < last; ++m)
    node[m] = node[first] + (node[last] - node[first]) * (edges[m] - e0) / (e1 - e0);
}

}  // namespace

void trail_structure(std::span<const double> edges, std::span<const double> g, double threshold,
                     TrailStructure& s) {
  const int M = static_cast<int>(g.size());
  s.src.resize(M);
  s.envelope.resize(M);
  for (int i = 0; i < M; ++i) s.envelope[i] = i;
  s.node.assign(edges.begin(), edges.end());
  const int p = static_cast<int>(std::max_element(g.begin(), g.end()) - g.begin());
  int o = -1;  // the outboard negative peak, if any
  if (p + 1 < M) {
    o = static_cast<int>(std::min_element(g.begin() + p + 1, g.end()) - g.begin());
    if (!(g[p] > 0.0 && g[o] < -threshold * g[p])) o = -1;
  }
  s.peak = p;
  s.dual = o >= 0;
  for (int i = 0; i < M; ++i) s.src[i] = i <= p ? i : (s.dual ? o : p);
  s.src_inner = p;
  if (!s.dual) {
    // The outboard envelope (header): its trailed vorticity rolls up, the dips stay in the sheet.
    std::vector<double> hat(g.begin(), g.end());
    for (int i = M - 2; i > p; --i)
      if (g[s.envelope[i + 1]] > g[i]) s.envelope[i] = s.envelope[i + 1];
    for (int i = p + 1; i < M; ++i) hat[i] = g[s.envelope[i]];
    s.node[M] = p + 1 <= M ? trailed_centroid(edges, hat, p + 1, M) : edges[M];
    s.mid = std::clamp(p, 1, M - 1);
    if (s.mid > p) {  // the peak at the root station: the middle node lies outboard of it
      s.node[s.mid] = edges[p] + (s.node[M] - edges[p]) * (edges[s.mid] - edges[p]) / (edges[M] - edges[p]);
    }
    spread(edges, s.node, s.mid, M);
    return;
  }
  // Dual peak: the inboard vortex on node p + 1, the tip vortex on node M.
  s.mid = p + 1;
  s.node[s.mid] = trailed_centroid(edges, g, p + 1, o);
  s.node[M] = trailed_centroid(edges, g, o + 1, M);
  spread(edges, s.node, s.mid, M);
}

void move_release(std::span<const double> edges, double tip, TrailStructure& s) {
  const int M = static_cast<int>(s.node.size()) - 1;
  const double lo = std::min(s.node[s.mid] + 1e-3 * (edges[M] - edges[0]), edges[M]);
  s.node[M] = std::clamp(tip, lo, edges[M]);
  spread(edges, s.node, s.mid, M);
}

}  // namespace rs::inflow
