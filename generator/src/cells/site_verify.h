// The independent check of site layouts (glassgen verify on a layout whose
// lattice block is in sites mode): every cell recomputed WITHOUT a
// triangulation, by clipping the outline with the bisector half-plane of its
// site and each nearby site (candidates from a uniform grid of buckets,
// visited ring by ring until the security radius, twice the farthest cell
// vertex, is passed), an edge whose four sites are exactly cocircular
// (geom/predicates InCircle) dropped, and compared with the layout's cells:
// the same cells, the same neighbour sets, the same vertex counts, vertices
// within the tolerance (in units of the mean site spacing).
#pragma once
#include <vector>

#include "cells/verify.h"
#include "geom/outline.h"

namespace glassgen {

// Per site: its clipped cell (empty when it has no area in the window) and
// the site across each edge (-1 - e: outline edge e).
struct ClippedCell {
  Polygon polygon;
  std::vector<long long> across;
};
std::vector<ClippedCell> ClipSiteCells(const Outline& outline, const std::vector<Vec2>& sites);

// Compares a sites-mode layout (Layout::sites) with ClipSiteCells.
VerifyReport VerifySiteCells(const Layout& layout, double tol);

}  // namespace glassgen
