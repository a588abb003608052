# libFuzzer targets (clang, the `fuzz` preset). The whole fuzz build (platform, simd, engine and
# these targets) is compiled with coverage instrumentation and ASan + UBSan (top-level
# CMakeLists.txt), so mutations are guided by the engine's own branches, down to the SIMD kernels,
# and any out-of-bounds access or overflow is a crash. One target per *_fuzzer.cpp:
#   blob_reader_fuzzer   blob container + detector model view + one cascade window
#   detector_fuzzer      detector blob -> arena_bytes, init, detect() on a small frame (any ISA)
#   pose_blob_fuzzer     pose blob -> PoseModel, PoseClassifier init + classify
#   image_header_fuzzer  the image header check before decoding + the PNM decoder
#   box_csv_fuzzer       the CSV reader of `ubd classify --boxes`
#   pos_boxes_csv_fuzzer the positive-box CSV line reader of `train-detector --pos-boxes`
#   mat_importer_fuzzer  MAT pre-check + libmatio + toolbox importer (when matio is installed)
# tests/fuzz/run_fuzzers.sh runs each for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "UBD_FUZZ needs clang (libFuzzer): fuzzers skipped")
  return()
endif()

function(ubd_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

ubd_fuzzer(blob_reader_fuzzer)
target_link_libraries(blob_reader_fuzzer PRIVATE ubd_engine)
ubd_fuzzer(detector_fuzzer)
target_link_libraries(detector_fuzzer PRIVATE ubd_engine)
ubd_fuzzer(pose_blob_fuzzer)
target_link_libraries(pose_blob_fuzzer PRIVATE ubd_engine)
ubd_fuzzer(image_header_fuzzer)
target_link_libraries(image_header_fuzzer PRIVATE ubd_cli_common)
ubd_fuzzer(box_csv_fuzzer)
target_link_libraries(box_csv_fuzzer PRIVATE ubd_cli_common)
# The trainer is not built in the fuzz preset: its OpenCV-free CSV reader is compiled in directly.
ubd_fuzzer(pos_boxes_csv_fuzzer ${CMAKE_SOURCE_DIR}/models/trainer/positive_box_csv.cpp)
target_link_libraries(pos_boxes_csv_fuzzer PRIVATE ubd_engine)

find_library(UBD_FUZZ_MATIO matio)
find_path(UBD_FUZZ_MATIO_INCLUDE matio.h)
find_package(ZLIB)
if(UBD_FUZZ_MATIO AND UBD_FUZZ_MATIO_INCLUDE AND ZLIB_FOUND)
  ubd_fuzzer(mat_importer_fuzzer
    ${CMAKE_SOURCE_DIR}/models/importer/mat_precheck.cpp
    ${CMAKE_SOURCE_DIR}/models/importer/mat_struct.cpp
    ${CMAKE_SOURCE_DIR}/models/importer/toolbox_importer.cpp
    ${CMAKE_SOURCE_DIR}/models/format/detector_blob.cpp
    ${CMAKE_SOURCE_DIR}/models/format/blob_writer.cpp)
  target_include_directories(mat_importer_fuzzer PRIVATE ${UBD_FUZZ_MATIO_INCLUDE})
  # The pre-check reads and BlobWriter writes through the runtime's file helpers (ubd_cli_common).
  target_link_libraries(mat_importer_fuzzer PRIVATE ubd_cli_common ubd_engine ${UBD_FUZZ_MATIO} ZLIB::ZLIB)
else()
  message(STATUS "ubd: libmatio not found: mat_importer_fuzzer skipped")
endif()
