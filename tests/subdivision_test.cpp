// The subdivision builder: shared vertices by key, short-edge merging that
// agrees between cells, twins, and dropped cells turning edges into border.
#include <gtest/gtest.h>

#include "geom/subdivision.h"

namespace glassgen {
namespace {

// Two unit squares side by side, cells 10 and 20; outline edges -1..-4 name
// nothing in particular, they only make border vertices distinct.
SubdivisionBuilder TwoSquares(double shift = 0) {
  SubdivisionBuilder b;
  const VertexKey k00 = VertexKey::Of(10, -1, -2), k10 = VertexKey::Of(10, 20, -1);
  const VertexKey k11 = VertexKey::Of(10, 20, -3), k01 = VertexKey::Of(10, -3, -4);
  const VertexKey k20 = VertexKey::Of(20, -1, -5), k21 = VertexKey::Of(20, -3, -5);
  b.BeginCell(10, {0.5, 0.5}, {0, 0});
  b.AddVertex(k00, {0, 0}, -1);
  b.AddVertex(k10, {1, 0}, 20);
  b.AddVertex(k11, {1, 1}, -1);
  b.AddVertex(k01, {0, 1}, -1);
  b.BeginCell(20, {1.5, 0.5}, {1, 0});
  b.AddVertex(k10, {1, 0}, -1);
  b.AddVertex(k20, {2, 0}, -1);
  b.AddVertex(k21, {2, 1 + shift}, -1);
  b.AddVertex(k11, {1, 1}, 10);
  return b;
}

TEST(Subdivision, EqualKeysShareOneVertex) {
  Subdivision s = std::move(TwoSquares()).Finish({{2, 3}, 0, 0, 1});
  EXPECT_EQ(CheckSubdivision(s), "");
  ASSERT_EQ(s.cell_count(), 2);
  EXPECT_EQ(s.vertex_count(), 6);
  const CellView a = s.cell(0), b = s.cell(1);
  EXPECT_EQ(a.vertex_id(1), b.vertex_id(0));
  EXPECT_EQ(a.vertex_id(2), b.vertex_id(3));
  EXPECT_EQ(a.across(1), 1);
  EXPECT_EQ(b.across(3), 0);
  EXPECT_EQ(a.twin(1), b.half_edge(3));
  EXPECT_EQ(a.across(0), kBorder);
  EXPECT_EQ(a.vertex(2).x, 2.0);  // to_mm scales x by 2, y by 3
  EXPECT_EQ(a.vertex(2).y, 3.0);
  EXPECT_DOUBLE_EQ(a.area(), 6.0);
  EXPECT_EQ(a.Neighbors(), std::vector<int>{1});
  int edges = 0;  // each edge once: across > cell or border
  for (CellView c : s.cells())
    for (int k = 0; k < c.size(); ++k) edges += c.across(k) > c.id() || c.across(k) == kBorder;
  EXPECT_EQ(edges, 7);
}

TEST(Subdivision, ShortEdgeMergedAlikeInEveryCell) {
  // A third cell on top of cell 20 whose corner sits 1e-12 from (2, 1):
  // merging that edge must move the vertex in cell 20 too.
  SubdivisionBuilder b = TwoSquares();
  b.BeginCell(30, {1.5, 1.5}, {1, 1});
  b.AddVertex(VertexKey::Of(10, 20, -3), {1, 1}, 20);
  b.AddVertex(VertexKey::Of(20, -3, -5), {2, 1}, -1);
  b.AddVertex(VertexKey::Of(30, -5, -6), {2, 1 + 1e-12}, -1);
  b.AddVertex(VertexKey::Of(30, -6, -7), {1, 2}, -1);
  Subdivision s = std::move(b).Finish({{1, 1}, 1e-9, 0, 1});
  ASSERT_EQ(s.cell_count(), 3);
  EXPECT_EQ(s.cell(2).size(), 3);
  EXPECT_EQ(s.cell(2).vertex_id(1), s.cell(1).vertex_id(2));
  EXPECT_EQ(s.cell(2).across(0), 1);
}

TEST(Subdivision, DroppedCellLeavesBorder) {
  SubdivisionBuilder b = TwoSquares();
  b.BeginCell(40, {9, 9}, {5, 5});  // a sliver with no area
  b.AddVertex(VertexKey::Of(40, -8, -9), {9, 9}, 10);
  b.AddVertex(VertexKey::Of(40, -9, -10), {9.5, 9}, -1);
  b.AddVertex(VertexKey::Of(40, -10, -8), {10, 9}, -1);
  b.BeginCell(50, {0, 0}, {6, 6});
  b.CancelCell();
  Subdivision s = std::move(b).Finish({{1, 1}, 0, 1e-12, 1});
  EXPECT_EQ(s.cell_count(), 2);
  EXPECT_EQ(CheckSubdivision(s), "");
}

TEST(Subdivision, AppendKeepsOrder) {
  SubdivisionBuilder a = TwoSquares(), rest;
  rest.BeginCell(30, {1.5, 1.5}, {1, 1});
  rest.AddVertex(VertexKey::Of(10, 20, -3), {1, 1}, 20);
  rest.AddVertex(VertexKey::Of(20, -3, -5), {2, 1}, -1);
  rest.AddVertex(VertexKey::Of(30, -5, -6), {1, 2}, -1);
  a.Append(std::move(rest));
  Subdivision s = std::move(a).Finish({});
  ASSERT_EQ(s.cell_count(), 3);
  EXPECT_EQ(s.index[2].j, 1);
  EXPECT_EQ(s.cell(2).vertex_id(0), s.cell(0).vertex_id(2));
}

}  // namespace
}  // namespace glassgen
