// Image layers of a --lines curved window: the same contract as the
// straight cells' (layers.h), on rings of arcs. A cell's glass is its ring
// inset exactly (geom/arc.h InsetRing: came / 2 at shared edges, the border
// came's width at the outline), so the lead is the same width along every
// curve; the glass area in each texel is exact (the ring clipped to the
// texel's row, then at column edges; arcs stay arcs), and the id layer
// takes the texel centres inside each ring by scanline crossings.
#pragma once
#include <cstdint>
#include <vector>

#include "geom/arc.h"
#include "geom/subdivision.h"

namespace glassgen {
namespace detail {

struct CurvedCellGeom {
  ArcRing ring;   // the cell, mm
  ArcRing glass;  // the glass inside its lead, mm (may be empty)
  double y0 = 0, y1 = 0;  // texel rows spanned (y down)
};

// The texel frame: W columns of sx mm, rows of sy mm down from Hmm.
struct TexelFrame {
  int W = 0;
  double sx = 1, sy = 1, Hmm = 0;
};

CurvedCellGeom MakeCurvedCell(const CellView& c, double ri, double rb, const Polygon& outline, const TexelFrame& f);
// Cell `id` into the id layer (texel centres inside its ring), rows [r0, r1).
void RasterizeIdCurved(const CurvedCellGeom& g, int id, int r0, int r1, const TexelFrame& f, int32_t* ids);
// Adds the glass area of the cell to every texel of rows [r0, r1), as a share of the texel.
void AddGlassAreaCurved(const CurvedCellGeom& g, int r0, int r1, const TexelFrame& f, float* glass);
// Signed distance into the glass at (x, y) mm, for --border-falloff: the
// least distance to the cell's edges less their lead half-width.
double CurvedGlassDistance(const CellView& c, double ri, double rb, const Polygon& outline, double x, double y);

}  // namespace detail
}  // namespace glassgen
