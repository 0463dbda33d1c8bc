// Image layers: exact ids, lead coverage against a supersampled reference,
// even lead width, came 0 blending, glass look, thread independence, files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "color/colors.h"
#include "color/palette.h"
#include "raster/layers.h"
#include "util/error.h"
#include "support/support.h"

namespace glassgen {
namespace {

struct Window { const char* name; OutlineKind kind; double w, h, cell; uint64_t seed; double ppm; };
const Window kWindows[] = {
    {"rect", OutlineKind::Rect, 200, 150, 25, 1, 0.8},
    {"arch", OutlineKind::Arch, 160, 240, 20, 7, 0.7},
    {"rose", OutlineKind::Rose, 180, 180, 18, 3, 0.9},
    {"small-cells", OutlineKind::Rect, 120, 90, 6, 11, 1.5},
};

Layout MakeLayout(const Window& w) {
  Lattice l;
  l.cell_w = l.cell_h = w.cell, l.jitter = 1, l.seed = w.seed;
  return ComputeCells(MakeOutline(w.kind, w.w, w.h, 0.05), l, CellOptions{1});
}

LayerSize SizeFor(const Layout& layout, double ppm) {
  return ChooseLayerSize(layout.outline.width, layout.outline.height, ppm, 0, 1e4);
}

Vec2 TexelCentre(const Layout& layout, const Layers& L, double c, double r) {
  return {c * layout.outline.width / L.width, layout.outline.height - r * layout.outline.height / L.height};
}

// Signed distance from p into a convex CCW polygon (positive inside).
double InsideDistance(const Polygon& poly, Vec2 p) {
  double d = 1e300;
  for (size_t k = 0; k < poly.size(); ++k) {
    Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    d = std::min(d, Cross(b - a, p - a) / Length(b - a));
  }
  return d;
}

double SegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double t = std::clamp(Dot(p - a, ab) / Dot(ab, ab), 0.0, 1.0);
  return Length(p - (a + t * ab));
}

// Buckets of ids over a grid of the bounding box, for brute-force references.
struct Grid {
  double cs;
  int nx, ny;
  std::vector<std::vector<int>> b;
  Grid(double w, double h, double cs_) : cs(cs_), nx(static_cast<int>(w / cs_) + 1), ny(static_cast<int>(h / cs_) + 1),
                                         b(static_cast<size_t>(nx) * ny) {}
  void Add(int id, double x0, double y0, double x1, double y1) {
    for (int j = std::max(0, static_cast<int>(y0 / cs)); j <= std::min(ny - 1, static_cast<int>(y1 / cs)); ++j)
      for (int i = std::max(0, static_cast<int>(x0 / cs)); i <= std::min(nx - 1, static_cast<int>(x1 / cs)); ++i)
        b[static_cast<size_t>(j) * nx + i].push_back(id);
  }
  const std::vector<int>& At(Vec2 p) const {
    int i = std::clamp(static_cast<int>(p.x / cs), 0, nx - 1), j = std::clamp(static_cast<int>(p.y / cs), 0, ny - 1);
    return b[static_cast<size_t>(j) * nx + i];
  }
};

TEST(Layers, IdEqualsPointInPolygonAtEveryTexelCentre) {
  for (const Window& w : kWindows) {
    SCOPED_TRACE(w.name);
    Layout layout = MakeLayout(w);
    Layers L = RasterizeLayers(layout, {}, {}, SizeFor(layout, w.ppm), LayerOptions{}, LayerMask{false});
    Grid g(layout.outline.width, layout.outline.height, w.cell);
    for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
      double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
      for (Vec2 v : layout.subdivision.cell(static_cast<int>(id)).polygon()) x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
      g.Add(static_cast<int>(id), x0, y0, x1, y1);
    }
    const double eps = 1e-9 * w.cell;
    size_t mismatches = 0, inside = 0;
    for (int r = 0; r < L.height; ++r)
      for (int c = 0; c < L.width; ++c) {
        Vec2 p = TexelCentre(layout, L, c + 0.5, r + 0.5);
        const int id = L.id[static_cast<size_t>(r) * L.width + c];
        if (id >= 0) {
          ++inside;
          if (InsideDistance(layout.subdivision.cell(static_cast<int>(static_cast<size_t>(id))).polygon(), p) < -eps) ++mismatches;
        } else {
          for (int k : g.At(p))
            if (InsideDistance(layout.subdivision.cell(static_cast<int>(static_cast<size_t>(k))).polygon(), p) > eps) ++mismatches;
        }
      }
    EXPECT_EQ(mismatches, 0u) << L.width << "x" << L.height;
    EXPECT_GT(inside, static_cast<size_t>(L.width) * L.height / 2);
  }
}

