# odeval::gates: accuracy gates (a metric of a study within bounds), read
# from JSON files; the default gates (gates.json) are compiled in.
add_library(odeval_gates
  src/gate_file.cpp
  src/claimed_gates.cpp
  src/gate_run.cpp)
add_library(odeval::gates ALIAS odeval_gates)
target_include_directories(odeval_gates PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_gates PUBLIC odeval::runs
                                   PRIVATE odeval::json_input)
odeval_target_options(odeval_gates)

# The default gates, compiled in so that `odeval gate` needs no file at run
# time; editing gates.json re-runs the configure step.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/gates.json" _gates_json)
# In pieces of at most 16 000 characters, one raw string literal each: C++
# compilers need only support literals of 65 536 (clang's -Woverlength-strings).
set(ODEVAL_DEFAULT_GATES_JSON "")
string(LENGTH "${_gates_json}" _gates_length)
set(_gates_at 0)
while(_gates_at LESS _gates_length)
  string(SUBSTRING "${_gates_json}" ${_gates_at} 16000 _gates_piece)
  string(APPEND ODEVAL_DEFAULT_GATES_JSON "    R\"odeval_gates(${_gates_piece})odeval_gates\",\n")
  math(EXPR _gates_at "${_gates_at} + 16000")
endwhile()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gates.json")
set(_gates_generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
configure_file(src/default_gates.hpp.in "${_gates_generated}/odeval_default_gates.hpp" @ONLY)
target_include_directories(odeval_gates PRIVATE "${_gates_generated}")
