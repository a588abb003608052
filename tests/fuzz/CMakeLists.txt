# libFuzzer targets (clang, the `fuzz` preset). The code under test is compiled into each
# fuzzer with the fuzzer's coverage instrumentation, so mutations are guided by the reader's
# own branches; ASan + UBSan turn any out-of-bounds read or overflow into a crash.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "UBD_FUZZ needs clang (libFuzzer): fuzzers skipped")
  return()
endif()
set(UBD_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_executable(blob_reader_fuzzer
  blob_reader_fuzzer.cpp
  ${CMAKE_SOURCE_DIR}/engine/blob/blob_reader.cpp
  ${CMAKE_SOURCE_DIR}/engine/blob/crc32.cpp
  ${CMAKE_SOURCE_DIR}/engine/detect/detector_model.cpp
  ${CMAKE_SOURCE_DIR}/engine/detect/cascade_model.cpp
  ${CMAKE_SOURCE_DIR}/engine/core/status.cpp
  ${CMAKE_SOURCE_DIR}/simd/scalar/cascade_general.cpp)
# The model view's parameter check asks the pyramid (Pyramid::check_config): that code, and
# what it pulls in, comes from the engine library, uninstrumented.
target_link_libraries(blob_reader_fuzzer PRIVATE ubd_engine)
target_compile_options(blob_reader_fuzzer PRIVATE ${UBD_FUZZ_FLAGS})
target_link_options(blob_reader_fuzzer PRIVATE ${UBD_FUZZ_FLAGS})
set_target_properties(blob_reader_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
