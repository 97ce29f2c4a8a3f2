# pytest on the outputs of the small study the study.small test writes.
if(ODEVAL_PYTHON)
  add_test(NAME report.pytest
           COMMAND ${ODEVAL_PYTHON} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(report.pytest PROPERTIES
    LABELS report FIXTURES_REQUIRED study_results TIMEOUT 600
    ENVIRONMENT "ODEVAL_RESULTS_DIR=${ODEVAL_TEST_RESULTS};PYTHONDONTWRITEBYTECODE=1")
else()
  message(WARNING "odeval: report tests not registered: ${ODEVAL_PYTHON_STATUS}")
endif()
