// bench_biot_savart: the straight-segment Biot-Savart kernel (kernels/biot_savart.hpp), Vatistas core,
// 2,000 targets x 20,000 segments (four helical tip vortices of 5,000 segments and a grid of targets
// over the disk), in interactions per second on one core, against two baselines built and run here:
//   - the kernel's own scalar reference (induced_velocity_scalar);
//   - an OLAF-style scalar loop, written after the structure of OpenFAST's free-vortex-wake segment
//     kernel: a points array with a connectivity table gathered per pair, the Bhagwat-Leishman form
//     (r1 + r2) / (r1 r2 (r1 r2 + r1 . r2)) (r1 x r2), per-pair branches on the cut-offs and a
//     switch on the core model inside the loop.
// Prints the rates, their ratios, and the vector kernel's FP64 rate against this core's FMA peak:
// 71 floating-point operations per interaction (counted in kernels/biot_savart.cpp, an FMA as 2, a
// square root or division as 1), peak = clock (cpu MHz of /proc/cpuinfo) x 2 FMA pipes x 2 x the lanes
// of the instruction set the kernel dispatched to (16 for AVX2, 32 for AVX-512) - the nominal clock,
// not the boost clock, so the fraction is an upper estimate. A timing program, not a test: the results of the
// three are compared (largest relative difference) only to show they compute the same field.
// The FMA peak is not what bounds this kernel: each interaction takes three square roots and one
// division (kernels/biot_savart_impl.hpp), which run on the divider, not on the FMA pipes. So the
// program also times those four operations alone, on independent AVX2 batches (eight chains, enough
// to hide their latency), and prints the kernel's rate against that bound: the rate no kernel with
// these four correctly rounded operations per interaction can beat on this core.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>
#include <xsimd/xsimd.hpp>

#include "kernels/biot_savart.hpp"
#include "kernels/simd_archs.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double pi = std::numbers::pi;
constexpr double kFlopsPerInteraction = 71.0;

struct Problem {
  // Segments as the kernel takes them (SoA) and as the OLAF-style loop does (points + connectivity).
  std::vector<double> ax, ay, az, bx, by, bz, gamma, core;
  std::vector<double> points;      // x y z per point
  std::vector<int> connectivity;   // two point indices per segment
  std::vector<double> px, py, pz;  // targets
};

