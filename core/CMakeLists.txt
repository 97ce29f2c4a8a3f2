# odeval::core: particle state, forces, energy and the fixed-step integrators.
# Links Eigen only: no SUNDIALS, no GSL, no I/O.
add_library(odeval_core
  src/particle_system.cpp
  src/uniform_gravity.cpp
  src/gravitation.cpp
  src/springs.cpp
  src/grid_springs.cpp
  src/linear_drag.cpp
  src/driven.cpp
  src/integrator_catalog.cpp
  src/step_matrix.cpp
  src/block_sparse_matrix.cpp
  src/jacobian_product.cpp
  src/scalar_cast.cpp)
add_library(odeval::core ALIAS odeval_core)
target_include_directories(odeval_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Installed and exported as odeval::core (cmake/OdevalInstall.cmake).
set_target_properties(odeval_core PROPERTIES EXPORT_NAME core)
target_link_libraries(odeval_core PUBLIC Eigen3::Eigen)
odeval_target_options(odeval_core)
