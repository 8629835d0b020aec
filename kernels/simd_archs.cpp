#include "kernels/simd_archs.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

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

bool choose_avx512() {
  const bool has = xsimd::available_architectures().avx512f;
  const char* env = std::getenv("ROTORSWEEP_SIMD");
  const std::string v = env ? env : "";
  if (v.empty()) return has;
  if (v == "avx2") return false;
  if (v == "avx512") {
    if (!has)
      throw std::invalid_argument(
          "ROTORSWEEP_SIMD = \"avx512\": this CPU has no AVX-512 (use \"avx2\", or leave it unset "
          "for the best the CPU has)");
    return true;
  }
  throw std::invalid_argument("ROTORSWEEP_SIMD = \"" + v +
                              "\": expected \"avx2\" or \"avx512\" (or unset: the best the CPU has)");
}

}  // namespace

bool kernels_use_avx512() {
  static const bool wide = choose_avx512();
  return wide;
}

const char* kernel_arch() {
  return dispatch(ArchName{})();
}

int kernel_lanes() {
  return dispatch(ArchLanes{})();
}

}  // namespace rs::kernels
