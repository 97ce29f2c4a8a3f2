#include "plugin_library.hpp"

#include <odeval/plugins/plugin_integrator.hpp>

#include <dlfcn.h>

#include <string>

namespace odeval::plugins::detail {

namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& why) { throw PluginError(file + ": " + why); }

// Checks what odeval reads of a version-1 description. The version is read
// first, from the two fields that keep their place in every version, so a
// description of another shape is refused before any other field is read.
void check_description(const std::string& file, const odeval_plugin_v1* p) {
  if (!p) refuse(file, std::string(ODEVAL_PLUGIN_SYMBOL) + "() returned no description");
  if (p->abi_version != ODEVAL_PLUGIN_ABI_VERSION) {
    refuse(file, "plugin ABI version " + std::to_string(p->abi_version) + ", this odeval supports " +
                     std::to_string(ODEVAL_PLUGIN_ABI_VERSION));
  }
  if (p->struct_size < sizeof(odeval_plugin_v1)) {
    refuse(file, "plugin description of " + std::to_string(p->struct_size) + " bytes, ABI version 1 has " +
                     std::to_string(sizeof(odeval_plugin_v1)) + " (set struct_size = sizeof(odeval_plugin_v1))");
  }
  if (!p->name || !*p->name) refuse(file, "the plugin has no name");
  const std::string named = "plugin '" + std::string(p->name) + "'";
  if (!p->step) refuse(file, named + " has no step function");
  if (p->order < 1) refuse(file, named + ": order must be at least 1, got " + std::to_string(p->order));
  if (p->order_velocity_dependent < 0) {
    refuse(file, named + ": order_velocity_dependent must be 0 (as order) or at least 1, got " +
                     std::to_string(p->order_velocity_dependent));
  }
  if (p->create && !p->destroy) refuse(file, named + " has create but no destroy: its states would leak");
}

}  // namespace

void PluginLibrary::Closer::operator()(void* handle) const { dlclose(handle); }

PluginLibrary::PluginLibrary(const std::filesystem::path& file) : file_(file.string()) {
  // An absolute path, so that dlopen loads this file and never searches the
  // library path for a bare name. RTLD_LOCAL: two plugins may use the same
  // internal symbol names.
  const std::string path = std::filesystem::absolute(file).string();
  handle_.reset(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL));
  if (!handle_) {
    const char* why = dlerror();
    throw PluginError(why ? why : file_ + ": cannot be loaded");
  }
  void* symbol = dlsym(handle_.get(), ODEVAL_PLUGIN_SYMBOL);
  if (!symbol) refuse(file_, std::string("no symbol ") + ODEVAL_PLUGIN_SYMBOL + ": not an odeval plugin");
  // POSIX guarantees that a function's address survives the trip through void*.
  const auto describe = reinterpret_cast<odeval_plugin_fn>(symbol);
  plugin_ = describe();
  check_description(file_, plugin_);
  name_ = plugin_->name;
}

}  // namespace odeval::plugins::detail
