# pytest on the outputs of the small study the study.small test writes; the
# browser test (headless Chromium, required) on its own, so a missing browser
# is one named failure.
if(ODEVAL_PYTHON)
  set(ODEVAL_REPORT_TEST_ENV "ODEVAL_RESULTS_DIR=${ODEVAL_TEST_RESULTS};PYTHONDONTWRITEBYTECODE=1;ODEVAL_REPORT_FRAMES=4")
  add_test(NAME report.pytest
           COMMAND ${ODEVAL_PYTHON} -m pytest -q -rs -p no:cacheprovider
                   --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_browser.py ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(report.pytest PROPERTIES
    LABELS report FIXTURES_REQUIRED study_results TIMEOUT 600 ENVIRONMENT "${ODEVAL_REPORT_TEST_ENV}")
  add_test(NAME report.browser
           COMMAND ${ODEVAL_PYTHON} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_browser.py)
  set_tests_properties(report.browser PROPERTIES
    LABELS report FIXTURES_REQUIRED study_results TIMEOUT 600
    ENVIRONMENT "${ODEVAL_REPORT_TEST_ENV};ODEVAL_SCREENSHOT=${CMAKE_BINARY_DIR}/report-first-screen.png")
else()
  message(WARNING "odeval: report tests not registered: ${ODEVAL_PYTHON_STATUS}")
endif()
