#include "urabench/core/module.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <mutex>
#include <system_error>
#include <vector>

#include "urabench/core/error.hpp"

#ifndef URABENCH_MODULE_ABI
#error "URABENCH_MODULE_ABI must be defined by the build"
#endif
#ifndef URABENCH_BUILD_MODULE_DIR
#define URABENCH_BUILD_MODULE_DIR ""
#endif

namespace urabench::core {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> module_directories() {
  if (const char* env = std::getenv("URABENCH_MODULE_DIR"); env != nullptr && *env != '\0') return {fs::path(env)};
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.has_parent_path()) dirs.push_back(exe.parent_path());
  const fs::path build_dir(URABENCH_BUILD_MODULE_DIR);
  if (!build_dir.empty() && (dirs.empty() || !fs::equivalent(dirs.front(), build_dir, ec))) dirs.push_back(build_dir);
  return dirs;
}

std::string module_file(std::string_view module) { return fmt::format("{}.so", module); }

struct Loaded {
  std::mutex mutex;
  std::map<std::string, void*, std::less<>> handles;  // never closed
};
Loaded& loaded() {
  static Loaded l;
  return l;
}

void* open_module(std::string_view module) {
  const fs::path path = find_module(module);
  if (path.empty()) {
    std::vector<std::string> tried;
    for (const fs::path& d : module_directories()) tried.push_back((d / module_file(module)).string());
    throw InputError(fmt::format("module {} not found (looked for {}); it is built beside the urabench executable, "
                                 "or set URABENCH_MODULE_DIR to the folder that holds it",
                                 module, fmt::join(tried, ", ")));
  }
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw InputError(fmt::format("{}: cannot load module ({})", path.string(), why != nullptr ? why : "unknown error"));
  }
  using AbiFn = const char*();
  auto* abi = reinterpret_cast<AbiFn*>(dlsym(handle, URABENCH_MODULE_ABI_SYMBOL));
  if (abi == nullptr || std::string_view(abi()) != URABENCH_MODULE_ABI) {
    const std::string theirs = abi != nullptr ? abi() : "none";
    dlclose(handle);
    throw InputError(fmt::format("{}: module built for another urabench (module ABI '{}', this program '{}'); "
                                 "rebuild it with this program",
                                 path.string(), theirs, URABENCH_MODULE_ABI));
  }
  return handle;
}

}  // namespace

fs::path find_module(std::string_view module) {
  std::error_code ec;
  for (const fs::path& d : module_directories()) {
    const fs::path p = d / module_file(module);
    if (fs::is_regular_file(p, ec)) return p;
  }
  return {};
}

void* module_symbol(std::string_view module, std::string_view symbol) {
  Loaded& l = loaded();
  void* handle = nullptr;
  {
    const std::lock_guard lock(l.mutex);
    auto it = l.handles.find(module);
    if (it == l.handles.end()) it = l.handles.emplace(std::string(module), open_module(module)).first;
    handle = it->second;
  }
  void* f = dlsym(handle, std::string(symbol).c_str());
  if (f == nullptr) {
    throw InputError(fmt::format("{}: module has no entry point '{}'", find_module(module).string(), symbol));
  }
  return f;
}

}  // namespace urabench::core
