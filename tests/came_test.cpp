// Came geometry: the came faces and the inset pieces tile the window (no gap,
// no overlap), the came never exceeds its face width (no spikes), and the
// stage writes what --came-style and --came-repr ask for.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "support/support.h"

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <ostream>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "came/came.h"
#include "cells/cells.h"

namespace glassgen {
namespace {

using glassgen_test::ScratchDir;
using glassgen_test::Shell;
using glassgen_test::Slurp;

struct Fixture {
  const char* name;
  OutlineKind kind;
  double w, h, cell, jitter;
  uint64_t seed;
  CameParams came;
};

const Fixture kFixtures[] = {
    {"rect-jitter1", OutlineKind::Rect, 600, 900, 50, 1, 1, {6.35, 12.7, 6}},
    {"grid-jitter0 (4-way joints)", OutlineKind::Rect, 400, 300, 50, 0, 3, {6.35, 12.7, 6}},
    {"grid-offset (edges end on border)", OutlineKind::Rect, 425, 310, 50, 0, 3, {9, 9, 6}},
    {"arch", OutlineKind::Arch, 500, 1000, 45, 1, 2, {6.35, 12.7, 6}},
    {"lancet (acute corners)", OutlineKind::Lancet, 400, 1200, 40, 0.9, 5, {6.35, 12.7, 6}},
    {"rose", OutlineKind::Rose, 700, 700, 60, 1, 7, {5, 10, 5}},
    {"wide came (all-lead cells)", OutlineKind::Rect, 300, 300, 15, 1, 9, {12, 12.7, 6}},
    {"no border came (outline keeps half a came)", OutlineKind::Rect, 300, 200, 40, 1, 4, {6.35, 0, 6}},
    {"thin border came", OutlineKind::Arch, 300, 500, 40, 1, 6, {8, 2, 6}},
};

Layout Make(const Fixture& f) {
  Lattice l;
  l.cell_w = l.cell_h = f.cell, l.jitter = f.jitter, l.seed = f.seed;
  return ComputeCells(MakeOutline(f.kind, f.w, f.h, 0.05), l);
}

// Signed distance from p to the line of a -> b, positive to the left (inside a CCW polygon).
double LeftDistance(Vec2 a, Vec2 b, Vec2 p) { return Cross(b - a, p - a) / Length(b - a); }

class CameTiling : public ::testing::TestWithParam<Fixture> {};

TEST_P(CameTiling, FacesAndInsetsTileTheWindow) {
  const Fixture& f = GetParam();
  SCOPED_TRACE(std::string("fixture ") + f.name + " seed " + std::to_string(f.seed));
  Layout layout = Make(f);
  CameGeometry geo = BuildCame(layout, f.came);
  ASSERT_EQ(geo.cells.size(), layout.subdivision.sites.size());
  const double area = layout.outline.Area();
  // 1. Areas: lead + glass = window, to rounding.
  EXPECT_NEAR((geo.lead_area + geo.glass_area) / area, 1.0, 1e-9);
  EXPECT_GT(geo.lead_area, 0);

  // 2. Every facet and inset is convex and lies inside its cell; lead is
  // only where it should be (within W/2 of a shared edge or B of the
  // outline: no spikes) and the glass starts no nearer than that (no gaps
  // under a too-thin came).
  struct Piece { Polygon poly; double x0, y0, x1, y1; };
  std::vector<Piece> pieces;
  auto add_piece = [&](const Polygon& p) {
    Piece q{p, 1e300, 1e300, -1e300, -1e300};
    for (Vec2 v : p) q.x0 = std::min(q.x0, v.x), q.y0 = std::min(q.y0, v.y), q.x1 = std::max(q.x1, v.x), q.y1 = std::max(q.y1, v.y);
    pieces.push_back(std::move(q));
  };
  const double tol = 1e-7 * std::max(f.w, f.h);
  const Polygon& outline = layout.outline.polygon;
  const double band = f.came.face > 0 ? std::max(f.came.border, f.came.face / 2) : 0;
  auto to_outline = [&](Vec2 v) {
    double d = 1e300;
    for (size_t k = 0; k < outline.size(); ++k) d = std::min(d, LeftDistance(outline[k], outline[(k + 1) % outline.size()], v));
    return d;
  };
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
    const CellView c = layout.subdivision.cell(static_cast<int>(id));
    const CameCell& cc = geo.cells[id];
    const size_t n = c.polygon().size();
    auto width_of = [&](size_t k) { return c.across(static_cast<int>(k)) == kBorder ? band : f.came.face / 2; };
    for (const CameFacet& fa : cc.facets) {
      ASSERT_EQ(fa.poly.size(), 3u);
      EXPECT_TRUE(IsConvexCcw(fa.poly, 1e-9)) << "cell " << id;
      for (Vec2 v : fa.poly) {
        EXPECT_TRUE(ContainsConvex(c.polygon(), v, tol)) << "cell " << id;
        double excess = band > 0 ? to_outline(v) - band : 1e300;
        for (size_t e = 0; e < n; ++e)
          excess = std::min(excess, LeftDistance(c.polygon()[e], c.polygon()[(e + 1) % n], v) - width_of(e));
        EXPECT_LE(excess, tol) << "spike: cell " << id;
      }
      add_piece(fa.poly);
    }
    if (!cc.inset.empty()) {
      EXPECT_TRUE(IsConvexCcw(cc.inset, 1e-9)) << "cell " << id;
      for (Vec2 v : cc.inset) {
        for (size_t k = 0; k < n; ++k)
          EXPECT_GE(LeftDistance(c.polygon()[k], c.polygon()[(k + 1) % n], v), width_of(k) - tol) << "cell " << id;
        if (band > 0) {
          EXPECT_GE(to_outline(v), band - tol) << "glass inside the border came, cell " << id;
        }
      }
      add_piece(cc.inset);
    }
  }

