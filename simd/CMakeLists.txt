# One scalar reference per kernel (simd/scalar) and one file per kernel per ISA.
# New kernel files are picked up by the globs; the ISA flags are set per directory.
file(GLOB UBD_SIMD_COMMON CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB UBD_SIMD_SCALAR CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scalar/*.cpp)
set(UBD_SIMD_SOURCES ${UBD_SIMD_COMMON} ${UBD_SIMD_SCALAR})
set(UBD_SIMD_DEFS "")

if(UBD_SIMD AND UBD_ARCH_X86)
  file(GLOB UBD_SIMD_SSE41 CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sse41/*.cpp)
  file(GLOB UBD_SIMD_AVX2 CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/avx2/*.cpp)
  file(GLOB UBD_SIMD_AVX512 CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/avx512/*.cpp)
  set_source_files_properties(${UBD_SIMD_SSE41} PROPERTIES COMPILE_OPTIONS "-msse4.1")
  set_source_files_properties(${UBD_SIMD_AVX2} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(${UBD_SIMD_AVX512} PROPERTIES
                              COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mavx2;-mfma")
  list(APPEND UBD_SIMD_SOURCES ${UBD_SIMD_SSE41} ${UBD_SIMD_AVX2} ${UBD_SIMD_AVX512})
  list(APPEND UBD_SIMD_DEFS UBD_HAVE_SSE41=1 UBD_HAVE_AVX2=1 UBD_HAVE_AVX512=1)
elseif(UBD_SIMD AND UBD_ARCH_ARM)
  file(GLOB UBD_SIMD_NEON CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/neon/*.cpp)
  list(APPEND UBD_SIMD_SOURCES ${UBD_SIMD_NEON})
  list(APPEND UBD_SIMD_DEFS UBD_HAVE_NEON=1)
endif()

add_library(ubd_simd STATIC ${UBD_SIMD_SOURCES})
target_compile_definitions(ubd_simd PUBLIC ${UBD_SIMD_DEFS})
target_link_libraries(ubd_simd PUBLIC ubd_platform)
