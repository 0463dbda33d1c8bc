// Nesting: the cut templates of one glass laid out on its sheets.
//
// Each template turns only as its glass allows (a piece whose glass has a
// grain keeps the grain along the sheet's x axis: turned so, then 0 or 180
// degrees; any other piece 0, 90, 180 or 270 degrees from its own
// orientation and from its longest direction laid along x), and is placed
// bottom-left first (the lowest top edge, then the leftmost) on the first
// of the last three sheets it fits (else a new one), largest templates first. Placement is on a raster of
// kNestCellMm cells: each template marks every cell within half the cut
// spacing (plus the cell's half diagonal) of it, so templates whose marks
// do not meet are at least the spacing apart, and at least half of it from
// the sheet's edge. No randomness: the same templates give the same layout.
//
// Debian's libnest2d-dev (5.0, no-fit-polygon placement) was not measured
// against this placer; what make bench measures is this placer against the
// bounding-box shelf packing below (generator/bench/nest_bench.cpp).
#pragma once
#include <vector>

#include "geom/geometry.h"

namespace glassgen {

constexpr double kNestCellMm = 2.0;

struct NestItem {
  Polygon outline;    // the template, mm, CCW (convex or not)
  bool grain = false; // its glass has a grain ...
  double grain_deg = 0;  // ... along this direction (degrees from +x)
};

struct NestOptions {
  double sheet_w = 305, sheet_h = 305;  // mm
  double spacing = 3;                   // mm between templates (the cut's kerf and score)
};

struct Placement {
  int sheet = -1;        // -1: larger than the sheet, not placed
  double rotation = 0;   // degrees the template is turned about the origin ...
  Vec2 offset;           // ... then moved by this: sheet point = R(rotation) p + offset
  Polygon placed;        // the template on its sheet (mm, origin at the sheet's lower left)
};

struct NestResult {
  std::vector<Placement> items;  // per item
  int sheets = 0;
  double used_area_mm2 = 0;      // the templates' area
  double utilisation = 0;        // used area over the sheets' area, the last sheet counted to its highest template
};

NestResult Nest(const std::vector<NestItem>& items, const NestOptions& options);

// The baseline nesting is measured against: each template's axis-aligned
// bounding box (in its best allowed rotation for a low box), boxes sorted
// by height, packed in shelves left to right, a new shelf above, a new
// sheet when a shelf does not fit. Same spacing and utilisation measure.
NestResult ShelfPack(const std::vector<NestItem>& items, const NestOptions& options);

}  // namespace glassgen
