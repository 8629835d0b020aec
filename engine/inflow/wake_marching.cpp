#include "engine/inflow/wake_marching.hpp"

#include <tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>

#include "engine/parallel_loop.hpp"

namespace rs::inflow {
namespace {

constexpr int kChunk = 16;  // markers per parallel task: fixed, so the bits do not follow the threads

// Velocity (free stream + wake at step j) at the count markers of row j from age first on.
void marker_velocity(const WakeShape& shape, WakeLattice& lattice, std::span<const double> gamma,
                     kernels::VortexCore core, bool curved, std::vector<double>& line_gamma, int j, int first,
                     int count, double* u, double* v, double* w) {
  lattice.build(shape, j, kWholeWake);
  lattice.strengths(gamma);
  std::fill_n(u, count, shape.vx);
  std::fill_n(v, count, shape.vy);
  std::fill_n(w, count, shape.vz);
  const kernels::SegmentSet segments = lattice.segments();
  const std::size_t row = static_cast<std::size_t>(j) * (shape.grid->K + 1) + first;
  const int chunks = (count + kChunk - 1) / kChunk;
  tbb::this_task_arena::isolate([&] {
    parallel_loop(0, chunks, [&](int c) {
      const int lo = c * kChunk, n = std::min(kChunk, count - lo);
      const std::size_t o = row + lo;
      kernels::induced_velocity_simd(
          core, segments,
          {static_cast<std::size_t>(n), shape.mx.data() + o, shape.my.data() + o, shape.mz.data() + o},
          {u + lo, v + lo, w + lo});
    });
  });
  if (curved) add_tip_vortex_curvature(shape, gamma, core, j, first, count, line_gamma, u, v, w);
}

}  // namespace

void march_tip_vortices(const WakeShape& shape, std::span<const double> gamma, kernels::VortexCore core,
                        bool curved, std::span<double> x, std::span<double> y, std::span<double> z) {
  const WakeGrid& g = *shape.grid;
  const std::size_t n = static_cast<std::size_t>(g.J) * (g.K + 1);
  if (shape.mx.data() != x.data() || shape.my.data() != y.data() || shape.mz.data() != z.data() ||
      x.size() != n || y.size() != n || z.size() != n)
    throw std::invalid_argument("wake marching: the shape must view the marched markers");
  WakeLattice lattice;
  std::vector<double> line_gamma;
  march_markers(
      g,
      [&](int j, int first, int count, double* u, double* v, double* w) {
        marker_velocity(shape, lattice, gamma, core, curved, line_gamma, j, first, count, u, v, w);
      },
      x, y, z);
}

}  // namespace rs::inflow
