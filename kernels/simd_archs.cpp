#include "kernels/simd_archs.hpp"

namespace rs::kernels {
namespace {

struct ArchName {
  template <class Arch>
  const char* operator()(Arch) const {
    return Arch::name();
  }
};
struct ArchLanes {
  template <class Arch>
  int operator()(Arch) const {
    return static_cast<int>(Arch::alignment() / sizeof(double));  // the register width in doubles
  }
};

}  // namespace

const char* kernel_arch() {
  static const char* name = xsimd::dispatch<KernelArchs>(ArchName{})();
  return name;
}

int kernel_lanes() {
  static const int lanes = xsimd::dispatch<KernelArchs>(ArchLanes{})();
  return lanes;
}

}  // namespace rs::kernels
