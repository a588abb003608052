# The C interface (engine/capi/ubd.h): libubd, a shared library with the engine linked in that
# exports only the ubd_* functions (ubd.map), so C programs need nothing but -lubd.
add_library(ubd_capi SHARED ubd.cpp)
target_link_libraries(ubd_capi PRIVATE ubd_engine)
set_target_properties(ubd_capi PROPERTIES
  OUTPUT_NAME ubd
  EXPORT_NAME capi
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ubd.map)
target_link_options(ubd_capi PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/ubd.map)
