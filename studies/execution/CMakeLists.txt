# odeval::execution: what every study takes (the integrators, the run
# control: jobs, shards, stop) and how its cases run (in parallel, with
# progress, interruptible).
add_library(odeval_execution
  src/study_inputs.cpp
  src/progress.cpp)
add_library(odeval::execution ALIAS odeval_execution)
target_include_directories(odeval_execution PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_execution PUBLIC odeval::core odeval::problems Threads::Threads)
odeval_target_options(odeval_execution)
