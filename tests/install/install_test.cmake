# cmake -P script for the install.find_package test (see CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)

foreach(var BUILD_DIR SOURCE_DIR WORK_DIR CONSUMER_DIR GENERATOR CXX_COMPILER INSTALL_BINDIR INSTALL_INCLUDEDIR
            INSTALL_CMAKEDIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "install test: ${var} not set")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run what)
  cmake_parse_arguments(ARG "" "OUTPUT" "COMMAND" ${ARGN})
  execute_process(COMMAND ${ARG_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  if(ARG_OUTPUT)
    set(${ARG_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

# 1. Install.
run("cmake --install" COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --config "${BUILD_TYPE}")

foreach(f
    "${INSTALL_BINDIR}/odeval"
    "${INSTALL_INCLUDEDIR}/odeval/plugin.h"
    "${INSTALL_INCLUDEDIR}/odeval/core/state.hpp"
    "${INSTALL_INCLUDEDIR}/odeval/core/integrators/symplectic_euler.hpp"
    "${INSTALL_CMAKEDIR}/odevalConfig.cmake"
    "${INSTALL_CMAKEDIR}/odevalConfigVersion.cmake"
    "${INSTALL_CMAKEDIR}/odevalTargets.cmake")
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install test: ${prefix}/${f} not installed")
  endif()
endforeach()
# Private headers, tests and examples stay out.
file(GLOB_RECURSE leaked RELATIVE "${prefix}" "${prefix}/*spring_terms.hpp" "${prefix}/*json_node.hpp" "${prefix}/*_test*"
     "${prefix}/*example*" "${prefix}/*leapfrog*")
if(leaked)
  message(FATAL_ERROR "install test: installed what should stay in the tree: ${leaked}")
endif()
# The exported targets name no path of the source or build tree and no
# warning flags.
file(GLOB targets_files "${prefix}/${INSTALL_CMAKEDIR}/odevalTargets*.cmake")
foreach(f IN LISTS targets_files)
  file(READ "${f}" text)
  foreach(bad "${SOURCE_DIR}" "${BUILD_DIR}" "-Werror" "-Wall")
    string(FIND "${text}" "${bad}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "install test: ${f} contains '${bad}'")
    endif()
  endforeach()
endforeach()

# 2. The installed command runs.
run("odeval --help" COMMAND "${prefix}/${INSTALL_BINDIR}/odeval" --help OUTPUT help)
string(FIND "${help}" "gate" at)
if(at EQUAL -1)
  message(FATAL_ERROR "install test: odeval --help does not list the gate command:\n${help}")
endif()

# 3. An outside project finds the package through CMAKE_PREFIX_PATH alone
#    (no package registry), builds without odeval's warning flags, and runs.
run("configuring the consumer" COMMAND "${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${consumer_build}" -G "${GENERATOR}"
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
file(STRINGS "${consumer_build}/CMakeCache.txt" odeval_dir REGEX "^odeval_DIR:")
if(NOT odeval_dir STREQUAL "odeval_DIR:PATH=${prefix}/${INSTALL_CMAKEDIR}")
  message(FATAL_ERROR "install test: the consumer found odeval elsewhere: ${odeval_dir}")
endif()
run("building the consumer" COMMAND "${CMAKE_COMMAND}" --build "${consumer_build}" --config "${BUILD_TYPE}")
file(READ "${consumer_build}/compile_commands.json" commands)
foreach(bad "-Werror" "-Wpedantic" "${SOURCE_DIR}/core")
  string(FIND "${commands}" "${bad}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "install test: the consumer's compile line has '${bad}':\n${commands}")
  endif()
endforeach()
run("running the consumer" COMMAND "${consumer_build}/odeval_consumer" OUTPUT out)
string(FIND "${out}" "odeval consumer: ok" at)
if(at EQUAL -1)
  message(FATAL_ERROR "install test: unexpected consumer output:\n${out}")
endif()
message(STATUS "install test: ${out}")
