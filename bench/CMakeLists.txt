# Google Benchmark microbenchmarks: every bench/*_bench.cpp is one executable. Those named
# *_tool_bench.cpp need OpenCV (image decoding, peers) and are only built with the tools.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ skipped")
  return()
endif()
ubd_glob_programs(UBD_BENCHES ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp _tool_bench)
foreach(src ${UBD_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ubd_engine benchmark::benchmark)
  if(name MATCHES "_tool_bench$")
    target_link_libraries(${name} PRIVATE ubd_offline ubd_cli_common)  # ubd_cli_common: the thread pool
  endif()
  target_compile_definitions(${name} PRIVATE UBD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  # A flag the program does not know is one line on stderr and exit status 1, before any
  # benchmark runs or data is read.
  if(UBD_BUILD_TESTS AND NOT CMAKE_CROSSCOMPILING)
    add_test(NAME ${name}_refuses_unknown_flags
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/refuses_unknown_flag.sh $<TARGET_FILE:${name}>)
  endif()
endforeach()
