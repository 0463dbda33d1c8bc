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
//   labels    piece number and colour code
//   legend    swatch, code, piece count and glass area per code; came totals
//   warnings  marks on pieces and lead the cuttability report flags
// Cut coordinates are written in shortest round-trip form (exact doubles).
#pragma once
#include <string>
#include <vector>

#include "pattern/bom.h"
#include "pattern/cuttability.h"
#include "pattern/pieces.h"

namespace glassgen {

struct PatternDoc {
  const Layout* layout = nullptr;
  const PieceSet* set = nullptr;
  const CutReport* report = nullptr;
  const Bom* bom = nullptr;
  std::vector<std::string> codes;  // per piece
  std::vector<uint32_t> colors;    // per piece, sRGB
  std::string name = "Window";
  double heart = 1.6, border_came = 12.7;  // heart: the cartoon's line width (foil: the foil gap)
  bool foil = false;                       // copper foil between pieces (bom.foil)
};

std::string PatternSvg(const PatternDoc& doc);

struct Paper {
  const char* name;
  double width, height;  // mm, portrait
};
// "a4" or "letter"; nullptr when unknown.
const Paper* FindPaper(const std::string& name);

constexpr double kPageMargin = 10;   // mm, unprinted edge
constexpr double kPageOverlap = 15;  // mm, shared by neighbouring pages

// The pattern tiled over pages: printable area (paper minus margins), pages
// overlapping by kPageOverlap, row-major from the top-left. Each page has the
// cartoon, cut, labels, warnings and legend layers clipped to its area,
// registration marks at the same pattern positions on both pages of each
// overlap, a 50 mm test square and its page number.
std::vector<std::string> PrintPages(const PatternDoc& doc, const Paper& paper);

}  // namespace glassgen
