# ubd_node (ROS 1, Debian bookworm's Noetic packages) and its message package ubd_msgs, whose
# C++ headers gencpp generates at build time (no catkin: Debian ships genmsg/gencpp as tools).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # ament/pluginlib's config scripts need the system Python
endif()
find_package(roscpp CONFIG QUIET)
find_package(sensor_msgs CONFIG QUIET)
find_package(image_transport CONFIG QUIET)
find_package(cv_bridge CONFIG QUIET)
find_program(UBD_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_path(UBD_STD_MSGS_DIR Header.msg PATHS /usr/share/std_msgs/msg NO_DEFAULT_PATH)
find_path(UBD_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
foreach(what roscpp sensor_msgs image_transport cv_bridge)
  if(NOT ${what}_FOUND)
    list(APPEND missing ${what})
  endif()
endforeach()
foreach(what UBD_GENCPP UBD_STD_MSGS_DIR UBD_GENCPP_TEMPLATES)
  if(NOT ${what})
    list(APPEND missing ${what})
  endif()
endforeach()
if(missing)
  message(STATUS "ubd ROS node: skipped (not found: ${missing}; toolchains/install-deps.sh installs them)")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)

set(msg_dir ${CMAKE_CURRENT_SOURCE_DIR}/ubd_msgs/msg)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(headers "")
foreach(msg UpperBody UpperBodies)
  add_custom_command(OUTPUT ${gen_dir}/ubd_msgs/${msg}.h
    COMMAND ${Python3_EXECUTABLE} ${UBD_GENCPP} ${msg_dir}/${msg}.msg -p ubd_msgs -o ${gen_dir}/ubd_msgs
            -I ubd_msgs:${msg_dir} -I std_msgs:${UBD_STD_MSGS_DIR} -e ${UBD_GENCPP_TEMPLATES}
    DEPENDS ${msg_dir}/${msg}.msg ${msg_dir}/UpperBody.msg
    COMMENT "gencpp ubd_msgs/${msg}")
  list(APPEND headers ${gen_dir}/ubd_msgs/${msg}.h)
endforeach()
add_custom_target(ubd_msgs_cpp DEPENDS ${headers})

# The Python side (genpy), so that rospy programs and `rostopic echo` decode the messages:
# PYTHONPATH=<build>/ros_python, or the installed lib/python3/dist-packages.
set(py_dir ${CMAKE_BINARY_DIR}/ros_python/ubd_msgs/msg)
find_program(UBD_GENPY genmsg_py.py PATHS /usr/lib/genpy NO_DEFAULT_PATH)
if(UBD_GENPY)
  set(py_files "")
  foreach(msg UpperBody UpperBodies)
    add_custom_command(OUTPUT ${py_dir}/_${msg}.py
      COMMAND ${Python3_EXECUTABLE} ${UBD_GENPY} ${msg_dir}/${msg}.msg -p ubd_msgs -o ${py_dir}
              -I ubd_msgs:${msg_dir} -I std_msgs:${UBD_STD_MSGS_DIR}
      DEPENDS ${msg_dir}/${msg}.msg ${msg_dir}/UpperBody.msg
      COMMENT "genpy ubd_msgs/${msg}")
    list(APPEND py_files ${py_dir}/_${msg}.py)
  endforeach()
  add_custom_command(OUTPUT ${py_dir}/__init__.py
    COMMAND ${Python3_EXECUTABLE} ${UBD_GENPY} --initpy -p ubd_msgs -o ${py_dir}
    DEPENDS ${py_files}
    COMMENT "genpy ubd_msgs/__init__")
  add_custom_target(ubd_msgs_py ALL DEPENDS ${py_files} ${py_dir}/__init__.py)
  install(DIRECTORY ${CMAKE_BINARY_DIR}/ros_python/ubd_msgs DESTINATION lib/python3/dist-packages COMPONENT ros)
  set(UBD_ROS_PYTHON_DIR ${CMAKE_BINARY_DIR}/ros_python CACHE INTERNAL "")
endif()

include(GNUInstallDirs)
add_library(ubd_ros_deps INTERFACE)
target_include_directories(ubd_ros_deps SYSTEM INTERFACE ${gen_dir} ${roscpp_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS}
                           ${image_transport_INCLUDE_DIRS} ${cv_bridge_INCLUDE_DIRS})
target_link_libraries(ubd_ros_deps INTERFACE ${roscpp_LIBRARIES} ${image_transport_LIBRARIES} ${cv_bridge_LIBRARIES})
add_dependencies(ubd_ros_deps ubd_msgs_cpp)

add_library(ubd_node_objects OBJECT ubd_node.cpp)
target_link_libraries(ubd_node_objects PUBLIC ubd_capi ubd_ros_deps)
target_compile_definitions(ubd_node_objects PRIVATE
  UBD_DEFAULT_MODEL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ubd/models")
add_executable(ubd_node)
target_link_libraries(ubd_node PRIVATE ubd_node_objects)
set_target_properties(ubd_node PROPERTIES INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ubd_node RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/ubd COMPONENT ros)
install(DIRECTORY ubd_msgs DESTINATION ${CMAKE_INSTALL_DATADIR} COMPONENT ros)
install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ubd_msgs COMPONENT ros)
