# odeval::json_input: checked values of a JSON input file, each error naming
# the file, the JSON pointer, what was found and what was expected.
add_library(odeval_json_input
  src/json_node.cpp
  src/did_you_mean.cpp)
add_library(odeval::json_input ALIAS odeval_json_input)
target_include_directories(odeval_json_input PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(odeval_json_input PUBLIC odeval::core nlohmann_json::nlohmann_json)
odeval_target_options(odeval_json_input)
