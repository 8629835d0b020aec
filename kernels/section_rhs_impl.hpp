#pragma once
// The section kernel's code (kernels/section_rhs.hpp), for the scalar reference and for each
// instruction set of kernels/simd_archs.hpp. Included by kernels/section_rhs.cpp and by
// kernels/arch/section_rhs_<arch>.cpp only; the per-station template is instantiated with plain
// doubles and with the batches of one instruction set per translation unit.
#include <xsimd/xsimd.hpp>

#include "kernels/section_rhs.hpp"
#include "kernels/section_rhs_dispatch.hpp"
#include "kernels/simd_archs.hpp"

namespace rs::kernels::detail {

// One expression template, instantiated for double (the reference) and for xsimd batches, so the
// two implementations perform the same operations in the same order.
template <class V, class Ld, class St>
inline void station_rhs(const SectionRhsBlock& b, int i, Ld load, St store) {
  const int xs = b.x_stride, cs = b.c_stride;
  const V ub = load(b.ub + i);
  const V h0 = load(b.hdot0 + i);
  const V h1 = load(b.hdot1 + i);
  // Roger lags, seed 4.11/4.14/4.15 in time: dx_m/dt = -(U/b) gamma_m x_m + C_{m+2} dh/dt, row by row.
  for (int k = 0; k < b.n_lag_states; ++k) {
    const V g = load(b.gamma + k * cs + i);
    const V e0 = load(b.gain + (2 * k) * cs + i);
    const V e1 = load(b.gain + (2 * k + 1) * cs + i);
    const V xk = load(b.x + k * xs + i);
    store(b.xdot + k * xs + i, (e0 * h0 + e1 * h1) - (ub * g) * xk);
  }
  if (!b.onera) return;
  // ONERA, seed 4.18: G'' + a (U/b) G' + r (U/b)^2 G = -r (U/b)^2 U dC - E (U/b) dW0/dt.
  const int o = b.n_lag_states;
  const V U = load(b.U + i);
  const V av = load(b.a + i);
  const V rv = load(b.r + i);
  const V ev = load(b.e + i);
  const V ub2 = ub * ub;
  const V forcing_e = ev * ub * h0;
  for (int j = 0; j < 3; ++j) {
    const V G = load(b.x + (o + j) * xs + i);
    const V Gd = load(b.x + (o + 3 + j) * xs + i);
    const V dc = load(b.dc + j * cs + i);
    store(b.xdot + (o + j) * xs + i, Gd);
    const V rhs = -(av * ub * Gd) - (rv * ub2) * G - (rv * ub2) * (U * dc) - forcing_e;
    store(b.xdot + (o + 3 + j) * xs + i, rhs);
  }
  // Stall-onset delays as first-order lags in reduced time (our reading of seed "case 2").
  const V al = load(b.alpha + i);
  const V lag_l = load(b.x + (o + 6) * xs + i);
  const V lag_md = load(b.x + (o + 7) * xs + i);
  store(b.xdot + (o + 6) * xs + i, ub * (al - lag_l) * V(b.inv_tau_l));
  store(b.xdot + (o + 7) * xs + i, ub * (al - lag_md) * V(b.inv_tau_md));
}

template <class Arch>
inline void section_scalar_range(Arch, const SectionRhsBlock& b, int from, int to) {
  auto ld = [](const double* p) { return *p; };
  auto st = [](double* p, double v) { *p = v; };
  for (int i = from; i < to; ++i) station_rhs<double>(b, i, ld, st);
}

template <class Arch>
void SectionRhsKernel::operator()(Arch a, const SectionRhsBlock& blk) const {
  using B = xsimd::batch<double, Arch>;
  constexpr int W = static_cast<int>(B::size);
  auto ld = [](const double* p) { return B::load_unaligned(p); };
  auto st = [](double* p, const B& v) { v.store_unaligned(p); };
  const int full = blk.count - blk.count % W;
  for (int i = 0; i < full; i += W) station_rhs<B>(blk, i, ld, st);
  section_scalar_range(a, blk, full, blk.count);
}

}  // namespace rs::kernels::detail
