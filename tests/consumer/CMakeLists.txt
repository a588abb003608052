# A program outside the ubd tree, built against an installed ubd (find_package(ubd)): the C++
# engine (ubd::engine) and the C API (ubd::capi). tests/consumer/run_consumer_test.cmake builds
# and runs it; the pkg-config route is exercised there too.
cmake_minimum_required(VERSION 3.22)
project(ubd_consumer LANGUAGES C CXX)

find_package(ubd 0.1 REQUIRED)

add_executable(detect_sample detect_sample.cpp)
target_link_libraries(detect_sample PRIVATE ubd::engine)
target_compile_features(detect_sample PRIVATE cxx_std_17)
target_compile_definitions(detect_sample PRIVATE UBD_MODEL_DIR="${ubd_MODEL_DIR}")

add_executable(detect_sample_c detect_sample_c.c)
target_link_libraries(detect_sample_c PRIVATE ubd::capi)
set_target_properties(detect_sample_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_compile_definitions(detect_sample_c PRIVATE UBD_MODEL_DIR="${ubd_MODEL_DIR}")
