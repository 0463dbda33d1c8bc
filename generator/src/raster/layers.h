// Image layers: the cells rasterised into the maps POV-Ray samples
// (NAME_color/filter/lead/id.png), and the texture that uses them (NAME.inc).
//
// Raster frame: W x H texels cover the outline's bounding box exactly; texel
// (col, row) covers x in [col, col + 1) * sx, y in (H_mm - (row + 1) sy,
// H_mm - row sy] (sx = width / W, sy = height / H mm), row 0 at the top.
//   id      cell id whose polygon holds the texel centre (-1: outside the
//           outline); ties on a shared edge go to the higher id.
//   lead    exact box-filtered coverage of the lead: 1 minus the area of the
//           texel covered by the cells' glass, where a cell's glass is the
//           cell minus the points within came / 2 of its shared edges and
//           within max(border_came, came / 2) of the outline (outline edges
//           are cell edges too): an intersection of half-planes. Inside a
//           convex cell the nearest edge line's foot lies on its segment, and
//           the outline's half-width is the larger, so this is exactly the
//           points within came / 2 of an edge segment plus the border band:
//           one width everywhere, also next to vertices.
//           Areas are clipped polygons, analytic up to rounding (< 1e-6).
//           With --border-falloff F > 0 the lead is instead a linear ramp of
//           the exact signed distance over F at the texel centre.
//   filter  pigment density (1 full pigment, 0 clear glass) after the glass look:
//           density * (1 - m), m the turbulence mix in [0, amount]
//   color   (below) takes half the mix toward white: POV-Ray's pigment_map
//           blends toward clear glass by the filter layer too
//   color   linear-light colour after the glass look, stored as sRGB bytes
// With came 0 (or --came-style none) there is no cell lead; colours blend
// across edges over --blend mm (the seed's table top): each texel mixes its
// cell and the neighbours with weights clamp(0.5 + s / blend) of its signed
// distance s into each cell, normalised, so colours are continuous.
// --lines curved: the same on the cells' rings of arcs (raster/curved_cells.h).
// Output is independent of the thread count: rows are split into bands and
// each texel is written by one band, visiting cells in id order.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cells/cells.h"
#include "util/json_writer.h"

namespace glassgen {

class OutputSet;

// The seed's glass look: turbulence composites pigment with clear glass,
// clouding pulls extreme mixes toward the even mix. amount 0: flat glass.
struct GlassLook {
  double amount = 0.25;   // 0..1: most clear glass mixed in
  double scale = 30;      // mm: wavelength of the coarsest octave
  int octaves = 4;
  double clouding = 0.5;  // 0..1
  uint64_t seed = 0;      // noise key
};

struct LayerOptions {
  double came = 6.35;         // lead face width, mm (0: none)
  double border_came = 12.7;  // border came face width, mm
  double border_falloff = 0;  // mm, 0: exact box coverage
  double blend = 10;          // mm, only without lead
  GlassLook look;
  int threads = 1;
};

// The stage's options: how to rasterise, and how large the maps may be.
struct ImageOptions {
  LayerOptions layer;
  double px_per_mm = 0;       // > 0: fixed resolution (--px-per-mm)
  int max_screen_px = 1024;   // otherwise from the on-screen size (--max-screen-px)
  double max_image_mb = 1024; // working-memory limit (--max-image-mb)
};

struct LayerSize {
  int width = 0, height = 0;
  double px_per_mm = 0;
};

// Raster size for --px-per-mm R (when > 0) or --max-screen-px N: the
// smallest map with at least 2 texels per screen pixel over the larger side.
// Refuses maps over max_mb of working memory (InputError naming the flag
// that raises it, with the size it would need).
LayerSize ChooseLayerSize(double width_mm, double height_mm, double px_per_mm, int max_screen_px, double max_mb);
// Bytes of working memory per texel (all layers plus encoding buffers).
constexpr double kBytesPerTexel = 20;

struct Layers {
  int width = 0, height = 0;
  double px_per_mm = 0;
  std::vector<int32_t> id;
  std::vector<float> lead, filter;
  std::vector<uint8_t> color;  // RGB, sRGB-encoded
};

// Which layers to compute (id and lead are always computed).
struct LayerMask { bool color = true; };

// colors: sRGB per cell; densities: pigment density per cell (empty: 1).
Layers RasterizeLayers(const Layout& layout, const std::vector<uint32_t>& colors,
                       const std::vector<double>& densities, const LayerSize& size,
                       const LayerOptions& options, LayerMask mask = {});

// PNG files of the layers: raster/layer_png.h.

// The four PNG layers as NAME_color.png, NAME_filter.png, NAME_lead.png and
// NAME_id.png, staged in `out`, encoded in parallel on up to `threads`.
void WriteImageLayers(const Layers& l, const std::string& name, OutputSet& out, int threads);
// NAME.json's "images" value (file names, resolution, size).
void WriteImagesJson(const std::string& name, const LayerSize& size, JsonWriter& w);

// The NAME.inc section declaring NAME_Pigment, NAME_Finish, NAME_Texture.
// foil (--joining foil): the painted lines default to solder's colour and finish.
std::string TextureInc(const std::string& name, const LayerSize& size, bool with_images, bool foil = false);

namespace detail {
// Area of a convex polygon inside the axis box [x0, x1] x [y0, y1].
double ClippedArea(const Polygon& poly, double x0, double y0, double x1, double y1);
}  // namespace detail

}  // namespace glassgen
