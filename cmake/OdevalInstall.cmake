# What `cmake --install <build> --prefix <dir>` puts under <dir>:
#   bin/odeval                                  the command
#   include/odeval/plugin.h                     the C plugin ABI
#   include/odeval/core/...                     odeval::core's public headers
#   lib/libodeval_core.a                        odeval::core
#   lib/cmake/odeval/odevalConfig.cmake         find_package(odeval)
#   lib/cmake/odeval/odevalConfigVersion.cmake
#   lib/cmake/odeval/odevalTargets*.cmake       the imported target odeval::core
# Only core is exported: reference, problems and studies link SUNDIALS, GSL
# and nlohmann-json privately and the odeval command is their only client.
# Tests, benchmarks and examples install nothing.
include(CMakePackageConfigHelpers)

set(ODEVAL_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/odeval" CACHE STRING
    "Where the odeval CMake package config is installed, relative to the prefix")

install(TARGETS odeval
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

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
