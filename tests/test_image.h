// PNG renders read for checks: RGB as stored (sRGB-encoded) in [0, 1].
#pragma once
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

struct RgbImage {
  int w = 0, h = 0;
  std::vector<float> rgb;
  std::array<float, 3> At(int x, int y) const {
    const float* p = &rgb[3 * (static_cast<size_t>(y) * w + x)];
    return {p[0], p[1], p[2]};
  }
  float Max(int x, int y) const {
    auto c = At(x, y);
    return std::max({c[0], c[1], c[2]});
  }
};

// Empty (w = 0) when the file cannot be read; grey and alpha images are
// expanded or dropped to three channels.
inline RgbImage ReadRgbPng(const std::string& path) {
  RgbImage im;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return im;
  const OIIO::ImageSpec& spec = in->spec();
  im.w = spec.width, im.h = spec.height;
  std::vector<float> all(static_cast<size_t>(im.w) * im.h * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data());
  im.rgb.resize(static_cast<size_t>(im.w) * im.h * 3);
  for (size_t k = 0; k < static_cast<size_t>(im.w) * im.h; ++k)
    for (int c = 0; c < 3; ++c) im.rgb[3 * k + c] = all[k * spec.nchannels + std::min(c, spec.nchannels - 1)];
  return im;
}
