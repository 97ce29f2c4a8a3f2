#include <odeval/reference/reference.hpp>

#include "common.hpp"

namespace odeval {

ReferenceFailure::ReferenceFailure(std::string solver, std::string flag, Real time_reached, const std::string& detail)
    : std::runtime_error(solver + " failed with " + flag + " at t = " + number_text(time_reached) +
                         (detail.empty() ? std::string() : ": " + detail)),
      solver_(std::move(solver)),
      flag_(std::move(flag)),
      time_(time_reached) {}

}  // namespace odeval
