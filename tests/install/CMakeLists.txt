# `cmake --install` of this build tree into a prefix under the build dir, then
# an outside project (consumer/) configured against it with find_package(odeval)
# alone, built and run; and the installed `odeval --help`. Needs the odeval
# target built (it is what ctest runs after the build).
add_test(NAME install.find_package
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
    "-DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DBUILD_TYPE=$<CONFIG>"
    "-DINSTALL_BINDIR=${CMAKE_INSTALL_BINDIR}"
    "-DINSTALL_INCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}"
    "-DINSTALL_CMAKEDIR=${ODEVAL_INSTALL_CMAKEDIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake")
set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 120)

# `cmake --install` into a prefix that is then moved; the installed odeval runs
# its installed report package (not the source tree's) on a small study, and
# ODEVAL_REPORT_SCRIPT overrides it.
add_test(NAME install.report
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/report-work"
    "-DBUILD_TYPE=$<CONFIG>"
    "-DINSTALL_BINDIR=${CMAKE_INSTALL_BINDIR}"
    "-DINSTALL_REPORTDIR=${ODEVAL_INSTALL_REPORTDIR}"
    "-DPYTHON=${ODEVAL_PYTHON}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/report_test.cmake")
set_tests_properties(install.report PROPERTIES LABELS install TIMEOUT 180)
