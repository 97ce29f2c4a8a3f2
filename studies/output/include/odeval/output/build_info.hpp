#pragma once
// What built this odeval: part of every manifest, of every run's sweep and of
// every reference cache key, so that two builds never pass for one.

#include <string>

namespace odeval::output {

// The git revision of the sources ("-dirty" when the tree had changes).
[[nodiscard]] std::string git_revision();

// Which uncommitted change a "-dirty" revision was built from (a SHA-256 of
// the diff and the untracked files); empty for a clean tree.
[[nodiscard]] std::string source_tree_hash();

// SUNDIALS', GSL's, Boost's and Eigen's versions.
[[nodiscard]] std::string library_versions();

}  // namespace odeval::output
