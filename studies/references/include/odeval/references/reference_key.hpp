#pragma once
// The key of a cached reference solution: a text that names everything the
// solution depends on, so that two requests with the same key text must give
// bit-identical references. The cache files an entry under the key's SHA-256
// and stores the whole text inside it, to be compared on load.
//
// The key holds: the running code (git revision, and for a "-dirty" build
// the hash of its uncommitted change; the compiler and build type; SUNDIALS,
// GSL and Eigen versions), the reference's name and the options its solver
// gets (tolerances, scales, max steps, linear solver, max order), its
// precision, how its error is measured, t0 and the output times as hex floats,
// and the problem as its scene text (write_scene: masses, states, forces and
// the closed form, every number in round-trip form).

#include <odeval/problems/problem.hpp>
#include <odeval/references/problem_reference.hpp>

#include <optional>
#include <string>
#include <vector>

namespace odeval::references {

// What identifies the code that computes a reference.
struct BuildIdentity {
  std::string revision;   // `git describe --always --dirty`, "unknown" without git
  std::string tree_hash;  // a dirty tree's change (WriteGitRevision.cmake); empty when clean
  std::string libraries;  // "SUNDIALS 6.4.1, GSL 2.7.1, Eigen 3.4.0"
  std::string compiler;   // compiler version and build type
  // A build whose code cannot be told apart from other code (no git, or a
  // dirty tree whose change could not be hashed) must not use a cache.
  [[nodiscard]] bool trusted() const;
};

// This build's identity.
[[nodiscard]] BuildIdentity current_build_identity();

// The key text of `request` on `p` at `times`, or nullopt when the problem
// cannot be described completely: a force a scene cannot express
// (write_scene throws), or a closed form held only as code.
[[nodiscard]] std::optional<std::string> reference_key_text(const Problem& p, const std::vector<Real>& times,
                                                            const ReferenceRequest& request,
                                                            const BuildIdentity& build);

}  // namespace odeval::references