  // 3. Coverage: points of a fine grid (irrational offsets keep them off
  // the lines) are covered exactly once inside the outline.
  const int nx = 600, ny = static_cast<int>(600 * f.h / f.w);
  const double bx = f.w * 0.03, by = f.h * 0.03;  // look a little outside too
  const int gx = 64, gy = 64;
  std::vector<std::vector<int>> bins(static_cast<size_t>(gx * gy));
  auto bin_of = [&](double x, double y) {
    int i = std::clamp(static_cast<int>(x / layout.outline.width * gx), 0, gx - 1);
    int j = std::clamp(static_cast<int>(y / layout.outline.height * gy), 0, gy - 1);
    return j * gx + i;
  };
  for (size_t p = 0; p < pieces.size(); ++p) {
    int i0 = bin_of(pieces[p].x0, pieces[p].y0) % gx, j0 = bin_of(pieces[p].x0, pieces[p].y0) / gx;
    int i1 = bin_of(pieces[p].x1, pieces[p].y1) % gx, j1 = bin_of(pieces[p].x1, pieces[p].y1) / gx;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) bins[static_cast<size_t>(j * gx + i)].push_back(static_cast<int>(p));
  }
  long gaps = 0, overlaps = 0, samples = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      Vec2 p{-bx + (f.w + 2 * bx) * (i + 0.5 + 0.1234567 * M_SQRT2) / nx, -by + (f.h + 2 * by) * (j + 0.5 + 0.0765432 * M_PI) / ny};
      int count = 0;
      for (int q : bins[static_cast<size_t>(bin_of(p.x, p.y))])
        if (ContainsConvex(pieces[static_cast<size_t>(q)].poly, p, 0)) ++count;
      // (Pieces lie inside their cells, checked above, so covered points are
      // inside the outline; the outline test is only needed for uncovered ones.)
      ++samples;
      if (count == 0 && ContainsConvex(layout.outline.polygon, p, 0)) ++gaps;
      if (count > 1) ++overlaps;
    }
  }
  EXPECT_EQ(gaps, 0) << "of " << samples << " samples";
  EXPECT_EQ(overlaps, 0) << "of " << samples << " samples";
}

