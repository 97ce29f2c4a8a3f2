# ODEVAL_BUILD_FUZZERS: the libFuzzer targets of fuzz/. They need clang and
# its libFuzzer runtime (Debian: libclang-rt-14-dev, which clang only
# recommends); refuse to configure without them rather than fail at link time.
if(NOT ODEVAL_BUILD_FUZZERS)
  return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "odeval fuzzers: ODEVAL_BUILD_FUZZERS needs clang (libFuzzer), but the C++ compiler is "
                      "${CMAKE_CXX_COMPILER} (${CMAKE_CXX_COMPILER_ID}); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (the preset 'fuzz' does) or without ODEVAL_BUILD_FUZZERS")
endif()

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer,address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer,address,undefined")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] ODEVAL_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT ODEVAL_HAVE_LIBFUZZER)
  # Checked again on the next configure, once the runtime is installed.
  unset(ODEVAL_HAVE_LIBFUZZER CACHE)
  string(REGEX MATCH "^[0-9]+" _clang_major "${CMAKE_CXX_COMPILER_VERSION}")
  message(FATAL_ERROR "odeval fuzzers: ${CMAKE_CXX_COMPILER} cannot link with -fsanitize=fuzzer,address,undefined: "
                      "libFuzzer or a sanitizer runtime is missing (Debian: apt-get install "
                      "libclang-rt-${_clang_major}-dev); see CMakeFiles/CMakeError.log")
endif()
message(STATUS "odeval fuzzers: building fuzz/ with ${CMAKE_CXX_COMPILER} ${CMAKE_CXX_COMPILER_VERSION} "
               "(every odeval library instrumented for libFuzzer, ASan and UBSan)")
