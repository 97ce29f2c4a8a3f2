#include <odeval/output/build_info.hpp>
#include <odeval/reference/reference.hpp>

#include "odeval_git_revision.hpp"

#include <Eigen/Core>

namespace odeval::output {

std::string git_revision() { return ODEVAL_GIT_REVISION; }

std::string source_tree_hash() { return ODEVAL_SOURCE_TREE_HASH; }

std::string library_versions() {
  return reference_library_versions() + ", Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
         std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
}

}  // namespace odeval::output
