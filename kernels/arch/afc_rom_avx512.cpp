// The afc_rom vector kernel for AVX-512 (compiled with -mavx512f and its companions:
// kernels/CMakeLists.txt); run only where the CPU has it (kernels/simd_archs.hpp).
#include "kernels/afc_rom_impl.hpp"

namespace rs::kernels::detail {
RS_AFC_ROM_ARCH(, xsimd::avx512f)
}  // namespace rs::kernels::detail
