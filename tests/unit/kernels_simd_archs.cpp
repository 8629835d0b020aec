// Runtime choice of the kernels' instruction set (kernels/simd_archs.hpp). Reference: the compiler's
// own CPU probe (__builtin_cpu_supports), independent of xsimd's CPUID reading.
#include <gtest/gtest.h>

#include <string>

#include "kernels/simd_archs.hpp"

TEST(SimdArchs, DispatchPicksTheBestSetThisCpuHas) {
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f");
  ASSERT_TRUE(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
      << "the build's floor is AVX2 + FMA";
  EXPECT_EQ(std::string(rs::kernels::kernel_arch()), avx512 ? "avx512f" : "fma3+avx2");
  EXPECT_EQ(rs::kernels::kernel_lanes(), avx512 ? 8 : 4);
}
