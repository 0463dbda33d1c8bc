// Images for tests, read through OpenImageIO (PNG, EXR, anything it reads)
// and written (test pictures):
// the pixels as stored, as floats in [0, 1] (8-bit values / 255 exactly, so
// two 8-bit images are equal exactly when their px are).
//
// OpenImageIO is not linked into the test binaries: Debian's pulls in ~250
// shared libraries, ~0.4 s of CPU to map at every start of a test process
// (one per ctest case), whether it reads an image or not. Its code lives in
// libglassgen_test_image.so (support/oiio/), opened on the first use, as
// glassgen itself opens libglassgen_image.so. PNGs (what POV-Ray, stitch and
// glassgen write) are read with libpng (support/png_read.h), the reader
// OpenImageIO itself uses for them, to the same values
// (support_test.cpp checks that).
#pragma once
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace glassgen_test {

struct Image {
  int w = 0, h = 0, nc = 0;   // nc channels per pixel; w == 0: not read
  std::string format;          // the file's pixel type: "uint8", "uint16", "half", ...
  std::vector<float> px;       // row-major from the top, nc per pixel, stored values (PNG: sRGB-encoded)
  std::map<std::string, std::string> meta;  // OpenImageIO's metadata (tags, gamma, ...) as text: ReadImageWithMetadata
  std::string error;           // why it was not read (w == 0)

  bool ok() const { return w > 0 && h > 0; }
  float At(int x, int y, int c) const { return px[(static_cast<size_t>(y) * w + x) * nc + c]; }
  // Red, green, blue (grey images repeat their one channel).
  std::array<float, 3> Rgb(int x, int y) const;
  // The stored integers of a uint8 or uint16 image (px times 255 or 65535,
  // exact), in px's order; empty for other formats.
  std::vector<int> Ints() const;
};

// PNGs without alpha through libpng (no metadata), anything else through OpenImageIO.
Image ReadImage(const std::string& path);
// Always through OpenImageIO, with its metadata.
Image ReadImageWithMetadata(const std::string& path);
// sRGB-encoded value -> linear.
float SrgbToLinear(float v);
// SrgbToLinear on the colour channels (not alpha).
Image Linearized(Image img);

// A w x h row-major plane (row 0 at the top) sampled bilinearly at a point in
// mm of a width_mm x height_mm window (y up), edges clamped.
double SampleBilinear(const std::vector<float>& plane, int w, int h, double width_mm, double height_mm,
                      double x_mm, double y_mm);

// How a written test picture stores its values.
enum class Stored { kUint8, kUint16 };

// Writes a w x h test picture with `nc` channels stored as `type` (4
// channels: the last is alpha); px(x, y, c) in [0, 1]. False on failure.
bool WriteImage(const std::string& path, int w, int h, int nc, Stored type,
                const std::function<float(int, int, int)>& px);

namespace detail {
// The table libglassgen_test_image.so exports as glassgen_test_image_api
// (same compiler and libstdc++: C++ types cross the boundary).
struct ImageApi {
  int version;
  Image (*read)(const std::string& path);
  bool (*write)(const std::string& path, int w, int h, int nc, Stored type, const std::vector<float>& px);
};
constexpr int kImageApiVersion = 1;
}  // namespace detail

}  // namespace glassgen_test
