# Every tests/unit/<name>_test.cpp is one GoogleTest executable and one CTest test; the same
# binaries run natively and, when cross-compiled, under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR).
# GoogleTest is built from Debian's sources so that cross builds get a target-arch copy.
set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
if(EXISTS /usr/src/googletest/CMakeLists.txt)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
else()
  find_package(GTest REQUIRED)
endif()

file(GLOB UBD_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(ubd_test_support STATIC ${UBD_TEST_SUPPORT})
target_link_libraries(ubd_test_support PUBLIC ubd_engine gtest)
target_compile_definitions(ubd_test_support PUBLIC UBD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Tests that need OpenCV/Eigen/offline code are named *_tool_test.cpp and only built with tools.
ubd_glob_programs(UBD_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp _tool_test)
foreach(src ${UBD_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # ubd_cli_common (no OpenCV) too: its parsers and file helpers are tested without a process.
  target_link_libraries(${name} PRIVATE ubd_test_support ubd_cli_common gtest_main)
  if(name MATCHES "_tool_test$")
    target_link_libraries(${name} PRIVATE ubd_offline)
    # Tool tests may also run the built commands (bin/ubd, bin/ubd-offline) and use the runtime
    # command's helpers (engine/cli).
    if(TARGET ubd)
      target_link_libraries(${name} PRIVATE ubd_cli_support)
      add_dependencies(${name} ubd)
    endif()
    add_dependencies(${name} ubd-offline)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endforeach()

# Under qemu-user a re-sealed trial costs about ten times more: a smaller sample of positions
# keeps the test far inside its timeout (the native run samples 1000).
if(CMAKE_CROSSCOMPILING)
  set_tests_properties(detector_blob_reseal_test PROPERTIES ENVIRONMENT "UBD_RESEAL_POSITIONS=150")
endif()

# A test that only reports itself skipped and why, where a dependency of the real one is missing
# (the test is listed in every build).
function(ubd_skipped_test name why)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${why}")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
endfunction()

# The runtime stays apart from the offline side: nothing under engine/ includes models/, and the
# runtime command links none of the offline libraries.
add_test(NAME runtime_includes_no_models
  COMMAND sh -c "! grep -rnE '#[[:space:]]*include[[:space:]]*\"models/' '${CMAKE_SOURCE_DIR}/engine'")
if(TARGET ubd AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME runtime_links_no_offline_libraries
    COMMAND sh -c "! ldd '$<TARGET_FILE:ubd>' | grep -E 'libmatio|libopencv_(objdetect|highgui|dnn|ml)'")
endif()

# The runtime command on the shipped sample (PNM, which every build reads), natively and, in the
# aarch64/armhf builds, under qemu-user: its JSON must match the native run's
# (runtime_sample_json_test; tolerances there).
if(TARGET ubd)
  set(UBD_RUNTIME_JSON ${CMAKE_BINARY_DIR}/tests/runtime_sample.json)
  # Written under a name of its own and renamed into place, so that two test runs over one build
  # at once never read each other's half-written file (both write the same JSON).
  string(REPLACE ";" " " ubd_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  add_test(NAME runtime_sample_detect
    COMMAND sh -c "${ubd_emulator} '$<TARGET_FILE:ubd>' detect --json '${UBD_RUNTIME_JSON}.$$' \
'${CMAKE_SOURCE_DIR}/models/samples/pennfudan_FudanPed00047.ppm' && mv '${UBD_RUNTIME_JSON}.$$' '${UBD_RUNTIME_JSON}'")
  set_tests_properties(runtime_sample_detect PROPERTIES FIXTURES_SETUP runtime_sample TIMEOUT 600)
  set_tests_properties(runtime_sample_json_test PROPERTIES FIXTURES_REQUIRED runtime_sample
    ENVIRONMENT "UBD_RUNTIME_JSON=${UBD_RUNTIME_JSON}")
endif()

# The C API from C11 (not GoogleTest): libubd plus the allocation counter.
add_executable(capi_test unit/capi_test.c support/alloc_counter.cpp)
find_package(Threads REQUIRED)  # the test's function-pointer worker pool
target_link_libraries(capi_test PRIVATE ubd_capi m Threads::Threads)
target_compile_definitions(capi_test PRIVATE UBD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(capi_test PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                           RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME capi_test COMMAND capi_test)

# The installed package seen from outside (tests/consumer): native, and aarch64 under qemu.
set(UBD_PACKAGE_TEST_DEFAULT OFF)
if(NOT UBD_SANITIZE AND NOT UBD_FUZZ AND UBD_SIMD AND CMAKE_BUILD_TYPE STREQUAL "Release"
   AND (NOT CMAKE_CROSSCOMPILING OR CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64"))
  set(UBD_PACKAGE_TEST_DEFAULT ON)
endif()
option(UBD_PACKAGE_TEST "Test the installed package with an out-of-tree consumer" ${UBD_PACKAGE_TEST_DEFAULT})
if(UBD_PACKAGE_TEST)
  add_executable(consumer_reference consumer/detect_sample.cpp)
  target_link_libraries(consumer_reference PRIVATE ubd_engine)
  target_compile_definitions(consumer_reference PRIVATE UBD_MODEL_DIR="${CMAKE_SOURCE_DIR}/models/shipped")
  set_target_properties(consumer_reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  string(REPLACE ";" "|" emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  add_test(NAME consumer_package_test
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/consumer_test -DGENERATOR=${CMAKE_GENERATOR}
                   -DC_COMPILER=${CMAKE_C_COMPILER}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE} -DEMULATOR=${emulator}
                   -DIMAGE=${CMAKE_CURRENT_SOURCE_DIR}/golden/pennfudan_FudanPed00047.ppm
                   -DREFERENCE=$<TARGET_FILE:consumer_reference> -DPYTHON=${UBD_PYTHON_EXECUTABLE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
  set_tests_properties(consumer_package_test PROPERTIES TIMEOUT 600)
endif()

# The Python module with the system Python (engine/bindings/python; built when pybind11 is found).
if(TARGET ubd_python)
  add_test(NAME python_module_test
           COMMAND ${UBD_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/ubd_module_test.py
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/models/shipped)
  set_tests_properties(python_module_test PROPERTIES TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:ubd_python>;PYTHONDONTWRITEBYTECODE=1")
elseif(UBD_PYTHON)
  ubd_skipped_test(python_module_test "pybind11-dev not found (toolchains/install-deps.sh)")
endif()

# ubd_node against a real roscore (engine/bindings/ros; built when Debian's ROS packages are found).
# Frames of ../shared/data/sequences/vtest.avi (skipped without ../shared); UBD_ROS_TEST_FRAMES
# bounds how many (0 = the whole video).
if(TARGET ubd_node)
  find_package(OpenCV REQUIRED COMPONENTS core videoio)
  set(UBD_ROS_TEST_FRAMES 0 CACHE STRING "Frames of vtest.avi the ROS test publishes (0 = all)")
  add_executable(ros_node_test ros/ros_node_test.cpp)
  target_link_libraries(ros_node_test PRIVATE ubd_engine ubd_ros_deps ${OpenCV_LIBS})
  target_include_directories(ros_node_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  set_target_properties(ros_node_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # The same node with the allocation counter linked in (it reports allocations per image).
  add_executable(ubd_node_counted support/alloc_counter.cpp)
  target_link_libraries(ubd_node_counted PRIVATE ubd_node_objects)
  set_target_properties(ubd_node_counted PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ros_node_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros/run_ros_node_test.sh $<TARGET_FILE:ubd_node_counted>
                   $<TARGET_FILE:ros_node_test> ${CMAKE_SOURCE_DIR}/models/shipped ${CMAKE_SOURCE_DIR}
                   ${UBD_ROS_TEST_FRAMES} ${UBD_ROS_PYTHON_DIR})
  set_tests_properties(ros_node_test PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
elseif(UBD_ROS)
  ubd_skipped_test(ros_node_test "Debian's ROS packages not found (toolchains/install-deps.sh)")
endif()

# The soak test runs 10,000 frames natively in an optimised build with SIMD; sanitizer, scalar
# and emulated (qemu) builds, 10-50x slower, run 300 (the same checks, a shorter loop).
if(TARGET soak_test)
  if(CMAKE_CROSSCOMPILING OR UBD_SANITIZE OR NOT UBD_SIMD OR NOT CMAKE_BUILD_TYPE STREQUAL "Release")
    set_tests_properties(soak_test PROPERTIES ENVIRONMENT "UBD_SOAK_FRAMES=300")
  endif()
endif()
