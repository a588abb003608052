# Offline side: blob writer, toolbox importer, trainers, evaluation, plots.
# May allocate, use threads, Eigen and OpenCV (image I/O and drawing).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui objdetect)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_library(MATIO_LIBRARY matio REQUIRED)
find_package(ZLIB REQUIRED)  # the MAT pre-check inflates compressed variables (models/importer/mat_precheck.h)
find_path(MATIO_INCLUDE_DIR matio.h REQUIRED)

file(GLOB UBD_OFFLINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/format/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/importer/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trainer/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp)
add_library(ubd_offline STATIC ${UBD_OFFLINE_SOURCES})
target_link_libraries(ubd_offline PUBLIC
  ubd_cli_common ubd_engine ${OpenCV_LIBS} Eigen3::Eigen Threads::Threads ${MATIO_LIBRARY} ZLIB::ZLIB)
target_include_directories(ubd_offline PUBLIC ${OpenCV_INCLUDE_DIRS} ${MATIO_INCLUDE_DIR})

# `ubd-offline`: the offline sub-commands (models/cli/*.cpp), sharing the runtime's command registry.
file(GLOB UBD_OFFLINE_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(ubd-offline ${UBD_OFFLINE_COMMANDS})
target_link_libraries(ubd-offline PRIVATE ubd_offline)
