# libFuzzer targets for the readers of odeval's input files (ODEVAL_BUILD_FUZZERS,
# clang only; cmake/OdevalFuzzing.cmake checks the toolchain). Each target
# takes its input as the text of one file; scripts/fuzz runs them over
# the seed corpora in corpus/<target>/ with the dictionaries beside them.

# odeval_fuzzer(<name> LIBS ...): <name>.cpp built with libFuzzer's main.
# odeval_target_options adds ASan, UBSan and -Werror as for every target.
function(odeval_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  odeval_target_options(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

odeval_fuzzer(scene_reader_fuzz LIBS odeval::problems)
odeval_fuzzer(obj_mesh_fuzz LIBS odeval::problems)
odeval_fuzzer(gate_file_fuzz LIBS odeval::studies)
