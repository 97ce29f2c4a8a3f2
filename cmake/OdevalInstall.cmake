# What `cmake --install <build> --prefix <dir>` puts under <dir>:
#   bin/odeval                                  the command
#   share/odeval/report/odeval_report/          the report package it runs
#   include/odeval/plugin.h                     the C plugin ABI
#   include/odeval/core/...                     odeval::core's public headers
#   lib/libodeval_core.a                        odeval::core
#   lib/cmake/odeval/odevalConfig.cmake         find_package(odeval)
#   lib/cmake/odeval/odevalConfigVersion.cmake
#   lib/cmake/odeval/odevalTargets*.cmake       the imported target odeval::core
# The report package is found by the installed odeval beside itself (its
# path relative to bin/ is compiled in, so a moved prefix keeps working); by
# hand: PYTHONPATH=<prefix>/share/odeval/report python3 -m odeval_report DIR.
# Only core is exported: reference, problems and studies link SUNDIALS, GSL
# and nlohmann-json privately and the odeval command is their only client.
# Tests, benchmarks and examples install nothing.
include(CMakePackageConfigHelpers)

set(ODEVAL_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/odeval" CACHE STRING
    "Where the odeval CMake package config is installed, relative to the prefix")
set(ODEVAL_INSTALL_REPORTDIR "${CMAKE_INSTALL_DATADIR}/odeval/report" CACHE STRING
    "Where the report package (odeval_report/) is installed, relative to the prefix")
# odeval finds the package from its own location: the path from bin/ to it is
# compiled in. With both relative to the prefix, it holds for any --prefix.
set(_report_dir "${ODEVAL_INSTALL_REPORTDIR}")
if(NOT IS_ABSOLUTE "${_report_dir}")
  set(_report_dir "${CMAKE_INSTALL_PREFIX}/${_report_dir}")
endif()
file(RELATIVE_PATH _report_from_bin "${CMAKE_INSTALL_FULL_BINDIR}" "${_report_dir}")
target_compile_definitions(odeval PRIVATE ODEVAL_REPORT_INSTALL_DIR="${_report_from_bin}")

install(TARGETS odeval
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/reports/odeval_report"
  DESTINATION "${ODEVAL_INSTALL_REPORTDIR}"
  FILES_MATCHING PATTERN "*.py" PATTERN "*.mplstyle"
  PATTERN "__pycache__" EXCLUDE)

install(TARGETS odeval_core
  EXPORT odevalTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# core/include/odeval/core holds the public headers; core/src
# (spring_terms.hpp) stays private.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/core/include/odeval"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
  FILES_MATCHING PATTERN "*.hpp")
# The plugin ABI, from the room that loads plugins.
install(FILES "${PROJECT_SOURCE_DIR}/studies/plugins/include/odeval/plugin.h"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/odeval")

install(EXPORT odevalTargets
  NAMESPACE odeval::
  DESTINATION "${ODEVAL_INSTALL_CMAKEDIR}")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/odevalConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/odevalConfig.cmake"
  INSTALL_DESTINATION "${ODEVAL_INSTALL_CMAKEDIR}")
# 0.x: a minor version may break the API, so only the same minor is compatible.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/odevalConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
    "${PROJECT_BINARY_DIR}/odevalConfig.cmake"
    "${PROJECT_BINARY_DIR}/odevalConfigVersion.cmake"
  DESTINATION "${ODEVAL_INSTALL_CMAKEDIR}")
