# cmake -P script for the install.report test (see CMakeLists.txt): the
# installed odeval runs its installed report package, from wherever the
# prefix is moved, and ODEVAL_REPORT_SCRIPT still overrides it.
cmake_minimum_required(VERSION 3.25)

foreach(var BUILD_DIR SOURCE_DIR WORK_DIR INSTALL_BINDIR INSTALL_REPORTDIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "install report test: ${var} not set")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# Runs COMMAND without a PYTHONPATH of the caller's (it could name the source
# tree's package); fails the test unless it exits with EXPECT (default 0).
function(run what)
  cmake_parse_arguments(ARG "" "OUTPUT;EXPECT" "COMMAND;ENV" ${ARGN})
  if(NOT DEFINED ARG_EXPECT)
    set(ARG_EXPECT 0)
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=PYTHONPATH ${ARG_ENV} ${ARG_COMMAND}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ARG_EXPECT)
    message(FATAL_ERROR "install report test: ${what} exited ${rc}, expected ${ARG_EXPECT}:\n${out}\n${err}")
  endif()
  if(ARG_OUTPUT)
    set(${ARG_OUTPUT} "${out}${err}" PARENT_SCOPE)
  endif()
endfunction()

function(expect_in text what needle)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "install report test: ${what} does not contain '${needle}':\n${text}")
  endif()
endfunction()

# 1. Install, then move the prefix: odeval finds the package relative to itself.
run("cmake --install" COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/installed"
    --config "${BUILD_TYPE}")
file(RENAME "${WORK_DIR}/installed" "${WORK_DIR}/moved")
set(prefix "${WORK_DIR}/moved")
set(odeval "${prefix}/${INSTALL_BINDIR}/odeval")
set(package "${prefix}/${INSTALL_REPORTDIR}/odeval_report")
foreach(f __main__.py cli.py style.py odeval.mplstyle)
  if(NOT EXISTS "${package}/${f}")
    message(FATAL_ERROR "install report test: ${package}/${f} not installed")
  endif()
endforeach()
file(GLOB_RECURSE stray RELATIVE "${prefix}" "${prefix}/*.pyc" "${prefix}/*make_report*")
if(stray)
  message(FATAL_ERROR "install report test: installed what should stay in the tree: ${stray}")
endif()

# 2. Its help names the package it runs: the moved prefix's, not the source tree's.
run("odeval report --help" COMMAND "${odeval}" report --help OUTPUT help)
expect_in("${help}" "odeval report --help" "the package from ${prefix}/${INSTALL_REPORTDIR}.")
expect_in("${help}" "odeval report --help" "ODEVAL_REPORT_SCRIPT=FILE")

# 3. A small study with its report: index.html, and every figure it links is there.
set(results "${WORK_DIR}/results")
run("odeval study" COMMAND "${odeval}" study -p spring -i velocity-verlet -i rk4 --quiet --no-cache --out "${results}"
    OUTPUT study)
if(NOT PYTHON)
  # Configured without a Python that imports matplotlib: the study says the report was skipped.
  expect_in("${study}" "odeval study" "report skipped")
  message(STATUS "install report test: no report Python; the package is installed and the study says so")
  return()
endif()
set(index "${results}/report/index.html")
if(NOT EXISTS "${index}")
  message(FATAL_ERROR "install report test: ${index} not written:\n${study}")
endif()
file(READ "${index}" page)
string(REGEX MATCHALL "(src|href)=\"[^\"#:]+\\.(png|svg)\"" links "${page}")
list(LENGTH links count)
if(count LESS 2)
  message(FATAL_ERROR "install report test: index.html links ${count} figure files:\n${links}")
endif()
foreach(link IN LISTS links)
  string(REGEX REPLACE "^(src|href)=\"([^\"]+)\"$" "\\2" file "${link}")
  if(NOT EXISTS "${results}/report/${file}")
    message(FATAL_ERROR "install report test: index.html links ${file}, which is not in ${results}/report")
  endif()
endforeach()
expect_in("${page}" "index.html" "convergence_spring.png")

# 4. ODEVAL_REPORT_SCRIPT overrides the package: PYTHON FILE DIR, its exit status 2 a refusal.
set(script "${WORK_DIR}/own_report.py")
file(WRITE "${script}" "import pathlib, sys\npathlib.Path(sys.argv[1], 'own-report.txt').write_text('ran')\n"
                       "sys.exit(2 if pathlib.Path(sys.argv[1], 'refuse').exists() else 0)\n")
run("odeval report with ODEVAL_REPORT_SCRIPT" ENV "ODEVAL_REPORT_SCRIPT=${script}"
    COMMAND "${odeval}" report "${results}")
if(NOT EXISTS "${results}/own-report.txt")
  message(FATAL_ERROR "install report test: ODEVAL_REPORT_SCRIPT=${script} was not run")
endif()
file(TOUCH "${results}/refuse")
run("odeval report with a refusing ODEVAL_REPORT_SCRIPT" ENV "ODEVAL_REPORT_SCRIPT=${script}" EXPECT 2
    COMMAND "${odeval}" report "${results}" OUTPUT refused)
expect_in("${refused}" "the refusal" "were refused")
message(STATUS "install report test: ${count} figure links checked in ${index}")