template <class F>
double best_seconds(int repeat, F&& f) {
  double best = 1e300;
  for (int k = 0; k < repeat; ++k) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

Problem make_problem(std::size_t targets, std::size_t segments) {
  Problem p;
  const int blades = 4;
  const std::size_t per = segments / blades;
  for (int b = 0; b < blades; ++b) {
    const std::size_t first = p.points.size() / 3;
    for (std::size_t k = 0; k <= per; ++k) {
      const double age = 10.0 * 2.0 * pi * static_cast<double>(k) / static_cast<double>(per);  // ten turns
      const double psi = 2.0 * pi * b / blades - age;
      const double r = 0.78 + 0.22 * std::exp(-0.2 * age);  // contracting
      p.points.insert(p.points.end(), {r * std::cos(psi) + 0.05 * age, r * std::sin(psi), -0.01 * age});
    }
    for (std::size_t k = 0; k < per; ++k) {
      const int i0 = static_cast<int>(first + k), i1 = i0 + 1;
      p.connectivity.insert(p.connectivity.end(), {i0, i1});
      p.ax.push_back(p.points[3 * i0]), p.ay.push_back(p.points[3 * i0 + 1]),
          p.az.push_back(p.points[3 * i0 + 2]);
      p.bx.push_back(p.points[3 * i1]), p.by.push_back(p.points[3 * i1 + 1]),
          p.bz.push_back(p.points[3 * i1 + 2]);
      p.gamma.push_back(0.01 * (1.0 + 0.1 * std::sin(0.01 * static_cast<double>(k))));
      p.core.push_back(0.01 + 0.002 * std::sqrt(static_cast<double>(k) / static_cast<double>(per)));
    }
  }
  for (std::size_t i = 0; i < targets; ++i) {  // a spiral of points over the disk, just above it
    const double t = static_cast<double>(i) / static_cast<double>(targets);
    p.px.push_back(std::sqrt(t) * std::cos(2.39996 * static_cast<double>(i)));
    p.py.push_back(std::sqrt(t) * std::sin(2.39996 * static_cast<double>(i)));
    p.pz.push_back(0.02);
  }
  return p;
}

// The OLAF-style baseline (see the header comment).
enum class Reg { none, rankine, lamb_oseen, vatistas };
void olaf_style(const Problem& p, Reg reg, std::vector<double>& u, std::vector<double>& v,
                std::vector<double>& w) {
  const double min_dist = 1e-8, min_denom = 1e-20, min_len = 1e-12;
  const std::size_t ns = p.connectivity.size() / 2;
  for (std::size_t i = 0; i < p.px.size(); ++i) {
    const double x = p.px[i], y = p.py[i], z = p.pz[i];
    double su = 0.0, sv = 0.0, sw = 0.0;
    for (std::size_t j = 0; j < ns; ++j) {
      const double* a = &p.points[3 * static_cast<std::size_t>(p.connectivity[2 * j])];
      const double* b = &p.points[3 * static_cast<std::size_t>(p.connectivity[2 * j + 1])];
      const double r1x = x - a[0], r1y = y - a[1], r1z = z - a[2];
      const double r2x = x - b[0], r2y = y - b[1], r2z = z - b[2];
      const double r1 = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z);
      const double r2 = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z);
      if (r1 < min_dist || r2 < min_dist) continue;
      const double lx = b[0] - a[0], ly = b[1] - a[1], lz = b[2] - a[2];
      const double len2 = lx * lx + ly * ly + lz * lz;
      if (len2 < min_len * min_len) continue;
      const double r1dr2 = r1x * r2x + r1y * r2y + r1z * r2z;
      const double denom = r1 * r2 * (r1 * r2 + r1dr2);
      if (denom < min_denom) continue;
      const double cx = r1y * r2z - r1z * r2y, cy = r1z * r2x - r1x * r2z, cz = r1x * r2y - r1y * r2x;
      const double h2 = (cx * cx + cy * cy + cz * cz) / len2;
      const double rc = p.core[j];
      double k = 1.0;
      switch (reg) {
        case Reg::none:
          break;
        case Reg::rankine:
          k = h2 < rc * rc ? h2 / (rc * rc) : 1.0;
          break;
        case Reg::lamb_oseen:
          k = 1.0 - std::exp(-h2 / (rc * rc));
          break;
        case Reg::vatistas:
          k = h2 / std::sqrt(rc * rc * rc * rc + h2 * h2);
          break;
      }
      const double kv = p.gamma[j] / (4.0 * pi) * (r1 + r2) / denom * k;
      su += kv * cx;
      sv += kv * cy;
      sw += kv * cz;
    }
    u[i] = su, v[i] = sv, w[i] = sw;
  }
}

// Interactions per second if an interaction cost only its three square roots and one division, on
// 4-lane AVX2 batches (the build's floor; kernels/simd_archs.hpp).
double root_division_bound(int repeat, std::size_t interactions) {
  using B = xsimd::batch<double, xsimd::fma3<xsimd::avx2>>;
  constexpr int kChains = 8;
  const std::size_t rounds = interactions / (B::size * kChains);
  double sink = 0.0;
  const double s = best_seconds(repeat, [&] {
    B x[kChains], acc[kChains];
    for (int c = 0; c < kChains; ++c) x[c] = B(1.0 + 0.1 * c), acc[c] = B(0.0);
    const B step(1e-9), one(1.0);
    for (std::size_t k = 0; k < rounds; ++k)
      for (int c = 0; c < kChains; ++c) {
        const B n1 = xsimd::sqrt(x[c]), n2 = xsimd::sqrt(x[c] + one), den = xsimd::sqrt(x[c] * x[c] + one);
        acc[c] += (n1 - n2) / den;
        x[c] += step;
      }
    for (int c = 0; c < kChains; ++c) sink += xsimd::hadd(acc[c]);
  });
  if (sink == 42.0) std::printf(" ");  // keeps the loop
  return static_cast<double>(rounds * B::size * kChains) / s;
}