void PrintTo(const Fixture& f, std::ostream* os) { *os << f.name; }

INSTANTIATE_TEST_SUITE_P(Fixtures, CameTiling, ::testing::ValuesIn(kFixtures),
                         [](const ::testing::TestParamInfo<Fixture>& info) {
                           std::string s;
                           for (const char* c = info.param.name; *c && *c != ' '; ++c)
                             s += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
                           return s + "_" + std::to_string(info.index);
                         });

// The mesh2 is watertight by construction: ridge vertices are the
// subdivision's shared vertex ids, so every mesh edge is used by exactly two
// triangles (front, back, flange and outline walls close the surface).
TEST_P(CameTiling, Mesh2IsWatertight) {
  const Fixture& f = GetParam();
  SCOPED_TRACE(std::string("fixture ") + f.name);
  Layout layout = Make(f);
  CameGeometry geo = BuildCame(layout, f.came);
  // The mesh NAME_came.inc holds (and NAME_Came and NAME_On_Surface build).
  const CameMesh mesh = BuildCameMesh(layout, geo, f.came, 0, geo.cells.size());
  ASSERT_FALSE(mesh.faces.empty());
  std::map<std::pair<size_t, size_t>, int> uses;
  for (const CameMesh::Face& t : mesh.faces)
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t.v[k], t.v[(k + 1) % 3]), std::max(t.v[k], t.v[(k + 1) % 3])}];
  size_t bad = 0;
  for (const auto& [edge, n] : uses) bad += n != 2;
  EXPECT_EQ(bad, 0u) << "of " << uses.size() << " mesh edges";
  EXPECT_GT(uses.size(), layout.subdivision.sites.size());
}

TEST(Came, CentroidOfAreaAndOfDegeneratePolygons) {
  // The one Centroid (geom/geometry.h) that the came fans and the piece labels share.
  const Polygon tri = {{0, 0}, {6, 0}, {0, 3}};
  EXPECT_DOUBLE_EQ(Centroid(tri).x, 2);
  EXPECT_DOUBLE_EQ(Centroid(tri).y, 1);
  // No area: the vertex mean, not the first vertex.
  const Polygon line = {{0, 0}, {1, 1}, {5, 5}};
  EXPECT_DOUBLE_EQ(Centroid(line).x, 2);
  EXPECT_DOUBLE_EQ(Centroid(line).y, 2);
  EXPECT_DOUBLE_EQ(Centroid(Polygon{{4, 2}, {6, 4}}).x, 5);
  EXPECT_DOUBLE_EQ(Centroid(Polygon{}).x, 0);
}

TEST(Came, SolderBeadIsRoundedMoreThanLead) {
  // --joining foil: the bead's flange-edge normals tilt further from the
  // vertical than lead's (a half-round profile), on the same window.
  const Layout layout = Make({"foil", OutlineKind::Rect, 200, 200, 40, 1, 2, {}});
  auto steepest = [&](const CameParams& p) {
    CameMesh m = BuildCameMesh(layout, BuildCame(layout, p), p, 0, layout.subdivision.sites.size());
    double most = 0;
    for (const auto& n : m.normals)
      if (n.z != 0) most = std::max(most, std::atan2(std::hypot(n.x, n.y), std::fabs(n.z)) * 180 / M_PI);
    return most;
  };
  CameParams bead{kSolderBeadWidth, 12.7, kSolderBeadDepth};
  bead.rounding = kSolderBeadRounding;
  const double lead = steepest({6.35, 12.7, 6}), solder = steepest(bead);
  EXPECT_GT(solder, 70);
  EXPECT_LT(solder, 80);
  EXPECT_LT(lead, 60);
}

