# ubd — upper-body detection and pose classification engine.
# Layers (each a directory, each depends only on the ones above it):
#   platform/  board-specific services (CPU features, arena, clock, file mapping)
#   simd/      compute kernels: scalar reference + one file per ISA, dispatched once
#   engine/    channels, pyramid, cascade, NMS, pose, public API (no OpenCV)
#   models/    blob writer, importer, trainers, evaluation (offline; may use OpenCV/Eigen)
#   bench/ tests/ toolchains/
cmake_minimum_required(VERSION 3.22)
project(ubd VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UBD_SIMD "Compile the SIMD kernels (OFF = scalar reference only)" ON)
option(UBD_BUILD_CLI "Build the runtime command ubd (detect, classify, blob-to-c)" ON)
option(UBD_BUILD_TOOLS "Build the offline tools: ubd-offline, trainer, evaluation (needs OpenCV, Eigen, matio)" ON)
option(UBD_BUILD_TESTS "Build the test suite" ON)
option(UBD_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(UBD_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(UBD_TSAN "Build with ThreadSanitizer (threads sharing one model: tests/unit/threads_test)" OFF)
option(UBD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Which instruction-set directories of simd/ this target can compile.
set(UBD_ARCH_X86 OFF)
set(UBD_ARCH_ARM OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i[3-6]86")
  set(UBD_ARCH_X86 ON)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64|armv7|arm")
  set(UBD_ARCH_ARM ON)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# 64-bit file offsets and inode numbers on 32-bit boards (armhf): readdir() and stat() otherwise
# fail with EOVERFLOW on large file systems.
add_compile_definitions(_FILE_OFFSET_BITS=64)
# No implicit fused multiply-add anywhere: GCC contracts a*b+c by default on aarch64 (and in
# the -mfma AVX2 files), which changes results in the last bits and breaks both the golden
# match and the scalar-vs-SIMD equality. Kernels that want FMA use the intrinsic explicitly.
add_compile_options(-ffp-contract=off)
if(UBD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(UBD_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# The fuzz build instruments everything it compiles (coverage for libFuzzer, ASan + UBSan), so the
# fuzzers' mutations are guided by, and checked in, the engine and kernels themselves.
if(UBD_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every header is included by its path from the repository root: "engine/channels/channels.h".
include_directories(${CMAKE_SOURCE_DIR})

# The programs of a folder, one per source matching `pattern`: the sources whose names end in
# `tool_suffix` (_tool_test, _tool_bench) need OpenCV and the offline code and are left out of
# builds without the tools.
function(ubd_glob_programs out_var pattern tool_suffix)
  file(GLOB sources CONFIGURE_DEPENDS ${pattern})
  set(kept)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    if(name MATCHES "${tool_suffix}$" AND NOT UBD_BUILD_TOOLS)
      continue()
    endif()
    list(APPEND kept ${src})
  endforeach()
  set(${out_var} ${kept} PARENT_SCOPE)
endfunction()

add_subdirectory(platform)
add_subdirectory(simd)
add_subdirectory(engine)
add_subdirectory(engine/capi)
add_subdirectory(engine/bindings)
add_subdirectory(engine/package)
if(UBD_BUILD_TOOLS)
  add_subdirectory(models)
endif()
# Shipped blobs are copied next to the built executables so `ubd detect` finds them without any
# environment (bin/models/*.ubm); `install` puts them beside the installed one.
file(GLOB UBD_SHIPPED_BLOBS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/models/shipped/*.ubm)
foreach(blob ${UBD_SHIPPED_BLOBS})
  get_filename_component(name ${blob} NAME)
  configure_file(${blob} ${CMAKE_BINARY_DIR}/bin/models/${name} COPYONLY)
endforeach()
install(FILES ${UBD_SHIPPED_BLOBS} DESTINATION bin/models)
if(UBD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UBD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(UBD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
