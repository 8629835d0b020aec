#pragma once
// The Biot-Savart vector kernels as functors of the instruction set, instantiated once per set of
// kernels/simd_archs.hpp in kernels/arch/biot_savart_<arch>.cpp (and nowhere else).
#include "kernels/biot_savart.hpp"
#include "kernels/simd_archs.hpp"

namespace rs::kernels::detail {

struct BiotSavartVelocity {
  template <class Arch>
  void operator()(Arch, VortexCore, const SegmentSet&, const PointSet&, const VelocitySet&) const;
};
struct BiotSavartCoefficients {
  template <class Arch>
  void operator()(Arch, VortexCore, const SegmentSet&, const PointSet&, double*, double*, double*) const;
};

#define RS_BIOT_SAVART_ARCH(EXTERN, ARCH)                                                               \
  EXTERN template void BiotSavartVelocity::operator()<ARCH>(ARCH, VortexCore, const SegmentSet&,        \
                                                            const PointSet&, const VelocitySet&) const; \
  EXTERN template void BiotSavartCoefficients::operator()<ARCH>(                                        \
      ARCH, VortexCore, const SegmentSet&, const PointSet&, double*, double*, double*) const;
RS_BIOT_SAVART_ARCH(extern, xsimd::avx512f)
RS_BIOT_SAVART_ARCH(extern, xsimd::fma3<xsimd::avx2>)

}  // namespace rs::kernels::detail