TEST(Came, FourWayJointsOfAGridAreSquare) {
  // Jitter 0: every interior vertex is a 4-way cross. A square cell away
  // from the border has a square of glass W smaller, and its came is the
  // ring of 8 triangles (two per side, ridge on the cell edge).
  Fixture f = kFixtures[1];
  Layout layout = Make(f);
  CameGeometry geo = BuildCame(layout, f.came);
  const double s = f.cell, w = f.came.face;
  int interior = 0;
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
    const CellView c = layout.subdivision.cell(static_cast<int>(id));
    bool border = false;
    for (int nb : c.Across()) border |= nb == kBorder;
    double x0 = 1e300, y0 = 1e300;
    for (Vec2 v : c.polygon()) x0 = std::min(x0, v.x), y0 = std::min(y0, v.y);
    if (border || c.polygon().size() != 4 || x0 < f.came.border || y0 < f.came.border ||
        x0 + s > f.w - f.came.border || y0 + s > f.h - f.came.border)
      continue;
    ++interior;
    const CameCell& cc = geo.cells[id];
    ASSERT_EQ(cc.inset.size(), 4u) << "cell " << id;
    EXPECT_NEAR(SignedArea(cc.inset), (s - w) * (s - w), 1e-9) << "cell " << id;
    EXPECT_EQ(cc.facets.size(), 8u) << "cell " << id;
    double lead = 0;
    for (const CameFacet& fa : cc.facets) {
      lead += SignedArea(fa.poly);
      EXPECT_NEAR(fa.width, w / 2, 1e-9) << "cell " << id;
    }
    EXPECT_NEAR(lead, s * s - (s - w) * (s - w), 1e-9) << "cell " << id;
  }
  EXPECT_GT(interior, 10);
}

TEST(Came, BorderCameIsABandAlongTheOutline) {
  // A cell that comes within B of the outline without touching it is cut
  // back by the border came too: no glass within B of the outline anywhere.
  Fixture f = kFixtures[0];
  Layout layout = Make(f);
  CameGeometry geo = BuildCame(layout, f.came);
  int trimmed = 0;
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
    bool touches = false;
    for (int nb : layout.subdivision.cell(static_cast<int>(id)).Across()) touches |= nb == kBorder;
    if (touches) continue;
    for (Vec2 v : layout.subdivision.cell(static_cast<int>(id)).polygon())
      if (std::min({v.x, v.y, f.w - v.x, f.h - v.y}) < f.came.border - f.came.face / 2) {
        ++trimmed;
        for (Vec2 g : geo.cells[id].inset) EXPECT_GE(std::min({g.x, g.y, f.w - g.x, f.h - g.y}), f.came.border - 1e-9);
        break;
      }
  }
  EXPECT_GT(trimmed, 0) << "fixture should have cells near the border that do not touch it";
}

TEST(Came, StressPerCellAreasAndOrientation) {
  // Many small windows: every outline, jitter 0..1, came from hairline to
  // wider than the cells. Per cell, the facets are CCW triangles whose areas
  // sum to the cell minus its glass (with positive orientation this means
  // they tile the ring), and the glass lies inside the cell.
  const OutlineKind kinds[] = {OutlineKind::Rect, OutlineKind::Arch, OutlineKind::Lancet, OutlineKind::Rose};
  int windows = 0;
  for (uint64_t seed = 1; seed <= 48; ++seed) {
    OutlineKind kind = kinds[seed % 4];
    double w = 120 + 37 * (seed % 5), h = kind == OutlineKind::Rose ? w : w * (1.5 + 0.25 * (seed % 3));
    Lattice l;
    l.cell_w = 18 + 5 * (seed % 4), l.cell_h = l.cell_w * (seed % 3 == 0 ? 1.4 : 1), l.jitter = (seed % 5) / 4.0, l.seed = seed;
    Layout layout = ComputeCells(MakeOutline(kind, w, h, 0.05), l);
    CameParams p{0.5 + 2.5 * (seed % 6), (seed % 7 == 0) ? 0 : 3 + 2.0 * (seed % 5), 6};
    CameGeometry geo = BuildCame(layout, p);
    ++windows;
    for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
      const CellView c = layout.subdivision.cell(static_cast<int>(id));
      const CameCell& cc = geo.cells[id];
      double lead = 0;
      for (const CameFacet& f : cc.facets) {
        ASSERT_EQ(f.poly.size(), 3u);
        double a = SignedArea(f.poly);
        EXPECT_GT(a, 0) << "seed " << seed << " cell " << id;
        lead += a;
      }
      double glass = cc.inset.empty() ? 0 : SignedArea(cc.inset);
      EXPECT_NEAR(lead + glass, c.area(), 1e-9 * c.area() + 1e-9) << "seed " << seed << " cell " << id;
      for (Vec2 v : cc.inset) EXPECT_TRUE(ContainsConvex(c.polygon(), v, 1e-9)) << "seed " << seed << " cell " << id;
    }
  }
  EXPECT_EQ(windows, 48);
}

