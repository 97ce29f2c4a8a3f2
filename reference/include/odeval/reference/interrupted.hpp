#pragma once
// A computation that stopped because it was asked to (a std::stop_token: the
// user's Ctrl-C, through the command line's signal watcher). Not a failure of
// the solver: no result of an interrupted computation is kept, shown or cached.

#include <stdexcept>
#include <string>

namespace odeval {

class Interrupted : public std::runtime_error {
 public:
  // `outcome`: what the interrupted work leaves behind, for the user
  // ("the tables in results/ are complete; ..."); empty where the thrower
  // cannot know (a runner deep inside a command).
  explicit Interrupted(std::string outcome = {})
      : std::runtime_error(outcome.empty() ? "interrupted" : "interrupted: " + outcome), outcome_(std::move(outcome)) {}
  [[nodiscard]] const std::string& outcome() const { return outcome_; }

 private:
  std::string outcome_;
};

}  // namespace odeval
