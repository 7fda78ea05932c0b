// The tool's side of the video plugin: find it next to the executable or in the installed
// library directory, load it once, and check that it comes from the same build.

#include <dlfcn.h>

#include <string>
#include <system_error>
#include <vector>

#include "cbfstl/error.hpp"
#include "video_plugin.hpp"

namespace cbfstl::app {
namespace {

std::vector<std::filesystem::path> candidates() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path dir = error ? std::filesystem::path(".") : exe.parent_path();
  return {dir / kVideoPluginFile, dir / CBFSTL_INSTALLED_PLUGIN_DIR / kVideoPluginFile};
}

const VideoPlugin& load() {
  std::string tried;
  for (const std::filesystem::path& path : candidates()) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
      tried += "\n  " + path.string() + ": " + (error ? error.message() : "not found");
      continue;
    }
    // Kept loaded until the process ends: the tool may call it again (run, then report).
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += "\n  " + path.string() + ": " + ::dlerror();
      continue;
    }
    using Entry = const VideoPlugin* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, kVideoPluginSymbol));
    const VideoPlugin* plugin = entry != nullptr ? entry() : nullptr;
    if (plugin == nullptr || plugin->version != kVideoPluginVersion) {
      tried += "\n  " + path.string() + ": not a cbfstl video plugin of this version";
      continue;
    }
    return *plugin;
  }
  throw Error("video support is not available (the plugin " + std::string(kVideoPluginFile) +
              " was not loaded):" + tried);
}

}  // namespace

const VideoPlugin& video_plugin() {
  static const VideoPlugin& plugin = load();
  return plugin;
}

}  // namespace cbfstl::app
