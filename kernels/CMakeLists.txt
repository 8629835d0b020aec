# Hot loops with no physics policy. Each kernel has a scalar reference and an xsimd version.
# The vector kernels are compiled once per instruction set of simd_archs.hpp (arch/*_<arch>.cpp) and
# chosen at run time; the AVX2 units use the build's flags, the AVX-512 ones add their own.
file(GLOB RS_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/arch/*.cpp)
file(GLOB RS_KERNEL_AVX512 CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arch/*_avx512.cpp)
# gcc 12 warns "may be used uninitialized" inside its own avx512fintrin.h (the masked intrinsics'
# undefined pass-through operand): not our code, and the build is warning-free otherwise.
set_source_files_properties(${RS_KERNEL_AVX512} PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-mavx512cd;-mavx512dq;-mavx512bw;-mavx512vl;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
if(RS_KERNEL_SOURCES)
  add_library(rs_kernels STATIC ${RS_KERNEL_SOURCES})
  # The kernels' FMAs are written (xsimd::fma); the build's -mno-fma is for everything else.
  target_compile_options(rs_kernels PRIVATE -mfma)
  target_include_directories(rs_kernels PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(rs_kernels PUBLIC xsimd)
else()
  add_library(rs_kernels INTERFACE)
  target_include_directories(rs_kernels INTERFACE ${CMAKE_SOURCE_DIR})
  target_link_libraries(rs_kernels INTERFACE xsimd)
endif()
