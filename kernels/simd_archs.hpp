#pragma once
// The instruction sets the vector kernels are compiled for, best first. Each has its own translation
// units (kernels/arch/*_<arch>.cpp, compiled with that set's flags: kernels/CMakeLists.txt), and
// dispatch() below picks the best one the running CPU has (unless ROTORSWEEP_SIMD pins one, below),
// once per process: one binary runs AVX-512 where there is AVX-512 and AVX2 + FMA elsewhere (the
// portable floor; the rest of the build is AVX2 without FMA instructions, CMakeLists.txt says why).
//
// The two sets round differently (the same sums in other groupings), so a case run with AVX-512 and
// the same case run with AVX2 agree to round-off in the kernels and, after trim and wake iterations
// stopped at their tolerances, to within those tolerances, not bit for bit (README, "Reproducible
// results across machines"). The environment variable ROTORSWEEP_SIMD pins the set for a study
// spread over machines of both kinds: "avx2" (every CPU of the floor), "avx512" (refused where the
// CPU lacks it); unset or empty, the best the CPU has.
#include <utility>
#include <xsimd/xsimd.hpp>

namespace rs::kernels {

using KernelArchs = xsimd::arch_list<xsimd::avx512f, xsimd::fma3<xsimd::avx2>>;

// Whether the kernels run their AVX-512 code: the CPU and ROTORSWEEP_SIMD, read once per process.
// Throws std::invalid_argument, naming the variable, for a value it does not know or AVX-512 asked of
// a CPU without it.
bool kernels_use_avx512();

// The kernel functor F called with the chosen set's tag (F's instantiations for each set of
// KernelArchs live in kernels/arch/, compiled with that set's flags).
template <class F>
struct Dispatched {
  F f;
  bool wide;
  template <class... Args>
  decltype(auto) operator()(Args&&... args) const {
    if (wide) return f(xsimd::avx512f{}, std::forward<Args>(args)...);
    return f(xsimd::fma3<xsimd::avx2>{}, std::forward<Args>(args)...);
  }
};
template <class F>
Dispatched<F> dispatch(F f) {
  return {f, kernels_use_avx512()};
}

namespace detail {
// The scalar reference's "architecture" tag: the kernels' templates take an architecture so that code
// compiled with one set's flags never stands in for another's (nor for the reference).
struct ScalarTag {};
}  // namespace detail

// The name of the set the kernels run ("avx512f", "fma3+avx2"), for reports, and its width in doubles.
const char* kernel_arch();
int kernel_lanes();

}  // namespace rs::kernels
