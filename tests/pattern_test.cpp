// Cutting patterns: inset geometry against an independent
// half-plane intersection, disjoint pieces and a pointwise glass/lead
// partition, numbering path, BOM totals, cuttability (hinges of jitter 0,
// --fix-small), DXF read back, SVG validity (xmllint) and layers, the colours
// layer against the id layer, byte-identical output for any --threads.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "export/bom.h"
#include "cells/cells.h"
#include "design/cuttability.h"
#include "export/dxf.h"
#include "export/svg.h"
#include "design/pieces.h"
#include "support/support.h"

namespace glassgen {
namespace {

// ---- helpers

using glassgen_test::Exists;
using glassgen_test::Slurp;

// A fresh empty folder for one test's outputs (its log goes next to it).
std::string TempDir(const std::string& tag) { return glassgen_test::ScratchDir("pattern-" + tag); }

// Runs a shell command; returns its exit status.
int Sh(const std::string& cmd) { return glassgen_test::Shell(cmd).code; }

int Glassgen(const std::string& args, const std::string& log) {
  return Sh(std::string(GLASSGEN_BIN) + " " + args + " >'" + log + "' 2>&1");
}

Layout MakeLayout(OutlineKind kind, double w, double h, double cell, double jitter, uint64_t seed) {
  Lattice l;
  l.cell_w = l.cell_h = cell;
  l.jitter = jitter;
  l.seed = seed;
  return ComputeCells(MakeOutline(kind, w, h, 0.1), l, CellOptions{1});
}

// Signed distance of p inside the half-plane left of a->b.
double Inside(Vec2 a, Vec2 b, Vec2 p) { return Cross(b - a, p - a) / Length(b - a); }

double SegmentDistance(Vec2 a, Vec2 b, Vec2 p) {
  Vec2 d = b - a;
  double t = std::clamp(Dot(p - a, d) / Dot(d, d), 0.0, 1.0);
  return Length(p - (a + t * d));
}

// Independent reference for a cut: every pairwise intersection of the
// constraint lines that satisfies all constraints, then their convex hull.
struct Line { Vec2 a, b; double d; };  // keep Inside(a, b, x) >= d

Polygon HalfPlaneIntersection(const std::vector<Line>& lines) {
  std::vector<Vec2> pts;
  for (size_t i = 0; i < lines.size(); ++i)
    for (size_t j = i + 1; j < lines.size(); ++j) {
      // Shifted lines: n_i . x = c_i with n the inward unit normal.
      auto nc = [](const Line& l) {
        Vec2 e = l.b - l.a;
        double len = Length(e);
        Vec2 n{-e.y / len, e.x / len};
        return std::make_pair(n, Dot(n, l.a) + l.d);
      };
      auto [n1, c1] = nc(lines[i]);
      auto [n2, c2] = nc(lines[j]);
      double det = Cross(n1, n2);
      if (std::fabs(det) < 1e-12) continue;
      Vec2 x{(c1 * n2.y - c2 * n1.y) / det, (n1.x * c2 - n2.x * c1) / det};
      bool ok = true;
      for (const Line& l : lines) ok = ok && Inside(l.a, l.b, x) >= l.d - 1e-9;
      if (ok) pts.push_back(x);
    }
  // Merge near-duplicates (several line pairs meet at one vertex), then a
  // convex hull (monotone chain) with an exact turn test.
  std::vector<Vec2> uniq;
  for (Vec2 p : pts) {
    bool dup = false;
    for (Vec2 q : uniq) dup = dup || Length(p - q) <= 1e-7;
    if (!dup) uniq.push_back(p);
  }
  pts = uniq;
  std::sort(pts.begin(), pts.end(), [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
  if (pts.size() < 3) return {};
  std::vector<Vec2> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull.size() >= 3 ? hull : Polygon{};
}

// The constraints of a cell's cut: interior edges heart/2, outline edges the border allowance.
std::vector<Line> CutConstraints(const Polygon& cell, const std::vector<int>& edge_nb, const Polygon& outline,
                                 double half_heart, double allowance) {
  std::vector<Line> lines;
  for (size_t k = 0; k < cell.size(); ++k)
    lines.push_back({cell[k], cell[(k + 1) % cell.size()], edge_nb[k] == kBorder ? allowance : half_heart});
  for (size_t k = 0; k < outline.size(); ++k) {
    Line l{outline[k], outline[(k + 1) % outline.size()], allowance};
    bool matters = false;  // redundant unless some cell vertex violates it
    for (Vec2 v : cell) matters = matters || Inside(l.a, l.b, v) < l.d;
    if (matters) lines.push_back(l);
  }
  return lines;
}

// Largest distance from any vertex of `a` to the nearest vertex of `b`, both ways.
double VertexSetDistance(const Polygon& a, const Polygon& b) {
  double worst = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const Polygon& p = pass ? b : a;
    const Polygon& q = pass ? a : b;
    for (Vec2 v : p) {
      double best = 1e300;
      for (Vec2 w : q) best = std::min(best, Length(v - w));
      worst = std::max(worst, best);
    }
  }
  return worst;
}

// SVG path "M x,y L x,y ... Z" to a polygon in layout coordinates (y up).
Polygon ParsePath(const std::string& d, double H) {
  Polygon p;
  std::regex num("[-+0-9.eE]+,[-+0-9.eE]+");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), num); it != std::sregex_iterator(); ++it) {
    std::string s = it->str();
    auto comma = s.find(',');
    p.push_back({std::stod(s.substr(0, comma)), H - std::stod(s.substr(comma + 1))});
  }
  return p;
}

std::map<int, Polygon> SvgCuts(const std::string& svg, double H) {
  std::map<int, Polygon> cuts;
  std::regex path("<path id=\"cut-([0-9]+)\" d=\"([^\"]*)\"/>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator(); ++it)
    cuts[std::stoi((*it)[1].str())] = ParsePath((*it)[2].str(), H);
  return cuts;
}

// ---- A small DXF reader: closed LWPOLYLINEs on a layer, and a header variable.
struct Dxf {
  std::vector<Polygon> polylines;
  std::vector<int> closed;
  std::map<std::string, std::string> header;
};
Dxf ReadDxf(const std::string& text, const std::string& layer) {
  std::vector<std::pair<int, std::string>> g;
  std::istringstream in(text);
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) g.push_back({std::stoi(code), value});
  Dxf d;
  for (size_t k = 0; k < g.size(); ++k) {
    if (g[k].first == 9 && k + 1 < g.size()) d.header[g[k].second] = g[k + 1].second;
    if (g[k].first != 0 || g[k].second != "LWPOLYLINE") continue;
    Polygon p;
    std::string lay;
    int flags = 0;
    size_t n = 0;
    for (size_t j = k + 1; j < g.size() && g[j].first != 0; ++j) {
      if (g[j].first == 8) lay = g[j].second;
      if (g[j].first == 70) flags = std::stoi(g[j].second);
      if (g[j].first == 90) n = std::stoul(g[j].second);
      if (g[j].first == 10) p.push_back({std::stod(g[j].second), 0});
      if (g[j].first == 20) p.back().y = std::stod(g[j].second);
    }
    EXPECT_EQ(p.size(), n);
    if (lay == layer) d.polylines.push_back(p), d.closed.push_back(flags & 1);
  }
  return d;
}

