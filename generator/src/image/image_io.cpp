#include "image/image_io.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>

namespace glassgen {
namespace {

constexpr const char* kLibName = "libglassgen_image.so";

std::string ExeDir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string p(buf, static_cast<size_t>(n));
  const size_t slash = p.rfind('/');
  return slash == std::string::npos ? "." : p.substr(0, slash);
}

// The library, opened once per process (the handle never changes after).
struct Library {
  const detail::ImageApi* api = nullptr;
  std::string error;
};

Library Open() {
  Library lib;
  std::vector<std::string> paths;
  if (const char* env = std::getenv("GLASSGEN_IMAGE_LIB")) paths.push_back(env);
  const std::string dir = ExeDir();
  paths.push_back(dir + "/" + kLibName);
  paths.push_back(dir + "/../lib/glassgen/" + kLibName);
  std::string tried;
  for (const std::string& p : paths) {
    void* h = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      tried += (tried.empty() ? "" : "; ") + std::string(dlerror());
      continue;
    }
    using Fn = const detail::ImageApi* (*)();
    auto fn = reinterpret_cast<Fn>(dlsym(h, "glassgen_image_api"));
    const detail::ImageApi* api = fn ? fn() : nullptr;
    if (api && api->version == detail::kImageApiVersion) {
      lib.api = api;
      return lib;
    }
    tried += (tried.empty() ? "" : "; ") + p + ": not glassgen's image library (version mismatch)";
    dlclose(h);
  }
  lib.error = "image support (" + std::string(kLibName) + ") not found: " + tried;
  return lib;
}

const Library& Get() {
  static const Library lib = Open();
  return lib;
}

template <class F>
bool Call(std::string* error, F&& f) {
  const Library& lib = Get();
  if (!lib.api) {
    if (error) *error = lib.error;
    return false;
  }
  return f(*lib.api);
}

}  // namespace

bool ReadImageInfo(const std::string& path, ImageInfo* info, std::string* error) {
  return Call(error, [&](const detail::ImageApi& a) { return a.read_info(path, info, error); });
}

bool ReadImagePixels(const std::string& path, ImageInfo* info, std::vector<float>* pixels, std::string* error) {
  return Call(error, [&](const detail::ImageApi& a) { return a.read_pixels(path, info, pixels, error); });
}

bool ImageLibraryLoaded() {
  void* h = dlopen(kLibName, RTLD_NOW | RTLD_NOLOAD);
  if (!h) {
    // Opened by path: RTLD_NOLOAD by soname finds it too on glibc, but be sure.
    const std::string p = ExeDir() + "/" + kLibName;
    h = dlopen(p.c_str(), RTLD_NOW | RTLD_NOLOAD);
  }
  if (h) dlclose(h);
  return h != nullptr;
}

}  // namespace glassgen
