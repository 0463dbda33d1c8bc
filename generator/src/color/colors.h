// The colour stage: a value in [0, 1), an sRGB colour, a pigment density and
// a glass code per cell (CellColors; NAME.json writes them per cell as
// "value", "color", "code", "density").
//
//   udn          uniformly distributed noise at the cell's site: gradient
//                noise of the site (in lattice units / 4, two octaves),
//                equalised through its own measured distribution so the
//                values over many cells are uniform on [0, 1), while
//                neighbouring cells get related values.
//   hash         an independent hash of the cell's lattice index.
//   image:PATH   the mean colour (linear light) of a picture read with
//                OpenImageIO, stretched over the window's bounding box, over
//                the pixel centres inside each cell (the nearest pixel to the
//                centroid when none is); the value is its luminance.
//   photo        (--photo PATH) the piece's mean CIELAB colour of the framed
//                photo, optionally quantised (--glasses K) or snapped to
//                --palette: photo/photo.h, not this module.
// The seed (sites) and --color-seed are both hash inputs of the noise, so
// either gives unrelated colours.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cells/cells.h"
#include "color/palette.h"

namespace glassgen {

// Photo: computed by photo/photo.h (PhotoColors), which reads the --photo file.
enum class ColorSource { Udn, Hash, Image, Photo };

struct ColorOptions {
  ColorSource source = ColorSource::Udn;
  std::string image_path;
  std::string palette = "medieval";
  bool palette_given = false;  // --palette on the command line (photo colours snap to it)
  std::optional<Palette> palette_data;  // given as data (--palette catalog), not loaded by name
  int glasses = 0;             // --glasses K: photo colours quantised to K glasses (0: none)
  bool distinct_neighbors = false;
  uint64_t color_seed = 0;
  uint64_t seed = 1;  // the pattern seed (--seed)
};

struct CellColors {
  std::vector<double> values;      // in [0, 1)
  std::vector<uint32_t> colors;    // sRGB 0xRRGGBB
  std::vector<double> densities;   // 1 full pigment, 0 clear
  std::vector<std::string> codes;  // palette entry codes
};

// The palette: palette_data, else LoadPalette("--palette", palette).
Palette ResolvePalette(const ColorOptions& options);

// Throws InputError naming --colors / --palette / --distinct-neighbors.
CellColors ComputeColors(const Layout& layout, const ColorOptions& options);

// What can be checked before computing: the palette loads, the picture's
// header opens and is at most 256 megapixels. Throws InputError naming the flag.
void CheckColorInputs(const ColorOptions& options);

// 2-D gradient noise at integer cell (ix, iy) plus fraction (fx, fy) in
// [0, 1)^2 with a 64-bit key: smooth, zero mean, roughly in [-1, 1].
// Splitting the integer part keeps it exact at any lattice offset.
double GradientNoise(int64_t ix, int64_t iy, double fx, double fy, uint64_t key);

// The UDN value at absolute lattice index (I, J) + offset (u, v) in [0, 1)^2.
double UdnValue(int64_t I, int64_t J, double u, double v, uint64_t key);

// Mixes the pattern seed and the colour seed into one noise key.
uint64_t ColorKey(uint64_t seed, uint64_t color_seed, uint32_t stream);

}  // namespace glassgen
