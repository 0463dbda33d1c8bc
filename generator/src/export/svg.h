// NAME.svg, the 1:1 cutting pattern, and NAME_page_NN.svg, the same tiled
// over printer pages.
//
// Contract: width/height in mm with a matching viewBox, 1 user unit = 1 mm;
// the window's bounding box occupies x in [0, W], y in [0, H] with SVG y
// pointing down (svg_y = H - layout_y), so texel (0, 0) of NAME_id.png is at
// the SVG's top-left corner; the legend sits below the window (y > H).
// Inkscape layers, bottom to top:
//   colours   each cell filled with its piece's glass colour (preview only)
//   cartoon   lead lines at heart width (foil: the foil gap), each shared edge once, ending at the
//             border came's heart line; that line and the outer edge
//   cut       one closed path per piece, pure red rgb(255,0,0) 0.025 mm hairline
//   labels    piece number and glass code
//   grain     an arrow along the grain on every piece whose glass has one (blue)
//   legend    swatch, code, glass name, piece count, glass area and sheets per code; came totals, cost
//   warnings  marks on pieces and lead the cuttability report flags
// Cut coordinates are written in shortest round-trip form (exact doubles).
#pragma once
#include <string>
#include <vector>

#include "export/print_plan.h"

namespace glassgen {

std::string PatternSvg(const PatternDoc& doc);

// The pattern tiled over pages as TiledPlan (print_plan.h) lays them out:
// tile pages with the cartoon, cut, labels and warnings layers clipped to
// their content area, a registration layer and a page layer (test square,
// page map, page number); then the legend pages.
std::vector<std::string> PrintPages(const PatternDoc& doc, const Paper& paper);

}  // namespace glassgen
