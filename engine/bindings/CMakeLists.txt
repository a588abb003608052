# Bindings over the C API (engine/capi): a Python module and a ROS 1 node. Each is built only
# when its Debian packages are found (toolchains/install-deps.sh installs them) and never for
# cross or sanitizer builds (the host's Python and ROS are native, uninstrumented libraries).
set(UBD_BINDINGS_DEFAULT ON)
if(CMAKE_CROSSCOMPILING OR UBD_SANITIZE OR UBD_FUZZ)
  set(UBD_BINDINGS_DEFAULT OFF)
endif()
option(UBD_PYTHON "Build the Python module (pybind11-dev, python3-numpy)" ${UBD_BINDINGS_DEFAULT})
option(UBD_ROS "Build the ROS 1 node (Debian's libroscpp-dev, libsensor-msgs-dev, ...)" ${UBD_BINDINGS_DEFAULT})
if(UBD_PYTHON)
  add_subdirectory(python)
endif()
if(UBD_ROS)
  add_subdirectory(ros)
endif()
