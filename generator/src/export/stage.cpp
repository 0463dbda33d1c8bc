// The cutting-pattern stage (stage.h).
#include "export/stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "export/dxf.h"
#include "export/grain_arrow.h"
#include "export/pdf.h"
#include "export/svg.h"
#include "util/json_writer.h"
#include "util/output_set.h"

namespace glassgen {

namespace {

// Grain arrows of the pieces whose glass has a grain, at their label point.
void AddGrainArrows(const WindowGlass& g, Pattern& p) {
  p.arrows.assign(p.set.pieces.size(), {});
  for (size_t pi = 0; pi < p.set.pieces.size(); ++pi) {
    const Piece& piece = p.set.pieces[pi];
    if (piece.covered || piece.cut.size() < 3) continue;
    const size_t c = static_cast<size_t>(piece.cells[0]);
    const Glass& glass = g.glasses.glasses[static_cast<size_t>(g.glass[c])];
    if (HasGrain(glass.type, glass.surface)) p.arrows[pi] = GrainArrow(piece.cut, LabelPoint(piece), g.grain[c]);
  }
}

// Each glass's catalogue name, price and sheet, and the sheets its nested
// templates take.
void AddGlassCosts(const WindowGlass& g, const PatternOptions& o, Pattern& p) {
  SetGlassCosts(p.bom, [&](const std::string& code) {
    GlassCostInfo info;
    const int k = FindGlass(g.glasses, code);
    if (k < 0) return info;
    const Glass& glass = g.glasses.glasses[static_cast<size_t>(k)];
    info.name = glass.name, info.price_m2 = glass.price_m2, info.sheet_w = glass.sheet_w, info.sheet_h = glass.sheet_h;
    for (const GlassSheets& s : p.sheets)
      if (s.code == code) info.sheets = s.nest.sheets;
    return info;
  }, o.price_per_piece);
}

}  // namespace

Pattern BuildPattern(const Layout& layout, const std::vector<std::string>& cell_codes,
                     const std::vector<uint32_t>& cell_colors, const PatternOptions& o, const WindowGlass* glass) {
  Pattern p;
  p.set = BuildPieces(layout, o.pieces);
  p.report = CheckCuttability(p.set, o.cut);
  // Colour per piece from its first cell; grey "G" without colours.
  p.codes.assign(p.set.pieces.size(), "G");
  p.colors.assign(p.set.pieces.size(), 0x808080u);
  for (size_t pi = 0; pi < p.set.pieces.size(); ++pi) {
    const size_t c = static_cast<size_t>(p.set.pieces[pi].cells[0]);
    if (c < cell_codes.size() && !cell_codes[c].empty()) p.codes[pi] = cell_codes[c];
    if (c < cell_colors.size()) p.colors[pi] = cell_colors[c];
  }
  p.bom = ComputeBom(layout, p.set, p.codes, p.colors, o.came.face, o.pieces.border_came, o.waste_factor, o.came.Foil());
  if (glass) {
    AddGrainArrows(*glass, p);
    // Sheets only from a catalogue (--catalog): it gives their sizes.
    if (glass->glasses.source != "palette") {
      std::vector<std::string> order;
      for (const BomGlass& b : p.bom.glass) order.push_back(b.code);
      p.sheets = NestGlasses(p.set, p.codes, *glass, order, o.cut_spacing);
    }
    AddGlassCosts(*glass, o, p);
  } else {
    p.arrows.assign(p.set.pieces.size(), {});
  }
  return p;
}

int WritePatternFiles(const Layout& layout, const Pattern& p, const PatternOptions& o, PatternFiles files,
                      const std::string& n, OutputSet& out) {
  PatternDoc doc;
  doc.layout = &layout;
  doc.set = &p.set;
  doc.report = &p.report;
  doc.bom = &p.bom;
  doc.codes = p.codes;
  doc.colors = p.colors;
  doc.arrows = &p.arrows;
  doc.name = n;
  // The cartoon draws the gap the shears leave: the heart, or with foil twice its allowance.
  doc.heart = o.came.Foil() ? 2 * o.pieces.joint_allowance : o.pieces.heart;
  doc.foil = o.came.Foil();
  doc.border_came = o.pieces.border_came;
  if (files.svg) out.WriteFile(n + ".svg", PatternSvg(doc));
  if (files.svg || files.bom) out.WriteFile(n + "_bom.csv", BomToCsv(p.bom));
  if (files.dxf) {
    DxfOptions dxf = o.dxf;
    dxf.codes = p.codes;
    // Not the command line: it names --out, and the bytes must not depend on where they go.
    dxf.title = "glassgen " GLASSGEN_VERSION ": " + n + " cutting templates, millimetres";
    out.WriteFile(n + ".dxf", PatternDxf(p.set, dxf));
    for (const GlassSheets& g : p.sheets)
      for (int s = 0; s < g.nest.sheets; ++s) {
        dxf.title = "glassgen " GLASSGEN_VERSION ": " + n + " glass " + g.code + " sheet " + std::to_string(s + 1) +
                    ", millimetres";
        out.WriteFile(SheetStem(n, g, s) + ".dxf", SheetDxf(g, s, p.set, dxf));
      }
  }
  if (files.svg)
    for (const GlassSheets& g : p.sheets)
      for (int s = 0; s < g.nest.sheets; ++s) out.WriteFile(SheetStem(n, g, s) + ".svg", SheetSvg(g, s, p.set, p.arrows, n));
  const Paper* paper = o.print.empty() ? nullptr : FindPaper(o.print);
  int pages = 0;
  if (files.pdf) {
    PrintPlan plan = paper ? TiledPlan(doc, *paper) : WholePlan(doc);
    if (!p.sheets.empty()) plan.pages.push_back(SheetOverviewPage(p.sheets, plan.width, plan.height, n));
    out.WriteFile(n + "_pattern.pdf", PatternPdf(doc, plan, out.FinalPath(n + "_pattern.pdf")));
    pages = paper ? static_cast<int>(plan.pages.size()) : 0;
  }
  // The page SVGs unless the PDF alone was asked for.
  if (!paper || (files.pdf && !files.svg)) return pages;
  auto svg_pages = PrintPages(doc, *paper);
  for (size_t k = 0; k < svg_pages.size(); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "_page_%02zu.svg", k + 1);
    out.WriteFile(n + buf, svg_pages[k]);
  }
  return static_cast<int>(svg_pages.size());
}

