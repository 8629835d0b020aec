// The section_rhs vector kernel for AVX2 + FMA (the build's own flags).
#include "kernels/section_rhs_impl.hpp"

namespace rs::kernels::detail {
RS_SECTION_RHS_ARCH(, xsimd::fma3<xsimd::avx2>)
}  // namespace rs::kernels::detail
