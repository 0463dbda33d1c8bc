// PNG files of the image layers (raster/layers.h), through image/png_file.h
// (run-length deflate; the filter per layer chosen by measurement, see
// there: Up, but None for the lead, whose flat runs Up breaks at every
// came edge). The decoded pixels are the same whatever the encoding.
//   color   8-bit RGB, tagged sRGB
//   filter  8-bit grey, tagged linear (gAMA 1.0): data, not colour
//   lead    8-bit grey, tagged linear
//   id      16-bit grey, cell id + 1 (0: outside the outline)
// Throws OutputError naming the file.
#pragma once
#include <string>
#include <vector>

#include "image/png_file.h"
#include "raster/layers.h"

namespace glassgen {

void WriteColorPng(const Layers& l, const std::string& path);
void WriteGreyPng(const Layers& l, const std::vector<float>& layer, const std::string& path,
                  PngFilter filter = PngFilter::kUp);
void WriteIdPng(const Layers& l, const std::string& path);

// The four layers, encoded in parallel on up to `threads` threads (the files
// do not depend on it). An empty path skips its layer.
struct LayerPngPaths {
  std::string color, filter, lead, id;
};
void WriteLayerPngs(const Layers& l, const LayerPngPaths& paths, int threads);

}  // namespace glassgen
