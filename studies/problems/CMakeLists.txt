# odeval::problems: the built-in problem catalog, scene files (JSON), OBJ
# mesh import and the trajectory CSV writer. nlohmann/json stays private: no
# public header includes it.
add_library(odeval_problems
  src/catalog.cpp
  src/closed_form.cpp
  src/frequency_bound.cpp
  src/obj_mesh.cpp
  src/scene_closed_form.cpp
  src/scene_forces.cpp
  src/scene_grid_springs.cpp
  src/scene_mesh.cpp
  src/scene_particles.cpp
  src/scene_reader.cpp
  src/scene_writer.cpp
  src/stiffness_spectrum.cpp
  src/trajectory_csv.cpp
  src/builtin/common.cpp
  src/builtin/spring_on_anchor.cpp
  src/builtin/two_body.cpp
  src/builtin/spring.cpp
  src/builtin/spring_damped_under.cpp
  src/builtin/spring_damped_critical.cpp
  src/builtin/spring_damped_over.cpp
  src/builtin/driven_spring_on_anchor.cpp
  src/builtin/spring_driven.cpp
  src/builtin/spring_driven_damped.cpp
  src/builtin/spring_pair.cpp
  src/builtin/rope.cpp
  src/builtin/cloth.cpp
  src/builtin/cloth_stiff.cpp
  src/builtin/free_fall.cpp
  src/builtin/projectile_drag.cpp
  src/builtin/kepler_circular.cpp
  src/builtin/kepler_eccentric.cpp
  src/builtin/figure_eight.cpp
  src/builtin/outer_solar_system.cpp
  src/builtin/spring_stiff_chain.cpp)
add_library(odeval::problems ALIAS odeval_problems)
target_include_directories(odeval_problems PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_problems
  PUBLIC odeval::core odeval::reference
  PRIVATE odeval::json_input nlohmann_json::nlohmann_json)
odeval_target_options(odeval_problems)
