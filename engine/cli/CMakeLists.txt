# The `ubd` command. Runtime sub-commands live here (engine/cli), offline ones in models/cli;
# each file registers itself with UBD_COMMAND (see command.h). OpenCV: decoding and drawing only.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)
file(GLOB UBD_CLI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_SOURCE_DIR}/models/cli/*.cpp)
add_executable(ubd ${UBD_CLI_SOURCES})
target_link_libraries(ubd PRIVATE ubd_offline ubd_engine ${OpenCV_LIBS})
target_include_directories(ubd PRIVATE ${OpenCV_INCLUDE_DIRS})
