// libFuzzer target: the gates-file reader, both of its steps: parse_gates
// (the file's shape) and, on a file it accepts, check_gates against the
// built-in problems and integrators (names, spans, ladders). Nothing is run.
//
// Input: the text of a gates file. A GateFileError is the reader's answer to
// a bad file, a normal outcome. Any other exception or a sanitizer report is a
// finding.
#include <odeval/gates/gates.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const odeval::gates::GateFile file = odeval::gates::parse_gates(text, "fuzz.json");
    odeval::gates::check_gates(file, odeval::gates::builtin_gate_environment());
  } catch (const odeval::gates::GateFileError&) {
  }
  return 0;
}
