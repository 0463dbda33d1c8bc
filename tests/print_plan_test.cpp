// The print plan (export/print_plan.h) in-process: every cut vertex is on a
// printed tile, registration marks sit inside both pages of their overlap,
// the test square is inside the printable area and off the pattern area,
// and the 1:1 page is the pattern plus margins. pdf_test checks the same
// plan through pdftoppm rasters of the PDF.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "export/print_plan.h"
#include "export/stage.h"

namespace glassgen {
namespace {

struct Fixture {
  Layout layout;
  Pattern pattern;
  PatternDoc doc;
};

std::unique_ptr<Fixture> Lancet() {
  auto f = std::make_unique<Fixture>();
  Lattice l;
  l.cell_w = l.cell_h = 50, l.jitter = 1, l.seed = 2;
  f->layout = ComputeCells(MakeOutline(OutlineKind::Lancet, 400, 1200, 0.1), l, CellOptions{1});
  f->pattern = BuildPattern(f->layout, {}, {}, PatternOptions{});
  f->doc.layout = &f->layout, f->doc.set = &f->pattern.set, f->doc.report = &f->pattern.report;
  f->doc.bom = &f->pattern.bom, f->doc.codes = f->pattern.codes, f->doc.colors = f->pattern.colors;
  return f;
}

bool In(Vec2 p, Vec2 a, Vec2 b) { return p.x >= a.x && p.x <= b.x && p.y >= a.y && p.y <= b.y; }

const Shape* SquareOf(const PlanPage& p) {
  for (const Shape& s : p.furniture)
    if (s.id == "test-square") return &s;
  return nullptr;
}

class PrintPlanOn : public ::testing::TestWithParam<const char*> {};

TEST_P(PrintPlanOn, EveryCutVertexIsOnAPrintedTile) {
  auto f = Lancet();
  const PrintPlan plan = TiledPlan(f->doc, *FindPaper(GetParam()));
  const double H = f->layout.outline.height;
  int checked = 0;
  for (const Piece& piece : f->pattern.set.pieces)
    for (Vec2 v : piece.cut) {
      const Vec2 p{v.x, H - v.y};
      bool seen = false;
      for (const PlanPage& page : plan.pages) seen = seen || (page.kind == PlanPage::kTile && In(p, page.view0, page.view1));
      EXPECT_TRUE(seen) << p.x << "," << p.y;
      ++checked;
    }
  EXPECT_GT(checked, 500);
  EXPECT_EQ(plan.pages.back().kind, PlanPage::kLegend);
}

TEST_P(PrintPlanOn, MarksOnBothPagesAndSquareOffThePattern) {
  auto f = Lancet();
  const PrintPlan plan = TiledPlan(f->doc, *FindPaper(GetParam()));
  std::map<std::pair<double, double>, int> pages_of_mark;
  for (const PlanPage& page : plan.pages) {
    const Shape* sq = SquareOf(page);
    ASSERT_NE(sq, nullptr);
    const Vec2 a = sq->pts[0], b = sq->pts[1];
    EXPECT_DOUBLE_EQ(b.x - a.x, 50);
    EXPECT_DOUBLE_EQ(b.y - a.y, 50);
    EXPECT_TRUE(In(a, {kPageMargin, kPageMargin}, {plan.width - kPageMargin, plan.height - kPageMargin}));
    EXPECT_TRUE(In(b, {kPageMargin, kPageMargin}, {plan.width - kPageMargin, plan.height - kPageMargin}));
    if (page.kind != PlanPage::kTile) continue;
    // The content area [at, at + view size] and the square do not meet.
    const Vec2 c1 = page.at + (page.view1 - page.view0);
    EXPECT_TRUE(b.x < page.at.x || a.x > c1.x || b.y < page.at.y || a.y > c1.y);
    for (const Shape& m : page.marks) {
      if (m.kind != Shape::kCircle) continue;
      EXPECT_TRUE(In(m.pts[0], page.view0 + Vec2{6, 6}, page.view1 - Vec2{6, 6})) << "whole mark on the page";
      ++pages_of_mark[{m.pts[0].x, m.pts[0].y}];
    }
  }
  EXPECT_FALSE(pages_of_mark.empty());
  for (const auto& [at, n] : pages_of_mark) EXPECT_EQ(n, 2) << at.first << "," << at.second;
}

INSTANTIATE_TEST_SUITE_P(Papers, PrintPlanOn, ::testing::Values("a4", "letter"),
                         [](const auto& info) { return std::string(info.param); });

TEST(PrintPlan, WholePageIsThePatternPlusMargins) {
  auto f = Lancet();
  const PrintPlan plan = WholePlan(f->doc);
  ASSERT_EQ(plan.pages.size(), 1u);
  EXPECT_DOUBLE_EQ(plan.width, 400 + 2 * kPageMargin);
  EXPECT_GT(plan.height, 1200 + 2 * kPageMargin + kTestSquare);
  const Shape* sq = SquareOf(plan.pages[0]);
  ASSERT_NE(sq, nullptr);
  EXPECT_GT(sq->pts[0].y, kPageMargin + 1200) << "below the pattern";
}

}  // namespace
}  // namespace glassgen
