# `cmake --install`: engine libraries (static, exported as ubd::engine / ubd::simd /
# ubd::platform), the C library (ubd::capi, libubd.so), public headers under include/ubd/
# (included by their repository path: "engine/detect/detector.h", "engine/capi/ubd.h"), the
# shipped models and their cards under share/ubd/models/, CMake package files and pkg-config
# files (ubd = the C API, ubd-engine = the C++ engine). Install component `ubd`; the bindings
# are components `python` and `ros` (cmake --install <build> --component ubd installs this alone).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(UBD_INSTALL_INCLUDE ${CMAKE_INSTALL_INCLUDEDIR}/ubd)
set(UBD_INSTALL_CMAKE ${CMAKE_INSTALL_LIBDIR}/cmake/ubd)
set(UBD_INSTALL_MODELS ${CMAKE_INSTALL_DATADIR}/ubd/models)

target_include_directories(ubd_platform INTERFACE $<INSTALL_INTERFACE:${UBD_INSTALL_INCLUDE}>)
target_include_directories(ubd_capi INTERFACE $<INSTALL_INTERFACE:${UBD_INSTALL_INCLUDE}>)
set_target_properties(ubd_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(ubd_simd PROPERTIES EXPORT_NAME simd)
set_target_properties(ubd_platform PROPERTIES EXPORT_NAME platform)

install(TARGETS ubd_engine ubd_simd ubd_platform ubd_capi EXPORT ubdTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ubd
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ubd
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ubd)
install(EXPORT ubdTargets NAMESPACE ubd:: DESTINATION ${UBD_INSTALL_CMAKE} COMPONENT ubd)

foreach(dir engine/core engine/channels engine/blob engine/detect engine/pose engine/capi
            simd simd/channels/table platform)
  file(GLOB headers ${CMAKE_SOURCE_DIR}/${dir}/*.h)
  install(FILES ${headers} DESTINATION ${UBD_INSTALL_INCLUDE}/${dir} COMPONENT ubd)
endforeach()

file(GLOB UBD_SHIPPED ${CMAKE_SOURCE_DIR}/models/shipped/*.ubm ${CMAKE_SOURCE_DIR}/models/shipped/*.md)
install(FILES ${UBD_SHIPPED} DESTINATION ${UBD_INSTALL_MODELS} COMPONENT ubd)

configure_package_config_file(ubdConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ubdConfig.cmake
  INSTALL_DESTINATION ${UBD_INSTALL_CMAKE}
  PATH_VARS UBD_INSTALL_MODELS UBD_INSTALL_INCLUDE)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ubdConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ubdConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ubdConfigVersion.cmake
  DESTINATION ${UBD_INSTALL_CMAKE} COMPONENT ubd)

# pkg-config files are relocatable (prefix from their own location).
file(RELATIVE_PATH UBD_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" UBD_PC_TO_PREFIX "${UBD_PC_TO_PREFIX}")
get_target_property(UBD_SIMD_DEFS ubd_simd INTERFACE_COMPILE_DEFINITIONS)
set(UBD_PC_ENGINE_CFLAGS "")
if(UBD_SIMD_DEFS)
  foreach(d ${UBD_SIMD_DEFS})
    string(APPEND UBD_PC_ENGINE_CFLAGS " -D${d}")
  endforeach()
endif()
configure_file(ubd.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ubd.pc @ONLY)
configure_file(ubd-engine.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ubd-engine.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ubd.pc ${CMAKE_CURRENT_BINARY_DIR}/ubd-engine.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT ubd)
