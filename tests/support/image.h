// Images for tests, read through OpenImageIO (PNG, EXR, anything it reads):
// the pixels as stored, as floats in [0, 1] (8-bit values / 255 exactly, so
// two 8-bit images are equal exactly when their px are).
#pragma once
#include <array>
#include <string>
#include <vector>

#include <OpenImageIO/paramlist.h>

namespace glassgen_test {

struct Image {
  int w = 0, h = 0, nc = 0;   // nc channels per pixel; w == 0: not read
  std::string format;          // the file's pixel type: "uint8", "uint16", "half", ...
  std::vector<float> px;       // row-major from the top, nc per pixel, stored values (PNG: sRGB-encoded)
  OIIO::ParamValueList meta;   // the file's metadata (tags, gamma, ...)

  bool ok() const { return w > 0 && h > 0; }
  float At(int x, int y, int c) const { return px[(static_cast<size_t>(y) * w + x) * nc + c]; }
  // Red, green, blue (grey images repeat their one channel).
  std::array<float, 3> Rgb(int x, int y) const;
};

Image ReadImage(const std::string& path);
// sRGB-encoded value -> linear.
float SrgbToLinear(float v);
// SrgbToLinear on the colour channels (not alpha).
Image Linearized(Image img);

}  // namespace glassgen_test