void WriteCuttabilityJson(const Pattern& p, const PatternOptions& o, JsonWriter& w) {
  const CutReport& report = p.report;
  const PieceSet& set = p.set;
  w.Raw("{").Key("min_piece_mm2", false).Number(o.cut.min_piece).Key("min_width_mm").Number(o.cut.min_width);
  w.Key("min_angle_deg").Number(o.cut.min_angle).Key("min_edge_mm").Number(o.cut.min_edge);
  w.Key("small").Int(report.small).Key("narrow").Int(report.narrow).Key("acute").Int(report.acute);
  w.Key("short_edges").Int(static_cast<int64_t>(report.short_edges.size()));
  w.Key("hinges").Int(static_cast<int64_t>(report.hinges.size()));
  if (report.curved) {
    w.Key("min_inside_radius_mm").Number(o.cut.min_inside_radius).Key("max_curve_depth").Number(o.cut.max_curve_depth);
    w.Key("tight_curves").Int(report.tight).Key("deep_curves").Int(report.deep).Key("necks").Int(report.necks);
  }
  w.Key("neighbor_steps").Int(set.neighbor_steps).Key("steps").Int(static_cast<int64_t>(set.order.size()) - 1);
  w.Key("changes").Raw("[");
  for (size_t k = 0; k < set.changes.size(); ++k) {
    if (k) w.Raw(", ");
    w.String(set.changes[k]);
  }
  w.Raw("]}");
}

void WritePieceFields(const Pattern& pattern, int id, JsonWriter& w) {
  const int pi = pattern.set.piece_of_cell[static_cast<size_t>(id)];
  const Piece& p = pattern.set.pieces[static_cast<size_t>(pi)];
  w.Key("piece").Int(p.number);
  if (p.cells[0] == id) {
    w.Key("cut").Raw("[");
    for (size_t k = 0; k < p.cut.size(); ++k) {
      if (k) w.Raw(", ");
      w.Point(p.cut[k].x, p.cut[k].y);
    }
    w.Raw("]");
    // Curved: the bulge of each template edge (cut[k] -> cut[k + 1]).
    if (!p.cut_bulges.empty()) {
      w.Key("cut_bulges").Raw("[");
      for (size_t k = 0; k < p.cut_bulges.size(); ++k) {
        if (k) w.Raw(", ");
        w.Number(p.cut_bulges[k]);
      }
      w.Raw("]");
    }
  }
  w.Key("cut_flags").String(CutFlagNames(pattern.report.pieces[static_cast<size_t>(pi)].flags));
}

std::vector<std::string> PatternSummary(const Pattern& p, const PatternOptions& o, int pages) {
  const PieceSet& set = p.set;
  std::vector<std::string> s;
  char buf[160];
  const int steps = std::max<int>(1, static_cast<int>(set.order.size()) - 1);
  std::snprintf(buf, sizeof buf, "%zu pieces (%zu cells all under lead; %.0f%% of numbering steps to a neighbour)",
                set.order.size(), set.pieces.size() - set.order.size(),
                set.order.size() > 1 ? 100.0 * set.neighbor_steps / steps : 100.0);
  s.push_back(buf);
  s.push_back(p.report.Summary());
  if (!set.changes.empty()) s.push_back("--fix-small merged " + std::to_string(set.changes.size()) + " pieces");
  if (pages) s.push_back(std::to_string(pages) + " " + o.print + " pages");
  return s;
}

}  // namespace glassgen
