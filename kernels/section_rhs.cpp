#include "kernels/section_rhs.hpp"

#include "kernels/section_rhs_dispatch.hpp"
#include "kernels/section_rhs_impl.hpp"

namespace rs::kernels {

void section_rhs_scalar(const SectionRhsBlock& blk) {
  detail::section_scalar_range(detail::ScalarTag{}, blk, 0, blk.count);
}

void section_rhs_simd(const SectionRhsBlock& blk) {
  static auto kernel = dispatch(detail::SectionRhsKernel{});
  kernel(blk);
}

}  // namespace rs::kernels
