# odeval::output: tables and their CSV, Markdown and JSON files, published
# all or none; run records; merging shards; what built this odeval.
add_library(odeval_output
  src/table.cpp
  src/output.cpp
  src/publication.cpp
  src/sha256.cpp
  src/run_record.cpp
  src/merge.cpp
  src/build_info.cpp)
add_library(odeval::output ALIAS odeval_output)
target_include_directories(odeval_output PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_output PUBLIC nlohmann_json::nlohmann_json
                                   PRIVATE odeval::reference Eigen3::Eigen OpenSSL::Crypto)
odeval_target_options(odeval_output)

# The git revision, rewritten at every build (only when it changed).
set(_revision_generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
add_custom_target(odeval_git_revision
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${_revision_generated}/odeval_git_revision.hpp
          -P "${PROJECT_SOURCE_DIR}/cmake/WriteGitRevision.cmake"
  BYPRODUCTS "${_revision_generated}/odeval_git_revision.hpp"
  COMMENT "Recording the git revision")
add_dependencies(odeval_output odeval_git_revision)
target_include_directories(odeval_output PRIVATE "${_revision_generated}")
