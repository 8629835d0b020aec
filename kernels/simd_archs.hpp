#pragma once
// The instruction sets the vector kernels are compiled for, best first. Each has its own translation
// units (kernels/arch/*_<arch>.cpp, compiled with that set's flags: kernels/CMakeLists.txt), and
// xsimd::dispatch picks the best one the running CPU has, once per process: one binary runs AVX-512
// where there is AVX-512 and AVX2 + FMA elsewhere (the portable floor; the rest of the build is AVX2
// without FMA instructions, CMakeLists.txt says why).
#include <xsimd/xsimd.hpp>

namespace rs::kernels {

using KernelArchs = xsimd::arch_list<xsimd::avx512f, xsimd::fma3<xsimd::avx2>>;

namespace detail {
// The scalar reference's "architecture" tag: the kernels' templates take an architecture so that code
// compiled with one set's flags never stands in for another's (nor for the reference).
struct ScalarTag {};
}  // namespace detail

// The name of the set the dispatch chooses on this CPU ("avx512f", "fma3+avx2"), for reports, and
// its width in doubles.
const char* kernel_arch();
int kernel_lanes();

}  // namespace rs::kernels
