// The Biot-Savart vector kernels for AVX-512 (compiled with -mavx512f and its companions:
// kernels/CMakeLists.txt); run only where the CPU has it (kernels/simd_archs.hpp).
#include "kernels/biot_savart_dispatch.hpp"
#include "kernels/biot_savart_impl.hpp"

namespace rs::kernels::detail {
RS_BIOT_SAVART_ARCH(, xsimd::avx512f)
}  // namespace rs::kernels::detail