// ---- Library-level fixtures

struct Fixture {
  const char* name;
  OutlineKind kind;
  double w, h, cell, jitter;
  uint64_t seed;
};
// gtest prints a parameter with PrintTo in failure messages (not its bytes).
void PrintTo(const Fixture& f, std::ostream* os) { *os << f.name; }
const Fixture kFixtures[] = {
    {"rect", OutlineKind::Rect, 300, 400, 40, 1, 3},
    {"arch", OutlineKind::Arch, 300, 500, 35, 1, 7},
    {"rose", OutlineKind::Rose, 400, 400, 45, 0.8, 11},
};

class PatternGeometry : public ::testing::TestWithParam<Fixture> {};

TEST_P(PatternGeometry, CutIsCellInsetByHalfHeartExactly) {
  const Fixture f = GetParam();
  SCOPED_TRACE(std::string("fixture ") + f.name + " seed " + std::to_string(f.seed));
  Layout layout = MakeLayout(f.kind, f.w, f.h, f.cell, f.jitter, f.seed);
  PieceOptions po;
  po.heart = 1.6;
  po.border_came = 12.7;
  PieceSet set = BuildPieces(layout, po);
  ASSERT_EQ(set.pieces.size(), layout.subdivision.sites.size());
  const double allowance = 0.5 * (12.7 + 1.6);
  EXPECT_DOUBLE_EQ(set.border_allowance, allowance);
  int checked = 0, interior_exact = 0;
  for (size_t c = 0; c < layout.subdivision.sites.size(); ++c) {
    const CellView cell = layout.subdivision.cell(static_cast<int>(c));
    const Piece& p = set.pieces[c];
    Polygon ref = HalfPlaneIntersection(
        CutConstraints(cell.polygon(), cell.Across(), layout.outline.polygon, 0.8, allowance));
    if (ref.empty()) {
      EXPECT_TRUE(p.covered) << "cell " << c << " should be all under lead";
      continue;
    }
    ASSERT_FALSE(p.covered) << "cell " << c;
    EXPECT_EQ(p.cut.size(), ref.size()) << "cell " << c;
    EXPECT_LT(VertexSetDistance(p.cut, ref), 1e-6) << "cell " << c;
    EXPECT_NEAR(p.cut_area, SignedArea(ref), 1e-6 * (1 + Length({f.w, f.h}))) << "cell " << c;
    // Every cut vertex keeps exactly half the heart from the cell's interior edges (at least).
    for (Vec2 v : p.cut)
      for (size_t k = 0; k < cell.polygon().size(); ++k)
        if (cell.across(static_cast<int>(k)) != kBorder) {
          EXPECT_GE(Inside(cell.polygon()[k], cell.polygon()[(k + 1) % cell.polygon().size()], v), 0.8 - 1e-6);
        }
    // Cells away from the border: the classic inset, each edge moved in by 0.8 mm.
    bool interior = true;
    for (int nb : cell.Across()) interior = interior && nb != kBorder;
    for (Vec2 v : cell.polygon())
      for (size_t k = 0; k < layout.outline.polygon.size(); ++k)
        interior = interior && Inside(layout.outline.polygon[k],
                                      layout.outline.polygon[(k + 1) % layout.outline.polygon.size()], v) > allowance;
    if (interior) {
      ++interior_exact;
      // Each cut edge lies exactly 0.8 mm inside one cell edge line.
      for (size_t k = 0; k < p.cut.size(); ++k) {
        Vec2 m = 0.5 * (p.cut[k] + p.cut[(k + 1) % p.cut.size()]);
        double best = 1e300;
        for (size_t e = 0; e < cell.polygon().size(); ++e)
          best = std::min(best, std::fabs(Inside(cell.polygon()[e], cell.polygon()[(e + 1) % cell.polygon().size()], m) - 0.8));
        EXPECT_LT(best, 1e-6) << "cell " << c << " cut edge " << k;
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 30);
  EXPECT_GT(interior_exact, 10);
}

TEST_P(PatternGeometry, GlassAndLeadPartitionTheWindow) {
  const Fixture f = GetParam();
  SCOPED_TRACE(std::string("fixture ") + f.name);
  Layout layout = MakeLayout(f.kind, f.w, f.h, f.cell, f.jitter, f.seed);
  PieceOptions po;
  PieceSet set = BuildPieces(layout, po);
  const double half = 0.5 * po.heart, allowance = set.border_allowance;
  const Polygon& out = layout.outline.polygon;
  // Sample a grid (offset so no sample sits on a grid-aligned line); each
  // sample in the window is glass of exactly one piece or lead, never both.
  const double step = 0.6;
  long window = 0, lead = 0, both = 0, neither = 0, multi = 0;
  double cut_sum = 0;
  for (const Piece& p : set.pieces) cut_sum += p.cut_area;
  for (size_t c = 0; c < layout.subdivision.sites.size(); ++c) {
    const CellView cell = layout.subdivision.cell(static_cast<int>(c));
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (Vec2 v : cell.polygon()) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    // Distance to a convex outline is concave inside it: a cell whose vertices
    // all keep the allowance keeps it everywhere.
    bool near_outline = false;
    for (Vec2 v : cell.polygon())
      for (size_t k = 0; k < out.size(); ++k)
        near_outline = near_outline || Inside(out[k], out[(k + 1) % out.size()], v) < allowance;
    for (double y = (std::floor(y0 / step) + 0.5) * step; y < y1; y += step)
      for (double x = (std::floor(x0 / step) + 0.5) * step; x < x1; x += step) {
        Vec2 s{x, y};
        if (!ContainsConvex(cell.polygon(), s)) continue;
        // Skip the measure-zero boundary of the cell (shared samples).
        double dmin = 1e300;
        for (size_t k = 0; k < cell.polygon().size(); ++k)
          dmin = std::min(dmin, Inside(cell.polygon()[k], cell.polygon()[(k + 1) % cell.polygon().size()], s));
        if (dmin < 1e-9) continue;
        ++window;
        // Lead, from segment distances: within half the heart of an interior edge
        // or within the allowance of the outline.
        bool in_lead = false;
        for (size_t k = 0; k < cell.polygon().size(); ++k)
          if (cell.across(static_cast<int>(k)) != kBorder &&
              SegmentDistance(cell.polygon()[k], cell.polygon()[(k + 1) % cell.polygon().size()], s) < half)
            in_lead = true;
        if (near_outline)
          for (size_t k = 0; k < out.size() && !in_lead; ++k)
            if (SegmentDistance(out[k], out[(k + 1) % out.size()], s) < allowance) in_lead = true;
        // Own piece and the neighbours' (each cut lies inside its cell, checked exactly above).
        int in_cuts = 0;
        bool own = false;
        std::vector<size_t> near = {c};
        for (int nb : cell.Neighbors()) near.push_back(static_cast<size_t>(nb));
        for (size_t q : near) {
          const Polygon& cut = set.pieces[q].cut;
          if (cut.size() < 3) continue;
          if (ContainsConvex(cut, s)) ++in_cuts, own = own || q == c;
        }
        lead += in_lead;
        if (in_cuts > 1) ++multi;
        if (in_lead && in_cuts) ++both;
        if (!in_lead && !own) ++neither;
      }
  }
  EXPECT_EQ(multi, 0) << "pieces overlap";
  // Samples within rounding of a cut line may fall either way: allow 1e-5 of them.
  EXPECT_LE(both + neither, window / 100000) << "both " << both << " neither " << neither;
  // Inset areas plus lead area equal the window area: exact by the partition; the
  // sampled lead area agrees with the analytic remainder to sampling accuracy.
  const double A = layout.outline.Area();
  const double lead_area = A - cut_sum;
  const double sampled = A * static_cast<double>(lead) / static_cast<double>(window);
  EXPECT_NEAR(sampled / lead_area, 1.0, 0.01) << "lead area " << lead_area << " sampled " << sampled;
  std::printf("[ %s ] window %.0f mm2 = glass %.1f + lead %.1f mm2 (sampled lead %.1f, %ld samples)\n", f.name, A,
              cut_sum, lead_area, sampled, window);
}

TEST_P(PatternGeometry, NumberingIsAPathOfNeighbours) {
  const Fixture f = GetParam();
  Layout layout = MakeLayout(f.kind, f.w, f.h, f.cell, f.jitter, f.seed);
  PieceSet set = BuildPieces(layout, PieceOptions{});
  std::vector<int> numbers;
  for (const Piece& p : set.pieces)
    if (!p.covered) numbers.push_back(p.number);
    else EXPECT_EQ(p.number, 0);
  std::sort(numbers.begin(), numbers.end());
  for (size_t k = 0; k < numbers.size(); ++k) ASSERT_EQ(numbers[k], static_cast<int>(k) + 1) << "not a permutation";
  // Count neighbour steps independently from the cells' neighbour lists.
  std::vector<int> by_number(numbers.size() + 1, -1);
  for (size_t pi = 0; pi < set.pieces.size(); ++pi)
    if (set.pieces[pi].number) by_number[static_cast<size_t>(set.pieces[pi].number)] = static_cast<int>(pi);
  int good = 0;
  for (size_t n = 2; n < by_number.size(); ++n) {
    const auto& nb = layout.subdivision.cell(static_cast<int>(static_cast<size_t>(by_number[n - 1]))).Neighbors();
    good += std::binary_search(nb.begin(), nb.end(), by_number[n]);
  }
  const double share = static_cast<double>(good) / static_cast<double>(numbers.size() - 1);
  std::printf("[ %s ] numbering: %d of %zu steps to a neighbour (%.1f%%)\n", f.name, good, numbers.size() - 1,
              100 * share);
  EXPECT_EQ(good, set.neighbor_steps);
  EXPECT_GE(share, 0.95);  // stated share: at least 95% of steps
}

TEST_P(PatternGeometry, BomTotalsMatchTheLayout) {
  const Fixture f = GetParam();
  Layout layout = MakeLayout(f.kind, f.w, f.h, f.cell, f.jitter, f.seed);
  PieceOptions po;
  po.border_came = 0;  // interior lead then runs to the outline: plain edge sums
  PieceSet set = BuildPieces(layout, po);
  std::vector<std::string> codes;
  std::vector<uint32_t> colors;
  for (size_t pi = 0; pi < set.pieces.size(); ++pi)
    codes.push_back(pi % 3 == 0 ? "A2" : pi % 3 == 1 ? "A10" : "B1"), colors.push_back(0x102030u * (pi % 3));
  Bom bom = ComputeBom(layout, set, codes, colors, 6.35, 0, 0.25);
  double shared = 0, cut = 0;
  int live = 0;
  for (size_t c = 0; c < layout.subdivision.sites.size(); ++c) {
    const CellView cell = layout.subdivision.cell(static_cast<int>(c));
    for (size_t k = 0; k < cell.polygon().size(); ++k)
      if (cell.across(static_cast<int>(k)) > static_cast<int>(c))
        shared += Length(cell.polygon()[(k + 1) % cell.polygon().size()] - cell.polygon()[k]);
    if (!set.pieces[c].covered) ++live, cut += set.pieces[c].cut_area;
  }
  EXPECT_NEAR(bom.inner_came_m, shared * 1e-3, 1e-9);
  EXPECT_EQ(bom.border_came_m, 0);
  EXPECT_EQ(bom.pieces, live);
  EXPECT_EQ(bom.inner_lengths, static_cast<int>(std::ceil(shared * 1e-3 / 1.8288)));
  int pieces = 0;
  double area = 0;
  for (const BomGlass& g : bom.glass) pieces += g.pieces, area += g.area_mm2;
  EXPECT_EQ(pieces, live);
  EXPECT_NEAR(area, cut, 1e-6);
  ASSERT_EQ(bom.glass.size(), 3u);
  EXPECT_EQ(bom.glass[0].code, "A2");  // natural order: A2 < A10 < B1
  EXPECT_EQ(bom.glass[1].code, "A10");
  // Solder joints: interior junctions (3+ cells) plus where lines meet the outline, plus corners.
  std::string csv = BomToCsv(bom);
  EXPECT_NE(csv.find("glass,total,," + std::to_string(live) + ","), std::string::npos) << csv;
  EXPECT_NE(csv.find("pieces,total,,,,,,,," + std::to_string(live)), std::string::npos) << csv;
  JsonWriter w;
  WriteBomJson(bom, w);
  auto j = nlohmann::json::parse(w.str());
  EXPECT_EQ(j["pieces"].get<int>(), live);
  EXPECT_NEAR(j["came"]["inner"]["length_m"].get<double>(), shared * 1e-3, 1e-9);
}

TEST_P(PatternGeometry, DxfReadsBackToTheSamePolygons) {
  const Fixture f = GetParam();
  Layout layout = MakeLayout(f.kind, f.w, f.h, f.cell, f.jitter, f.seed);
  PieceSet set = BuildPieces(layout, PieceOptions{});
  Dxf d = ReadDxf(PatternDxf(set), "CUT");
  EXPECT_EQ(d.header["$INSUNITS"], "4");
  ASSERT_EQ(d.polylines.size(), set.order.size());
  for (size_t k = 0; k < set.order.size(); ++k) {
    const Polygon& cut = set.pieces[static_cast<size_t>(set.order[k])].cut;
    EXPECT_EQ(d.closed[k], 1);
    ASSERT_EQ(d.polylines[k].size(), cut.size());
    for (size_t v = 0; v < cut.size(); ++v) {  // shortest round-trip: bitwise equal
      EXPECT_EQ(d.polylines[k][v].x, cut[v].x);
      EXPECT_EQ(d.polylines[k][v].y, cut[v].y);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Outlines, PatternGeometry, ::testing::ValuesIn(kFixtures),
                         [](const auto& info) { return std::string(info.param.name); });

// ---- Cuttability

TEST(Cuttability, JitterZeroGridLinesAreHinges) {
  // 300 x 400 with 50 mm cells: 5 vertical and 7 horizontal interior lines.
  Layout layout = MakeLayout(OutlineKind::Rect, 300, 400, 50, 0, 1);
  PieceSet set = BuildPieces(layout, PieceOptions{});
  CutReport r = CheckCuttability(set, CutOptions{});
  EXPECT_EQ(r.hinges.size(), 12u);
  for (const Hinge& h : r.hinges) {
    const bool vertical = std::fabs(h.a.x - h.b.x) < 1e-9, horizontal = std::fabs(h.a.y - h.b.y) < 1e-9;
    EXPECT_TRUE(vertical || horizontal);
  }
  // The 4-way crosses are clean: no short edges, and square pieces are not narrow.
  EXPECT_TRUE(r.short_edges.empty());
  EXPECT_EQ(r.acute, 0);
}

TEST(Cuttability, FullJitterHasNoHingesAndFlagsWhatIsSmall) {
  Layout layout = MakeLayout(OutlineKind::Rect, 300, 400, 40, 1, 3);
  PieceSet set = BuildPieces(layout, PieceOptions{});
  CutOptions o;
  CutReport r = CheckCuttability(set, o);
  EXPECT_TRUE(r.hinges.empty());
  int small = 0, narrow = 0, acute = 0;
  for (size_t pi = 0; pi < set.pieces.size(); ++pi) {
    const Piece& p = set.pieces[pi];
    if (p.covered) continue;
    small += p.cut_area < o.min_piece;
    // Independent width: brute force over directions (0.05 degree steps).
    double w = 1e300;
    for (int a = 0; a < 3600; ++a) {
      double t = a * M_PI / 3600;
      Vec2 n{std::cos(t), std::sin(t)};
      double lo = 1e300, hi = -1e300;
      for (Vec2 v : p.cut) lo = std::min(lo, Dot(n, v)), hi = std::max(hi, Dot(n, v));
      w = std::min(w, hi - lo);
    }
    EXPECT_NEAR(r.pieces[pi].width, w, 1e-3 * (1 + w)) << "piece " << pi;
    narrow += r.pieces[pi].width < o.min_width;
    acute += r.pieces[pi].min_angle < o.min_angle;
  }
  EXPECT_EQ(r.small, small);
  EXPECT_EQ(r.narrow, narrow);
  EXPECT_EQ(r.acute, acute);
  for (int e : r.short_edges) EXPECT_LT(Length(set.lead[static_cast<size_t>(e)].b - set.lead[static_cast<size_t>(e)].a), o.min_edge);
  EXPECT_NE(r.Summary().find("small"), std::string::npos);
}

TEST(Cuttability, FullJitterUnionsAreNeverConvexSoNothingMerges) {
  // At a 3-way junction the union of two cells turns by more than 180 degrees:
  // small pieces of a fully jittered window keep their lead (reported, not merged).
  Layout layout = MakeLayout(OutlineKind::Rect, 300, 400, 40, 1, 3);
  PieceOptions po;
  po.min_piece = 400;
  po.merge_small = true;
  PieceSet set = BuildPieces(layout, po);
  EXPECT_TRUE(set.changes.empty());
  EXPECT_EQ(set.pieces.size(), layout.subdivision.sites.size());
}

TEST(Cuttability, FixSmallMergesIntoConvexUnions) {
  // A square grid 320 mm wide: the last column is 20 mm, its cut 12.05 x 41.6 mm
  // (~500 mm2); each merges with its left neighbour into a 70 x 50 rectangle.
  Layout layout = MakeLayout(OutlineKind::Rect, 320, 400, 50, 0, 1);
  PieceOptions po;
  po.min_piece = 600;
  PieceSet before = BuildPieces(layout, po);
  po.merge_small = true;
  PieceSet after = BuildPieces(layout, po);
  ASSERT_FALSE(after.changes.empty());
  EXPECT_EQ(before.pieces.size() - after.pieces.size(), after.changes.size());
  int small_before = 0, small_after = 0;
  for (const Piece& p : before.pieces) small_before += !p.covered && p.cut_area < 600;
  for (const Piece& p : after.pieces) small_after += !p.covered && p.cut_area < 600;
  EXPECT_EQ(small_before, 8);
  EXPECT_EQ(small_after, 0);
  EXPECT_EQ(after.changes.size(), 8u);
  // Every cell belongs to exactly one piece; merged polygons are convex and keep the area.
  std::vector<int> seen(layout.subdivision.sites.size(), 0);
  for (const Piece& p : after.pieces) {
    double area = 0;
    for (int c : p.cells) ++seen[static_cast<size_t>(c)], area += layout.subdivision.cell(static_cast<int>(static_cast<size_t>(c))).area();
    EXPECT_TRUE(IsConvexCcw(p.polygon, 1e-9));
    EXPECT_NEAR(SignedArea(p.polygon), area, 1e-6);
    if (p.cells.size() > 1) {
      EXPECT_GT(p.cut_area, 0);
    }
  }
  for (int s : seen) EXPECT_EQ(s, 1);
  // The lead between merged cells is gone.
  EXPECT_LT(after.lead.size(), before.lead.size());
}

// ---- Through the command: SVG, pages, DXF, BOM, JSON

const char* kWindow = "window --name Pane --size 300x400 --cell 50 --seed 4 --came-style none";

TEST(PatternCli, SvgIsValidWithLayersAndPrintsAtOneToOne) {
  std::string dir = TempDir("svg");
  ASSERT_EQ(Glassgen(std::string(kWindow) + " --out " + dir + " --formats svg,dxf,json --print a4", dir + ".log"), 0)
      << Slurp(dir + ".log");
  const std::string svg_path = dir + "/Pane.svg";
  ASSERT_TRUE(Exists(svg_path));
  ASSERT_TRUE(Exists(dir + "/Pane_bom.csv")) << "svg implies the bill of materials";
  ASSERT_TRUE(Exists(dir + "/Pane.dxf"));
  EXPECT_EQ(Sh("xmllint --noout '" + svg_path + "'"), 0);
  std::string svg = Slurp(svg_path);
  // width/height in mm with a matching viewBox.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\" viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\"")));
  EXPECT_EQ(m[1].str(), m[3].str());
  EXPECT_EQ(m[2].str(), m[4].str());
  EXPECT_EQ(m[1].str(), "300");
  for (const char* layer : {"cartoon", "cut", "labels", "grain", "legend", "colours", "warnings"})
    EXPECT_NE(svg.find("inkscape:groupmode=\"layer\" id=\"" + std::string(layer) + "\" inkscape:label=\"" + layer + "\""),
              std::string::npos) << layer;
  EXPECT_NE(svg.find("stroke=\"#ff0000\" stroke-width=\"0.025\""), std::string::npos);
  // Layers counted by XPath too (namespace-aware).
  EXPECT_EQ(Sh("test \"$(xmllint --xpath 'count(//*[local-name()=\"g\"][@*[local-name()=\"groupmode\"]=\"layer\"])' '" +
               svg_path + "')\" = 7"), 0);
  // The cut paths equal the JSON cells inset, by the independent reference.
  auto j = nlohmann::json::parse(Slurp(dir + "/Pane.json"));
  const double H = j["window"]["height"].get<double>();
  auto cuts = SvgCuts(svg, H);
  Polygon outline;
  for (auto& v : j["window"]["polygon"]) outline.push_back({v[0].get<double>(), v[1].get<double>()});
  int compared = 0;
  std::set<int> numbers;
  for (auto& c : j["cells"]) {
    int piece = c["piece"].get<int>();
    Polygon poly;
    for (auto& v : c["polygon"]) poly.push_back({v[0].get<double>(), v[1].get<double>()});
    auto nb = c["edge_neighbors"].get<std::vector<int>>();
    Polygon ref = HalfPlaneIntersection(CutConstraints(poly, nb, outline, 0.8, 0.5 * (12.7 + 1.6)));
    if (piece == 0) {
      EXPECT_TRUE(ref.empty());
      continue;
    }
    numbers.insert(piece);
    ASSERT_TRUE(cuts.count(piece)) << "piece " << piece;
    EXPECT_LT(VertexSetDistance(cuts[piece], ref), 1e-6) << "piece " << piece;
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<int>(cuts.size()));
  EXPECT_EQ(static_cast<int>(numbers.size()), compared);
  // BOM in the JSON agrees with the CSV and counts every numbered piece.
  EXPECT_EQ(j["bom"]["pieces"].get<int>(), compared);
  std::string csv = Slurp(dir + "/Pane_bom.csv");
  EXPECT_NE(csv.find("pieces,total,,,,,,,," + std::to_string(compared) + "\n"), std::string::npos);
  // Pages: valid, 1:1 paper size, a 50 mm test square on each (its outer
  // edge a 50 mm square: an even-odd ring), registration marks on the tiles,
  // the legend on a page of its own (pdf_test measures the PDF's pages).
  int pages = 0;
  for (int k = 1; k < 100; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "/Pane_page_%02d.svg", k);
    if (!Exists(dir + name)) break;
    ++pages;
    EXPECT_EQ(Sh("xmllint --noout '" + dir + name + "'"), 0) << name;
    std::string page = Slurp(dir + name);
    EXPECT_NE(page.find("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\""), std::string::npos);
    std::smatch sq;
    ASSERT_TRUE(std::regex_search(page, sq, std::regex("id=\"test-square\" [^>]*d=\"M([0-9.]+),([0-9.]+) H([0-9.]+) V([0-9.]+)")));
    EXPECT_DOUBLE_EQ(std::stod(sq[3].str()) - std::stod(sq[1].str()), 50) << name;
    EXPECT_DOUBLE_EQ(std::stod(sq[4].str()) - std::stod(sq[2].str()), 50) << name;
    const bool legend = page.find("legend and bill of materials") != std::string::npos;
    EXPECT_EQ(legend, k == 5) << name;
    EXPECT_EQ(page.find("<circle") != std::string::npos, !legend) << "registration marks on tiles: " << name;
    EXPECT_EQ(page.find("id=\"cut-") != std::string::npos, !legend) << name;
  }
  // 300 x 400 mm on 190 x 219 mm tiles (printable area less the footer), 15 mm overlap: 2 x 2 pages, then the legend.
  EXPECT_EQ(pages, 5);
  // Registration marks sit at the same pattern positions on neighbouring pages,
  // inside the overlap band (x in [175, 190] between columns 1 and 2).
  auto marks = [&](int k) {
    char name[64];
    std::snprintf(name, sizeof name, "/Pane_page_%02d.svg", k);
    std::string page = Slurp(dir + name);
    size_t a = page.find("id=\"registration\""), b = page.find("</g>", a);
    std::set<std::pair<double, double>> m;
    std::regex c("<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"");
    std::string layer = page.substr(a, b - a);
    for (auto it = std::sregex_iterator(layer.begin(), layer.end(), c); it != std::sregex_iterator(); ++it)
      m.insert({std::stod((*it)[1].str()), std::stod((*it)[2].str())});
    return m;
  };
  auto m1 = marks(1), m2 = marks(2);
  int shared_marks = 0;
  for (const auto& p : m1)
    if (m2.count(p)) {
      ++shared_marks;
      EXPECT_GT(p.first, 175);
      EXPECT_LT(p.first, 190);
    }
  EXPECT_GE(shared_marks, 3);
  // It renders.
  EXPECT_EQ(Sh("rsvg-convert -w 300 '" + svg_path + "' -o '" + dir + "/preview.png'"), 0);
  EXPECT_GT(Slurp(dir + "/preview.png").size(), 1000u);
  glassgen_test::RemoveTree(dir);
  glassgen_test::RemoveTree(dir + ".log");
}

// ---- Copper foil (--joining foil)

// A jittered window with the default border came, cut for copper foil.
const char* kFoilWindow = "window --name Pane --size 300x400 --cell 50 --seed 4 --came-style none --joining foil";

// How far `cut` is from the intersection of the constraint `lines`: the
// largest violation of a constraint by a vertex, and the largest distance of
// a cut edge's ends from the nearest constraint line it could lie on. Both
// are 0 for the exact cut: a convex polygon whose vertices meet every
// constraint and whose every edge lies on a constraint line IS their
// intersection.
struct InsetError {
  double violation = 0, off_line = 0;
  void Add(const Polygon& cut, const std::vector<Line>& lines) {
    for (Vec2 v : cut)
      for (const Line& l : lines) violation = std::max(violation, l.d - Inside(l.a, l.b, v));
    for (size_t k = 0; k < cut.size(); ++k) {
      const Vec2 p = cut[k], q = cut[(k + 1) % cut.size()];
      double best = 1e300;
      for (const Line& l : lines)
        best = std::min(best, std::max(std::fabs(Inside(l.a, l.b, p) - l.d), std::fabs(Inside(l.a, l.b, q) - l.d)));
      off_line = std::max(off_line, best);
    }
  }
};

// Runs kFoilWindow into dir with `formats` (and json); NAME.json, or null when the run failed.
nlohmann::json RunFoilWindow(const std::string& dir, const std::string& formats) {
  const int code = Glassgen(std::string(kFoilWindow) + " --out " + dir + " --formats json," + formats, dir + ".log");
  EXPECT_EQ(code, 0) << Slurp(dir + ".log");
  return code == 0 ? nlohmann::json::parse(Slurp(dir + "/Pane.json")) : nlohmann::json();
}

TEST(PatternCli, FoilCutsAreTheCellsInsetByTheFoilAllowance) {
  const std::string dir = TempDir("foil-inset");
  auto j = RunFoilWindow(dir, "svg,dxf");
  ASSERT_FALSE(j.is_null());
  const double H = j["window"]["height"].get<double>();
  Polygon outline;
  for (auto& v : j["window"]["polygon"]) outline.push_back({v[0].get<double>(), v[1].get<double>()});
  auto svg = SvgCuts(Slurp(dir + "/Pane.svg"), H);
  const Dxf dxf = ReadDxf(Slurp(dir + "/Pane.dxf"), "CUT");  // numbering order
  ASSERT_EQ(dxf.polylines.size(), svg.size());
  // Interior edges lose kFoilAllowance (0.4 mm), outline edges the border
  // came's allowance (lead or zinc either way).
  const double border = 0.5 * (12.7 + 1.6);
  InsetError svg_error, dxf_error, interior_error;
  int pieces = 0, interior = 0;
  for (auto& c : j["cells"]) {
    const int piece = c["piece"].get<int>();
    if (piece == 0) continue;
    Polygon poly;
    for (auto& v : c["polygon"]) poly.push_back({v[0].get<double>(), v[1].get<double>()});
    auto nb = c["edge_neighbors"].get<std::vector<int>>();
    const auto lines = CutConstraints(poly, nb, outline, 0.4, border);
    ASSERT_TRUE(svg.count(piece)) << "piece " << piece;
    ASSERT_LE(static_cast<size_t>(piece), dxf.polylines.size());
    svg_error.Add(svg[piece], lines);
    dxf_error.Add(dxf.polylines[static_cast<size_t>(piece - 1)], lines);
    ++pieces;
    // Cells away from the outline: the plain inset, every edge 0.4 mm in.
    if (lines.size() == poly.size() && std::count(nb.begin(), nb.end(), kBorder) == 0) {
      interior_error.Add(svg[piece], lines);
      ++interior;
    }
  }
  EXPECT_GT(pieces, 30);
  EXPECT_GT(interior, 10);
  for (const auto& [what, e] : {std::pair<const char*, InsetError>{"svg", svg_error}, {"dxf", dxf_error},
                                {"interior cells (svg)", interior_error}}) {
    EXPECT_LT(e.violation, 1e-9) << what;
    EXPECT_LT(e.off_line, 1e-9) << what;
    std::printf("foil inset, %s: worst constraint violation %.3g mm, worst edge off its line %.3g mm\n", what,
                e.violation, e.off_line);
  }
  glassgen_test::RemoveTree(dir);
  glassgen_test::RemoveTree(dir + ".log");
}

double Perimeter(const Polygon& p) {
  double s = 0;
  for (size_t k = 0; k < p.size(); ++k) s += Length(p[(k + 1) % p.size()] - p[k]);
  return s;
}

TEST(PatternCli, FoilBomListsFoilForEveryPieceAndNoInnerCame) {
  const std::string dir = TempDir("foil-bom");
  auto j = RunFoilWindow(dir, "svg");
  ASSERT_FALSE(j.is_null());
  const double H = j["window"]["height"].get<double>();
  // The foil wraps every template once: the sum of the SVG cut paths' perimeters.
  double mm = 0;
  const auto cuts = SvgCuts(Slurp(dir + "/Pane.svg"), H);
  for (const auto& [n, cut] : cuts) mm += Perimeter(cut);
  const auto& bom = j["bom"];
  ASSERT_TRUE(bom.contains("foil")) << bom.dump();
  const auto& foil = bom["foil"];
  // Exact coordinates (round-trip) on both sides: only the order of the sums differs.
  EXPECT_NEAR(foil["length_m"].get<double>(), mm * 1e-3, 1e-9);
  EXPECT_DOUBLE_EQ(foil["width_mm"].get<double>(), 7.0 / 32 * 25.4);
  const double order_m = (mm + static_cast<double>(cuts.size()) * 6.35) * 1.1 * 1e-3;
  EXPECT_NEAR(foil["order_m"].get<double>(), order_m, 1e-9);
  EXPECT_EQ(foil["rolls"].get<int>(), static_cast<int>(std::ceil(order_m / 32.9184)));
  std::printf("foil BOM: %zu pieces, perimeters %.6f m, BOM off by %.3g m, order %.3f m, %d x 36 yd rolls\n",
              cuts.size(), mm * 1e-3, foil["length_m"].get<double>() - mm * 1e-3, foil["order_m"].get<double>(),
              foil["rolls"].get<int>());
  // No came sticks between pieces; the border came stays.
  EXPECT_FALSE(bom["came"].contains("inner")) << bom["came"].dump();
  EXPECT_GT(bom["came"]["border"]["length_m"].get<double>(), 1.3);
  const std::string csv = Slurp(dir + "/Pane_bom.csv");
  EXPECT_EQ(csv.find("inner H came"), std::string::npos) << csv;
  EXPECT_NE(csv.find("came,border came 12.7 mm"), std::string::npos) << csv;
  char line[160];
  std::snprintf(line, sizeof line, " mm) round every piece,,%zu,,,,%.4f,,\n", cuts.size(), mm * 1e-3);
  EXPECT_NE(csv.find(line), std::string::npos) << csv << "\nwanted: " << line;  // 0.05 mm: the CSV's 4 decimals
  EXPECT_NE(Slurp(dir + "/Pane.svg").find("copper foil"), std::string::npos) << "the legend names the foil";
  glassgen_test::RemoveTree(dir);
  glassgen_test::RemoveTree(dir + ".log");
}

TEST(PatternCli, JoiningLeadIsTheDefaultByteForByte) {
  const std::string a = TempDir("lead-default"), b = TempDir("lead-given"), f = TempDir("foil-given");
  const std::string args = "window --name Pane --size 300x400 --cell 50 --seed 4 --formats svg,dxf,bom,json,inc,png "
                           "--max-screen-px 120";
  ASSERT_EQ(Glassgen(args + " --out " + a, a + ".log"), 0) << Slurp(a + ".log");
  ASSERT_EQ(Glassgen(args + " --joining lead --out " + b, b + ".log"), 0) << Slurp(b + ".log");
  ASSERT_EQ(Glassgen(args + " --joining foil --out " + f, f + ".log"), 0) << Slurp(f + ".log");
  // NAME.inc's header quotes the command line, which names --out and
  // --joining, and NAME.json records the arguments as given ("args").
  auto body = [](const std::string& path) {
    std::string s = Slurp(path);
    auto drop_line = [&s](const char* start) {
      size_t c = s.find(start);
      if (c != std::string::npos) s.erase(c, s.find('\n', c) - c);
    };
    if (path.size() > 4 && path.compare(path.size() - 4, 4, ".inc") == 0) drop_line("// Command: ");
    if (path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0) drop_line("\"args\": ");
    return s;
  };
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    ++files;
    EXPECT_TRUE(body(a + "/" + name) == body(b + "/" + name)) << name;
  }
  EXPECT_GE(files, 10);
  // And foil changes what it should.
  for (const char* name : {"/Pane.svg", "/Pane.dxf", "/Pane_bom.csv", "/Pane_came.inc", "/Pane_lead.png"})
    EXPECT_FALSE(body(a + name) == body(f + name)) << name;
  for (const std::string& p : {a, b, f, a + ".log", b + ".log", f + ".log"}) glassgen_test::RemoveTree(p);
}

// Colours layer alone, rasterised at the id layer's resolution, names at every
// texel more than one texel from a line the colour of the cell the id layer
// names. The id layer is NAME_id.png when the image-layers stage is built in,
// else our own rasterisation of the JSON polygons (texel centres).
void CheckColoursAgainstIds(bool want_png) {
  std::string dir = TempDir(want_png ? "ids" : "ids-own");
  const double R = 1.5;  // texels per mm
  char extra[64];
  std::snprintf(extra, sizeof extra, " --px-per-mm %g", R);
  bool have_png = want_png &&
                  Glassgen(std::string(kWindow) + " --out " + dir + " --formats png,svg,json" + extra, dir + ".log") == 0;
  if (!have_png) {
    ASSERT_EQ(Glassgen(std::string(kWindow) + " --out " + dir + " --formats svg,json", dir + ".log"), 0)
        << Slurp(dir + ".log");
  }
  auto j = nlohmann::json::parse(Slurp(dir + "/Pane.json"));
  const double W = j["window"]["width"].get<double>(), H = j["window"]["height"].get<double>();
  std::vector<Polygon> cells;
  std::vector<uint32_t> colors;
  for (auto& c : j["cells"]) {
    Polygon p;
    for (auto& v : c["polygon"]) p.push_back({v[0].get<double>(), v[1].get<double>()});
    cells.push_back(p);
    colors.push_back(c.contains("color") ? std::stoul(c["color"].get<std::string>().substr(1), nullptr, 16) : 0x808080u);
  }
  int tw = static_cast<int>(std::lround(W * R)), th = static_cast<int>(std::lround(H * R));
  std::vector<uint16_t> ids(static_cast<size_t>(tw) * static_cast<size_t>(th), 0);
  double r = R;
  if (have_png && Exists(dir + "/Pane_id.png")) {
    const glassgen_test::Image id = glassgen_test::ReadImage(dir + "/Pane_id.png");
    ASSERT_TRUE(id.ok()) << id.error;
    ASSERT_EQ(id.format, "uint16");
    ASSERT_EQ(id.nc, 1);
    tw = id.w, th = id.h;
    r = tw / W;
    ids.assign(static_cast<size_t>(tw) * static_cast<size_t>(th), 0);
    const std::vector<int> stored = id.Ints();
    std::copy(stored.begin(), stored.end(), ids.begin());
    std::printf("[ ids ] using Pane_id.png %dx%d (%.3f texels/mm)\n", tw, th, r);
  } else {
    have_png = false;
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        Vec2 p{(x + 0.5) / r, H - (y + 0.5) / r};
        for (size_t c = 0; c < cells.size(); ++c)
          if (ContainsConvex(cells[c], p)) {
            ids[static_cast<size_t>(y) * tw + x] = static_cast<uint16_t>(c + 1);
            break;
          }
      }
    std::printf("[ ids ] own rasterisation of the JSON polygons %dx%d (texel centres)\n", tw, th);
  }
  // The colours layer alone.
  std::string svg = Slurp(dir + "/Pane.svg");
  std::regex other("(<g inkscape:groupmode=\"layer\" id=\"(cartoon|cut|labels|legend|warnings)\"[^>]*)>");
  std::string only = std::regex_replace(svg, other, "$1 style=\"display:none\">");
  ASSERT_NE(only, svg);
  std::ofstream(dir + "/colours.svg") << only;
  char cmd[512];
  std::snprintf(cmd, sizeof cmd, "rsvg-convert -d %.17g -p %.17g '%s/colours.svg' -o '%s/colours.png'", r * 25.4, r * 25.4,
                dir.c_str(), dir.c_str());
  ASSERT_EQ(Sh(cmd), 0);
  const glassgen_test::Image colours = glassgen_test::ReadImage(dir + "/colours.png");
  ASSERT_TRUE(colours.ok()) << colours.error;
  ASSERT_EQ(colours.format, "uint8");
  const int pw = colours.w, ph = colours.h, nch = colours.nc;
  ASSERT_GE(pw, tw);
  ASSERT_GE(ph, th);
  const std::vector<int> px = colours.Ints();
  long checked = 0, wrong = 0, far_off = 0;
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) {
      int id = ids[static_cast<size_t>(y) * tw + x];
      if (id == 0) continue;
      const Polygon& cell = cells[static_cast<size_t>(id - 1)];
      Vec2 p{(x + 0.5) / r, H - (y + 0.5) / r};
      double d = 1e300;
      for (size_t k = 0; k < cell.size(); ++k) d = std::min(d, Inside(cell[k], cell[(k + 1) % cell.size()], p));
      if (d < -1.0 / r) ++far_off;  // the id layer names a cell more than a texel away
      if (d <= 1.0 / r) continue;   // within a texel of a line
      ++checked;
      const int* q = &px[(static_cast<size_t>(y) * pw + x) * nch];
      uint32_t want = colors[static_cast<size_t>(id - 1)];
      int dr = std::abs(q[0] - static_cast<int>(want >> 16 & 255)), dg = std::abs(q[1] - static_cast<int>(want >> 8 & 255)),
          db = std::abs(q[2] - static_cast<int>(want & 255));
      if (std::max({dr, dg, db}) > 1 || (nch == 4 && q[3] != 255)) {
        if (wrong < 5) ADD_FAILURE() << "texel " << x << "," << y << " cell " << id - 1;
        ++wrong;
      }
    }
  std::printf("[ ids ] %ld texels compared (%s), %ld wrong, %ld far from their cell\n", checked,
              have_png ? "Pane_id.png" : "own raster", wrong, far_off);
  EXPECT_GT(checked, tw * th / 2);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(far_off, 0);
  glassgen_test::RemoveTree(dir);
  glassgen_test::RemoveTree(dir + ".log");
}

TEST(PatternCli, ColoursLayerMatchesTheIdLayer) { CheckColoursAgainstIds(true); }
TEST(PatternCli, ColoursLayerMatchesOwnRasterOfTheJson) { CheckColoursAgainstIds(false); }

// Inkscape (optional: skipped when not installed) reads the layers at 1:1.
TEST(PatternCli, InkscapeReadsTheLayersAtOneToOne) {
  if (Sh("command -v inkscape >/dev/null 2>&1") != 0) GTEST_SKIP() << "inkscape is not installed";
  std::string dir = TempDir("ink");
  // --fix-small none: flagged pieces, so that the warnings layer has marks to hold.
  ASSERT_EQ(Glassgen(std::string(kWindow) + " --out " + dir + " --formats svg --fix-small none", dir + ".log"), 0)
      << Slurp(dir + ".log");
  ASSERT_EQ(Sh("HOME='" + dir + "' inkscape --query-all '" + dir + "/Pane.svg' > '" + dir + "/query.txt' 2>/dev/null"), 0);
  std::string q = Slurp(dir + "/query.txt");
  std::map<std::string, std::vector<double>> boxes;
  std::istringstream in(q);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string part;
    while (std::getline(ss, part, ',')) f.push_back(part);
    if (f.size() == 5) boxes[f[0]] = {std::stod(f[1]), std::stod(f[2]), std::stod(f[3]), std::stod(f[4])};
  }
  for (const char* layer : {"colours", "cartoon", "cut", "labels", "legend", "warnings"})
    EXPECT_TRUE(boxes.count(layer)) << layer << "\n" << q.substr(0, 500);
  // Inkscape reports px at 96 per inch: the colours layer spans the 300 x 400 mm window.
  ASSERT_TRUE(boxes.count("colours"));
  EXPECT_NEAR(boxes["colours"][2], 300 * 96 / 25.4, 0.1);
  EXPECT_NEAR(boxes["colours"][3], 400 * 96 / 25.4, 0.1);
  glassgen_test::RemoveTree(dir);
  glassgen_test::RemoveTree(dir + ".log");
}

