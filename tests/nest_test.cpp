// nest/: templates nested on sheets. Exact checks on the placed polygons:
// no two overlap and each pair is at least the spacing apart, each lies on
// its sheet, each is its template turned only as allowed (0 or 180 degrees
// from the grain for grained glass) and moved; the same input gives the
// same layout; and the sheets are used better than by a shelf packing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geom/geometry.h"
#include "nest/nest.h"

namespace glassgen {
namespace {

double SegmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  auto point_seg = [](Vec2 p, Vec2 s0, Vec2 s1) {
    const Vec2 e = s1 - s0;
    const double t = Dot(e, e) > 0 ? std::clamp(Dot(p - s0, e) / Dot(e, e), 0.0, 1.0) : 0;
    return Length(p - (s0 + t * e));
  };
  const double o1 = Cross(b - a, c - a), o2 = Cross(b - a, d - a), o3 = Cross(d - c, a - c), o4 = Cross(d - c, b - c);
  if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0))) return 0;  // crossing
  return std::min({point_seg(a, c, d), point_seg(b, c, d), point_seg(c, a, b), point_seg(d, a, b)});
}

// Distance between two convex polygons (0 when they meet or one holds the other).
double PolygonDistance(const Polygon& p, const Polygon& q) {
  if (ContainsConvex(p, q[0]) || ContainsConvex(q, p[0])) return 0;
  double d = 1e300;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < q.size(); ++j)
      d = std::min(d, SegmentDistance(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()]));
  return d;
}

// Random convex templates: jittered ellipses of 6-10 vertices.
std::vector<NestItem> Templates(int n, uint32_t seed, bool grain) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<NestItem> items;
  for (int k = 0; k < n; ++k) {
    const int m = 6 + static_cast<int>(u(rng) * 5);
    const double rx = 10 + 40 * u(rng), ry = 8 + 25 * u(rng), turn = u(rng) * 2 * M_PI;
    const Vec2 at{1000 * u(rng), 1000 * u(rng)};
    Polygon p;
    for (int i = 0; i < m; ++i) {
      const double a = 2 * M_PI * (i + 0.3 * u(rng)) / m;
      const Vec2 e{rx * std::cos(a), ry * std::sin(a)};
      p.push_back(at + Vec2{e.x * std::cos(turn) - e.y * std::sin(turn), e.x * std::sin(turn) + e.y * std::cos(turn)});
    }
    items.push_back({p, grain, std::fmod(turn * 180 / M_PI, 180.0)});
  }
  return items;
}

void CheckLayout(const std::vector<NestItem>& items, const NestOptions& o, const NestResult& r) {
  ASSERT_EQ(r.items.size(), items.size());
  for (size_t k = 0; k < items.size(); ++k) {
    const Placement& p = r.items[k];
    ASSERT_GE(p.sheet, 0) << "item " << k << " placed";
    ASSERT_LT(p.sheet, r.sheets);
    // The template turned by the rotation and moved by the offset, exactly.
    const double a = p.rotation * M_PI / 180;
    ASSERT_EQ(p.placed.size(), items[k].outline.size());
    for (size_t v = 0; v < p.placed.size(); ++v) {
      const Vec2 q = items[k].outline[v];
      const Vec2 want = Vec2{std::cos(a) * q.x - std::sin(a) * q.y, std::sin(a) * q.x + std::cos(a) * q.y} + p.offset;
      EXPECT_NEAR(Length(p.placed[v] - want), 0, 1e-9) << "item " << k;
      // On its sheet, half the spacing from its edges.
      EXPECT_GE(p.placed[v].x, o.spacing / 2 - 1e-9);
      EXPECT_GE(p.placed[v].y, o.spacing / 2 - 1e-9);
      EXPECT_LE(p.placed[v].x, o.sheet_w - o.spacing / 2 + 1e-9);
      EXPECT_LE(p.placed[v].y, o.sheet_h - o.spacing / 2 + 1e-9);
    }
    if (items[k].grain) {  // the grain lies along the sheet's x: turned by -grain or 180 - grain
      double g = std::fmod(p.rotation + items[k].grain_deg + 720, 180.0);
      EXPECT_LT(std::min(g, 180 - g), 1e-9) << "item " << k << " rotation " << p.rotation;
    }
  }
  for (size_t i = 0; i < items.size(); ++i)
    for (size_t j = i + 1; j < items.size(); ++j) {
      if (r.items[i].sheet != r.items[j].sheet) continue;
      EXPECT_GE(PolygonDistance(r.items[i].placed, r.items[j].placed), o.spacing - 1e-9) << "items " << i << ", " << j;
    }
}

TEST(Nest, NoOverlapSpacingKeptOnTheSheetOnlyAllowedTurns) {
  for (bool grain : {false, true}) {
    const auto items = Templates(60, grain ? 7 : 8, grain);
    NestOptions o;
    o.sheet_w = 300, o.sheet_h = 200, o.spacing = 3;
    const NestResult r = Nest(items, o);
    SCOPED_TRACE(grain ? "grain" : "no grain");
    CheckLayout(items, o, r);
    std::printf("nest (%s): %d sheets, utilisation %.1f%%; shelf packing %d sheets, %.1f%%\n", grain ? "grain" : "free",
                r.sheets, 100 * r.utilisation, ShelfPack(items, o).sheets, 100 * ShelfPack(items, o).utilisation);
    EXPECT_GT(r.utilisation, ShelfPack(items, o).utilisation);
  }
}

TEST(Nest, SameInputSameLayout) {
  const auto items = Templates(40, 3, false);
  NestOptions o;
  const NestResult a = Nest(items, o), b = Nest(items, o);
  ASSERT_EQ(a.sheets, b.sheets);
  for (size_t k = 0; k < items.size(); ++k) {
    EXPECT_EQ(a.items[k].sheet, b.items[k].sheet);
    EXPECT_EQ(a.items[k].rotation, b.items[k].rotation);
    EXPECT_EQ(a.items[k].offset.x, b.items[k].offset.x);
    EXPECT_EQ(a.items[k].offset.y, b.items[k].offset.y);
  }
}

TEST(Nest, ATemplateLargerThanTheSheetIsLeftUnplaced) {
  std::vector<NestItem> items = {{{{0, 0}, {400, 0}, {400, 10}, {0, 10}}, true, 90}};
  NestOptions o;
  o.sheet_w = o.sheet_h = 305;
  const NestResult r = Nest(items, o);
  EXPECT_EQ(r.items[0].sheet, -1) << "400 mm along a vertical grain does not fit 305 mm";
  EXPECT_EQ(r.sheets, 0);
}

}  // namespace
}  // namespace glassgen
