# The odeval command: one executable, one file per subcommand.
add_executable(odeval
  main.cpp
  common.cpp
  signals.cpp
  cmd_list.cpp
  cmd_export.cpp
  cmd_run.cpp
  cmd_crosscheck.cpp
  cmd_convergence.cpp
  cmd_drift.cpp
  cmd_stability.cpp
  cmd_workprecision.cpp
  cmd_advise.cpp
  cmd_study.cpp
  study_command.cpp
  cmd_report.cpp
  cmd_merge.cpp
  cmd_gate.cpp)
target_link_libraries(odeval PRIVATE odeval::studies CLI11::CLI11)
target_compile_definitions(odeval PRIVATE
  ODEVAL_PYTHON="${ODEVAL_PYTHON}"
  ODEVAL_PYTHON_STATUS="${ODEVAL_PYTHON_STATUS}"
  ODEVAL_REPORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}/reports")
# ODEVAL_REPORT_INSTALL_DIR (the installed package, relative to bin/): cmake/OdevalInstall.cmake.
odeval_target_options(odeval)
odeval_precompile_headers(odeval <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>)
