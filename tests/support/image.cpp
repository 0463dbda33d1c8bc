#include "support/image.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "support/png_read.h"

namespace glassgen_test {
namespace {

// libglassgen_test_image.so, opened once per process on first use (the
// table never changes after). GLASSGEN_TEST_IMAGE_LIB: its path in the build.
struct Library {
  const detail::ImageApi* api = nullptr;
  std::string error;
};

Library Open() {
  Library lib;
  void* h = dlopen(GLASSGEN_TEST_IMAGE_LIB, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    lib.error = dlerror();
    return lib;
  }
  using Fn = const detail::ImageApi* (*)();
  auto fn = reinterpret_cast<Fn>(dlsym(h, "glassgen_test_image_api"));
  const detail::ImageApi* api = fn ? fn() : nullptr;
  if (api && api->version == detail::kImageApiVersion)
    lib.api = api;
  else
    lib.error = GLASSGEN_TEST_IMAGE_LIB ": not the test image library of this build";
  return lib;
}

const Library& Get() {
  static const Library lib = Open();
  return lib;
}

}  // namespace

std::array<float, 3> Image::Rgb(int x, int y) const {
  std::array<float, 3> c{};
  for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] = At(x, y, std::min(k, std::max(nc - 1, 0)));
  if (nc == 2) c = {At(x, y, 0), At(x, y, 0), At(x, y, 0)};  // grey + alpha
  return c;
}

std::vector<int> Image::Ints() const {
  const float scale = format == "uint8" ? 255.0f : format == "uint16" ? 65535.0f : 0.0f;
  std::vector<int> v;
  if (scale == 0.0f) return v;
  v.reserve(px.size());
  for (float f : px) v.push_back(static_cast<int>(std::lround(f * scale)));
  return v;
}

Image ReadImage(const std::string& path) {
  if (access(path.c_str(), R_OK) != 0) {  // no need to map OpenImageIO to say so
    Image img;
    img.error = path + ": cannot open";
    return img;
  }
  if (IsPngFile(path)) {
    Image img;
    ReadPngFile(path, &img);
    // With alpha, OpenImageIO hands the colours premultiplied (its own
    // rounding, gamma-dependent): those PNGs go through it.
    if (!img.ok() || (img.nc != 2 && img.nc != 4)) return img;
  }
  return ReadImageWithMetadata(path);
}

Image ReadImageWithMetadata(const std::string& path) {
  const Library& lib = Get();
  if (!lib.api) {
    Image img;
    img.error = lib.error;
    return img;
  }
  return lib.api->read(path);
}

double SampleBilinear(const std::vector<float>& plane, int w, int h, double width_mm, double height_mm,
                      double x_mm, double y_mm) {
  const double fc = x_mm * w / width_mm - 0.5, fr = (height_mm - y_mm) * h / height_mm - 0.5;
  const int c = static_cast<int>(std::floor(fc)), r = static_cast<int>(std::floor(fr));
  const double tx = fc - c, ty = fr - r;
  auto at = [&](int cc, int rr) {
    cc = std::clamp(cc, 0, w - 1), rr = std::clamp(rr, 0, h - 1);
    return static_cast<double>(plane[static_cast<size_t>(rr) * w + cc]);
  };
  return (1 - ty) * ((1 - tx) * at(c, r) + tx * at(c + 1, r)) + ty * ((1 - tx) * at(c, r + 1) + tx * at(c + 1, r + 1));
}

float SrgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

Image Linearized(Image img) {
  const int colour = img.nc == 2 || img.nc == 4 ? img.nc - 1 : img.nc;
  for (size_t k = 0; k < img.px.size(); ++k) {
    if (static_cast<int>(k % static_cast<size_t>(img.nc)) >= colour) continue;
    img.px[k] = SrgbToLinear(img.px[k]);
  }
  return img;
}

bool WriteImage(const std::string& path, int w, int h, int nc, Stored type,
                const std::function<float(int, int, int)>& px) {
  std::vector<float> data(static_cast<size_t>(w) * h * nc);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < nc; ++c) data[(static_cast<size_t>(y) * w + x) * nc + c] = px(x, y, c);
  const Library& lib = Get();
  return lib.api && lib.api->write(path, w, h, nc, type, data);
}

}  // namespace glassgen_test
