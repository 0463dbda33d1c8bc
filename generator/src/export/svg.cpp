#include "export/svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "color/palette.h"
#include "util/format.h"

namespace glassgen {
namespace {

// ---- Number formatting (util/format.h): coordinates shortest, never "-0";
// label positions and sizes to 3 decimals.
std::string Exact(double v) { return Shortest(v == 0 ? 0.0 : v); }
std::string Fix(double v, int digits = 3) { return TrimmedFixed(v, digits); }
std::string Escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// ---- Layout of the sheet
struct Sheet {
  double W, H;          // window bounding box, mm
  double width, height; // canvas (window + legend)
  int legend_cols = 1, legend_rows = 0;
};
constexpr double kLegendRow = 7, kLegendCol = 95, kLegendHead = 26;  // a column holds "CODE name: N pcs, A m2, S sheets"

Sheet MakeSheet(const PatternDoc& d) {
  Sheet s;
  s.W = d.layout->outline.width, s.H = d.layout->outline.height;
  s.width = std::max(s.W, kLegendCol + 10);
  s.legend_cols = std::max(1, static_cast<int>((s.width - 10) / kLegendCol));
  const int n = static_cast<int>(d.bom->glass.size());
  s.legend_rows = (n + s.legend_cols - 1) / s.legend_cols;
  s.height = s.H + kLegendHead + kLegendRow * s.legend_rows + 6;
  return s;
}

struct Flip {
  double H;
  std::string P(Vec2 p, bool exact = false) const {
    return exact ? Exact(p.x) + "," + Exact(H - p.y) : Fix(p.x) + "," + Fix(H - p.y);
  }
};

std::string PathD(const Polygon& poly, const Flip& f, bool exact) {
  std::string d;
  for (size_t k = 0; k < poly.size(); ++k) d += (k ? " L" : "M") + f.P(poly[k], exact);
  return d + " Z";
}

// SVG's arc command for one arc. SVG's y points down, so a counter-clockwise
// arc (positive bulge) runs through decreasing SVG angles: sweep-flag 0.
// Bulges stay within a half circle (large-arc 0).
std::string ArcTo(const Arc& a, const Flip& f, bool exact) {
  if (a.bulge == 0) return " L" + f.P(a.b, exact);
  const double r = ArcRadius(a);
  const std::string rs = exact ? Exact(r) : Fix(r, 4);
  return " A" + rs + "," + rs + " 0 0 " + (a.bulge > 0 ? "0 " : "1 ") + f.P(a.b, exact);
}

std::string PathD(const ArcRing& ring, const Flip& f, bool exact) {
  std::string d = "M" + f.P(ring.points[0], exact);
  for (size_t k = 0; k < ring.size(); ++k) {
    if (k + 1 == ring.size() && ring.bulges[k] == 0) break;  // Z draws the last segment
    d += ArcTo(ring.arc(k), f, exact);
  }
  return d + " Z";
}

// Elements of one layer with their boxes (SVG coordinates), so print pages
// carry only what they show.
struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  Box& Grow(double x, double y, double r = 0) {
    x0 = std::min(x0, x - r), y0 = std::min(y0, y - r), x1 = std::max(x1, x + r), y1 = std::max(y1, y + r);
    return *this;
  }
  bool Meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};
struct Body {
  std::vector<std::pair<Box, std::string>> items;
  void Add(const Box& box, std::string text) { items.push_back({box, std::move(text)}); }
  std::string All() const {
    std::string s;
    for (const auto& it : items) s += it.second;
    return s;
  }
  std::string In(const Box& view) const {
    std::string s;
    for (const auto& it : items)
      if (it.first.Meets(view)) s += it.second;
    return s;
  }
};
struct Bodies {
  Body colours, cartoon, cut, labels, grain, legend, warnings;
};

// Boxes in SVG coordinates (y down from the window's top at s.H).
Box BoxOf(const Polygon& poly, double H, double r) {
  Box bx;
  for (Vec2 v : poly) bx.Grow(v.x, H - v.y, r);
  return bx;
}

Box BoxOf(const ArcRing& ring, double H, double r) { return BoxOf(SampleRing(ring, 0.05), H, r); }

Box TextBox(double x, double y, double fs, size_t chars) {
  const double half = 0.4 * fs * static_cast<double>(chars);
  Box bx;
  return bx.Grow(x - half, y - fs).Grow(x + half, y + 0.3 * fs);
}

// Every cell of a piece, in the piece's colour.
void AddColours(const PatternDoc& d, const Sheet& s, Body& out) {
  const Flip f{s.H};
  for (size_t pi = 0; pi < d.set->pieces.size(); ++pi)
    for (int c : d.set->pieces[pi].cells) {
      if (d.layout->subdivision.curved()) {
        const ArcRing ring = d.layout->subdivision.cell(c).Ring();
        out.Add(BoxOf(ring, s.H, 0), "<path fill=\"" + HexColor(d.colors[pi]) + "\" d=\"" + PathD(ring, f, false) + "\"/>\n");
        continue;
      }
      const Polygon poly = d.layout->subdivision.cell(c).polygon();
      out.Add(BoxOf(poly, s.H, 0), "<path fill=\"" + HexColor(d.colors[pi]) + "\" d=\"" + PathD(poly, f, false) + "\"/>\n");
    }
}

// One element per lead edge (style on the layer), the border heart line and the outer edge.
void AddCartoon(const PatternDoc& d, const Sheet& s, Body& out) {
  const Flip f{s.H};
  for (const LeadEdge& l : d.set->lead) {
    if (l.bulges.empty()) {
      out.Add(BoxOf({l.a, l.b}, s.H, d.heart), "<path d=\"M" + f.P(l.a) + " L" + f.P(l.b) + "\"/>\n");
      continue;
    }
    std::string path = "M" + f.P(l.a);
    Polygon pts{l.a};
    for (const Arc& a : LeadArcs(l)) path += ArcTo(a, f, false), SampleArc(a, 0.05, pts);
    out.Add(BoxOf(pts, s.H, d.heart), "<path d=\"" + path + "\"/>\n");
  }
  Box everything;
  everything.Grow(0, 0).Grow(s.width, s.height);
  out.Add(everything, "<path stroke-linejoin=\"round\" d=\"" + PathD(d.set->inner_outline, f, false) + "\"/>\n");
  out.Add(everything, "<path stroke-width=\"0.25\" d=\"" + PathD(d.layout->outline.polygon, f, false) + "\"/>\n");
}

void AddCuts(const PatternDoc& d, const Sheet& s, Body& out) {
  const Flip f{s.H};
  for (int pi : d.set->order) {
    const Piece& p = d.set->pieces[static_cast<size_t>(pi)];
    if (p.cut.size() < 3) continue;
    if (!p.cut_bulges.empty()) {
      const ArcRing ring = CutRing(p);
      out.Add(BoxOf(ring, s.H, 0.1), "<path id=\"cut-" + std::to_string(p.number) + "\" d=\"" + PathD(ring, f, true) + "\"/>\n");
      continue;
    }
    out.Add(BoxOf(p.cut, s.H, 0.1), "<path id=\"cut-" + std::to_string(p.number) + "\" d=\"" + PathD(p.cut, f, true) + "\"/>\n");
  }
}

void AddLabels(const PatternDoc& d, const Sheet& s, Body& out) {
  for (size_t pi = 0; pi < d.set->pieces.size(); ++pi) {
    const Piece& p = d.set->pieces[pi];
    if (p.covered) continue;
    const double fs = LabelSize(d.report->pieces[pi]);
    const Vec2 at = LabelPoint(p);
    const std::string num = std::to_string(p.number);
    Box bx = TextBox(at.x, s.H - at.y, fs, std::max(num.size(), d.codes[pi].size()));
    bx.Grow(at.x, s.H - at.y + 1.2 * fs);
    out.Add(bx, "<text x=\"" + Fix(at.x) + "\" y=\"" + Fix(s.H - at.y - 0.05 * fs) + "\" font-size=\"" + Fix(fs, 2) +
                    "\" font-weight=\"bold\">" + num + "</text><text x=\"" + Fix(at.x) + "\" y=\"" +
                    Fix(s.H - at.y + 0.85 * fs) + "\" font-size=\"" + Fix(0.75 * fs, 2) + "\">" + Escape(d.codes[pi]) +
                    "</text>\n");
  }
}

// One arrow per piece whose glass has a grain (tail, tip, wings).
void AddGrain(const PatternDoc& d, const Sheet& s, Body& out) {
  if (!d.arrows) return;
  const Flip f{s.H};
  for (size_t pi = 0; pi < d.arrows->size(); ++pi) {
    const auto& a = (*d.arrows)[pi];
    if (a.size() != 5) continue;
    out.Add(BoxOf(a, s.H, 0.3), "<path id=\"grain-" + std::to_string(d.set->pieces[pi].number) + "\" d=\"M" + f.P(a[0], true) +
                                    " L" + f.P(a[1], true) + " M" + f.P(a[2], true) + " L" + f.P(a[3], true) + " L" +
                                    f.P(a[4], true) + "\"/>\n");
  }
}

// Title, the BOM sentence, the cuttability summary, then one swatch per glass.
void AddLegend(const PatternDoc& d, const Sheet& s, Body& out) {
  const double y = s.H + 8;
  Box head;
  head.Grow(0, s.H).Grow(s.width, s.height);
  out.Add(head, "<text x=\"5\" y=\"" + Fix(y) + "\" font-size=\"4\" font-weight=\"bold\">" + Escape(d.name) +
                    " cutting pattern, 1:1 (millimetres)</text>\n");
  out.Add(head, "<text x=\"5\" y=\"" + Fix(y + 6) + "\" font-size=\"2.8\">" + Escape(BomSentence(d)) + "</text>\n");
  out.Add(head, "<text x=\"5\" y=\"" + Fix(y + 11) + "\" font-size=\"2.8\">" + Escape(d.report->Summary()) +
                    (d.foil ? "; foil gap " : "; heart ") + Fix(d.heart) + " mm, border came " + Fix(d.border_came) +
                    " mm</text>\n");
  const double y0 = s.H + kLegendHead - 4;
  const int rows = std::max(1, s.legend_rows);
  char buf[400];
  for (size_t k = 0; k < d.bom->glass.size(); ++k) {
    const BomGlass& g = d.bom->glass[k];
    const double x = 5 + static_cast<int>(k) / rows * kLegendCol, yy = y0 + static_cast<int>(k) % rows * kLegendRow;
    std::snprintf(buf, sizeof buf, "%s", GlassLegendLine(g).c_str());
    Box bx;
    bx.Grow(x, yy).Grow(x + kLegendCol, yy + kLegendRow);
    out.Add(bx, "<rect x=\"" + Fix(x) + "\" y=\"" + Fix(yy) + "\" width=\"8\" height=\"5\" fill=\"" + HexColor(g.color) +
                    "\" stroke=\"#000000\" stroke-width=\"0.2\"/><text x=\"" + Fix(x + 10) + "\" y=\"" + Fix(yy + 4) +
                    "\" font-size=\"3.2\">" + Escape(buf) + "</text>\n");
  }
}

// Flagged pieces (circled, named), short lead edges, hinges.
void AddWarnings(const PatternDoc& d, const Sheet& s, Body& out) {
  const PieceSet& set = *d.set;
  for (size_t pi = 0; pi < set.pieces.size(); ++pi) {
    const PieceCut& c = d.report->pieces[pi];
    const unsigned flags = c.flags & ~static_cast<unsigned>(kCutShortEdge);
    if (!flags || set.pieces[pi].covered) continue;
    const Vec2 at = LabelPoint(set.pieces[pi]);
    const double r = std::clamp(c.width * 0.45, 2.0, 12.0);
    const std::string names = CutFlagNames(flags);
    const Box bx = TextBox(at.x, s.H - at.y - r - 0.6, 2, names.size()).Grow(at.x, s.H - at.y, r + 1);
    out.Add(bx, "<circle cx=\"" + Fix(at.x) + "\" cy=\"" + Fix(s.H - at.y) + "\" r=\"" + Fix(r) +
                    "\" fill=\"none\" stroke=\"#ff8c00\" stroke-width=\"0.6\"><title>piece " +
                    std::to_string(set.pieces[pi].number) + ": " + names + "</title></circle><text x=\"" + Fix(at.x) +
                    "\" y=\"" + Fix(s.H - at.y - r - 0.6) + "\" font-size=\"2\" fill=\"#ff8c00\">" + names + "</text>\n");
  }
  for (int e : d.report->short_edges) {
    const LeadEdge& l = set.lead[static_cast<size_t>(e)];
    const Vec2 m = 0.5 * (l.a + l.b);
    Box bx;
    bx.Grow(m.x, s.H - m.y, 4);
    out.Add(bx, "<circle cx=\"" + Fix(m.x) + "\" cy=\"" + Fix(s.H - m.y) +
                    "\" r=\"3\" fill=\"none\" stroke=\"#c000c0\" stroke-width=\"0.6\"><title>short lead edge " +
                    Fix(LeadLength(l), 2) + " mm (near-crossing)</title></circle>\n");
  }
  const Flip f{s.H};
  for (const Hinge& h : d.report->hinges)
    out.Add(BoxOf({h.a, h.b}, s.H, 1),
            "<path fill=\"none\" stroke=\"#c000c0\" stroke-width=\"1\" stroke-dasharray=\"6 4\" d=\"M" + f.P(h.a) + " L" +
                f.P(h.b) + "\"><title>hinge: straight lead from border to border</title></path>\n");
}

Bodies MakeBodies(const PatternDoc& d, const Sheet& s) {
  Bodies b;
  AddColours(d, s, b.colours);
  AddCartoon(d, s, b.cartoon);
  AddCuts(d, s, b.cut);
  AddLabels(d, s, b.labels);
  AddGrain(d, s, b.grain);
  AddLegend(d, s, b.legend);
  AddWarnings(d, s, b.warnings);
  return b;
}

const char* kHead =
    "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
    "<svg xmlns=\"http://www.w3.org/2000/svg\" "
    "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
    "xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\" version=\"1.1\" ";
// Tells Inkscape the document is in millimetres.
const char* kNamedView = "<sodipodi:namedview id=\"namedview\" inkscape:document-units=\"mm\"/>\n";

std::string Layer(const std::string& id, const std::string& label, const std::string& attrs, const std::string& body) {
  return "<g inkscape:groupmode=\"layer\" id=\"" + id + "\" inkscape:label=\"" + label + "\"" + attrs + ">\n" +
         body + "</g>\n";
}

std::string kCartoonStyle(const PatternDoc& d) {
  return " fill=\"none\" stroke=\"#000000\" stroke-width=\"" + Fix(d.heart) + "\" stroke-linecap=\"round\"";
}
const char* kCutStyle = " fill=\"none\" stroke=\"#ff0000\" stroke-width=\"0.025\"";
const char* kTextStyle = " font-family=\"sans-serif\" text-anchor=\"middle\" fill=\"#000000\"";
const char* kLegendStyle = " font-family=\"sans-serif\" fill=\"#000000\"";
const char* kGrainStyle = " fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"0.35\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";

}  // namespace

