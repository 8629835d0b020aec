// bench_afc_rom_kernel: the batched pulsed-jet ROM kernel (kernels/afc_rom.hpp), xsimd against its
// scalar reference, for 3 actuated stations (the default segment on 19 stations), 64 and 1000 (a
// batch across many blades or cases). Inputs are of the built-in table's magnitudes. Best of N
// samples (--repeat N, default 7), scalar and xsimd alternating; the ratio is measured in the same
// run. The target is >= 4x with AVX2 or wider. Not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "kernels/afc_rom.hpp"
#include "kernels/simd_archs.hpp"
#include "rotorsweep/version.hpp"

namespace {

using rs::kernels::AfcRomBlock;
using rs::kernels::kAfcStates;
using Kernel = void (*)(const AfcRomBlock&);

struct Problem {
  std::vector<double> x, xdot, ub, U, uss, ups, K, tau, dc;
  AfcRomBlock block;
};

Problem make_problem(int n) {
  std::mt19937_64 rng(2021);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Problem p;
  const std::size_t k = static_cast<std::size_t>(kAfcStates) * n;
  p.x.resize(k);
  p.xdot.assign(k, 0.0);
  p.K.resize(k);
  p.tau.resize(k);
  p.ub.resize(n);
  p.U.resize(n);
  p.uss.resize(n);
  p.ups.resize(n);
  p.dc.assign(3 * static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    p.U[i] = 0.5 + 0.5 * unit(rng);  // / Omega R
    p.ub[i] = p.U[i] / 0.0275;
    const bool ss = unit(rng) < 0.5;
    p.uss[i] = ss ? 0.5 : 0.0;
    p.ups[i] = ss ? 0.0 : 0.5;
    for (int c = 0; c < kAfcStates; ++c) {
      p.K[c * n + i] = (c % 2 ? 0.2 : -0.19) * (c < 2 ? 1.0 : c < 4 ? -0.16 : 0.05);
      p.tau[c * n + i] = c < 2 ? 3.9 : c < 4 ? 1.3 : 4.5;
      p.x[c * n + i] = p.tau[c * n + i] * 0.5 * unit(rng);
    }
  }
  AfcRomBlock& b = p.block;
  b.count = n;
  b.x_stride = n;
  b.c_stride = n;
  b.x = p.x.data();
  b.xdot = p.xdot.data();
  b.ub = p.ub.data();
  b.U = p.U.data();
  b.u_ss = p.uss.data();
  b.u_ps = p.ups.data();
  b.K = p.K.data();
  b.tau = p.tau.data();
  b.dc = p.dc.data();
  return p;
}

double time_calls(Kernel f, const AfcRomBlock& b, long calls) {
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < calls; ++k) f(b);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void bench(int n, int repeat) {
  Problem p = make_problem(n);
  long calls = 16;
  while (time_calls(rs::kernels::afc_rom_scalar, p.block, calls) < 0.02 && calls < (1L << 30)) calls *= 2;
  double scalar = 1e300, simd = 1e300;
  for (int k = 0; k < repeat; ++k) {
    scalar = std::min(scalar, time_calls(rs::kernels::afc_rom_scalar, p.block, calls));
    simd = std::min(simd, time_calls(rs::kernels::afc_rom_simd, p.block, calls));
  }
  const double per = 1e9 / (static_cast<double>(calls) * n);
  std::printf(
      "afc rom kernel %4d stations: scalar %.2f ns/station, xsimd %.2f ns/station, speedup %.2fx "
      "(target >= 4x with AVX2: %s)\n",
      n, scalar * per, simd * per, scalar / simd, scalar / simd >= 4.0 ? "met" : "missed");
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 7;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
      if (repeat < 1) repeat = 1;
    }
  }
  std::printf(
      "bench_afc_rom_kernel: kernels for %s (chosen at run time), %d doubles per batch (engine built "
      "from git %s)\n",
      rs::kernels::kernel_arch(), rs::kernels::kernel_lanes(), rs::kGitRevision);
  for (int n : {3, 64, 1000}) bench(n, repeat);
  return 0;
}
