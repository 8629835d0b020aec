// bench_section_kernel: the batched section-state derivative kernel (kernels/section_rhs.hpp), xsimd
// against its scalar reference, on one block of 19 stations (the rotor's count), 1000 and 1024, with
// 2 lags (Leishman-Nguyen with quasi-steady non-circulatory terms, the default) and 8 lags (full
// Leishman-Nguyen), ONERA stall on. Inputs are filled the way engine/aero/section_model.cpp fills
// them (RFA and ONERA coefficients from the engine) for a Bo-105-like blade at mu = 0.3 on the
// retreating side, so that some stations are stalled. Best of N samples (--repeat N, default 7),
// each sample many kernel calls; scalar and xsimd samples alternate. Not a test.
//
// 1000 and 1024 both: with x_stride = c_stride = 1024 doubles (8 KiB) every state component and
// coefficient of a station falls into the same L1/L2 cache set, and the conflict misses cost far
// more than the arithmetic (the scalar loop more than the vector one, which inflates the speedup).
// 1000 shows the kernel itself at a size beyond the rotor's. The engine's blocks use strides of 19
// (states) and 32 (coefficients), so the rotor does not see this.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "engine/aero/onera_stall.hpp"
#include "engine/aero/section_model.hpp"
#include "engine/config/case_config.hpp"
#include "kernels/section_rhs.hpp"
#include "kernels/simd_archs.hpp"
#include "rotorsweep/version.hpp"

