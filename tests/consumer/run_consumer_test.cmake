# ctest driver (cmake -P): installs the build tree into a fresh prefix, builds tests/consumer
# against it (find_package(ubd)) and a C file by hand with `pkg-config ubd`, runs them (under the
# emulator when cross-compiled) on IMAGE, and requires their detections to equal the in-tree
# engine's (REFERENCE: the same detect_sample.cpp linked against the build tree).
# With PYTHON (native builds with the module), the installed module is imported and run too.
# -D: BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR C_COMPILER CXX_COMPILER IMAGE REFERENCE [TOOLCHAIN] [EMULATOR] [PYTHON]
# (WORK_DIR: the prefix of the run's scratch folder, WORK_DIR.XXXXXX)
cmake_minimum_required(VERSION 3.22)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

string(REPLACE "|" ";" EMULATOR "${EMULATOR}")
# A folder of this run's own beside WORK_DIR (mktemp): two test runs over one build at once must
# not remove or overwrite each other's install. Removed when the test passes, kept when it fails.
execute_process(COMMAND mktemp -d ${WORK_DIR}.XXXXXX RESULT_VARIABLE rc OUTPUT_VARIABLE WORK_DIR
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mktemp -d ${WORK_DIR}.XXXXXX failed (${rc})")
endif()
set(prefix ${WORK_DIR}/prefix)

# The package's own install components only (the build may hold other installable programs).
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component ubd)
if(PYTHON)
  run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component python)
endif()
foreach(f lib/cmake/ubd/ubdConfig.cmake lib/cmake/ubd/ubdConfigVersion.cmake lib/cmake/ubd/ubdTargets.cmake
          lib/pkgconfig/ubd.pc lib/pkgconfig/ubd-engine.pc include/ubd/engine/capi/ubd.h
          include/ubd/engine/detect/detector.h share/ubd/models/acfinria.ubm share/ubd/models/acfinria.md
          share/ubd/models/pose.ubm)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# find_package(ubd) route. ubd_DIR rather than CMAKE_PREFIX_PATH: cross toolchains re-root the
# package search under their sysroot.
set(args -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
         -Dubd_DIR=${prefix}/lib/cmake/ubd)
if(TOOLCHAIN)
  list(APPEND args -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
endif()
run(${CMAKE_COMMAND} ${args})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)

# pkg-config route, the way a Makefile would do it.
set(ENV{PKG_CONFIG_LIBDIR} ${prefix}/lib/pkgconfig)
run(pkg-config --cflags ubd)
string(STRIP "${out}" cflags)
run(pkg-config --libs ubd)
string(STRIP "${out}" libs)
run(pkg-config --variable=modeldir ubd)
string(STRIP "${out}" modeldir)
separate_arguments(cflags UNIX_COMMAND "${cflags}")
separate_arguments(libs UNIX_COMMAND "${libs}")
run(${C_COMPILER} -std=c11 -O2 ${cflags} -DUBD_MODEL_DIR="${modeldir}" ${SOURCE_DIR}/tests/consumer/detect_sample_c.c
    -o ${WORK_DIR}/detect_sample_pc ${libs} -Wl,-rpath,${prefix}/lib)
run(pkg-config --cflags ubd-engine)
string(STRIP "${out}" cflags)
run(pkg-config --libs ubd-engine)
string(STRIP "${out}" libs)
separate_arguments(cflags UNIX_COMMAND "${cflags}")
separate_arguments(libs UNIX_COMMAND "${libs}")
run(${CXX_COMPILER} -std=c++17 -O2 ${cflags} -DUBD_MODEL_DIR="${modeldir}"
    ${SOURCE_DIR}/tests/consumer/detect_sample.cpp -o ${WORK_DIR}/detect_sample_engine_pc ${libs})

run(${EMULATOR} ${REFERENCE} ${IMAGE})
set(reference "${out}")
string(REGEX MATCHALL "\n" lines "${reference}")
list(LENGTH lines n)
if(n LESS 1)
  message(FATAL_ERROR "the in-tree engine found nothing on ${IMAGE}")
endif()
foreach(program build/detect_sample build/detect_sample_c detect_sample_pc detect_sample_engine_pc)
  run(${EMULATOR} ${WORK_DIR}/${program} ${IMAGE})
  if(NOT out STREQUAL reference)
    message(FATAL_ERROR "${program} (installed package) differs from the in-tree engine:\n${out}\nvs\n${reference}")
  endif()
endforeach()
run(${EMULATOR} ${WORK_DIR}/build/detect_sample_c ${IMAGE} --pose)
message(STATUS "installed package, ${n} detections equal to the in-tree engine's "
  "(C++ and C via CMake and via pkg-config):\n${out}")

file(GLOB python_module ${prefix}/lib/python3/dist-packages/ubd*.so)
if(PYTHON AND python_module)
  set(ENV{PYTHONPATH} ${prefix}/lib/python3/dist-packages)
  run(${PYTHON} -c "import sys, numpy as np, ubd
f = open(sys.argv[1], 'rb').read().split(maxsplit=4)
w, h = int(f[1]), int(f[2])
img = np.frombuffer(f[4][:w * h * 3], np.uint8).reshape(h, w, 3)
r = ubd.Detector(sys.argv[2] + '/acfinria.ubm').detect(img)
rows = zip(r.boxes.tolist(), r.scores.tolist())
print(''.join('%.3f %.3f %.3f %.3f %.4f\\n' % (tuple(b) + (s,)) for b, s in rows), end='')
" ${IMAGE} ${prefix}/share/ubd/models)
  if(NOT out STREQUAL reference)
    message(FATAL_ERROR "the installed Python module differs from the in-tree engine:\n${out}\nvs\n${reference}")
  endif()
  message(STATUS "installed Python module: same detections")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
