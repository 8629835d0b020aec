#pragma once
// The jet ROM kernel's code (kernels/afc_rom.hpp), for the scalar reference and for each instruction
// set of kernels/simd_archs.hpp. Included by kernels/afc_rom.cpp and kernels/arch/afc_rom_<arch>.cpp.
#include <xsimd/xsimd.hpp>

#include "kernels/afc_rom.hpp"
#include "kernels/afc_rom_dispatch.hpp"
#include "kernels/simd_archs.hpp"

namespace rs::kernels::detail {

// One template for double and xsimd batches: both implementations do the same operations in the
// same order.
template <class V, class Ld, class St>
inline void station(const AfcRomBlock& b, int i, Ld load, St store) {
  const int xs = b.x_stride, cs = b.c_stride;
  const V ub = load(b.ub + i);
  const V inv_u = V(1.0) / load(b.U + i);
  const V u[2] = {load(b.u_ss + i), load(b.u_ps + i)};
  for (int l = 0; l < 3; ++l) {
    V sum = V(0.0);
    for (int j = 0; j < 2; ++j) {
      const int k = 2 * l + j;
      const V x = load(b.x + k * xs + i);
      const V inv_tau = V(1.0) / load(b.tau + k * cs + i);
      if (b.xdot) store(b.xdot + k * xs + i, ub * (u[j] - x * inv_tau));
      sum = sum + load(b.K + k * cs + i) * inv_tau * x;
    }
    store(b.dc + l * cs + i, sum * inv_u);
  }
}

template <class Arch>
inline void afc_scalar_range(Arch, const AfcRomBlock& b, int from, int to) {
  auto ld = [](const double* p) { return *p; };
  auto st = [](double* p, double v) { *p = v; };
  for (int i = from; i < to; ++i) station<double>(b, i, ld, st);
}

template <class Arch>
void AfcRomKernel::operator()(Arch a, const AfcRomBlock& b) const {
  using B = xsimd::batch<double, Arch>;
  constexpr int W = static_cast<int>(B::size);
  auto ld = [](const double* p) { return B::load_unaligned(p); };
  auto st = [](double* p, const B& v) { v.store_unaligned(p); };
  const int full = b.count - b.count % W;
  for (int i = 0; i < full; i += W) station<B>(b, i, ld, st);
  afc_scalar_range(a, b, full, b.count);
}

}  // namespace rs::kernels::detail