namespace {

constexpr double kPi = 3.141592653589793;

// Everything a SectionRhsBlock points at, for one block of n stations (c_stride = x_stride = n).
struct Problem {
  int n = 0, n_lags = 0, n_states = 0;
  std::vector<double> x, xdot_scalar, xdot_simd, ub, hdot0, hdot1, gamma, gain, U, alpha, dc, a, r, e;
  rs::kernels::SectionRhsBlock block;
};

Problem make_problem(int n, bool full_lags) {
  rs::CaseConfig cfg;  // bo105 preset
  cfg.aero.dynamic_stall = true;
  cfg.aero.indicial = rs::IndicialSet::leishman_nguyen;
  cfg.aero.quasi_steady_noncirculatory = !full_lags;
  const double b = 0.5 * cfg.rotor.chord, omega = cfg.rotor.omega, tip = omega * cfg.rotor.radius;
  const double mu = 0.3, a_sound = cfg.flight.speed_of_sound;
  const rs::aero::SectionParams p = rs::aero::make_section_params(cfg.aero, b, n);

  Problem q;
  q.n = n;
  q.n_lags = p.n_lags;
  q.n_states = rs::aero::states_per_station(p);
  std::vector<double> mach(n), W0(n), W1(n), rlm(n, 1.0);
  q.U.resize(n);
  q.alpha.resize(n);
  q.hdot0.resize(n);
  q.hdot1.resize(n);
  // Station i: radial position cycles over 19 stations from 0.25 R to the tip; blocks of 19 step in
  // azimuth from 240 deg on. alpha: collective, cyclic and -8 deg/R twist, 2 to 18 deg.
  const int per_rev = (n + 18) / 19;
  for (int i = 0; i < n; ++i) {
    const double rr = 0.25 + 0.75 * ((i % 19) + 0.5) / 19.0;
    const double psi = 4.2 + 2.0 * kPi * (i / 19) / per_rev;
    const double U = tip * std::max(0.1, rr + mu * std::sin(psi));
    const double alpha_deg = 9.0 - 4.7 * std::sin(psi) - 8.0 * (rr - 0.75);
    q.U[i] = U;
    mach[i] = U / a_sound;
    q.alpha[i] = alpha_deg * kPi / 180.0;
    W0[i] = U * q.alpha[i];
    W1[i] = b * omega * 0.08 * std::cos(psi);
    q.hdot0[i] = omega * U * 0.05 * std::cos(psi + rr);     // dW0/dt
    q.hdot1[i] = b * omega * omega * 0.08 * std::sin(psi);  // dW1/dt
  }
  const rs::aero::SectionInputs in{q.U.data(), mach.data(),    q.alpha.data(), W0.data(),
                                   W1.data(),  q.hdot0.data(), q.hdot1.data(), rlm.data()};
  // The quasi-static state, then perturbed: at the settled state the derivatives cancel to round-off,
  // which would make the comparison of the two kernels meaningless.
  q.x.assign(static_cast<size_t>(q.n_states) * n, 0.0);
  rs::aero::section_initial_state(p, in, q.x.data());
  for (size_t k = 0; k < q.x.size(); ++k) {
    const double w = std::sin(0.7 * static_cast<double>(k) + 0.3);
    q.x[k] = q.x[k] * (1.0 + 0.2 * w) + 0.05 * w;  // lag states alpha: +-3 deg around alpha
  }
  q.xdot_scalar.assign(q.x.size(), 0.0);
  q.xdot_simd.assign(q.x.size(), 0.0);

  // Per-station coefficients exactly as section_derivatives fills its scratch, c_stride = n.
  const int L = p.n_lag_states, o = L;
  q.ub.resize(n);
  q.gamma.assign(static_cast<size_t>(L) * n, 0.0);
  q.gain.assign(static_cast<size_t>(2 * L) * n, 0.0);
  q.dc.assign(3 * static_cast<size_t>(n), 0.0);
  q.a.resize(n);
  q.r.resize(n);
  q.e.resize(n);
  rs::aero::RfaCoeffs c;
  for (int i = 0; i < n; ++i) {
    rs::aero::rfa_coefficients(p, mach[i], q.alpha[i], c);
    q.ub[i] = q.U[i] / b;
    for (int k = 0; k < L; ++k) {
      const int m = p.lag_of[k], j = p.lag_row[k];
      q.gamma[k * n + i] = c.gamma[m];
      q.gain[(2 * k) * n + i] = c.E[m](j, 0);
      q.gain[(2 * k + 1) * n + i] = c.E[m](j, 1);
    }
    const rs::aero::StallDeficit d =
        rs::aero::stall_deficit(p.onera, mach[i], q.x[(o + 6) * n + i], q.x[(o + 7) * n + i]);
    const rs::aero::OneraCoeffs oc = rs::aero::onera_coeffs(p.onera, d.dcl);
    q.dc[i] = d.dcl;
    q.dc[n + i] = d.dcm;
    q.dc[2 * n + i] = d.dcd;
    q.a[i] = oc.a;
    q.r[i] = oc.r;
    q.e[i] = oc.e;
  }
  rs::kernels::SectionRhsBlock& blk = q.block;
  blk.count = n;
  blk.x_stride = n;
  blk.c_stride = n;
  blk.n_lag_states = L;
  blk.x = q.x.data();
  blk.ub = q.ub.data();
  blk.hdot0 = q.hdot0.data();
  blk.hdot1 = q.hdot1.data();
  blk.gamma = q.gamma.data();
  blk.gain = q.gain.data();
  blk.onera = true;
  blk.U = q.U.data();
  blk.alpha = q.alpha.data();
  blk.dc = q.dc.data();
  blk.a = q.a.data();
  blk.r = q.r.data();
  blk.e = q.e.data();
  blk.inv_tau_l = 1.0 / p.onera.tau_lift;
  blk.inv_tau_md = 1.0 / p.onera.tau_moment_drag;
  return q;
}

int stalled_stations(const Problem& q) {
  int s = 0;
  for (int i = 0; i < q.n; ++i) s += (q.dc[i] != 0.0 || q.dc[q.n + i] != 0.0 || q.dc[2 * q.n + i] != 0.0);
  return s;
}

using Kernel = void (*)(const rs::kernels::SectionRhsBlock&);

double time_calls(Kernel f, const rs::kernels::SectionRhsBlock& blk, long calls) {
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < calls; ++k) f(blk);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Stat {
  double best = 1e300, worst = 0.0;
  void add(double s) {
    best = std::min(best, s);
    worst = std::max(worst, s);
  }
  double spread() const { return (worst - best) / best; }
};

void bench(int n, bool full_lags, int repeat) {
  Problem q = make_problem(n, full_lags);
  rs::kernels::SectionRhsBlock scalar_blk = q.block, simd_blk = q.block;
  scalar_blk.xdot = q.xdot_scalar.data();
  simd_blk.xdot = q.xdot_simd.data();

  // Same inputs, compare every derivative.
  rs::kernels::section_rhs_scalar(scalar_blk);
  rs::kernels::section_rhs_simd(simd_blk);
  double max_rel = 0.0;
  long differ = 0;
  for (size_t k = 0; k < q.x.size(); ++k) {
    const double s = q.xdot_scalar[k], v = q.xdot_simd[k];
    if (s == v) continue;
    ++differ;
    const double scale = std::max(std::abs(s), std::abs(v));
    max_rel = std::max(max_rel, std::isfinite(scale) && scale > 0.0 ? std::abs(s - v) / scale : INFINITY);
  }

  // Calls per sample: about 20 ms of the scalar kernel.
  long calls = 16;
  while (time_calls(rs::kernels::section_rhs_scalar, scalar_blk, calls) < 0.02 && calls < (1L << 30))
    calls *= 2;
  Stat st_scalar, st_simd;
  for (int k = 0; k < repeat; ++k) {
    st_scalar.add(time_calls(rs::kernels::section_rhs_scalar, scalar_blk, calls));
    st_simd.add(time_calls(rs::kernels::section_rhs_simd, simd_blk, calls));
  }
  const double evals = static_cast<double>(calls) * n;
  const double ns_scalar = 1e9 * st_scalar.best / evals, ns_simd = 1e9 * st_simd.best / evals;
  std::printf(
      "section kernel %4d stations, %d lags, stall on (%d stalled), %d states/station, %ld calls/sample: "
      "scalar %.2f ns/station-eval (spread %.1f%%), xsimd %.2f ns/station-eval (spread %.1f%%), "
      "ratio simd/scalar %.3f (speedup %.2fx)%s%s\n",
      n, q.n_lags, stalled_stations(q), q.n_states, calls, ns_scalar, 100.0 * st_scalar.spread(), ns_simd,
      100.0 * st_simd.spread(), ns_simd / ns_scalar, ns_scalar / ns_simd,
      ns_simd > ns_scalar ? "  <-- xsimd SLOWER than scalar" : "",
      (n >= 512 && (n & (n - 1)) == 0)
          ? "  [stride 2^k: cache-set aliasing, compare the non-power-of-two row]"
          : "");
  std::printf(
      "section kernel %4d stations, %d lags: max relative difference simd vs scalar %.3g "
      "(%ld of %zu derivatives not bit-identical)\n",
      n, q.n_lags, max_rel, differ, q.x.size());
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s [--repeat N]   (N >= 1, default 7)\n", argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 7;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
      if (repeat < 1) return usage(argv[0]);
    } else {
      return usage(argv[0]);
    }
  }
  std::printf(
      "bench_section_kernel: kernels for %s (chosen at run time; batches of %d doubles), best of %d "
      "samples, scalar and xsimd alternating (engine built from git %s)\n",
      rs::kernels::kernel_arch(), rs::kernels::kernel_lanes(), repeat, rs::kGitRevision);
  for (int n : {19, 1000, 1024})
    for (bool full : {false, true}) bench(n, full, repeat);
  return 0;
}
