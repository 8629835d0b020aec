// Runtime choice of the kernels' instruction set (kernels/simd_archs.hpp). Reference: the compiler's
// own CPU probe (__builtin_cpu_supports), independent of xsimd's CPUID reading.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "kernels/simd_archs.hpp"

TEST(SimdArchs, DispatchPicksTheBestSetThisCpuHas) {
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f");
  ASSERT_TRUE(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
      << "the build's floor is AVX2 + FMA";
  // ROTORSWEEP_SIMD = "avx2" pins AVX2 + FMA (tests/cli/simd_choice.sh runs the command with it).
  const char* env = std::getenv("ROTORSWEEP_SIMD");
  const bool wide = avx512 && !(env && std::string(env) == "avx2");
  EXPECT_EQ(std::string(rs::kernels::kernel_arch()), wide ? "avx512f" : "fma3+avx2");
  EXPECT_EQ(rs::kernels::kernel_lanes(), wide ? 8 : 4);
}
