// The print plan: which pages a printed pattern has and what goes where on
// them, shared by the SVG pages (svg.h) and the PDF (pdf.h) so that both
// print the same thing.
//
// Frames: the PATTERN frame is the SVG one (x right, y down, the window's
// bounding box in [0, W] x [0, H], pattern_y = H - layout_y); the PAGE frame
// is millimetres from the paper's top-left corner, y down.
//
// Every page (tiled or the 1:1 page) keeps kPageMargin unprinted on each
// side and has a footer of kFooter beside its content area holding the
// 50 mm test square, its instructions and, on tiles, the page map. So the
// square is never on the pattern and no registration mark can fall in it.
// Tiled pages:
//   - portrait or landscape, the footer a band below the content or a
//     column right of it: whichever of the four needs the fewest pages;
//   - tiles of the content area, neighbours overlapping by kPageOverlap,
//     row-major from the top-left; a tile is skipped when its share (the
//     tile less half of each overlap) meets no cut template: no page
//     without a cut line, and none whose lines are all on its neighbours;
//   - registration marks at the centre of each overlap band shared with a
//     printed neighbour, at the same pattern positions on both pages;
//   - the legend and bill of materials follow on pages of their own.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "export/bom.h"
#include "design/cuttability.h"
#include "design/pieces.h"

namespace glassgen {

struct PatternDoc {
  const Layout* layout = nullptr;
  const PieceSet* set = nullptr;
  const CutReport* report = nullptr;
  const Bom* bom = nullptr;
  std::vector<std::string> codes;  // per piece
  std::vector<uint32_t> colors;    // per piece, sRGB
  const std::vector<std::vector<Vec2>>* arrows = nullptr;  // per piece, its grain arrow polyline (may be empty)
  std::string name = "Window";
  double heart = 1.6, border_came = 12.7;  // heart: the cartoon's line width (foil: the foil gap)
  bool foil = false;                       // copper foil between pieces (bom.foil)
};

struct Paper {
  const char* name;
  double width, height;  // mm, portrait
};
// "a4" or "letter"; nullptr when unknown.
const Paper* FindPaper(const std::string& name);

constexpr double kPageMargin = 10;   // mm, unprinted edge
constexpr double kPageOverlap = 15;  // mm, shared by neighbouring pages
constexpr double kTestSquare = 50;   // mm, outer edge of the test square's frame
constexpr double kFooter = 58;       // mm, band below the content: square, instructions, page map

// Where labels and marks of a piece go, and how large its text may be
// (shared by every pattern writer).
Vec2 LabelPoint(const Piece& p);
double LabelSize(const PieceCut& c);

// Furniture: what a page shows besides the pattern, in the page frame.
struct Shape {
  enum Kind { kText, kLine, kPolygon, kCircle, kFrame } kind = kText;
  std::vector<Vec2> pts;  // text: anchor; line: polyline; polygon: closed; circle: centre; frame: two corners
  double size = 0;        // text: font size; circle: radius; frame: bar width (inside the corners)
  double stroke = 0;      // line width, 0: none
  uint32_t color = 0;     // stroke, text or frame colour, sRGB
  int64_t fill = -1;      // polygon fill, sRGB; -1: none
  std::string text, id;   // id: an SVG id ("test-square")
  bool bold = false, centred = false;
};

struct PlanPage {
  enum Kind { kTile, kLegend, kWhole } kind = kTile;
  int row = 0, col = 0;    // tile grid position
  Vec2 view0, view1;       // pattern-frame rectangle shown (empty for legend pages)
  Vec2 at;                 // page position of view0; the content is clipped to [at, at + view1 - view0]
  std::vector<Shape> marks;      // registration marks, pattern frame (drawn with the pattern)
  std::vector<Shape> furniture;  // page frame
};

struct PrintPlan {
  double width = 0, height = 0;  // paper, mm
  int rows = 0, cols = 0;        // tile grid (1 x 1 for the 1:1 page)
  int skipped = 0;               // empty tiles left out
  std::vector<PlanPage> pages;
};

// The pattern tiled over `paper` (width, height: the chosen orientation), then the legend pages.
PrintPlan TiledPlan(const PatternDoc& doc, const Paper& paper);
// One page at 1:1 holding the whole pattern, the test square and the legend.
PrintPlan WholePlan(const PatternDoc& doc);

// The bill-of-materials sentence of the legend (NAME.svg and the pages).
std::string BomSentence(const PatternDoc& doc);
// A glass's legend line: code, catalogue name, pieces, area, sheets.
std::string GlassLegendLine(const BomGlass& g);

}  // namespace glassgen