// Reference lead: every point within came/2 of a cell edge segment, within
// border_came of the outline, or outside it; 16 x 16 samples a texel.
TEST(Layers, LeadCoverageMatchesSupersampledReference) {
  double worst = 0, sum = 0;
  size_t n = 0;
  // Every window with a border came, and the rose without one (the outline
  // itself is then the lead's edge).
  for (int pass = 0; pass < 5; ++pass) {
    const Window& w = kWindows[pass < 4 ? pass : 2];
    LayerOptions o;
    o.came = 3.2, o.border_came = pass < 4 ? 5 : 0;
    SCOPED_TRACE(std::string(w.name) + " border " + std::to_string(o.border_came));
    Layout layout = MakeLayout(w);
    Layers L = RasterizeLayers(layout, {}, {}, SizeFor(layout, w.ppm), o, LayerMask{false});
    struct Seg { Vec2 a, b; bool border; };
    std::vector<Seg> segs;
    for (CellView c : layout.subdivision.cells())
      for (size_t k = 0; k < c.polygon().size(); ++k) {
        int nb = c.across(static_cast<int>(k));
        if (nb != kBorder && nb < c.id()) continue;  // each shared edge once
        segs.push_back({c.polygon()[k], c.polygon()[(k + 1) % c.polygon().size()], nb == kBorder});
      }
    for (size_t k = 0; k < layout.outline.polygon.size(); ++k)
      segs.push_back({layout.outline.polygon[k], layout.outline.polygon[(k + 1) % layout.outline.polygon.size()], true});
    Grid g(layout.outline.width, layout.outline.height, 4);
    const double reach = std::max(o.came / 2, o.border_came);  // outline: max of the two
    for (size_t k = 0; k < segs.size(); ++k) {
      const Seg& s = segs[k];
      g.Add(static_cast<int>(k), std::min(s.a.x, s.b.x) - reach, std::min(s.a.y, s.b.y) - reach,
            std::max(s.a.x, s.b.x) + reach, std::max(s.a.y, s.b.y) + reach);
    }
    const double diag = Length(TexelCentre(layout, L, 1, 0) - TexelCentre(layout, L, 0, 1));
    for (int r = 0; r < L.height; ++r)
      for (int c = 0; c < L.width; ++c) {
        int hits = 0;
        // Outline distance at the centre decides the whole texel when far from B.
        const Vec2 centre = TexelCentre(layout, L, c + 0.5, r + 0.5);
        const double dc = InsideDistance(layout.outline.polygon, centre);
        const bool decided = std::fabs(dc - o.border_came) > diag;
        // So do the segments, the same way: every sample lies within `diag`
        // of the centre, so a segment nearer than its threshold - diag makes
        // every sample lead, and when none is nearer than threshold + diag no
        // sample is lead by a segment. Those texels count 256 (or what the
        // outline decides) without sampling: the same counts, most texels.
        // Candidates: the buckets of the corner samples (every sample's).
        int by_segs = -1;  // 1: every sample lead; -1: none by a segment; 0: sample each
        for (double fj : {0.5 / 16, 15.5 / 16})
          for (double fi : {0.5 / 16, 15.5 / 16})
            for (int k : g.At(TexelCentre(layout, L, c + fi, r + fj))) {
              const Seg& s = segs[static_cast<size_t>(k)];
              const double t = s.border ? std::max(o.border_came, o.came / 2) : o.came / 2;
              const double d = SegmentDistance(centre, s.a, s.b);
              if (d < t - diag) by_segs = 1;
              else if (d <= t + diag && by_segs < 0) by_segs = 0;
            }
        if (by_segs == 1 || (by_segs < 0 && decided)) hits = by_segs == 1 || dc < o.border_came ? 256 : 0;
        for (int sj = 0; sj < 16 && (by_segs == 0 || (by_segs < 0 && !decided)); ++sj)
          for (int si = 0; si < 16; ++si) {
            Vec2 p = TexelCentre(layout, L, c + (si + 0.5) / 16, r + (sj + 0.5) / 16);
            bool lead = decided ? dc < o.border_came : InsideDistance(layout.outline.polygon, p) < o.border_came;
            for (int k : g.At(p)) {
              if (lead) break;
              const Seg& s = segs[static_cast<size_t>(k)];
              lead = SegmentDistance(p, s.a, s.b) < (s.border ? std::max(o.border_came, o.came / 2) : o.came / 2);
            }
            hits += lead;
          }
        const double err = std::fabs(L.lead[static_cast<size_t>(r) * L.width + c] - hits / 256.0);
        if (err > 1.0 / 16)
          ADD_FAILURE() << w.name << " texel " << c << "," << r << " (of " << L.width << "x" << L.height << "): lead "
                        << L.lead[static_cast<size_t>(r) * L.width + c] << ", reference " << hits / 256.0 << ", id "
                        << L.id[static_cast<size_t>(r) * L.width + c];
        worst = std::max(worst, err);
        sum += err;
        ++n;
      }
  }
  std::printf("lead coverage vs 16x16 reference: %zu texels, mean |error| %.5f, max %.4f\n", n, sum / n, worst);
  // 16 x 16 point sampling of a straight boundary is off by at most 1/16 of
  // the texel (one row or column of samples); the layer is exact up to float.
  EXPECT_LE(worst, 1.0 / 16);
  EXPECT_LE(sum / n, 0.001);
}

