// Curved lead lines: arcs and biarcs (geom/arc.h), curves stored once in the
// subdivision, the lattice's flowing curves (curves/lead_curves.h) and their
// exact heart inset.
#include <gtest/gtest.h>

#include <cmath>

#include "curves/lead_curves.h"
#include "geom/arc.h"
#include "geom/outline.h"
#include "design/pieces.h"
#include "raster/layers.h"
#include "support/image.h"

namespace glassgen {
namespace {

Layout Window(double w, double h, double cell, double jitter, uint64_t seed = 1) {
  Lattice l;
  l.cell_w = l.cell_h = cell, l.jitter = jitter, l.seed = seed;
  return ComputeCells(MakeOutline(OutlineKind::Rect, w, h, 0.1), l);
}

TEST(Arc, CentreRadiusAndArea) {
  const Arc half{{1, 0}, {-1, 0}, 1};  // counter-clockwise half circle through (0, 1)
  EXPECT_NEAR(ArcRadius(half), 1, 1e-15);
  EXPECT_NEAR(Length(ArcCenter(half)), 0, 1e-15);
  // A positive bulge bows right of a -> b: from (1,0) to (-1,0) that is up.
  EXPECT_NEAR(ArcPoint(half, 0.5).y, 1, 1e-12);
  EXPECT_NEAR(ArcSegmentArea(half), M_PI / 2, 1e-12);
  EXPECT_NEAR(ArcLength(half), M_PI, 1e-12);
  EXPECT_NEAR(ArcDistance(half, {0, 0}), 1, 1e-12);
  EXPECT_NEAR(ArcDistance(half, {0, 3}), 2, 1e-12);
  EXPECT_NEAR(ArcDistance(half, {0, -3}), std::hypot(1, 3), 1e-12);  // past its ends
}

TEST(Arc, BiarcIsTangentContinuousAndMatchesItsEndTurns) {
  const Vec2 a{0, 0}, b{10, 2};
  for (double alpha : {-0.5, 0.0, 0.3})
    for (double beta : {-0.4, 0.0, 0.6}) {
      const Biarc arc = MakeBiarc(a, b, alpha, beta);
      const Arc u{a, arc.joint, arc.bulge1}, w{arc.joint, b, arc.bulge2};
      const Vec2 t0 = ArcTangent(u, 0), t1 = ArcTangent(u, 1), t2 = ArcTangent(w, 0), t3 = ArcTangent(w, 1);
      const double chord = std::atan2(b.y - a.y, b.x - a.x);
      EXPECT_NEAR(std::atan2(t0.y, t0.x) - chord, alpha, 1e-12);
      EXPECT_NEAR(std::atan2(t3.y, t3.x) - chord, beta, 1e-12);
      EXPECT_NEAR(Cross(t1, t2), 0, 1e-12);  // G1 at the joint
      EXPECT_GT(Dot(t1, t2), 0);
    }
}

TEST(Arc, InsetOfADiscIsASmallerDisc) {
  // A circle as four quarter arcs, counter-clockwise, inset by 0.25.
  ArcRing ring;
  const double b = std::tan(M_PI / 8);
  ring.points = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  ring.bulges = {b, b, b, b};
  ring.smooth = {1, 1, 1, 1};
  const ArcRing in = InsetRing(ring, {0.25, 0.25, 0.25, 0.25}, {}, 0);
  ASSERT_EQ(in.size(), 4u);
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(ArcRadius(in.arc(k)), 0.75, 1e-12);
  EXPECT_NEAR(RingArea(in), M_PI * 0.5625, 1e-12);
}

TEST(Curves, CurveZeroIsTheStraightLayout) {
  Layout straight = Window(300, 400, 40, 1), curved = straight;
  CurveLayout(curved, {0.0, 30, 15});
  EXPECT_FALSE(curved.subdivision.curved());
  EXPECT_EQ(CheckSubdivision(curved.subdivision), "");
}

class CurvesOnLattice : public ::testing::TestWithParam<double> {};

TEST_P(CurvesOnLattice, StoredOnceSimpleInBandAndAreasSumToTheOutline) {
  Layout layout = Window(400, 600, 50, GetParam());
  const CurveStats stats = CurveLayout(layout, {1.0, 30, 15});
  const Subdivision& s = layout.subdivision;
  EXPECT_EQ(CheckSubdivision(s), "");
  EXPECT_GT(stats.curves, s.cell_count());
  // Both cells beside an edge read the same arcs, one backwards.
  for (CellView c : s.cells())
    for (int k = 0; k < c.size(); ++k) {
      if (c.twin(k) < 0) continue;
      std::vector<Arc> mine, theirs;
      c.EdgeArcs(k, mine);
      const CellView o = s.cell(c.across(k));
      o.EdgeArcs(c.twin(k) - o.half_edge(0), theirs);
      ASSERT_EQ(mine.size(), theirs.size());
      for (size_t i = 0; i < mine.size(); ++i) {
        const Arc back = Reversed(theirs[theirs.size() - 1 - i]);
        EXPECT_TRUE(mine[i].a == back.a && mine[i].b == back.b && mine[i].bulge == back.bulge);
      }
    }
  double sum = 0;
  for (double a : CurvedAreas(s)) sum += a;
  EXPECT_NEAR(sum / layout.outline.Area(), 1, 1e-12);
  for (int c = 0; c < s.cell_count(); ++c) EXPECT_TRUE(CellRingSimple(s, c)) << "cell " << c;
  for (int k = 0; k < s.curve_count(); ++k) EXPECT_LE(CurveBandRatio(s, k), kCurveBand);
}

TEST_P(CurvesOnLattice, EveryPieceKeepsItsGlassAndTheInsetIsExact) {
  Layout layout = Window(400, 600, 50, GetParam());
  CurveLayout(layout, {1.0, 30, 15});
  PieceOptions po;
  const PieceSet set = BuildPieces(layout, po);
  const PieceSet straight = BuildPieces(Window(400, 600, 50, GetParam()), po);
  for (size_t p = 0; p < set.pieces.size(); ++p) {
    // Slivers may come and go with the bend; real glass stays glass.
    if (straight.pieces[p].cut_area > 20) {
      EXPECT_FALSE(set.pieces[p].covered) << "piece " << p;
    }
    if (set.pieces[p].covered) continue;
    // Every point of the template lies exactly the inset away from the lead
    // (or farther): sampled, against the cell's arcs.
    const ArcRing cut = CutRing(set.pieces[p]);
    const CellView cell = layout.subdivision.cell(set.pieces[p].cells[0]);
    std::vector<Arc> arcs;
    for (int k = 0; k < cell.size(); ++k) cell.EdgeArcs(k, arcs);
    for (Vec2 q : SampleRing(cut, 0.001)) {
      double d = INFINITY;
      for (const Arc& a : arcs) d = std::min(d, ArcDistance(a, q));
      EXPECT_GE(d, 0.8 - 1e-6) << "piece " << p;
    }
  }
}

// The lead layer along curves: the same width everywhere (measured across
// each arc's middle, where no other line is near), cv <= 0.01 as the
// straight lead's.
TEST(CurvedLayers, LeadWidthEvenAlongCurves) {
  Layout layout = Window(400, 300, 50, 0.8, 3);
  CurveLayout(layout, {1.0, 30, 15});
  LayerOptions o;
  o.came = 6.35;
  const LayerSize size = ChooseLayerSize(400, 300, 4, 0, 1e4);
  const Layers L = RasterizeLayers(layout, {}, {}, size, o, LayerMask{false});
  const double sx = 400.0 / L.width;  // mm per texel
  auto lead_at = [&](Vec2 p) { return glassgen_test::SampleBilinear(L.lead, L.width, L.height, 400, 300, p.x, p.y); };
  auto half = [&](Vec2 q, Vec2 n) {
    for (double s = 0; s < 3 * o.came; s += 0.002)
      if (lead_at(q + s * n) < 0.5) return s;
    return 1e9;
  };
  const Subdivision& sub = layout.subdivision;
  std::vector<Arc> all, arcs;
  for (CellView c : sub.cells())
    for (int k = 0; k < c.size(); ++k) c.EdgeArcs(k, all);
  std::vector<double> widths;
  for (int k = 0; k < sub.curve_count(); ++k) {
    const int h = sub.curve_owner[static_cast<size_t>(k)];
    const int cell = static_cast<int>(std::upper_bound(sub.ring_begin.begin(), sub.ring_begin.end(), h) - sub.ring_begin.begin()) - 1;
    arcs.clear();
    sub.cell(cell).EdgeArcs(h - sub.ring_begin[static_cast<size_t>(cell)], arcs);
    for (const Arc& a : arcs) {
      const Vec2 q = ArcPoint(a, 0.5), t = ArcTangent(a, 0.5), n{-t.y, t.x};
      if (q.x < 25 || q.y < 25 || q.x > 375 || q.y > 275) continue;  // clear of the border came
      bool alone = true;  // no other line within reach of the measurement
      for (const Arc& b : all)
        if (!(b.a == a.a && b.b == a.b) && !(b.a == a.b && b.b == a.a) &&
            std::min(ArcDistance(b, q + (0.5 * o.came) * n), ArcDistance(b, q - (0.5 * o.came) * n)) < o.came / 2 + 3 * sx)
          alone = false;
      if (alone) widths.push_back(half(q, n) + half(q, -1.0 * n));
    }
  }
  ASSERT_GT(widths.size(), 40u);
  double mean = 0, var = 0;
  for (double w : widths) mean += w / widths.size();
  for (double w : widths) var += (w - mean) * (w - mean) / widths.size();
  const double cv = std::sqrt(var) / mean;
  std::printf("curved lead width: %zu samples, mean %.4f mm (came %.2f), cv %.5f\n", widths.size(), mean, o.came, cv);
  EXPECT_NEAR(mean, o.came, 0.02);
  EXPECT_LE(cv, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Jitter, CurvesOnLattice, ::testing::Values(0.0, 0.5, 1.0),
                         [](const auto& info) { return "j" + std::to_string(static_cast<int>(info.param * 10)); });

}  // namespace
}  // namespace glassgen
