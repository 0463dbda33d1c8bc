// --sites photo: a window's pieces from a photograph, cuttable by
// construction. Reads and frames the photo (image.h), places N sites down
// the flat-colour error (placement.h) within spacing and edge-length limits
// derived from the cuttability limits, then moves any site the exact check
// still flags (design/nudge.h) and builds the exact cells
// (cells/site_cells.h). And --colors photo: the pieces' glass colours
// (glass.h).
#pragma once
#include <string>
#include <vector>

#include "cells/cells.h"
#include "color/colors.h"
#include "design/nudge.h"
#include "design/pieces.h"
#include "photo/image.h"
#include "photo/placement.h"

namespace glassgen {

struct PhotoOptions {
  std::string path;          // --photo ("" : none)
  bool sites = false;        // --sites photo
  long long pieces = 0;      // --pieces (0: window area / cell area)
  Framing framing;           // --fit, --focus
  int iterations = 160;      // optimiser steps over all pyramid levels
};

// What the cuttability limits ask of the sites.
struct PhotoCut {
  CutOptions cut;
  PieceOptions pieces;  // heart and border came
};

struct PhotoLayout {
  Layout layout;
  PlacementStats stats;
  NudgeResult nudge;
  double place_seconds = 0, nudge_seconds = 0;
  unsigned flags_left = 0;  // cuttability flags of the final layout (pieces with any)
};

// Refuses impossible requests before computing: a piece count the window
// cannot hold with the limits (InputError naming --pieces).
void CheckPhotoPieces(const Outline& outline, long long pieces, const PhotoCut& cut);

PhotoLayout MakePhotoLayout(const Photo& photo, const Outline& outline, const PhotoOptions& options,
                            const PhotoCut& cut, uint64_t seed);

// Sites of pieces that fail the cuttability checks of `cut` (exact cells).
std::vector<int> FlaggedSites(const Outline& outline, const std::vector<Vec2>& sites, const PhotoCut& cut);

// --colors photo: each cell's mean CIELAB colour over the photo's pixels,
// quantised to `glasses` glasses (k-means) when > 0, snapped to `palette`
// when not empty, neighbours kept apart with distinct_neighbors.
CellColors PhotoColors(const Layout& layout, const Photo& photo, const Framing& framing, const ColorOptions& o);

}  // namespace glassgen
