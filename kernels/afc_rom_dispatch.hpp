#pragma once
// The afc_rom vector kernel as a functor of the instruction set, instantiated once per set of
// kernels/simd_archs.hpp in kernels/arch/afc_rom_<arch>.cpp (and nowhere else).
#include "kernels/afc_rom.hpp"
#include "kernels/simd_archs.hpp"

namespace rs::kernels::detail {

struct AfcRomKernel {
  template <class Arch>
  void operator()(Arch, const AfcRomBlock&) const;
};

#define RS_AFC_ROM_ARCH(EXTERN, ARCH) \
  EXTERN template void AfcRomKernel::operator()<ARCH>(ARCH, const AfcRomBlock&) const;
RS_AFC_ROM_ARCH(extern, xsimd::avx512f)
RS_AFC_ROM_ARCH(extern, xsimd::fma3<xsimd::avx2>)

}  // namespace rs::kernels::detail
