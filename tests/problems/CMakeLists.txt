# Tests of odeval::problems: the catalog, scene files, OBJ import and the
# trajectory CSV. Test data (scenes, meshes) live in data/.
odeval_test(problem_tests
  SOURCES
    catalog_test.cpp
    builtin_problems_test.cpp
    run_settings_test.cpp
    scene_round_trip_test.cpp
    scene_errors_test.cpp
    obj_mesh_test.cpp
    trajectory_csv_test.cpp
    outer_solar_system_data_test.cpp
    stiffness_spectrum_test.cpp
    stiff_problems_test.cpp
    time_reversal_test.cpp
    scalar_cast_test.cpp
    driven_test.cpp
  LIBS odeval::problems nlohmann_json::nlohmann_json
  LABELS unit)
target_compile_definitions(problem_tests PRIVATE
  ODEVAL_PROBLEMS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ODEVAL_PROBLEMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/studies/problems"
  ODEVAL_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
