# The runtime command `ubd` (detect, classify, blob-to-c): the engine and OpenCV's image and video
# I/O (core, imgproc, imgcodecs, videoio), nothing from models/. Each cmd_*.cpp registers one
# sub-command (command.h); main.cpp dispatches. The registry, the progress bar, the C-array writer,
# whole-file input and atomic output, the option reader, the option-number parser and the thread
# pool of `detect --threads` are ubd_cli_common (no OpenCV), which the offline command
# `ubd-offline` (models/cli), the tests and the benchmarks share.
add_library(ubd_cli_common STATIC command.cpp progress.cpp worker_threads.cpp blob_c_array.cpp output_file.cpp
            input_file.cpp option_reader.cpp number_text.cpp image_header.cpp pnm_image.cpp box_csv.cpp)
find_package(Threads REQUIRED)  # worker_threads: the thread pool `ubd detect --threads` owns
target_link_libraries(ubd_cli_common PUBLIC ubd_engine Threads::Threads)

if(NOT UBD_BUILD_CLI)
  return()
endif()
# OpenCV (core, imgproc, imgcodecs, videoio) decodes images and videos and draws. Where it is not
# installed for the target (the aarch64/armhf cross builds: Debian's multiarch OpenCV is not set up
# there), the command is built with its own binary PNM reader instead: detect and classify on
# .ppm/.pgm images, no video, camera or --out.
# UBD_CLI_OPENCV=OFF builds that PNM-only command natively too (4 shared libraries instead of ~244).
option(UBD_CLI_OPENCV "Decode images and videos with OpenCV in the ubd command (else PNM only)" ON)
if(UBD_CLI_OPENCV)
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs videoio)
endif()
if(OpenCV_FOUND)
  set(UBD_CLI_IO_OPENCV 1)
else()
  set(UBD_CLI_IO_OPENCV 0)
  message(STATUS "ubd: no OpenCV (not found for this target, or UBD_CLI_OPENCV=OFF); "
    "the ubd command reads binary PNM images only")
endif()
file(GLOB UBD_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
file(GLOB UBD_CLI_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER UBD_CLI_SUPPORT EXCLUDE REGEX "/(cmd_[^/]*|main|command|progress|worker_threads|blob_c_array)\\.cpp$")
list(FILTER UBD_CLI_SUPPORT EXCLUDE REGEX "/(output_file|input_file|option_reader|number_text)\\.cpp$")
list(FILTER UBD_CLI_SUPPORT EXCLUDE REGEX "/(image_header|pnm_image|box_csv)\\.cpp$")
add_library(ubd_cli_support STATIC ${UBD_CLI_SUPPORT})
target_compile_definitions(ubd_cli_support PUBLIC UBD_CLI_OPENCV=${UBD_CLI_IO_OPENCV})
target_link_libraries(ubd_cli_support PUBLIC ubd_cli_common ubd_engine)
if(OpenCV_FOUND)
  target_link_libraries(ubd_cli_support PUBLIC ${OpenCV_LIBS})
  target_include_directories(ubd_cli_support SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
endif()
add_executable(ubd main.cpp ${UBD_CLI_COMMANDS})
target_link_libraries(ubd PRIVATE ubd_cli_support)
install(TARGETS ubd RUNTIME DESTINATION bin)
