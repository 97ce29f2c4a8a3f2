#pragma once
// A loaded plugin library and its checked description (private to the
// studies library). Owns the dlopen handle: shared by every integrator made
// from the plugin, closed when the last one goes.

#include <odeval/plugin.h>

#include <filesystem>
#include <memory>
#include <string>

namespace odeval::plugins::detail {

class PluginLibrary {
 public:
  // Loads the file and checks the description; throws PluginError.
  explicit PluginLibrary(const std::filesystem::path& file);
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  [[nodiscard]] const odeval_plugin_v1& plugin() const { return *plugin_; }
  // A copy of the plugin's name, for traits() and messages.
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  struct Closer {
    void operator()(void* handle) const;
  };
  std::string file_;
  std::unique_ptr<void, Closer> handle_;
  const odeval_plugin_v1* plugin_ = nullptr;
  std::string name_;
};

}  // namespace odeval::plugins::detail
