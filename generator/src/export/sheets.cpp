// Sheets: nesting per glass and the sheet files (sheets.h).
#include "export/sheets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/format.h"

namespace glassgen {

std::vector<GlassSheets> NestGlasses(const PieceSet& set, const std::vector<std::string>& codes, const WindowGlass& wg,
                                     const std::vector<std::string>& code_order, double spacing) {
  std::vector<GlassSheets> out;
  for (const std::string& code : code_order) {
    GlassSheets g;
    g.code = code;
    const int k = FindGlass(wg.glasses, code);
    if (k < 0) continue;
    const Glass& glass = wg.glasses.glasses[static_cast<size_t>(k)];
    g.name = glass.name, g.sheet_w = glass.sheet_w, g.sheet_h = glass.sheet_h;
    g.grain = HasGrain(glass.type, glass.surface);
    std::vector<NestItem> items;
    for (size_t pi = 0; pi < set.pieces.size(); ++pi) {
      const Piece& p = set.pieces[pi];
      if (p.covered || p.cut.size() < 3 || codes[pi] != code) continue;
      g.pieces.push_back(static_cast<int>(pi));
      items.push_back({p.cut, g.grain, wg.grain[static_cast<size_t>(p.cells[0])]});
    }
    NestOptions no;
    no.sheet_w = g.sheet_w, no.sheet_h = g.sheet_h, no.spacing = spacing;
    g.nest = Nest(items, no);
    out.push_back(std::move(g));
  }
  return out;
}

std::string SheetStem(const std::string& name, const GlassSheets& g, int sheet) {
  return name + "_sheet_" + g.code + "_" + std::to_string(sheet + 1);
}

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// A point of the sheet frame (y up) in SVG (y down).
std::string Pt(Vec2 p, double H) { return Shortest(p.x) + "," + Shortest(H - p.y); }

Vec2 Turn(Vec2 v, double deg) {
  const double a = deg * M_PI / 180, c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace

std::string SheetSvg(const GlassSheets& g, int sheet, const PieceSet& set, const std::vector<std::vector<Vec2>>& arrows,
                     const std::string& name) {
  const double W = g.sheet_w, H = g.sheet_h;
  std::string cut, labels, grain;
  for (size_t k = 0; k < g.pieces.size(); ++k) {
    const Placement& p = g.nest.items[k];
    if (p.sheet != sheet) continue;
    const Piece& piece = set.pieces[static_cast<size_t>(g.pieces[k])];
    cut += "<path id=\"cut-" + std::to_string(piece.number) + "\" d=\"M";
    for (size_t v = 0; v < p.placed.size(); ++v) cut += (v ? " L" : "") + Pt(p.placed[v], H);
    cut += " Z\"/>\n";
    const Vec2 c = Centroid(p.placed);
    labels += "<text x=\"" + Num(c.x) + "\" y=\"" + Num(H - c.y) + "\" font-size=\"4\">" + std::to_string(piece.number) +
              "</text>\n";
    const auto& a = arrows[static_cast<size_t>(g.pieces[k])];
    if (a.size() == 5) {
      std::string d = "M";
      for (size_t v = 0; v < 5; ++v) d += std::string(v == 0 ? "" : v == 2 ? " M" : " L") + Pt(Turn(a[v], p.rotation) + p.offset, H);
      grain += "<path d=\"" + d + "\"/>\n";
    }
  }
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
                  "version=\"1.1\" width=\"" + Shortest(W) + "mm\" height=\"" + Shortest(H) + "mm\" viewBox=\"0 0 " +
                  Shortest(W) + " " + Shortest(H) + "\">\n";
  o += "<title>" + name + ": glass " + g.code + " (" + g.name + "), sheet " + std::to_string(sheet + 1) + " of " +
       std::to_string(g.nest.sheets) + (g.grain ? ", grain along x" : "") + "</title>\n";
  auto layer = [](const std::string& id, const std::string& attrs, const std::string& body) {
    return "<g inkscape:groupmode=\"layer\" id=\"" + id + "\" inkscape:label=\"" + id + "\"" + attrs + ">\n" + body + "</g>\n";
  };
  o += layer("sheet", " fill=\"none\" stroke=\"#808080\" stroke-width=\"0.3\"",
             "<rect x=\"0\" y=\"0\" width=\"" + Shortest(W) + "\" height=\"" + Shortest(H) + "\"/>\n");
  o += layer("cut", " fill=\"none\" stroke=\"#ff0000\" stroke-width=\"0.025\"", cut);
  o += layer("labels", " font-family=\"sans-serif\" text-anchor=\"middle\" fill=\"#000000\"", labels);
  o += layer("grain", " fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"0.35\" stroke-linecap=\"round\"", grain);
  return o + "</svg>\n";
}

std::string SheetDxf(const GlassSheets& g, int sheet, const PieceSet& set, const DxfOptions& options) {
  PieceSet one;
  DxfOptions o = options;
  o.codes.clear();
  for (size_t k = 0; k < g.pieces.size(); ++k) {
    const Placement& p = g.nest.items[k];
    if (p.sheet != sheet) continue;
    Piece piece;
    piece.number = set.pieces[static_cast<size_t>(g.pieces[k])].number;
    piece.cut = p.placed;
    piece.cells = {0};
    one.order.push_back(static_cast<int>(one.pieces.size()));
    one.pieces.push_back(std::move(piece));
    o.codes.push_back(g.code);
  }
  return PatternDxf(one, o);
}

PlanPage SheetOverviewPage(const std::vector<GlassSheets>& sheets, double w, double h, const std::string& name) {
  PlanPage page;
  page.kind = PlanPage::kLegend;
  auto text = [&page](Vec2 at, double size, const std::string& t, bool bold) {
    Shape s;
    s.kind = Shape::kText, s.pts = {at}, s.size = size, s.text = t, s.bold = bold;
    page.furniture.push_back(s);
  };
  auto poly = [&page](Polygon pts, double stroke, uint32_t color) {
    Shape s;
    s.kind = Shape::kPolygon, s.pts = std::move(pts), s.stroke = stroke, s.color = color;
    page.furniture.push_back(s);
  };
  text({10, 16}, 4.2, name + ": glass sheets (nested cut templates)", true);
  // Every sheet as a thumbnail in rows, one scale for all.
  int count = 0;
  double largest = 1;
  for (const GlassSheets& g : sheets) count += g.nest.sheets, largest = std::max({largest, g.sheet_w, g.sheet_h});
  if (count == 0) return page;
  const double area_w = w - 20, area_h = h - 40;
  int cols = 1;
  while (cols < count && (area_w / cols) * std::ceil(static_cast<double>(count) / cols) > area_h * 1.0) ++cols;
  const double cell = std::min(area_w / cols, area_h / std::ceil(static_cast<double>(count) / cols));
  const double scale = (cell - 10) / largest;
  int k = 0;
  for (const GlassSheets& g : sheets)
    for (int s = 0; s < g.nest.sheets; ++s, ++k) {
      const Vec2 at{10 + (k % cols) * cell, 28 + (k / cols) * cell};
      const double sh = g.sheet_h * scale;
      auto P = [&](Vec2 p) { return Vec2{at.x + p.x * scale, at.y + sh - p.y * scale}; };
      poly({P({0, 0}), P({g.sheet_w, 0}), P({g.sheet_w, g.sheet_h}), P({0, g.sheet_h})}, 0.3, 0x808080);
      for (size_t i = 0; i < g.pieces.size(); ++i) {
        if (g.nest.items[i].sheet != s) continue;
        Polygon pts;
        for (Vec2 v : g.nest.items[i].placed) pts.push_back(P(v));
        poly(pts, 0.15, 0xff0000);
      }
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %s: sheet %d/%d%s", g.code.c_str(), g.name.c_str(), s + 1, g.nest.sheets,
                    g.grain ? ", grain along x" : "");
      text({at.x, at.y + sh + 4}, 2.6, buf, false);
    }
  return page;
}

}  // namespace glassgen