TEST(Came, InsetPerEdgeLabelsEdges) {
  Polygon sq = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  LabeledPolygon in = detail::InsetPerEdge(sq, {1, 2, 3, 4});
  ASSERT_EQ(in.vertices.size(), 4u);
  EXPECT_NEAR(SignedArea(in.vertices), (10 - 1 - 3) * (10 - 2 - 4), 1e-12);
  for (size_t k = 0; k < 4; ++k) {
    // Edge k of the result lies on the moved line of the input edge it names.
    size_t L = static_cast<size_t>(in.labels[k]);
    Vec2 a = sq[L], b = sq[(L + 1) % 4];
    double d = LeftDistance(a, b, in.vertices[k]);
    EXPECT_NEAR(d, 1.0 + L, 1e-12);
    EXPECT_NEAR(LeftDistance(a, b, in.vertices[(k + 1) % 4]), 1.0 + L, 1e-12);
  }
}

TEST(Came, ReprNamesRoundTrip) {
  for (CameRepr r : {CameRepr::Mesh2, CameRepr::Meshes, CameRepr::Prism, CameRepr::Box}) EXPECT_EQ(ParseCameRepr(ToString(r)), r);
  EXPECT_FALSE(ParseCameRepr("sphere_sweep"));
}

// ---- The command.

std::string TempDir(const std::string& tag) { return ScratchDir("came_test_" + tag); }

const std::string kWindow = std::string(GLASSGEN_BIN) + " window --name Tw --size 300x400 --cell 50 --seed 3 -q";

