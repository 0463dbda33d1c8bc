// The print plan (print_plan.h).
#include "export/print_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/error.h"

namespace glassgen {
namespace {

constexpr uint32_t kBlack = 0x000000, kSquareBlue = 0x0000ff, kMarkGreen = 0x008000, kGrey = 0x808080;
constexpr double kBleed = 1;           // mm of pattern shown beyond its box, so the outer edge's stroke is whole
constexpr double kMinWholeWidth = 150; // mm, the 1:1 page's content is at least this wide (instructions, legend)
constexpr double kLineStep = 5, kGlassStep = 7, kGlassCol = 95, kTextSize = 3.2;

Polygon RectPoly(Vec2 a, Vec2 b) { return {a, {b.x, a.y}, b, {a.x, b.y}}; }

Shape Text(Vec2 at, double size, std::string text, bool bold = false, bool centred = false, uint32_t color = kBlack) {
  Shape s;
  s.kind = Shape::kText, s.pts = {at}, s.size = size, s.text = std::move(text), s.bold = bold, s.centred = centred;
  s.color = color;
  return s;
}
Shape Poly(Polygon pts, double stroke, uint32_t color, int64_t fill = -1) {
  Shape s;
  s.kind = Shape::kPolygon, s.pts = std::move(pts), s.stroke = stroke, s.color = color, s.fill = fill;
  return s;
}
Shape Line(Vec2 a, Vec2 b, double stroke, uint32_t color) {
  Shape s;
  s.kind = Shape::kLine, s.pts = {a, b}, s.stroke = stroke, s.color = color;
  return s;
}

// ---- Does a tile show any cut line? Segment-rectangle test (Liang-Barsky).
bool SegmentMeetsRect(Vec2 a, Vec2 b, Vec2 r0, Vec2 r1) {
  double t0 = 0, t1 = 1;
  const double d[2] = {b.x - a.x, b.y - a.y}, p0[2] = {a.x, a.y}, lo[2] = {r0.x, r0.y}, hi[2] = {r1.x, r1.y};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (p0[k] < lo[k] || p0[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - p0[k]) / d[k], tb = (hi[k] - p0[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}
// A cut outline crosses or lies in the rectangle (a rectangle strictly inside
// one template shows no line, and is rightly empty).
bool TileMeetsCut(const PatternDoc& d, Vec2 v0, Vec2 v1) {
  const double H = d.layout->outline.height;
  for (const Piece& p : d.set->pieces) {
    // Curved templates by their chords within 0.05 mm of the arcs.
    const Polygon cut = p.cut_bulges.empty() ? p.cut : SampleRing(CutRing(p), 0.05);
    for (size_t k = 0; k < cut.size(); ++k) {
      const Vec2 a = cut[k], b = cut[(k + 1) % cut.size()];
      if (SegmentMeetsRect({a.x, H - a.y}, {b.x, H - b.y}, v0, v1)) return true;
    }
  }
  return false;
}

// ---- The legend: its text, then its placement on one or more boxes.
struct LegendText {
  std::vector<std::pair<std::string, bool>> lines;  // text, bold
  std::vector<std::pair<std::string, uint32_t>> glass;
};

// Greedy word wrap at a conservative 0.6 em per character (sans-serif).
std::vector<std::string> Wrap(const std::string& text, double width, double size) {
  const size_t chars = std::max<size_t>(10, static_cast<size_t>(width / (0.6 * size)));
  std::vector<std::string> out;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > chars) out.push_back(line), line.clear();
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : text) {
    if (c == ' ') flush_word();
    else word += c;
  }
  flush_word();
  if (!line.empty()) out.push_back(line);
  return out;
}

LegendText MakeLegendText(const PatternDoc& d, double width) {
  LegendText t;
  t.lines.push_back({d.name + ": legend and bill of materials", true});
  std::vector<std::string> parts;
  const std::string sentence = BomSentence(d) + "; " + d.report->Summary();
  for (size_t a = 0; a <= sentence.size();) {
    size_t b = sentence.find("; ", a);
    if (b == std::string::npos) b = sentence.size();
    parts.push_back(sentence.substr(a, b - a));
    a = b + 2;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %g mm, border came %g mm", d.foil ? "foil gap" : "heart", d.heart, d.border_came);
  parts.push_back(buf);
  for (const std::string& p : parts)
    for (auto& l : Wrap(p, width, kTextSize)) t.lines.push_back({l, false});
  for (const BomGlass& g : d.bom->glass) t.glass.push_back({GlassLegendLine(g), g.color});
  return t;
}

struct LegendCursor {
  size_t line = 0, glass = 0;
  bool Done(const LegendText& t) const { return line >= t.lines.size() && glass >= t.glass.size(); }
};

// Places what fits of the legend from `cur` on into the box at `at`; returns the height used.
double PlaceLegend(const LegendText& t, Vec2 at, double w, double h, LegendCursor& cur, std::vector<Shape>& out) {
  double y = 0;
  for (; cur.line < t.lines.size() && y + kLineStep <= h; ++cur.line, y += kLineStep) {
    const auto& [text, bold] = t.lines[cur.line];
    out.push_back(Text({at.x, at.y + y + 4}, bold ? 4.2 : kTextSize, text, bold));
  }
  if (cur.line < t.lines.size() || cur.glass >= t.glass.size()) return y;
  if (y > 0) y += 3;
  const int cols = std::max(1, static_cast<int>(w / kGlassCol));
  const int rows_fit = static_cast<int>((h - y) / kGlassStep);
  if (rows_fit <= 0) return y;
  const size_t left = t.glass.size() - cur.glass;
  const int rows = static_cast<int>(std::min<size_t>(static_cast<size_t>(rows_fit), (left + cols - 1) / cols));
  for (int k = 0; k < rows * cols && cur.glass < t.glass.size(); ++k, ++cur.glass) {
    const Vec2 p{at.x + (k / rows) * kGlassCol, at.y + y + (k % rows) * kGlassStep};
    out.push_back(Poly(RectPoly(p, {p.x + 8, p.y + 5}), 0.2, kBlack, t.glass[cur.glass].second));
    out.push_back(Text({p.x + 10, p.y + 4}, kTextSize, t.glass[cur.glass].first));
  }
  return y + rows * kGlassStep;
}

// ---- Footer: the test square and how to use it.
void AddTestSquare(Vec2 at, Vec2 text, std::vector<Shape>& out) {
  Shape s;
  s.kind = Shape::kFrame, s.pts = {at, {at.x + kTestSquare, at.y + kTestSquare}}, s.size = 0.5;
  s.color = kSquareBlue, s.id = "test-square";
  out.push_back(s);
  out.push_back(Text({text.x, text.y + 5}, 3.2, "50 mm test square", true));
  const char* lines[] = {"Print at actual size", "(100 %, not fit to page).", "The blue frame must",
                         "measure 50 mm outside,", "both ways."};
  double y = text.y + 11;
  for (const char* l : lines) out.push_back(Text({text.x, y}, 2.8, l)), y += 4;
}

// The paper in one orientation, with the footer as a band below the content
// area or as a column to its right.
struct Sheet {
  double w = 0, h = 0;
  bool column = false;
  Vec2 Area() const {
    return column ? Vec2{w - 2 * kPageMargin - kFooter, h - 2 * kPageMargin} : Vec2{w - 2 * kPageMargin, h - 2 * kPageMargin - kFooter};
  }
  Vec2 Square() const {
    return column ? Vec2{w - kPageMargin - kFooter + 4, kPageMargin} : Vec2{kPageMargin, h - kPageMargin - kFooter + 4};
  }
  Vec2 TextAt() const { return column ? Square() + Vec2{0, kTestSquare + 4} : Square() + Vec2{kTestSquare + 4, 0}; }
  Vec2 Map0() const { return column ? Square() + Vec2{0, kTestSquare + 40} : Square() + Vec2{kTestSquare + 50, 0}; }
  Vec2 Map1() const { return column ? Vec2{w - kPageMargin, h - kPageMargin} : Vec2{w - kPageMargin, h - kPageMargin - 2}; }
  void AddFooter(std::vector<Shape>& out) const { AddTestSquare(Square(), TextAt(), out); }
};

// Registration mark: a circle and a cross at pattern position p.
void AddMark(Vec2 page_p, std::vector<Shape>& out) {
  Shape c;
  c.kind = Shape::kCircle, c.pts = {page_p}, c.size = 3, c.stroke = 0.2, c.color = kMarkGreen;
  out.push_back(c);
  out.push_back(Line({page_p.x - 6, page_p.y}, {page_p.x + 6, page_p.y}, 0.2, kMarkGreen));
  out.push_back(Line({page_p.x, page_p.y - 6}, {page_p.x, page_p.y + 6}, 0.2, kMarkGreen));
}

struct Grid {
  double area_w, area_h, sx, sy;
  int rows, cols;
  std::vector<int> page;  // per tile, row-major: page index or -1 when skipped
  Vec2 View0(int r, int c) const { return {c * sx - kBleed, r * sy - kBleed}; }
  bool Printed(int r, int c) const { return r >= 0 && c >= 0 && r < rows && c < cols && page[r * cols + c] >= 0; }
};

// The page map: the outline and every printed tile, this one filled.
void AddMap(const PatternDoc& d, const Grid& g, int here, Vec2 b0, Vec2 b1, std::vector<Shape>& out) {
  const double gw = g.cols * g.sx + kPageOverlap, gh = g.rows * g.sy + kPageOverlap;
  const double s = std::min((b1.x - b0.x) / gw, (b1.y - b0.y) / gh);
  const Vec2 o{b1.x - gw * s, b0.y};  // right-aligned in the box
  auto map = [&](Vec2 p) { return Vec2{o.x + (p.x + kBleed) * s, o.y + (p.y + kBleed) * s}; };
  auto tile = [&](int r, int c) { return std::pair{map(g.View0(r, c)), map({g.View0(r, c).x + g.area_w, g.View0(r, c).y + g.area_h})}; };
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c)
      if (g.page[r * g.cols + c] == here) out.push_back(Poly(RectPoly(tile(r, c).first, tile(r, c).second), 0, kBlack, 0xfff0a0));
  Polygon outline;
  for (Vec2 v : d.layout->outline.polygon) outline.push_back(map({v.x, d.layout->outline.height - v.y}));
  out.push_back(Poly(outline, 0.3, kGrey));
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const int k = g.page[r * g.cols + c];
      if (k < 0) continue;
      const auto [m0, m1] = tile(r, c);
      out.push_back(Poly(RectPoly(m0, m1), 0.15, 0x606060));
      const double fs = std::clamp(0.35 * (m1.y - m0.y), 1.5, 3.5);
      out.push_back(Text({0.5 * (m0.x + m1.x), 0.5 * (m0.y + m1.y) + 0.35 * fs}, fs, std::to_string(k + 1), k == here, true));
    }
}

PlanPage TilePage(const PatternDoc& d, const Sheet& sheet, const Grid& g, int r, int c, int total) {
  PlanPage p;
  p.kind = PlanPage::kTile, p.row = r, p.col = c;
  p.view0 = g.View0(r, c), p.view1 = {p.view0.x + g.area_w, p.view0.y + g.area_h};
  p.at = {kPageMargin, kPageMargin};
  const int here = g.page[r * g.cols + c];
  auto& f = p.furniture;
  AddMap(d, g, here, sheet.Map0(), sheet.Map1(), f);
  f.push_back(Poly(RectPoly(p.at, {p.at.x + g.area_w, p.at.y + g.area_h}), 0.2, kGrey));
  char buf[300];
  std::snprintf(buf, sizeof buf, "%s page %d of %d (row %d, column %d), 1:1 mm; overlap %g mm: align the green marks",
                d.name.c_str(), here + 1, total, r + 1, c + 1, kPageOverlap);
  f.push_back(Text({kPageMargin, kPageMargin - 3}, 3.2, buf));
  // Marks in the middle of each band shared with a printed neighbour.
  const double half = 0.5 * kPageOverlap;
  const double ys[] = {p.view0.y + 20, p.view0.y + 0.5 * g.area_h, p.view1.y - 20};
  const double xs[] = {p.view0.x + 20, p.view0.x + 0.5 * g.area_w, p.view1.x - 20};
  for (int dc : {0, 1})
    if (g.Printed(r, c - 1 + 2 * dc))
      for (double y : ys) AddMark({(c + dc) * g.sx - kBleed + half, y}, p.marks);
  for (int dr : {0, 1})
    if (g.Printed(r - 1 + 2 * dr, c))
      for (double x : xs) AddMark({x, (r + dr) * g.sy - kBleed + half}, p.marks);
  sheet.AddFooter(f);
  return p;
}

}  // namespace

const Paper* FindPaper(const std::string& name) {
  static const Paper kPapers[] = {{"a4", 210, 297}, {"letter", 215.9, 279.4}};
  for (const Paper& p : kPapers)
    if (name == p.name) return &p;
  return nullptr;
}

Vec2 LabelPoint(const Piece& p) { return Centroid(p.cut.size() >= 3 ? p.cut : p.polygon); }
double LabelSize(const PieceCut& c) { return std::clamp(c.width * 0.28, 1.2, 7.0); }

std::string GlassLegendLine(const BomGlass& g) {
  char buf[300];
  std::snprintf(buf, sizeof buf, "%s%s%s: %d pcs, %.4f m2", g.code.c_str(), g.name.empty() || g.name == g.code ? "" : " ",
                g.name == g.code ? "" : g.name.c_str(), g.pieces, g.area_mm2 * 1e-6);
  std::string s = buf;
  if (g.sheets > 0) s += ", " + std::to_string(g.sheets) + (g.sheets == 1 ? " sheet" : " sheets");
  return s;
}

std::string BomSentence(const PatternDoc& d) {
  const Bom& bom = *d.bom;
  char buf[400];
  if (bom.foil)
    std::snprintf(buf, sizeof buf,
                  "%s: %d pieces, glass %.4f m2 (order %.4f m2 with %.0f%% waste); copper foil %.2f m "
                  "(%d x 36 yd rolls), border came %.2f m (%d x 6 ft); %d solder joints",
                  d.name.c_str(), bom.pieces, bom.glass_area_mm2 * 1e-6, bom.glass_area_mm2 * 1e-6 * (1 + bom.waste),
                  bom.waste * 100, bom.foil_m, bom.foil_rolls, bom.border_came_m, bom.border_lengths, bom.joints);
  else
    std::snprintf(buf, sizeof buf,
                  "%s: %d pieces, glass %.4f m2 (order %.4f m2 with %.0f%% waste); lead %.2f m inner H "
                  "(%d x 6 ft), %.2f m border (%d x 6 ft); %d solder joints",
                  d.name.c_str(), bom.pieces, bom.glass_area_mm2 * 1e-6, bom.glass_area_mm2 * 1e-6 * (1 + bom.waste),
                  bom.waste * 100, bom.inner_came_m, bom.inner_lengths, bom.border_came_m, bom.border_lengths,
                  bom.joints);
  std::string s = buf;
  if (bom.priced) {
    std::snprintf(buf, sizeof buf, "; cost %.2f (glass %.2f, labour %d x %.2f)", bom.total_cost, bom.glass_cost,
                  bom.pieces, bom.price_per_piece);
    s += buf;
  }
  return s;
}

namespace {

PrintPlan PlanOnSheet(const PatternDoc& d, const Sheet& sheet) {
  const double W = d.layout->outline.width + 2 * kBleed, H = d.layout->outline.height + 2 * kBleed;
  Grid g;
  g.area_w = sheet.Area().x, g.area_h = sheet.Area().y;
  g.sx = g.area_w - kPageOverlap, g.sy = g.area_h - kPageOverlap;
  g.cols = std::max(1, static_cast<int>(std::ceil((W - kPageOverlap) / g.sx - 1e-9)));
  g.rows = std::max(1, static_cast<int>(std::ceil((H - kPageOverlap) / g.sy - 1e-9)));
  PrintPlan plan;
  plan.width = sheet.w, plan.height = sheet.h, plan.rows = g.rows, plan.cols = g.cols;
  int tiles = 0;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      // A tile is printed when its share of the grid (the tile less half of
      // each overlap it shares) shows a cut line: the shares cover the grid,
      // so whatever a skipped tile showed is on a printed neighbour.
      const Vec2 v0 = g.View0(r, c), v1{v0.x + g.area_w, v0.y + g.area_h};
      const double h = 0.5 * kPageOverlap;
      const Vec2 s0{c > 0 ? v0.x + h : v0.x, r > 0 ? v0.y + h : v0.y};
      const Vec2 s1{c + 1 < g.cols ? v1.x - h : v1.x, r + 1 < g.rows ? v1.y - h : v1.y};
      const bool used = TileMeetsCut(d, s0, s1);
      g.page.push_back(used ? tiles++ : -1);
      plan.skipped += used ? 0 : 1;
    }
  // The legend's pages, counted before numbering ("page k of N").
  const LegendText legend = MakeLegendText(d, g.area_w);
  std::vector<PlanPage> legend_pages;
  for (LegendCursor cur; !cur.Done(legend);) {
    PlanPage p;
    p.kind = PlanPage::kLegend, p.at = {kPageMargin, kPageMargin};
    const LegendCursor before = cur;
    PlaceLegend(legend, p.at, g.area_w, g.area_h, cur, p.furniture);
    GLASSGEN_CHECK(cur.line > before.line || cur.glass > before.glass);  // every page takes a row
    sheet.AddFooter(p.furniture);
    legend_pages.push_back(std::move(p));
  }
  const int total = tiles + static_cast<int>(legend_pages.size());
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c)
      if (g.Printed(r, c)) plan.pages.push_back(TilePage(d, sheet, g, r, c, total));
  for (size_t k = 0; k < legend_pages.size(); ++k) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s page %d of %d: legend and bill of materials", d.name.c_str(),
                  tiles + static_cast<int>(k) + 1, total);
    legend_pages[k].furniture.push_back(Text({kPageMargin, kPageMargin - 3}, 3.2, buf));
    plan.pages.push_back(std::move(legend_pages[k]));
  }
  return plan;
}

}  // namespace

