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
file(GLOB UBD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(src ${UBD_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "_tool_test$" AND NOT UBD_BUILD_TOOLS)
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ubd_test_support gtest_main)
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
  add_test(NAME runtime_sample_detect
    COMMAND ubd detect --json ${UBD_RUNTIME_JSON} ${CMAKE_SOURCE_DIR}/models/samples/pennfudan_FudanPed00047.ppm)
  set_tests_properties(runtime_sample_detect PROPERTIES FIXTURES_SETUP runtime_sample TIMEOUT 600)
  set_tests_properties(runtime_sample_json_test PROPERTIES FIXTURES_REQUIRED runtime_sample
    ENVIRONMENT "UBD_RUNTIME_JSON=${UBD_RUNTIME_JSON}")
endif()