// Width of the line (lead >= 0.5, bilinear on the layer) across interior
// edges, at midpoints and one came width from a vertex.
TEST(Layers, LeadWidthSameAtMidpointsAndNextToVertices) {
  Window w{"width", OutlineKind::Rect, 400, 300, 40, 5, 4};
  Layout layout = MakeLayout(w);
  LayerOptions o;
  o.came = 6.35;
  Layers L = RasterizeLayers(layout, {}, {}, SizeFor(layout, w.ppm), o, LayerMask{false});
  const double sx = layout.outline.width / L.width;  // mm per texel
  auto lead_at = [&](Vec2 p) {
    return glassgen_test::SampleBilinear(L.lead, L.width, L.height, layout.outline.width, layout.outline.height, p.x, p.y);
  };
  // Half-width from edge point q along unit normal nrm: first drop below 0.5.
  auto half_width = [&](Vec2 q, Vec2 nrm) {
    for (double s = 0; s < 3 * o.came; s += 0.005)
      if (lead_at(q + s * nrm) < 0.5) return s;
    return 1e9;
  };
  auto angle_at = [](const Polygon& p, size_t k) {  // interior angle at vertex k
    Vec2 a = p[(k + p.size() - 1) % p.size()], b = p[k], c = p[(k + 1) % p.size()];
    return std::acos(std::clamp(Dot(a - b, c - b) / (Length(a - b) * Length(c - b)), -1.0, 1.0));
  };
  std::vector<double> mid, near;
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
    const CellView c = layout.subdivision.cell(static_cast<int>(id));
    const size_t n = c.polygon().size();
    for (size_t k = 0; k < n; ++k) {
      if (c.across(static_cast<int>(k)) == kBorder) continue;
      Vec2 a = c.polygon()[k], b = c.polygon()[(k + 1) % n];
      const double len = Length(b - a);
      if (len < 4 * o.came) continue;
      Vec2 u = (1 / len) * (b - a), in{-u.y, u.x};
      // Stay clear of the border came.
      if (InsideDistance(layout.outline.polygon, a) < 20 || InsideDistance(layout.outline.polygon, b) < 20) continue;
      // Measure where the line's inner boundary belongs to this edge alone: the
      // point came/2 inside is farther than came/2 + 2 texels from every other edge.
      auto alone = [&](Vec2 q) {
        Vec2 p = q + (o.came / 2) * in;
        for (size_t e = 0; e < n; ++e)
          if (e != k && SegmentDistance(p, c.polygon()[e], c.polygon()[(e + 1) % n]) < o.came / 2 + 2 * sx) return false;
        return true;
      };
      Vec2 qm = a + 0.5 * len * u, qa = a + o.came * u, qb = b - o.came * u;
      if (alone(qm)) mid.push_back(half_width(qm, in));
      if (angle_at(c.polygon(), k) >= M_PI / 2 && alone(qa)) near.push_back(half_width(qa, in));
      if (angle_at(c.polygon(), (k + 1) % n) >= M_PI / 2 && alone(qb)) near.push_back(half_width(qb, in));
    }
  }
  ASSERT_GT(mid.size(), 50u);
  ASSERT_GT(near.size(), 50u);
  auto stats = [](const std::vector<double>& v, double& mean, double& dev) {
    mean = 0, dev = 0;
    for (double x : v) mean += x / v.size();
    for (double x : v) dev = std::max(dev, std::fabs(x - mean));
  };
  double mm, md, nm, nd;
  stats(mid, mm, md);
  stats(near, nm, nd);
  std::printf("lead half-width (came/2 = %.4f mm, texel %.3f mm): midpoints %zu mean %.4f max dev %.4f; "
              "next to vertices %zu mean %.4f max dev %.4f\n", o.came / 2, sx, mid.size(), mm, md, near.size(), nm, nd);
  EXPECT_NEAR(mm, o.came / 2, 0.02);
  EXPECT_NEAR(nm, o.came / 2, 0.02);
  EXPECT_NEAR(nm, mm, 0.02);
  EXPECT_LE(md, 0.1 * sx + 0.01);
  EXPECT_LE(nd, 0.1 * sx + 0.01);
}

