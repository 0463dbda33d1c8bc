// PNG writer of our own (image/deflate_rle.h for the compression): the
// image layers are written without loading OpenImageIO (image/image_io.h
// says why that matters).
//
// Files carry the chunks OpenImageIO 2.4 wrote before (gAMA, sRGB and cHRM
// for sRGB; gAMA 1.0 for linear data; oFFs; tEXt oiio:ColorSpace), so readers
// see the same images; the pixels decode to the same values.
// Encoding, chosen by measurement on the 8 px/mm layers of the 600x900 mm
// bench window: one filter
// for every row, no per-row search (libpng's adaptive search was a quarter
// of the layers' CPU), run-length matches only. Up gives the smallest files
// for colour, filter and id, None for the lead; zlib level 1 (default or
// RLE strategy) and libdeflate levels 1-6 took 3-8.5x the CPU for files
// 0.94-1.32x the size.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

namespace glassgen {

struct PngImage {
  int width = 0, height = 0, channels = 0;  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (unassociated)
  int bits = 8;                      // 8 or 16
  // Fills row y (0 at the top) as the file stores it: channels interleaved,
  // 16-bit samples big-endian; width * channels * bits / 8 bytes. Rows are
  // asked for in order, once each, so no whole-image copy is needed.
  std::function<void(int y, uint8_t* row)> row;
  const char* color_space = "sRGB";  // "sRGB" or "Linear" (gAMA 1.0: data, not colour)
};

// The PNG filter type of every row (no per-row search: measured, see above).
enum class PngFilter : uint8_t { kNone = 0, kSub = 1, kUp = 2 };

struct PngEncoding {
  PngFilter filter = PngFilter::kUp;
};

// Writes `image` to `path`; false and a message when it cannot.
bool WritePngFile(const std::string& path, const PngImage& image, const PngEncoding& encoding, std::string* error);

}  // namespace glassgen
