#include "kernels/biot_savart.hpp"

#include "kernels/biot_savart_dispatch.hpp"
#include "kernels/biot_savart_impl.hpp"

namespace rs::kernels {

void induced_velocity_scalar(VortexCore core, const SegmentSet& s, const PointSet& p,
                             const VelocitySet& out) {
  if (core == VortexCore::scully)
    detail::velocity_scalar<VortexCore::scully>(s, p, out);
  else
    detail::velocity_scalar<VortexCore::vatistas>(s, p, out);
}

void influence_coefficients_scalar(VortexCore core, const SegmentSet& s, const PointSet& p, double* cx,
                                   double* cy, double* cz) {
  if (core == VortexCore::scully)
    detail::coefficients_scalar<VortexCore::scully>(s, p, cx, cy, cz);
  else
    detail::coefficients_scalar<VortexCore::vatistas>(s, p, cx, cy, cz);
}

void induced_velocity_simd(VortexCore core, const SegmentSet& s, const PointSet& p, const VelocitySet& out) {
  static auto kernel = dispatch(detail::BiotSavartVelocity{});
  kernel(core, s, p, out);
}

void influence_coefficients_simd(VortexCore core, const SegmentSet& s, const PointSet& p, double* cx,
                                 double* cy, double* cz) {
  static auto kernel = dispatch(detail::BiotSavartCoefficients{});
  kernel(core, s, p, cx, cy, cz);
}

}  // namespace rs::kernels