TEST(PatternCli, SameBytesWhateverThreads) {
  std::string a = TempDir("t1"), b = TempDir("t2");
  const std::string args = std::string(kWindow) + " --formats svg,dxf,bom,json --print letter --fix-small merge";
  ASSERT_EQ(Glassgen(args + " --threads 1 --out " + a, a + ".log"), 0) << Slurp(a + ".log");
  ASSERT_EQ(Glassgen(args + " --threads 2 --out " + b, b + ".log"), 0) << Slurp(b + ".log");
  for (const char* f : {"/Pane.svg", "/Pane.dxf", "/Pane_bom.csv", "/Pane.json", "/Pane_page_01.svg"}) {
    std::string x = Slurp(a + f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_TRUE(x == Slurp(b + f)) << f;
  }
  for (const std::string& p : {a, b, a + ".log", b + ".log"}) glassgen_test::RemoveTree(p);
}

TEST(PatternCli, BadOptionsNameTheFlagAndWriteNothing) {
  std::string dir = TempDir("bad");
  struct Case { const char* args; const char* message; };
  const Case cases[] = {
      {" --formats svg --print a3", "glassgen: --print: unknown paper 'a3'"},
      {" --formats svg --fix-small always", "glassgen: --fix-small: unknown mode 'always'"},
      {" --formats svg --min-angle 200", "glassgen: --min-angle:"},
      {" --formats bom --min-piece x", "glassgen: --min-piece:"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(Glassgen(std::string(kWindow) + c.args + " --out " + dir, dir + ".log"), 2) << c.args;
    EXPECT_NE(Slurp(dir + ".log").find(c.message), std::string::npos) << Slurp(dir + ".log");
    EXPECT_FALSE(Exists(dir + "/Pane.svg"));
    EXPECT_FALSE(Exists(dir + "/Pane_bom.csv"));
  }
  glassgen_test::RemoveTree(dir);
  glassgen_test::RemoveTree(dir + ".log");
}

}  // namespace
}  // namespace glassgen
