#include "raster/layer_png.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>

#include "util/error.h"
#include "util/parallel.h"

namespace glassgen {
namespace {

void Write(const std::string& path, const PngImage& img, PngFilter filter) {
  std::string error;
  if (!WritePngFile(path, img, PngEncoding{filter}, &error)) throw OutputError(path + ": cannot write PNG (" + error + ")");
}

// round(clamp(v, 0, 1) * 255), the same as std::lround of the float
// product: the float is exact in double, so floor(x + 0.5) rounds alike.
// Written as min/max (NaN -> 0) so that the row loop vectorises.
inline uint8_t ToByte(float v) {
  const float s = std::min(1.0f, std::max(0.0f, v)) * 255;
  return static_cast<uint8_t>(static_cast<int>(static_cast<double>(s) + 0.5));
}

// A row of bytes (restrict: the output never overlaps the layer, so the
// loop vectorises).
void GreyRow(const float* __restrict src, size_t n, uint8_t* __restrict out) {
  for (size_t k = 0; k < n; ++k) out[k] = ToByte(src[k]);
}

}  // namespace

void WriteColorPng(const Layers& l, const std::string& path) {
  const size_t n = static_cast<size_t>(l.width) * 3;
  Write(path, PngImage{l.width, l.height, 3, 8, [&](int y, uint8_t* row) {
                         std::memcpy(row, l.color.data() + static_cast<size_t>(y) * n, n);
                       }, "sRGB"}, PngFilter::kUp);
}

void WriteGreyPng(const Layers& l, const std::vector<float>& layer, const std::string& path, PngFilter filter) {
  const size_t n = static_cast<size_t>(l.width);
  Write(path, PngImage{l.width, l.height, 1, 8, [&layer, n](int y, uint8_t* row) {
                         GreyRow(layer.data() + static_cast<size_t>(y) * n, n, row);
                       }, "Linear"}, filter);
}

void WriteIdPng(const Layers& l, const std::string& path) {
  const size_t n = static_cast<size_t>(l.width);
  Write(path, PngImage{l.width, l.height, 1, 16, [&](int y, uint8_t* row) {
                         const int32_t* src = l.id.data() + static_cast<size_t>(y) * n;
                         for (size_t k = 0; k < n; ++k) {
                           const uint16_t v = static_cast<uint16_t>(src[k] + 1);
                           row[2 * k] = static_cast<uint8_t>(v >> 8), row[2 * k + 1] = static_cast<uint8_t>(v);
                         }
                       }, "Linear"}, PngFilter::kUp);
}

void WriteLayerPngs(const Layers& l, const LayerPngPaths& paths, int threads) {
  std::vector<std::function<void()>> jobs;
  if (!paths.color.empty()) jobs.push_back([&] { WriteColorPng(l, paths.color); });
  if (!paths.filter.empty()) jobs.push_back([&] { WriteGreyPng(l, l.filter, paths.filter, PngFilter::kUp); });
  if (!paths.lead.empty()) jobs.push_back([&] { WriteGreyPng(l, l.lead, paths.lead, PngFilter::kNone); });
  if (!paths.id.empty()) jobs.push_back([&] { WriteIdPng(l, paths.id); });
  // One job per file; the first failing file (in this order) is reported.
  ParallelFor(static_cast<int64_t>(jobs.size()), threads, [&](int64_t k) { jobs[static_cast<size_t>(k)](); });
}

}  // namespace glassgen
