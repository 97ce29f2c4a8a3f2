add_subdirectory(sundials)  # odeval::sundials: the contiguous N_Vector, handle owners

# odeval::reference: CVODE, GSL odeiv2 and closed-form reference solutions
# behind one interface (include/odeval/reference/reference.hpp).
# SUNDIALS and GSL are PRIVATE: their headers appear only in src/*.cpp, so the
# public headers speak core types only.
add_library(odeval_reference
  src/reference_failure.cpp
  src/common.cpp
  src/closed_forms.cpp
  src/closed_form_reference.cpp
  src/cvode_reference.cpp
  src/timed_linear_solver.cpp
  src/gsl_reference.cpp
  src/odeint_reference.cpp
  src/catalog.cpp)
add_library(odeval::reference ALIAS odeval_reference)
target_include_directories(odeval_reference PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_reference
  PUBLIC odeval::core
  PRIVATE
    odeval::sundials
    SUNDIALS::cvode_shared
    SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunmatrixsparse_shared
    SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunlinsolklu_shared
    SUNDIALS::sunlinsolspgmr_shared
    SUNDIALS::sunnonlinsolfixedpoint_shared
    SUNDIALS::sunnonlinsolnewton_shared
    GSL::gsl
    Boost::headers)
odeval_target_options(odeval_reference)
