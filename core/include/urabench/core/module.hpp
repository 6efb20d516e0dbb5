#pragma once
// Optional parts that need a heavy library (LibTorch for segmentation, OMPL for its RRT*) are
// shared modules loaded on first use, so that a process pays for a library only when one of its
// commands needs it (`urabench --version` loads neither). A module is a self-contained .so: it
// carries its own hidden copy of the urabench code it uses and offers a few extern "C" entry
// points; the registries (planners, probability sources, the CLI) stay in the host process, which
// calls those entry points from the factories it registers.
//
// A module <name>.so is looked for in, in order:
//  - $URABENCH_MODULE_DIR, when set (then only there: tests use it to make a module go missing);
//  - the directory of the running executable (/proc/self/exe), where the build puts the modules
//    beside `urabench`;
//  - the build tree's module directory, compiled in (so that test and benchmark binaries, which
//    live elsewhere in the build tree, find them).
// Loaded modules stay loaded for the life of the process (objects they made may be alive).
#include <filesystem>
#include <string>
#include <string_view>

namespace urabench::core {

// The entry point `symbol` of module `module` (e.g. "urabench_ompl_module"), loading the module
// on first use; thread-safe. Throws InputError naming the paths looked at when the module is
// missing, the file when it cannot be loaded (e.g. a library it needs is not installed) or was
// built for another urabench, and the symbol when the module lacks it.
void* module_symbol(std::string_view module, std::string_view symbol);

// Typed form: module_function<Signature>(module, symbol).
template <class Signature>
Signature* module_function(std::string_view module, std::string_view symbol) {
  return reinterpret_cast<Signature*>(module_symbol(module, symbol));
}

// Where module_symbol() would load `module` from, or an empty path when it finds none.
std::filesystem::path find_module(std::string_view module);

}  // namespace urabench::core

// Every module defines this entry point; the loader refuses a module whose value differs from the
// host's (a module left over from another version or build configuration).
#define URABENCH_MODULE_ABI_SYMBOL "urabench_module_abi"

// Marks a module's entry point: C linkage (a plain symbol name for dlsym) and exported, in a module
// whose other symbols are hidden. Entry points may take and return C++ types: host and module are
// built together (the ABI check above).
#define URABENCH_MODULE_ENTRY extern "C" __attribute__((visibility("default")))