std::string PatternSvg(const PatternDoc& d) {
  const Sheet s = MakeSheet(d);
  const Bodies b = MakeBodies(d, s);
  std::string o = kHead;
  o += "width=\"" + Fix(s.width, 4) + "mm\" height=\"" + Fix(s.height, 4) + "mm\" viewBox=\"0 0 " + Fix(s.width, 4) +
       " " + Fix(s.height, 4) + "\">\n";
  o += kNamedView;
  o += "<title>" + Escape(d.name) + " cutting pattern (glassgen " GLASSGEN_VERSION ")</title>\n";
  o += Layer("colours", "colours", " shape-rendering=\"crispEdges\"", b.colours.All());
  o += Layer("cartoon", "cartoon", kCartoonStyle(d), b.cartoon.All());
  o += Layer("cut", "cut", kCutStyle, b.cut.All());
  o += Layer("labels", "labels", kTextStyle, b.labels.All());
  o += Layer("grain", "grain", kGrainStyle, b.grain.All());
  o += Layer("legend", "legend", kLegendStyle, b.legend.All());
  o += Layer("warnings", "warnings", kTextStyle, b.warnings.All());
  o += "</svg>\n";
  return o;
}

namespace {

std::string ShapeSvg(const Shape& s) {
  const std::string stroke =
      s.stroke > 0 ? " stroke=\"" + HexColor(s.color) + "\" stroke-width=\"" + Fix(s.stroke) + "\"" : std::string();
  auto points = [&](bool close) {
    std::string d;
    for (size_t k = 0; k < s.pts.size(); ++k) d += (k ? " L" : "M") + Fix(s.pts[k].x) + "," + Fix(s.pts[k].y);
    return d + (close ? " Z" : "");
  };
  switch (s.kind) {
    case Shape::kText:
      return "<text x=\"" + Fix(s.pts[0].x) + "\" y=\"" + Fix(s.pts[0].y) + "\" font-size=\"" + Fix(s.size, 2) + "\"" +
             (s.bold ? " font-weight=\"bold\"" : "") + (s.centred ? " text-anchor=\"middle\"" : "") + " fill=\"" +
             HexColor(s.color) + "\">" + Escape(s.text) + "</text>\n";
    case Shape::kLine: return "<path fill=\"none\"" + stroke + " d=\"" + points(false) + "\"/>\n";
    case Shape::kPolygon:
      return "<path fill=\"" + (s.fill >= 0 ? HexColor(static_cast<uint32_t>(s.fill)) : std::string("none")) + "\"" + stroke +
             " d=\"" + points(true) + "\"/>\n";
    case Shape::kCircle:
      return "<circle cx=\"" + Fix(s.pts[0].x) + "\" cy=\"" + Fix(s.pts[0].y) + "\" r=\"" + Fix(s.size) +
             "\" fill=\"none\"" + stroke + "/>\n";
    case Shape::kFrame: {
      // Outer edge exactly at the corners: an even-odd ring, not a centred stroke.
      const Vec2 a = s.pts[0], b = s.pts[1];
      const double w = s.size;
      auto rect = [](Vec2 p, Vec2 q) {
        return "M" + Fix(p.x) + "," + Fix(p.y) + " H" + Fix(q.x) + " V" + Fix(q.y) + " H" + Fix(p.x) + " Z";
      };
      return "<path id=\"" + s.id + "\" fill=\"" + HexColor(s.color) + "\" fill-rule=\"evenodd\" d=\"" + rect(a, b) + " " +
             rect({a.x + w, a.y + w}, {b.x - w, b.y - w}) + "\"/>\n";
    }
  }
  return "";
}

std::string ShapesSvg(const std::vector<Shape>& shapes) {
  std::string o;
  for (const Shape& s : shapes) o += ShapeSvg(s);
  return o;
}

}  // namespace