double cpu_mhz() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("cpu MHz", 0) == 0) return std::atof(line.c_str() + line.find(':') + 1);
  return 0.0;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0.0, d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) scale = std::max(scale, std::abs(a[i]));
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return scale > 0 ? d / scale : d;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  std::size_t targets = 2000, segments = 20000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (std::strcmp(argv[i], "--targets") == 0 && i + 1 < argc)
      targets = static_cast<std::size_t>(std::max(1, std::atoi(argv[++i])));
    else {
      std::fprintf(stderr, "usage: %s [--repeat N] [--targets N]\n", argv[0]);
      return 2;
    }
  }
  const Problem p = make_problem(targets, segments);
  const std::size_t nt = p.px.size(), ns = p.ax.size();
  const rs::kernels::SegmentSet s{ns,          p.ax.data(), p.ay.data(),    p.az.data(),  p.bx.data(),
                                  p.by.data(), p.bz.data(), p.gamma.data(), p.core.data()};
  const rs::kernels::PointSet t{nt, p.px.data(), p.py.data(), p.pz.data()};
  std::vector<double> ou(nt), ov(nt), ow(nt), ru(nt), rv(nt), rw(nt), vu(nt), vv(nt), vw(nt);
  const double olaf_s = best_seconds(repeat, [&] { olaf_style(p, Reg::vatistas, ou, ov, ow); });
  const double scalar_s = best_seconds(repeat, [&] {
    std::fill(ru.begin(), ru.end(), 0.0), std::fill(rv.begin(), rv.end(), 0.0),
        std::fill(rw.begin(), rw.end(), 0.0);
    rs::kernels::induced_velocity_scalar(rs::kernels::VortexCore::vatistas, s, t,
                                         {ru.data(), rv.data(), rw.data()});
  });
  const double simd_s = best_seconds(repeat, [&] {
    std::fill(vu.begin(), vu.end(), 0.0), std::fill(vv.begin(), vv.end(), 0.0),
        std::fill(vw.begin(), vw.end(), 0.0);
    rs::kernels::induced_velocity_simd(rs::kernels::VortexCore::vatistas, s, t,
                                       {vu.data(), vv.data(), vw.data()});
  });
  const double n = static_cast<double>(nt) * static_cast<double>(ns);
  const double bound = root_division_bound(repeat, nt * ns);
  const double lanes = static_cast<double>(rs::kernels::kernel_lanes());
  const double mhz = cpu_mhz();
  const double peak = mhz * 1e6 * 2.0 * 2.0 * lanes;  // two FMA pipes x (multiply + add) x lanes
  const double gflops = kFlopsPerInteraction * n / simd_s;
  std::printf("bench_biot_savart: %zu targets x %zu segments, Vatistas core, one core, best of %d\n", nt, ns,
              repeat);
  std::printf("  OLAF-style scalar loop      %8.1f M interactions/s\n", n / olaf_s / 1e6);
  std::printf("  kernel scalar reference     %8.1f M interactions/s\n", n / scalar_s / 1e6);
  std::printf("  kernel xsimd (%d lanes, %s) %8.1f M interactions/s\n", static_cast<int>(lanes),
              rs::kernels::kernel_arch(), n / simd_s / 1e6);
  std::printf("  xsimd vs OLAF-style: %.1fx (target >= 10x)   xsimd vs scalar reference: %.1fx\n",
              olaf_s / simd_s, scalar_s / simd_s);
  std::printf(
      "  FP64: %.1f GFLOP/s at %.0f flops per interaction; peak %.1f GFLOP/s (%.0f MHz x %.0f flops/cycle): "
      "%.0f %% (target >= 50 %%)\n",
      gflops / 1e9, kFlopsPerInteraction, peak / 1e9, mhz, 4.0 * lanes,
      peak > 0 ? 100.0 * gflops / peak : 0.0);
  // The bound is timed on AVX2 batches (this file is compiled for the build's floor): it bounds the
  // AVX2 kernel, not the AVX-512 one, which does the same operations on twice the lanes.
  std::printf(
      "  bound of 3 square roots + 1 division per interaction (4-lane AVX2, those operations alone): "
      "%.1f M interactions/s; the kernel reaches %.0f %% of it%s; 10x the OLAF-style loop would need %.0f "
      "%%\n",
      bound / 1e6, 100.0 * (n / simd_s) / bound,
      lanes > 4 ? " (it runs on 8 lanes: the bound is AVX2's)" : "", 100.0 * 10.0 * (n / olaf_s) / bound);
  std::printf("  same field: max relative difference OLAF-style vs xsimd %.1e, scalar vs xsimd %.1e\n",
              std::max({max_rel_diff(ou, vu), max_rel_diff(ov, vv), max_rel_diff(ow, vw)}),
              std::max({max_rel_diff(ru, vu), max_rel_diff(rv, vv), max_rel_diff(rw, vw)}));
  return 0;
}
