#pragma once
// The section_rhs vector kernel as a functor of the instruction set, instantiated once per set of
// kernels/simd_archs.hpp in kernels/arch/section_rhs_<arch>.cpp (and nowhere else).
#include "kernels/section_rhs.hpp"
#include "kernels/simd_archs.hpp"

namespace rs::kernels::detail {

struct SectionRhsKernel {
  template <class Arch>
  void operator()(Arch, const SectionRhsBlock&) const;
};

#define RS_SECTION_RHS_ARCH(EXTERN, ARCH) \
  EXTERN template void SectionRhsKernel::operator()<ARCH>(ARCH, const SectionRhsBlock&) const;
RS_SECTION_RHS_ARCH(extern, xsimd::avx512f)
RS_SECTION_RHS_ARCH(extern, xsimd::fma3<xsimd::avx2>)

}  // namespace rs::kernels::detail