TEST(Layers, SameBytesWhateverTheThreadCount) {
  Window w{"threads", OutlineKind::Arch, 300, 420, 15, 9, 1.7};
  Layout layout = MakeLayout(w);
  ColorOptions co;
  CellColors cc = ComputeColors(layout, co);
  LayerOptions o;
  Layers ref;
  for (int t : {1, 2, 3, 5}) {
    o.threads = t;
    Layers L = RasterizeLayers(layout, cc.colors, cc.densities, SizeFor(layout, w.ppm), o);
    if (t == 1) { ref = L; continue; }
    EXPECT_EQ(L.id, ref.id) << t;
    EXPECT_EQ(L.lead, ref.lead) << t;
    EXPECT_EQ(L.filter, ref.filter) << t;
    EXPECT_EQ(L.color, ref.color) << t;
  }
}

TEST(Layers, ResolutionAndMemoryBudget) {
  LayerSize s = ChooseLayerSize(600, 900, 0, 500, 1024);
  EXPECT_EQ(s.height, 1000);  // 2 texels per screen pixel over the larger side
  EXPECT_EQ(s.width, 667);
  s = ChooseLayerSize(600, 900, 2.5, 500, 1024);  // --px-per-mm wins
  EXPECT_EQ(s.width, 1500);
  EXPECT_EQ(s.height, 2250);
  try {
    ChooseLayerSize(6000, 9000, 10, 0, 1024);
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("--px-per-mm"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-image-mb"), std::string::npos) << m;
    EXPECT_NE(m.find("60000 x 90000"), std::string::npos) << m;
  }
  EXPECT_THROW(ChooseLayerSize(600, 900, 0, 100000, 1024), InputError);
}

TEST(Layers, ClippedAreaIsExact) {
  Polygon tri{{0, 0}, {4, 0}, {0, 4}};
  EXPECT_NEAR(detail::ClippedArea(tri, 0, 0, 1, 1), 1.0, 1e-15);
  EXPECT_NEAR(detail::ClippedArea(tri, 1, 1, 3, 3), 2.0, 1e-15);  // half of the 2x2 box under x + y = 4
  EXPECT_NEAR(detail::ClippedArea(tri, 5, 5, 6, 6), 0.0, 1e-15);
}

// Without lead: no lead inside, colours meet at the mean across an edge and
// are the cells' own colours away from edges.
TEST(Layers, CameZeroBlendsColoursSmoothly) {
  Window w{"blend", OutlineKind::Rect, 300, 300, 50, 2, 2};
  Layout layout = MakeLayout(w);
  CellColors cc = ComputeColors(layout, ColorOptions{});
  LayerOptions o;
  o.came = 0, o.border_came = 0, o.blend = 10, o.look.amount = 0;
  Layers L = RasterizeLayers(layout, cc.colors, cc.densities, SizeFor(layout, w.ppm), o);
  const double sx = layout.outline.width / L.width;
  size_t far_ok = 0, far = 0;
  double max_jump = 0;
  for (int r = 0; r < L.height; ++r)
    for (int c = 0; c < L.width; ++c) {
      const size_t t = static_cast<size_t>(r) * L.width + c;
      Vec2 p = TexelCentre(layout, L, c + 0.5, r + 0.5);
      if (InsideDistance(layout.outline.polygon, p) > 2 * sx) {
        EXPECT_LT(L.lead[t], 1e-6f);
      }
      const int id = L.id[t];
      if (id < 0) continue;
      if (InsideDistance(layout.subdivision.cell(static_cast<int>(static_cast<size_t>(id))).polygon(), p) > 5.5) {
        ++far;
        uint32_t px = static_cast<uint32_t>(L.color[3 * t]) << 16 | L.color[3 * t + 1] << 8 | L.color[3 * t + 2];
        far_ok += px == cc.colors[static_cast<size_t>(id)];
      }
      if (c + 1 < L.width)
        for (int k = 0; k < 3; ++k)
          max_jump = std::max(max_jump, std::fabs(SrgbToLinear(L.color[3 * t + k] / 255.0) - SrgbToLinear(L.color[3 * t + 3 + k] / 255.0)));
    }
  EXPECT_EQ(far_ok, far);
  // Largest step (linear light) between adjacent texels. Each weight changes
  // by at most texel / blend = 0.05 per texel; normalised over >= 0.5 total
  // weight with up to 3 cells near a vertex the colour moves by at most
  // 3 * 0.05 / 0.5 = 0.3 per texel. Hard borders step by ~1.
  std::printf("came 0, blend 10 mm: largest linear step between adjacent texels %.3f\n", max_jump);
  EXPECT_LE(max_jump, 0.3);
  // The same window without blending steps by far more at cell borders.
  o.blend = 0;
  Layers hard = RasterizeLayers(layout, cc.colors, cc.densities, SizeFor(layout, w.ppm), o);
  double hard_jump = 0;
  for (size_t t = 0; t + 1 < hard.id.size(); ++t)
    for (int k = 0; k < 3; ++k)
      hard_jump = std::max(hard_jump, std::fabs(SrgbToLinear(hard.color[3 * t + k] / 255.0) - SrgbToLinear(hard.color[3 * t + 3 + k] / 255.0)));
  std::printf("came 0, blend 0: largest linear step %.3f\n", hard_jump);
  EXPECT_GT(hard_jump, 0.5);
}

TEST(Layers, GlassLookMixesClearGlassAndAmountZeroIsFlat) {
  Window w{"look", OutlineKind::Rect, 300, 300, 60, 4, 2};
  Layout layout = MakeLayout(w);
  CellColors cc = ComputeColors(layout, ColorOptions{});
  LayerOptions o;
  o.look.amount = 0;
  Layers flat = RasterizeLayers(layout, cc.colors, cc.densities, SizeFor(layout, w.ppm), o);
  for (size_t t = 0; t < flat.id.size(); ++t) {
    const int id = flat.id[t];
    if (id < 0) continue;
    uint32_t px = static_cast<uint32_t>(flat.color[3 * t]) << 16 | flat.color[3 * t + 1] << 8 | flat.color[3 * t + 2];
    ASSERT_EQ(px, cc.colors[static_cast<size_t>(id)]) << t;
    ASSERT_FLOAT_EQ(flat.filter[t], static_cast<float>(cc.densities[static_cast<size_t>(id)]));
  }
  o.look.amount = 0.6, o.look.clouding = 0.5;
  Layers look = RasterizeLayers(layout, cc.colors, cc.densities, SizeFor(layout, w.ppm), o);
  // Mix fraction m = 1 - filter / density, in [0, amount]; mostly an even mix.
  size_t n = 0, mid = 0, lo = 0, hi = 0;
  for (size_t t = 0; t < look.id.size(); ++t) {
    const int id = look.id[t];
    if (id < 0) continue;
    const double m = 1 - look.filter[t] / cc.densities[static_cast<size_t>(id)];
    ASSERT_GE(m, -1e-6);
    ASSERT_LE(m, 0.6 + 1e-6);
    ++n;
    mid += m > 0.15 && m < 0.45;
    lo += m <= 0.15;
    hi += m >= 0.45;
  }
  std::printf("glass look amount 0.6: %.1f%% even mix, %.1f%% near pigment, %.1f%% near clear\n", 100.0 * mid / n,
              100.0 * lo / n, 100.0 * hi / n);
  EXPECT_GT(mid, n / 2);
  EXPECT_GT(lo, n / 50);  // patches of pigment
  EXPECT_GT(hi, n / 200);  // and of clear glass
}

// ---- The command: files, JSON, include.
using glassgen_test::Slurp;

TEST(LayersCli, WritesFourLayersJsonAndInclude) {
  glassgen_test::Scratch scratch("layers_cli");
  const std::string dir = scratch.path();
  auto run = [&](const std::string& extra) {
    std::string cmd = std::string(GLASSGEN_BIN) + " window -q --name Lc --outline arch --size 240x360 --cell 30 --out " +
                      dir + " --formats json,png,inc --max-screen-px 150 " + extra;
    return glassgen_test::Shell(cmd).code;
  };
  ASSERT_EQ(run("--threads 1"), 0);
  auto j = nlohmann::json::parse(Slurp(dir + "/Lc.json"));
  const auto& im = j.at("images");
  EXPECT_EQ(im.at("color"), "Lc_color.png");
  EXPECT_EQ(im.at("height").get<int>(), 300);
  EXPECT_EQ(im.at("width").get<int>(), 200);
  EXPECT_DOUBLE_EQ(im.at("px_per_mm").get<double>(), 300.0 / 360);
  for (const char* layer : {"color", "filter", "lead", "id"}) {
    const glassgen_test::Image s = glassgen_test::ReadImage(dir + "/Lc_" + std::string(layer) + ".png");
    ASSERT_TRUE(s.ok()) << layer << ": " << s.error;
    EXPECT_EQ(s.w, 200);
    EXPECT_EQ(s.h, 300);
    EXPECT_EQ(s.nc, std::string(layer) == "color" ? 3 : 1) << layer;
    EXPECT_EQ(s.format, std::string(layer) == "id" ? "uint16" : "uint8") << layer;
    if (std::string(layer) == "id") {
      const std::vector<int> px = s.Ints();
      ASSERT_EQ(px.size(), 200u * 300u);
      EXPECT_EQ(px[0], 0);  // top-left corner is outside the arch
      EXPECT_EQ(*std::max_element(px.begin(), px.end()), static_cast<int>(j.at("cells").size()));
      EXPECT_GT(px[299 * 200 + 100], 0);  // bottom middle is glass
    }
  }
  // sRGB chunk on the colour layer, gAMA 1.0 on the data layers.
  std::string col = Slurp(dir + "/Lc_color.png"), lead = Slurp(dir + "/Lc_lead.png");
  EXPECT_NE(col.find("sRGB"), std::string::npos);
  EXPECT_NE(lead.find(std::string("gAMA\x00\x01\x86\xa0", 8)), std::string::npos);
  std::string inc = Slurp(dir + "/Lc.inc");
  for (const char* id : {"#declare Lc_Pigment", "#declare Lc_Texture", "#declare Lc_Finish", "\"Lc_lead.png\" gamma 1.0",
                         "\"Lc_filter.png\" gamma 1.0", "\"Lc_color.png\" gamma srgb"})
    EXPECT_NE(inc.find(id), std::string::npos) << id;
  // Same bytes with another thread count.
  std::vector<std::string> before;
  for (const char* f : {"Lc_color.png", "Lc_filter.png", "Lc_lead.png", "Lc_id.png"}) before.push_back(Slurp(dir + "/" + f));
  ASSERT_EQ(run("--threads 2"), 0);
  int k = 0;
  for (const char* f : {"Lc_color.png", "Lc_filter.png", "Lc_lead.png", "Lc_id.png"})
    EXPECT_TRUE(Slurp(dir + "/" + f) == before[static_cast<size_t>(k++)]) << f;
  // A map over the budget is refused naming the flags, exit 2, no files.
  auto big = glassgen_test::Glassgen({"window", "-q", "--name", "Big", "--size", "2000x2000", "--out", dir, "--formats",
                                      "png", "--px-per-mm", "50"});
  EXPECT_EQ(big.code, 2);
  const std::string& err = big.err;
  EXPECT_NE(err.find("--max-image-mb"), std::string::npos) << err;
  EXPECT_FALSE(std::ifstream(dir + "/Big_color.png").good());
}

}  // namespace
}  // namespace glassgen
