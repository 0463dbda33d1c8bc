// Plugins opened on first use (plugin.h).
#include "util/plugin.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

namespace glassgen {

std::string ExeDir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string p(buf, static_cast<size_t>(n));
  const size_t slash = p.rfind('/');
  return slash == std::string::npos ? "." : p.substr(0, slash);
}

const void* OpenPlugin(const char* lib_name, const char* env_var, const char* symbol, int version,
                       std::string* error) {
  std::vector<std::string> paths;
  if (const char* env = std::getenv(env_var)) paths.push_back(env);
  const std::string dir = ExeDir();
  paths.push_back(dir + "/" + lib_name);
  paths.push_back(dir + "/../lib/glassgen/" + lib_name);
  std::string tried;
  for (const std::string& p : paths) {
    void* h = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      tried += (tried.empty() ? "" : "; ") + std::string(dlerror());
      continue;
    }
    using Fn = const void* (*)();
    auto fn = reinterpret_cast<Fn>(dlsym(h, symbol));
    const void* api = fn ? fn() : nullptr;
    if (api && *static_cast<const int*>(api) == version) return api;
    tried += (tried.empty() ? "" : "; ") + p + ": not this glassgen's library (version mismatch)";
    dlclose(h);
  }
  *error = tried;
  return nullptr;
}

}  // namespace glassgen