// Portrait or landscape, footer below or beside: whichever needs the fewest
// pages (the first of equals, portrait with the footer below preferred).
PrintPlan TiledPlan(const PatternDoc& d, const Paper& paper) {
  PrintPlan best;
  for (const Sheet& sheet : {Sheet{paper.width, paper.height, false}, Sheet{paper.width, paper.height, true},
                             Sheet{paper.height, paper.width, false}, Sheet{paper.height, paper.width, true}}) {
    PrintPlan plan = PlanOnSheet(d, sheet);
    if (best.pages.empty() || plan.pages.size() < best.pages.size()) best = std::move(plan);
  }
  return best;
}

PrintPlan WholePlan(const PatternDoc& d) {
  const double W = d.layout->outline.width, H = d.layout->outline.height;
  const double content_w = std::max(W, kMinWholeWidth);
  const LegendText legend = MakeLegendText(d, content_w);
  PlanPage p;
  p.kind = PlanPage::kWhole;
  // Everything but the outermost 2 mm: warning marks on border pieces reach past the outline.
  const double reach = kPageMargin - 2;
  p.view0 = {-reach, -reach}, p.view1 = {W + reach, H + reach};
  p.at = {kPageMargin - reach, kPageMargin - reach};
  const double footer = kPageMargin + H + 4;
  AddTestSquare({kPageMargin, footer}, {kPageMargin + kTestSquare + 4, footer}, p.furniture);
  LegendCursor cur;
  const double legend_h = PlaceLegend(legend, {kPageMargin, footer + kTestSquare + 6}, content_w, 1e9, cur, p.furniture);
  char buf[300];
  std::snprintf(buf, sizeof buf, "%s cutting pattern, 1:1 (millimetres), %g x %g mm", d.name.c_str(), W, H);
  p.furniture.push_back(Text({kPageMargin, kPageMargin - 3}, 3.2, buf));
  PrintPlan plan;
  plan.width = content_w + 2 * kPageMargin;
  plan.height = footer + kTestSquare + 6 + legend_h + kPageMargin;
  plan.rows = plan.cols = 1;
  plan.pages.push_back(std::move(p));
  return plan;
}

}  // namespace glassgen