TEST(CameCommand, StylesAndRepresentations) {
  std::string d = TempDir("styles");
  for (const char* repr : {"mesh2", "meshes", "prism", "box"}) {
    auto r = Shell(kWindow + " --formats inc --out " + d + " --came-repr " + repr);
    ASSERT_EQ(r.code, 0) << r.out;
    std::string inc = Slurp(d + "/Tw.inc"), data = Slurp(d + "/Tw_came.inc");
    const bool mesh = repr == std::string("mesh2");
    EXPECT_NE(inc.find("#declare Tw_Came =\n" + std::string(mesh ? "object {\n  SG_Came_Mesh(Tw_Came_Vertices" : "union")),
              std::string::npos) << repr;
    // The mesh's data, in Tw_came.inc whatever the representation (for Tw_On_Surface).
    EXPECT_NE(inc.find("#include \"Tw_came.inc\""), std::string::npos) << repr;
    for (const char* id : {"Tw_Came_Vertices", "Tw_Came_Normals", "Tw_Came_Faces", "Tw_Came_Face_Normals",
                           "Tw_Glass_Vertices", "Tw_Glass_Faces"})
      EXPECT_NE(data.find("#declare " + std::string(id) + " = array["), std::string::npos) << repr << " " << id;
    if (mesh) {
      EXPECT_EQ(inc.find("vertex_vectors"), std::string::npos) << "the mesh belongs in Tw_came.inc";
    }
    EXPECT_NE(inc.find("#declare Tw_Has_Came = true;"), std::string::npos);
    EXPECT_NE(inc.find("#declare Tw_Came_Depth = 6;"), std::string::npos);
    EXPECT_NE(inc.find("#declare Tw_Outline = polygon {"), std::string::npos);
    EXPECT_NE(inc.find("#declare Tw_Glass = object { Tw_Outline texture { Tw_Texture } }"), std::string::npos);
    EXPECT_NE(inc.find("#declare Tw = union { object { Tw_Glass } object { Tw_Came } }"), std::string::npos);
  }
  for (const char* style : {"--came-style painted", "--came-style none", "--came 0"}) {
    const std::string e = TempDir("styles_none");
    auto r = Shell(kWindow + " --formats inc,json --out " + e + " " + style);
    ASSERT_EQ(r.code, 0) << r.out;
    std::string inc = Slurp(e + "/Tw.inc");
    EXPECT_EQ(inc.find("Tw_came.inc"), std::string::npos) << style;
    EXPECT_NE(Shell("test -e " + e + "/Tw_came.inc").code, 0) << style << ": no came data to write";
    EXPECT_NE(inc.find("#declare Tw_Has_Came = false;"), std::string::npos) << style;
    EXPECT_EQ(inc.find("mesh2"), std::string::npos) << style;
    EXPECT_EQ(inc.find("prism"), std::string::npos) << style;
    EXPECT_NE(inc.find("#declare Tw_Came = box { <0, 0, 0>, <0, 0, 0> no_image"), std::string::npos) << style;
    EXPECT_LT(inc.size(), 6000u) << style << ": no geometry written";
  }
  auto bad = Shell(kWindow + " --formats inc --out " + d + " --came-repr sweep");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("glassgen: --came-repr: unknown representation 'sweep'"), std::string::npos) << bad.out;
  auto flat = Shell(kWindow + " --formats inc --out " + d + " --came-depth 0");
  EXPECT_EQ(flat.code, 2);
  EXPECT_NE(flat.out.find("glassgen: --came-depth: must be positive"), std::string::npos) << flat.out;
  EXPECT_EQ(Shell(kWindow + " --formats inc --out " + d + " --came-depth 0 --came-style painted").code, 0);
  // Hidden from --help: it is for the representation benchmark only.
  EXPECT_EQ(Shell(std::string(GLASSGEN_BIN) + " window --help").out.find("--came-repr"), std::string::npos);
}

TEST(CameCommand, SameBytesWhateverThreads) {
  std::string d1 = TempDir("t1"), d2 = TempDir("t2");
  ASSERT_EQ(Shell(kWindow + " --formats inc,json --threads 1 --out " + d1).code, 0);
  ASSERT_EQ(Shell(kWindow + " --formats inc,json --threads 2 --out " + d2).code, 0);
  // The header names the command line (with --threads); the rest must agree.
  auto body = [](std::string s) {
    size_t a = s.find("// Command:"), b = s.find('\n', a);
    return a == std::string::npos ? s : s.erase(a, b - a);
  };
  std::string a = body(Slurp(d1 + "/Tw.inc")), b = body(Slurp(d2 + "/Tw.inc"));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(Slurp(d1 + "/Tw.json"), Slurp(d2 + "/Tw.json"));
}

}  // namespace
}  // namespace glassgen

namespace glassgen {
namespace {

// The came's names parse to their enums and back; anything else is refused.
TEST(CameSpec, NamesRoundTrip) {
  for (const char* s : {"lead", "foil"}) EXPECT_EQ(ToString(*ParseJoining(s)), s);
  for (const char* s : {"geometry", "painted", "none"}) EXPECT_EQ(ToString(*ParseCameStyle(s)), s);
  EXPECT_FALSE(ParseJoining("Foil"));
  EXPECT_FALSE(ParseCameStyle(""));
  CameSpec none;
  none.style = CameStyle::None;
  EXPECT_FALSE(none.Shown());
  EXPECT_FALSE(none.Geometry());
  CameSpec painted;
  painted.style = CameStyle::Painted;
  EXPECT_TRUE(painted.Shown());
  EXPECT_FALSE(painted.Geometry());
  painted.face = 0;
  EXPECT_FALSE(painted.Shown());
}

}  // namespace
}  // namespace glassgen
