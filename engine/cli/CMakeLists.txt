# The runtime command `ubd` (detect, classify, blob-to-c): the engine and OpenCV's image and video
# I/O (core, imgproc, imgcodecs, videoio), nothing from models/. Each cmd_*.cpp registers one
# sub-command (command.h); main.cpp dispatches. The registry, the progress bar and the C-array
# writer are ubd_cli_common (no OpenCV), which the offline command `ubd-offline` (models/cli) shares.
add_library(ubd_cli_common STATIC command.cpp progress.cpp blob_c_array.cpp)
target_link_libraries(ubd_cli_common PUBLIC ubd_engine)

if(NOT UBD_BUILD_CLI)
  return()
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
file(GLOB UBD_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
file(GLOB UBD_CLI_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER UBD_CLI_SUPPORT EXCLUDE REGEX "/(cmd_[^/]*|main|command|progress|blob_c_array)\\.cpp$")
add_library(ubd_cli_support STATIC ${UBD_CLI_SUPPORT})
target_link_libraries(ubd_cli_support PUBLIC ubd_cli_common ubd_engine ${OpenCV_LIBS})
target_include_directories(ubd_cli_support SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
add_executable(ubd main.cpp ${UBD_CLI_COMMANDS})
target_link_libraries(ubd PRIVATE ubd_cli_support)
install(TARGETS ubd RUNTIME DESTINATION bin)
