#pragma once
// Integrators from shared libraries (studies/plugins/include/odeval/plugin.h): a plugin
// is loaded once, and every run gets its own Integrator (with its own plugin
// state) from the choice's factory. The library stays loaded while any
// factory or integrator made from it lives.

#include <odeval/execution/study_inputs.hpp>

#include <filesystem>
#include <stdexcept>

namespace odeval::plugins {

// A plugin that cannot be used: the file cannot be loaded (the loader's
// message), it exports no odeval_plugin, it was built for another ABI
// version, or its description lacks a required field. The message starts
// with the file name.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads `library` and checks its description; throws PluginError. The
// choice's name is the plugin's.
[[nodiscard]] execution::IntegratorChoice load_plugin_integrator(const std::filesystem::path& library);

}  // namespace odeval::plugins
