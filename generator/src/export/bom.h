// Bill of materials: glass area per colour code (from the cut templates),
// came length by kind, solder joints and piece count.
//
// Contract: areas in m^2 (mm^2 inside), lengths in metres.
//   - glass area = sum of the cut templates' areas of that code; the order
//     area multiplies by (1 + waste) (default 0.25: offcuts of convex pieces
//     nested on sheets run 20-30%).
//   - inner H came = PieceSet::lead (interior edges, each once, clipped to
//     the border came's heart line, where they end under the border came).
//   - pieces: those with glass (covered cells, all under lead, are left out).
//   - border came = the outline's perimeter (its outer edge: mitred corners).
//   - 6 ft lengths = ceil(metres / 1.8288) per kind, whole sticks.
//   - solder joints = lead-network vertices (junctions, and where lines meet
//     the border) plus outline corners that turn by more than 15 degrees.
//   - copper foil (--joining foil) instead of inner came: every piece with
//     glass is wrapped once, so foil length = sum of the cut templates'
//     perimeters; ordered in 36 yd rolls with kFoilOverlapMm per piece (the
//     wrap's ends lap) and kFoilWaste. The border came is still came.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "design/pieces.h"
#include "util/json_writer.h"

namespace glassgen {

struct BomGlass {
  std::string code;
  uint32_t color = 0x808080;  // sRGB
  int pieces = 0;
  double area_mm2 = 0;
  // From the glass catalogue (SetGlassCosts): name, price, sheet.
  std::string name;
  double price_m2 = 0;      // 0: no price
  double sheet_w = 0, sheet_h = 0;  // mm; 0: no sheet size
  int sheets = 0;           // sheets to buy (nested, SetGlassCosts)
  double cost = 0;          // sheets * sheet area * price_m2
};

struct Bom {
  std::vector<BomGlass> glass;  // by code, natural order (G2 before G10)
  int pieces = 0;
  double glass_area_mm2 = 0;
  double waste = 0.25;
  double inner_came_face = 0, border_came_face = 0;  // mm
  double inner_came_m = 0, border_came_m = 0;
  int inner_lengths = 0, border_lengths = 0;  // 6 ft sticks
  int joints = 0;
  bool foil = false;  // copper foil between pieces: no inner came
  double foil_m = 0, foil_order_m = 0;
  int foil_rolls = 0;
  // Cost: glass (the sheets bought at catalogue prices) plus labour per piece.
  bool priced = false;  // any glass has a price, or --price-per-piece is given
  double price_per_piece = 0, glass_cost = 0, labour_cost = 0, total_cost = 0;
};

constexpr double kSixFeetM = 1.8288;
// Copper foil: 7/32" is the usual width for 1/8" (3 mm) glass (5/32"-1/2"
// are sold); rolls of 36 yd; the ends of each wrap lap by about 1/4"; 10%
// for foil torn or trimmed at corners.
constexpr double kFoilWidthMm = 5.55625;  // 7/32 in
constexpr double kFoilRollM = 36 * 0.9144;
constexpr double kFoilOverlapMm = 6.35;
constexpr double kFoilWaste = 0.10;

// codes/colors are per piece (PieceSet order).
Bom ComputeBom(const Layout& layout, const PieceSet& set, const std::vector<std::string>& codes,
               const std::vector<uint32_t>& colors, double inner_came_face, double border_came_face, double waste,
               bool foil = false);

// Fills each glass's name, price and sheets (per code, `sheets_of` the
// sheets its pieces need), then the costs: glass = sum of sheets x sheet
// area x price, labour = pieces x price_per_piece, total = both.
struct GlassCostInfo {
  std::string name;
  double price_m2 = 0, sheet_w = 0, sheet_h = 0;
  int sheets = 0;
};
void SetGlassCosts(Bom& bom, const std::function<GlassCostInfo(const std::string& code)>& info, double price_per_piece);

std::string BomToCsv(const Bom& bom);
void WriteBomJson(const Bom& bom, JsonWriter& w);  // NAME.json's "bom" value

// Natural order of colour codes: letters, then the number ("G2" < "G10").
bool CodeLess(const std::string& a, const std::string& b);


}  // namespace glassgen