std::vector<std::string> PrintPages(const PatternDoc& d, const Paper& paper) {
  const Sheet s = MakeSheet(d);
  const Bodies b = MakeBodies(d, s);
  const PrintPlan plan = TiledPlan(d, paper);
  std::vector<std::string> pages;
  for (const PlanPage& p : plan.pages) {
    std::string o = kHead;
    o += "width=\"" + Fix(plan.width, 4) + "mm\" height=\"" + Fix(plan.height, 4) + "mm\" viewBox=\"0 0 " +
         Fix(plan.width, 4) + " " + Fix(plan.height, 4) + "\">\n";
    o += kNamedView;
    if (p.kind != PlanPage::kLegend) {
      const Vec2 size = p.view1 - p.view0;
      o += "<defs><clipPath id=\"area\"><rect x=\"" + Fix(p.at.x) + "\" y=\"" + Fix(p.at.y) + "\" width=\"" +
           Fix(size.x) + "\" height=\"" + Fix(size.y) + "\"/></clipPath></defs>\n";
      const std::string shift = "<g transform=\"translate(" + Fix(p.at.x - p.view0.x, 4) + "," +
                                Fix(p.at.y - p.view0.y, 4) + ")\">\n";
      auto clipped = [&](const std::string& body) { return shift + body + "</g>\n"; };
      const std::string clip = " clip-path=\"url(#area)\"";
      Box view;
      view.Grow(p.view0.x, p.view0.y).Grow(p.view1.x, p.view1.y);
      o += Layer("cartoon", "cartoon", clip + kCartoonStyle(d), clipped(b.cartoon.In(view)));
      o += Layer("cut", "cut", clip + kCutStyle, clipped(b.cut.In(view)));
      o += Layer("labels", "labels", clip + kTextStyle, clipped(b.labels.In(view)));
      o += Layer("grain", "grain", clip + kGrainStyle, clipped(b.grain.In(view)));
      o += Layer("warnings", "warnings", clip + kTextStyle, clipped(b.warnings.In(view)));
      o += Layer("registration", "registration", clip, clipped(ShapesSvg(p.marks)));
    }
    o += Layer("page", "page", " font-family=\"sans-serif\"", ShapesSvg(p.furniture));
    o += "</svg>\n";
    pages.push_back(std::move(o));
  }
  return pages;
}

}  // namespace glassgen
