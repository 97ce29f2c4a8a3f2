#include <odeval/output/build_info.hpp>
#include <odeval/problems/scene.hpp>
#include <odeval/references/reference_error.hpp>
#include <odeval/references/reference_key.hpp>

#include <charconv>
#include <stdexcept>

namespace odeval::references {

using output::git_revision;
using output::library_versions;
using output::source_tree_hash;

namespace {

// A double as a hex float: exact, and different for every bit pattern that
// matters (-0 and 0 differ).
std::string hex(Real x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::hex);
  return {buffer, result.ptr};
}

std::string options_text(const ReferenceOptions& o) {
  return "rtol " + hex(o.relative_tolerance) + ", atol " + hex(o.absolute_tolerance) + ", length_scale " +
         hex(o.length_scale) + ", velocity_scale " + hex(o.velocity_scale) + ", max_steps " +
         std::to_string(o.max_steps) + ", linear_solver '" + o.linear_solver + "', max_order " +
         std::to_string(o.max_order) + ", vector '" +
         // The default named as what it is: "" and "odeval" are one solution.
         (o.vector.empty() ? std::string(ReferenceOptions::kDefaultVector) : o.vector) + "'";
}

}  // namespace

bool BuildIdentity::trusted() const { return revision != "unknown" && tree_hash != "unknown"; }

BuildIdentity current_build_identity() {
  BuildIdentity b;
  b.revision = git_revision();
  b.tree_hash = source_tree_hash();
  b.libraries = library_versions();
  b.compiler = std::string(__VERSION__) + ", " + ODEVAL_BUILD_TYPE;
  return b;
}

std::optional<std::string> reference_key_text(const Problem& p, const std::vector<Real>& times,
                                              const ReferenceRequest& request, const BuildIdentity& build) {
  // The closed-form reference evaluates p.exact; only its data form is in the scene.
  if (p.exact && !p.closed_form) return std::nullopt;
  std::string scene;
  try {
    scene = write_scene(p);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
  const std::string name = request.name.empty() ? default_reference(p) : request.name;
  std::string key = "odeval reference cache key, format 4\n";
  key += "revision: " + build.revision + "\n";
  key += "uncommitted change: " + (build.tree_hash.empty() ? std::string("none") : build.tree_hash) + "\n";
  key += "libraries: " + build.libraries + "\n";
  key += "compiler: " + build.compiler + "\n";
  key += "reference: " + name + "\n";
  // The precision is the reference's own (rkf78-long-double: long double;
  // the closed form is measured in long double too): named, so that two
  // precisions of one method never share an entry.
  key += "precision: " + std::string(name == "rkf78-long-double" ? "long double" : "double") + "\n";
  key += "options: " + options_text(reference_options(p, request)) + "\n";
  key +=
      "error measured: " + (request.measure_error ? reference_error_plan(p, name, request) : std::string("no")) + "\n";
  key += "t0: " + hex(p.t0) + "\n";
  key += "output times: " + std::to_string(times.size()) + "\n";
  for (Real t : times) key += hex(t) + "\n";
  key += "problem:\n" + scene;
  return key;
}

}  // namespace odeval::references
