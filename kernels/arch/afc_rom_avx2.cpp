// The afc_rom vector kernel for AVX2 + FMA (the build's own flags).
#include "kernels/afc_rom_impl.hpp"

namespace rs::kernels::detail {
RS_AFC_ROM_ARCH(, xsimd::fma3<xsimd::avx2>)
}  // namespace rs::kernels::detail
