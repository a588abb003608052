# The engine proper: no OpenCV, no allocation after init. cli/ (the `ubd` command) is the only
# OpenCV user here.
file(GLOB UBD_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/channels/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/blob/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/detect/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose/*.cpp)
add_library(ubd_engine STATIC ${UBD_ENGINE_SOURCES})
target_link_libraries(ubd_engine PUBLIC ubd_simd ubd_platform)

# The tests need cli/'s ubd_cli_common too (its thread pool runs detector_pool_test).
if(UBD_BUILD_CLI OR UBD_BUILD_TOOLS OR UBD_FUZZ OR UBD_BUILD_TESTS)
  add_subdirectory(cli)
endif()
