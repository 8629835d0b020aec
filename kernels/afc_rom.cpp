#include "kernels/afc_rom.hpp"

#include "kernels/afc_rom_dispatch.hpp"
#include "kernels/afc_rom_impl.hpp"

namespace rs::kernels {

void afc_rom_scalar(const AfcRomBlock& b) {
  detail::afc_scalar_range(detail::ScalarTag{}, b, 0, b.count);
}

void afc_rom_simd(const AfcRomBlock& b) {
  static auto kernel = dispatch(detail::AfcRomKernel{});
  kernel(b);
}

}  // namespace rs::kernels
