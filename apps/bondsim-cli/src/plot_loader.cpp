#include "plot_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <system_error>

#include "plot_module.h"

namespace bondsim::cli {

namespace {

namespace fs = std::filesystem;

BondsimCliSavePlotPng loadModule() {
  static std::map<std::string, BondsimCliSavePlotPng> loaded;  // by path: dlopen once each
  std::string why;
  std::vector<std::string> paths;
  if (const char* chosen = std::getenv("BONDSIM_CLI_PLOT_MODULE"); chosen && *chosen) {
    paths.emplace_back(chosen);
  } else {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    paths = plotModuleCandidates(ec ? fs::path() : exe);
  }
  for (const std::string& path : paths) {
    if (const auto it = loaded.find(path); it != loaded.end()) return it->second;
    if (!fs::exists(path)) {
      why += "\n  " + path + ": no such file";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* text = dlerror();
      why += "\n  " + path + ": " + (text ? text : "cannot be loaded");
      continue;
    }
    const auto entry =
        reinterpret_cast<BondsimCliSavePlotPng>(dlsym(handle, BONDSIM_CLI_PLOT_SYMBOL));
    if (entry != nullptr) return loaded[path] = entry;
    why += "\n  " + path + ": has no " BONDSIM_CLI_PLOT_SYMBOL;
  }
  throw std::runtime_error("cannot draw plots: the plot module could not be loaded:" + why);
}

}  // namespace

std::vector<std::string> plotModuleCandidates(const std::filesystem::path& executable) {
  std::vector<std::string> out;
  if (!executable.empty()) {
    const fs::path bin = executable.parent_path();
    out.push_back((bin / BONDSIM_CLI_PLOT_MODULE_NAME).string());
    out.push_back(
        (bin.parent_path() / BONDSIM_CLI_PLOT_MODULE_INSTALL_DIR / BONDSIM_CLI_PLOT_MODULE_NAME)
            .lexically_normal()
            .string());
  }
  out.emplace_back(BONDSIM_CLI_PLOT_MODULE_BUILD);
  return out;
}

void savePlotImage(const ui::PlotData& plot, int width, int height, const std::string& file) {
  const char* error = loadModule()(&plot, width, height, file.c_str());
  if (error != nullptr && *error != '\0') throw std::runtime_error(error);
}

}  // namespace bondsim::cli
