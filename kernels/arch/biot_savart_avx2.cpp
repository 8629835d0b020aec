// The Biot-Savart vector kernels for AVX2 + FMA (the build's own flags).
#include "kernels/biot_savart_dispatch.hpp"
#include "kernels/biot_savart_impl.hpp"

namespace rs::kernels::detail {
RS_BIOT_SAVART_ARCH(, xsimd::fma3<xsimd::avx2>)
}  // namespace rs::kernels::detail
