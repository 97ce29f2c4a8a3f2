# Target-scoped compiler settings shared by every odeval target.
function(odeval_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # std::sqrt must set errno on a negative argument unless told otherwise, so
  # GCC keeps a scalar call beside every inlined sqrt and cannot vectorise a
  # loop that takes one (the grid springs' stencil kernel). Nothing here reads
  # errno after a math function, and sqrt is correctly rounded either way:
  # no result changes, only the instructions that compute it.
  target_compile_options(${target} PRIVATE -fno-math-errno)
  # GCC 12 reports -Wmaybe-uninitialized falsely inside std::variant holding a
  # std::string at -O2 and above (GCC bug 107138 and relatives), which the
  # result tables use; the warning stays on under clang and at -O0.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  # ODEVAL_NATIVE (for benchmarking) applies to every odeval target at once:
  # Eigen's heap alignment follows the instruction set (64 bytes with
  # AVX-512, 16 with SSE2), so an Eigen object allocated in a library built
  # without it and freed in a benchmark built with it crashes.
  if(ODEVAL_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
  if(ODEVAL_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(ODEVAL_SANITIZE OR ODEVAL_BUILD_FUZZERS)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  # The fuzzers (fuzz/) steer by the coverage of the code they reach, which is
  # all in the libraries: instrument every odeval target for libFuzzer; the
  # fuzz targets themselves link its runtime (-fsanitize=fuzzer).
  if(ODEVAL_BUILD_FUZZERS)
    target_compile_options(${target} PUBLIC -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# Precompiles the third-party `headers` of `target` (ODEVAL_PRECOMPILED_HEADERS):
# each test and command-line source parses GoogleTest, Eigen, CLI11 or
# nlohmann/json anew, most of its compile time. Only headers from outside the
# project, which every source of the target includes anyway, so that a source
# that forgets one of its own includes still fails to build.
function(odeval_precompile_headers target)
  if(ODEVAL_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
