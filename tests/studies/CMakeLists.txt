odeval_test(studies_tests
  SOURCES fit_test.cpp table_test.cpp study_test.cpp
  LIBS odeval::studies
  LABELS unit)
