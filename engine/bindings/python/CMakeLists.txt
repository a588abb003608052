# `import ubd`: pybind11 module over the C API, for the system Python (/usr/bin/python3).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "ubd Python module: skipped (pybind11-dev not found)")
  return()
endif()
include(GNUInstallDirs)
set(UBD_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where `cmake --install` puts the module")
pybind11_add_module(ubd_python MODULE ubd_module.cpp)
target_link_libraries(ubd_python PRIVATE ubd_capi)
set_target_properties(ubd_python PROPERTIES OUTPUT_NAME ubd
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  INSTALL_RPATH "$ORIGIN/../../../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ubd_python LIBRARY DESTINATION ${UBD_PYTHON_INSTALL_DIR} COMPONENT python)
set(UBD_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")
