# One folder per kernel family (simd/README.md). A kernel's scalar specification and its
# portable helpers are plain files; a file ending in _<isa>.cpp is that ISA's thin
# instantiation and is compiled with that ISA's flags (runtime dispatch picks it only on a
# CPU that has the ISA: simd/isa.h). New files are picked up by the globs.
file(GLOB_RECURSE UBD_SIMD_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(UBD_SIMD_SSE41 ${UBD_SIMD_ALL})
list(FILTER UBD_SIMD_SSE41 INCLUDE REGEX "_sse41\\.cpp$")
set(UBD_SIMD_AVX2 ${UBD_SIMD_ALL})
list(FILTER UBD_SIMD_AVX2 INCLUDE REGEX "_avx2\\.cpp$")
set(UBD_SIMD_AVX512 ${UBD_SIMD_ALL})
list(FILTER UBD_SIMD_AVX512 INCLUDE REGEX "_avx512\\.cpp$")
set(UBD_SIMD_NEON ${UBD_SIMD_ALL})
list(FILTER UBD_SIMD_NEON INCLUDE REGEX "_neon\\.cpp$")
set(UBD_SIMD_SOURCES ${UBD_SIMD_ALL})
list(FILTER UBD_SIMD_SOURCES EXCLUDE REGEX "_(sse41|avx2|avx512|neon)\\.cpp$")
set(UBD_SIMD_DEFS "")

if(UBD_SIMD AND UBD_ARCH_X86)
  set_source_files_properties(${UBD_SIMD_SSE41} PROPERTIES COMPILE_OPTIONS "-msse4.1")
  set_source_files_properties(${UBD_SIMD_AVX2} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(${UBD_SIMD_AVX512} PROPERTIES
                              COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mavx2;-mfma")
  list(APPEND UBD_SIMD_SOURCES ${UBD_SIMD_SSE41} ${UBD_SIMD_AVX2} ${UBD_SIMD_AVX512})
  list(APPEND UBD_SIMD_DEFS UBD_HAVE_SSE41=1 UBD_HAVE_AVX2=1 UBD_HAVE_AVX512=1)
elseif(UBD_SIMD AND UBD_ARCH_ARM)
  list(APPEND UBD_SIMD_SOURCES ${UBD_SIMD_NEON})
  list(APPEND UBD_SIMD_DEFS UBD_HAVE_NEON=1)
endif()

add_library(ubd_simd STATIC ${UBD_SIMD_SOURCES})
target_compile_definitions(ubd_simd PUBLIC ${UBD_SIMD_DEFS})
target_link_libraries(ubd_simd PUBLIC ubd_platform)
