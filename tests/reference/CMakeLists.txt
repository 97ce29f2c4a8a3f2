# Tests of odeval::reference: the closed forms, the accuracy bars for CVODE
# and GSL, failures, large sparse systems, the catalog, and odeval's N_Vector
# (odeval::sundials) against SUNDIALS' serial one.
odeval_test(reference_tests
  SOURCES
    closed_forms_test.cpp
    accuracy_bars_test.cpp
    energy_budget_test.cpp
    failure_test.cpp
    large_system_test.cpp
    jacobian_test.cpp
    catalog_test.cpp
    contiguous_vector_test.cpp
    cvode_vector_test.cpp
  LIBS odeval::reference odeval::sundials
  LABELS unit)
# White-box access to the library's private Jacobian assembly (jacobian_test).
target_include_directories(reference_tests PRIVATE ${PROJECT_SOURCE_DIR}/reference/src)
