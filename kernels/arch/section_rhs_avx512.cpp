// The section_rhs vector kernel for AVX-512 (compiled with -mavx512f and its companions:
// kernels/CMakeLists.txt); run only where the CPU has it (kernels/simd_archs.hpp).
#include "kernels/section_rhs_impl.hpp"

namespace rs::kernels::detail {
RS_SECTION_RHS_ARCH(, xsimd::avx512f)
}  // namespace rs::kernels::detail
