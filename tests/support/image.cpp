#include "support/image.h"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imageio.h>

namespace glassgen_test {

std::array<float, 3> Image::Rgb(int x, int y) const {
  std::array<float, 3> c{};
  for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] = At(x, y, std::min(k, std::max(nc - 1, 0)));
  if (nc == 2) c = {At(x, y, 0), At(x, y, 0), At(x, y, 0)};  // grey + alpha
  return c;
}

Image ReadImage(const std::string& path) {
  Image img;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return img;
  const OIIO::ImageSpec& s = in->spec();
  std::vector<float> px(static_cast<size_t>(s.width) * s.height * s.nchannels);
  if (!in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return img;
  img.w = s.width, img.h = s.height, img.nc = s.nchannels;
  img.format = s.format.c_str();
  img.meta = s.extra_attribs;
  img.px = std::move(px);
  in->close();
  return img;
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

}  // namespace glassgen_test
