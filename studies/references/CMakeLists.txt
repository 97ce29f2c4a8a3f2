# odeval::references: a problem's reference at its output times, solved
# once per key and cached on disk, with its own error measured; the error
# metrics every study uses against it.
add_library(odeval_references
  src/metrics.cpp
  src/problem_reference.cpp
  src/reference_error.cpp
  src/reference_key.cpp
  src/reference_cache.cpp
  src/reference_source.cpp)
add_library(odeval::references ALIAS odeval_references)
target_include_directories(odeval_references PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_references PUBLIC odeval::execution odeval::output odeval::problems odeval::reference nlohmann_json::nlohmann_json)
odeval_target_options(odeval_references)
# Part of the reference cache's key: a Debug and a Release build may round
# differently, so they never share an entry.
set_source_files_properties(src/reference_key.cpp PROPERTIES
  COMPILE_DEFINITIONS "ODEVAL_BUILD_TYPE=\"$<CONFIG>\"")
