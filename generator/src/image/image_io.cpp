#include "image/image_io.h"

#include <dlfcn.h>

#include "image/png_read.h"
#include "util/plugin.h"

namespace glassgen {
namespace {

constexpr const char* kLibName = "libglassgen_image.so";

const Plugin<detail::ImageApi>& Get() {
  static const Plugin<detail::ImageApi> lib(kLibName, "GLASSGEN_IMAGE_LIB", "glassgen_image_api", detail::kImageApiVersion);
  return lib;
}

template <class F>
bool Call(std::string* error, F&& f) {
  const auto& lib = Get();
  if (!lib.api) {
    if (error) *error = "image support (" + std::string(kLibName) + ") not found: " + lib.error;
    return false;
  }
  return f(*lib.api);
}

}  // namespace

// PNGs are read on libpng (image/png_read.h); OpenImageIO reads the rest.
bool ReadImageInfo(const std::string& path, ImageInfo* info, std::string* error) {
  if (IsPngFile(path)) return ReadPngInfo(path, info, error);
  return Call(error, [&](const detail::ImageApi& a) { return a.read_info(path, info, error); });
}

bool ReadImagePixels(const std::string& path, ImageInfo* info, std::vector<float>* pixels, std::string* error) {
  if (IsPngFile(path)) return ReadPngPixels(path, info, pixels, error);
  return detail::ReadWithOpenImageIo(path, info, pixels, error);
}

namespace detail {
bool ReadWithOpenImageIo(const std::string& path, ImageInfo* info, std::vector<float>* pixels, std::string* error) {
  return Call(error, [&](const detail::ImageApi& a) { return a.read_pixels(path, info, pixels, error); });
}
}  // namespace detail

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
