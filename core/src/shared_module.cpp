#include "telos/core/shared_module.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace telos {

namespace fs = std::filesystem;

namespace {

// The directory of the binary holding this code: the program, or a shared object that links the
// telos libraries (the Python module); the program itself when that does not resolve.
fs::path find_binary_directory() {
  Dl_info info{};
  std::error_code ec;
  if (::dladdr(reinterpret_cast<void*>(&find_binary_directory), &info) != 0 &&
      info.dli_fname != nullptr && *info.dli_fname != '\0') {
    const fs::path object = fs::weakly_canonical(info.dli_fname, ec);
    if (!ec && object.has_parent_path()) return object.parent_path();
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// Found once per process: `dladdr` takes the dynamic loader's lock, which a module being loaded
// on another thread holds for as long as its relocation takes.
const fs::path& binary_directory() {
  static const fs::path directory = find_binary_directory();
  return directory;
}

std::string tried(const std::vector<fs::path>& paths) {
  std::string out;
  for (const fs::path& p : paths) {
    if (!out.empty()) out.append(", ");
    out.append(p.string());
  }
  return out;
}

const char* environment_value(const SharedModuleSpec& spec) {
  const char* env = std::getenv(spec.environment);
  return env != nullptr && *env != '\0' ? env : nullptr;
}

}  // namespace

std::vector<fs::path> shared_module_candidates(const SharedModuleSpec& spec) {
  if (const char* env = environment_value(spec)) return {fs::path(env)};
  const fs::path& here = binary_directory();
  std::vector<fs::path> out;
  const auto add = [&out](const fs::path& p) {
    if (!p.empty() && std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  };
  if (!here.empty()) {
    add((here / spec.relative_dir / spec.file_name).lexically_normal());
    add(here / spec.file_name);
  }
  add(fs::path(spec.install_path));
  add(fs::path(spec.build_path));
  return out;
}

std::optional<fs::path> locate_shared_module(const SharedModuleSpec& spec) {
  for (const fs::path& p : shared_module_candidates(spec)) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  return std::nullopt;
}

SharedModuleEntry open_shared_module(const SharedModuleSpec& spec) {
  SharedModuleEntry out;
  const std::string what(spec.what);
  const std::optional<fs::path> path = locate_shared_module(spec);
  if (!path) {
    const char* env = environment_value(spec);
    out.error = env != nullptr ? what + ": " + spec.environment + " names " + std::string(env) +
                                     ", which is not a file"
                               : what + ": " + spec.file_name + " not found (tried " +
                                     tried(shared_module_candidates(spec)) + "); set " +
                                     spec.environment + " to its path";
    return out;
  }
  out.path = *path;
  void* handle = ::dlopen(path->c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    out.error = what + ": cannot load " + path->string() + ": " +
                std::string(why != nullptr ? why : "unknown error");
    return out;
  }
  out.entry = ::dlsym(handle, spec.entry_point);
  if (out.entry == nullptr) {
    out.error = what + ": " + path->string() + " has no entry point " + spec.entry_point +
                " (a module of another telos build?)";
  }
  return out;
}

}  // namespace telos
