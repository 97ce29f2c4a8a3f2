# odeval::runs: the studies (convergence, drift, stability, work-precision,
# advice, reference cross-checks, trajectories) and the manifest they carry.
add_library(odeval_runs
  src/precision.cpp
  src/fit.cpp
  src/convergence.cpp
  src/drift.cpp
  src/linear_step_map.cpp
  src/stability.cpp
  src/cost.cpp
  src/workprecision.cpp
  src/advice.cpp
  src/trajectories.cpp
  src/animation_frames.cpp
  src/memory_estimate.cpp
  src/crosscheck.cpp
  src/manifest.cpp)
add_library(odeval::runs ALIAS odeval_runs)
target_include_directories(odeval_runs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_runs PUBLIC odeval::execution odeval::output odeval::references odeval::problems nlohmann_json::nlohmann_json)
odeval_target_options(odeval_runs)
