// Invariants of the exact cells, and agreement with CGAL on hard cases.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "cells/cells.h"
#include "cells/local_cell.h"
#include "geom/predicates.h"
#include "cells/verify.h"
#include "geom/outline.h"
#include "support/hard_cases.h"

namespace glassgen {
namespace {

using Fixture = glassgen_test::HardCase;

Layout Make(const Fixture& f, int threads = 1) {
  Lattice l;
  l.cell_w = f.s, l.cell_h = f.t, l.jitter = f.jitter, l.seed = f.seed, l.origin_i = f.oi, l.origin_j = f.oj;
  Outline o = MakeOutline(*ParseOutlineKind(f.outline), f.w, f.h, f.Tolerance());
  return ComputeCells(o, l, CellOptions{threads});
}

void CheckInvariants(const Fixture& f, const Layout& layout) {
  SCOPED_TRACE(std::string("fixture ") + f.name + " seed " + std::to_string(f.seed));
  ASSERT_FALSE(layout.subdivision.empty());
  double sum = 0;
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
    const CellView c = layout.subdivision.cell(static_cast<int>(id));
    sum += c.area();
    ASSERT_GE(c.polygon().size(), 3u) << "cell " << id;
    // Convex and counter-clockwise, in lattice units so tolerances are scale-free.
    Polygon lat;
    for (Vec2 v : c.polygon()) lat.push_back(layout.lattice.FromMm(v));
    EXPECT_TRUE(IsConvexCcw(lat, 1e-9)) << "cell " << id;
    // No repeated vertices (closed, no zero-length edges).
    for (size_t k = 0; k < lat.size(); ++k) EXPECT_FALSE(lat[k] == lat[(k + 1) % lat.size()]) << "cell " << id;
    // The site lies in its own cell when it lies in the window.
    Vec2 site = layout.lattice.FromMm(c.site());
    Polygon win;
    for (Vec2 v : layout.outline.polygon) win.push_back(layout.lattice.FromMm(v));
    if (ContainsConvex(win, site, 1e-9)) {
      EXPECT_TRUE(ContainsConvex(lat, site, 1e-9)) << "cell " << id;
    }
    // Symmetric neighbour relation.
    for (int n : c.Neighbors()) {
      const auto& nn = layout.subdivision.cell(static_cast<int>(static_cast<size_t>(n))).Neighbors();
      EXPECT_TRUE(std::binary_search(nn.begin(), nn.end(), static_cast<int>(id))) << id << " -> " << n;
    }
  }
  EXPECT_NEAR(sum / layout.outline.Area(), 1.0, 1e-10);
}

class HardCases : public ::testing::TestWithParam<Fixture> {};

TEST_P(HardCases, InvariantsHold) {
  const Fixture& f = GetParam();
  CheckInvariants(f, Make(f));
}

TEST_P(HardCases, AgreesWithCgal) {
  const Fixture& f = GetParam();
  Layout layout = Make(f);
  VerifyReport r = VerifyLayout(layout, 1e-9);
  EXPECT_TRUE(r.Ok(1e-9)) << "fixture " << f.name << ": " << r.first_problem << " (max dev " << r.max_vertex_dev << ")";
  EXPECT_EQ(r.cells_compared, layout.subdivision.sites.size());
}

INSTANTIATE_TEST_SUITE_P(Cells, HardCases, ::testing::ValuesIn(glassgen_test::kHardCases),
                         [](const auto& info) { return glassgen_test::HardCaseTestName(info.param); });

TEST(Cells, JitterZeroIsTheRegularGrid) {
  Fixture f{"grid", "rect", 500, 400, 50, 50, 0, 3, 0, 0};
  Layout layout = Make(f);
  ASSERT_EQ(layout.subdivision.sites.size(), 80u);
  for (CellView c : layout.subdivision.cells()) {
    ASSERT_EQ(c.polygon().size(), 4u);  // cocircular corners give one vertex
    EXPECT_DOUBLE_EQ(c.area(), 2500.0);
    EXPECT_DOUBLE_EQ(c.site().x, (c.index().i + 0.5) * 50);
    EXPECT_LE(c.Neighbors().size(), 4u);  // diagonal cells touch at a point only
  }
}

TEST(Cells, SeedIsAHashInputNotAnOffset) {
  Fixture a{"s1", "rect", 500, 500, 50, 50, 1, 1, 0, 0};
  Fixture b = a;
  b.seed = 2;
  Layout la = Make(a), lb = Make(b);
  size_t moved = 0, n = std::min(la.subdivision.sites.size(), lb.subdivision.sites.size());
  for (size_t k = 0; k < n; ++k) moved += !(la.subdivision.cell(static_cast<int>(k)).site() == lb.subdivision.cell(static_cast<int>(k)).site());
  EXPECT_GT(moved, n * 95 / 100);
}

TEST(Cells, SameResultForAnyThreadCount) {
  Fixture f{"threads", "rose", 900, 900, 20, 20, 1, 21, 0, 0};
  Layout a = Make(f, 1), b = Make(f, 2), c = Make(f, 3);
  ASSERT_EQ(a.subdivision.sites.size(), b.subdivision.sites.size());
  ASSERT_EQ(a.subdivision.sites.size(), c.subdivision.sites.size());
  for (size_t k = 0; k < a.subdivision.sites.size(); ++k) {
    EXPECT_EQ(a.subdivision.cell(static_cast<int>(k)).polygon(), b.subdivision.cell(static_cast<int>(k)).polygon());
    EXPECT_EQ(a.subdivision.cell(static_cast<int>(k)).polygon(), c.subdivision.cell(static_cast<int>(k)).polygon());
    EXPECT_EQ(a.subdivision.cell(static_cast<int>(k)).Neighbors(), c.subdivision.cell(static_cast<int>(k)).Neighbors());
  }
}

TEST(Cells, SweepOverSeedsAndJittersAgreesWithCgal) {
  const double jitters[] = {0, 1e-12, 0.25, 2.0 / 3, 0.9, 1};
  for (double j : jitters)
    for (uint64_t seed = 100; seed < 106; ++seed) {
      Fixture f{"sweep", "arch", 300, 420, 20, 20, j, seed, static_cast<int64_t>(seed) * 7919, -3};
      Layout layout = Make(f);
      VerifyReport r = VerifyLayout(layout, 1e-9);
      EXPECT_TRUE(r.Ok(1e-9)) << "sweep jitter " << j << " seed " << seed << ": " << r.first_problem;
      CheckInvariants(f, layout);
    }
}

TEST(Cells, ThreeByThreeSearchIsWrongSomewhereAtFullJitter) {
  // The fast-but-wrong variant must differ from the exact cells in some
  // cell over a large window: otherwise the benchmark's comparison is moot.
  Lattice l;
  l.jitter = 1, l.seed = 77, l.cell_w = l.cell_h = 1;
  size_t differing = 0;
  for (int64_t j = 0; j < 300 && differing == 0; ++j)
    for (int64_t i = 0; i < 300; ++i) {
      LocalCell a = ComputeLocalCell(l, i, j, NeighborSearch::Exact);
      LocalCell b = ComputeLocalCell(l, i, j, NeighborSearch::ThreeByThree);
      if (a.generators != b.generators) ++differing;
    }
  EXPECT_GT(differing, 0u);
}

TEST(Cells, MovedSitesAtTheirCellsEdgesStayExact) {
  // --fix-small nudge moves sites anywhere in their own lattice cell: the
  // extreme offsets (2^-48 and 1 - 2^-48 from each edge, sites on both
  // sides of a lattice line) must still give CGAL's cells, kernel (with its
  // disc re-checks) and clipping alike. (Four sites within 2^-47 of one
  // lattice corner would make vertices ill-conditioned for any rounded
  // circumcentre; a cuttable window has no such pieces.)
  Lattice l;
  l.jitter = 1, l.seed = 5, l.cell_w = 40, l.cell_h = 30;
  const double lo = 0x1p-48, hi = 1 - 0x1p-48;
  const double a = Lattice::Quantize(0.3), b = Lattice::Quantize(0.7), c = Lattice::Quantize(0.6);
  const Vec2 edges[4] = {{lo, a}, {hi, b}, {c, lo}, {Lattice::Quantize(0.2), hi}};
  for (int64_t j = -3; j < 14; ++j)
    for (int64_t i = -3; i < 14; ++i) {
      const int64_t h = (i * 7 + j * 13 + 100) % 5;
      if (h < 4) l.moved[{i, j}] = edges[h];
    }
  for (const auto& [ij, u] : l.moved) ASSERT_TRUE(Lattice::ValidOffset(u));
  const Outline o = MakeOutline(OutlineKind::Rect, 400, 300, 0.1);
  const Layout layout = ComputeCells(o, l, CellOptions{2});
  EXPECT_EQ(layout.lattice.moved.size(), l.moved.size());
  const VerifyReport r = VerifyLayout(layout, 1e-9);
  EXPECT_TRUE(r.Ok(1e-9)) << r.first_problem;
  EXPECT_GT(r.cells_compared, 90u);
  // The moved sites are the cells' sites.
  for (CellView c : layout.subdivision.cells()) {
    const auto it = l.moved.find({c.index().i, c.index().j});
    if (it == l.moved.end()) continue;
    EXPECT_DOUBLE_EQ(c.site().x, (static_cast<double>(c.index().i) + it->second.x) * l.cell_w);
  }
}

TEST(Predicates, InCircleExactOnCocircularSquares) {
  // A naive determinant gets the sign of exactly cocircular squares wrong
  // about half the time; the exact predicate says 0 for all.
  int wrong = 0;
  for (int k = 0; k < 2000; ++k) {
    double x = 0.1 * k + 1e6, y = 0.37 * k - 1e5, s = 0.001 * (k + 1);
    if (InCircle({x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}) != 0) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace glassgen
