// Glass colours from a photo: each piece's mean colour, optionally
// quantised to K glasses or snapped to a palette.
//
// Contract:
//   - Means are taken in CIELAB (D65) over the photo pixels whose centres
//     lie in the piece (the piece's own picture when it covers none: the
//     photo at its centroid). CIELAB because the flat window is judged by
//     Delta E there; the mean in CIELAB is the flat colour of least squared
//     Delta E.
//   - --glasses K: k-means in CIELAB, pieces weighted by area, seeded by
//     k-means++ from the pattern seed (deterministic), 100 Lloyd rounds at
//     most; glasses are numbered by decreasing total area (P1 the largest).
//   - --palette: each piece takes the palette glass nearest in CIELAB.
//   - distinct neighbours: in cell order, a piece whose glass equals a
//     lower-numbered neighbour's takes the nearest glass none of them has
//     (always possible with more glasses than neighbours).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "color/palette.h"
#include "cells/cells.h"
#include "photo/image.h"

namespace glassgen {

using Lab = std::array<double, 3>;

// Mean CIELAB colour per cell of `cells`, from the photo framed by `frame`.
std::vector<Lab> PieceMeans(const Photo& photo, const PhotoFrame& frame, const Layout& layout);

struct Glasses {
  std::vector<Lab> glass;      // the glasses' colours
  std::vector<std::string> code;
  std::vector<int> of_piece;   // glass index per cell
};

Glasses QuantizeKMeans(const std::vector<Lab>& means, const std::vector<double>& weights, int k, uint64_t seed);
Glasses SnapToPalette(const std::vector<Lab>& means, const Palette& palette);
// Every piece its own glass (codes P1..Pn by cell).
Glasses OwnGlasses(const std::vector<Lab>& means);

// Reassigns pieces so that no two neighbours share a glass, where the
// glasses allow it; returns how many pieces changed.
int MakeNeighborsDistinct(const Layout& layout, const std::vector<Lab>& means, Glasses& g);

// sRGB packed 0xRRGGBB of a CIELAB colour (clamped to the gamut).
uint32_t LabToSrgb(const Lab& lab);
Lab SrgbToLab(uint32_t srgb);

}  // namespace glassgen
