// Sheets: each glass's cut templates nested on its sheets (nest/nest.h),
// and the files made of them: NAME_sheet_CODE_N.svg and .dxf (one per
// sheet, for shops that cut from them) and the PDF's sheet overview page.
//
// Sheet frame: millimetres, origin at the sheet's lower-left corner, y up,
// the sheet's grain (for glasses with one) along +x.
#pragma once
#include <string>
#include <vector>

#include "design/pieces.h"
#include "export/dxf.h"
#include "export/print_plan.h"
#include "glass/glass.h"
#include "nest/nest.h"

namespace glassgen {

struct GlassSheets {
  std::string code, name;
  double sheet_w = 0, sheet_h = 0;  // mm
  bool grain = false;
  std::vector<int> pieces;  // piece indices (PieceSet order) of this glass
  NestResult nest;          // per entry of `pieces`
};

// Per glass code in the bill's order: its pieces (with glass) nested on its
// catalogue sheets with `spacing` mm between templates.
std::vector<GlassSheets> NestGlasses(const PieceSet& set, const std::vector<std::string>& codes, const WindowGlass& glass,
                                     const std::vector<std::string>& code_order, double spacing);

// One sheet as an SVG (Inkscape layers sheet, cut, labels, grain) and as a
// DXF of its templates.
std::string SheetSvg(const GlassSheets& g, int sheet, const PieceSet& set, const std::vector<std::vector<Vec2>>& arrows,
                     const std::string& name);
std::string SheetDxf(const GlassSheets& g, int sheet, const PieceSet& set, const DxfOptions& options);
// The file stem of a sheet: NAME_sheet_CODE_N (N from 1).
std::string SheetStem(const std::string& name, const GlassSheets& g, int sheet);

// A page of the PDF (paper w x h mm) that shows every glass's sheets with
// their templates, scaled to fit.
PlanPage SheetOverviewPage(const std::vector<GlassSheets>& sheets, double w, double h, const std::string& name);

}  // namespace glassgen
