# odeval::sundials (internal): odeval's contiguous N_Vector and the owners of
# SUNDIALS handles, shared by odeval::reference and the benchmarks. Its
# headers include SUNDIALS', so SUNDIALS is PUBLIC here; odeval::reference
# links this library PRIVATE, and its public headers never include it.
add_library(odeval_sundials STATIC src/contiguous_vector.cpp)
add_library(odeval::sundials ALIAS odeval_sundials)
target_include_directories(odeval_sundials PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_sundials PUBLIC odeval::core SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
odeval_target_options(odeval_sundials)
# No fused multiply-add contraction (GCC contracts by default in C++, e.g.
# under ODEVAL_NATIVE): the vector must round as SUNDIALS' serial vector does.
target_compile_options(odeval_sundials PRIVATE -ffp-contract=off)
