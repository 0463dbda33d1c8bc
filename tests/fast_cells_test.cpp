// The fast row kernel (cells/fast_cells.h) against the reference search
// (ComputeLocalCell, itself checked against CGAL in cells_test): the same
// ring of neighbours for every cell, vertices within 1e-9 lattice units, on
// the hard cases: jitter 0 (every vertex 4-way cocircular), 1e-12, 2/3, 1;
// lattice origins up to 1e12; many seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cells/cells.h"
#include "cells/local_cell.h"
#include "cells/fast_cells.h"
#include "hwy/targets.h"

namespace glassgen {
namespace {

struct Case {
  double jitter;
  uint64_t seed;
  int64_t origin_i, origin_j;
  int64_t nx, ny;
};

std::string Name(const Case& c) {
  char b[160];
  std::snprintf(b, sizeof b, "jitter %g seed %llu origin (%lld, %lld)", c.jitter,
                static_cast<unsigned long long>(c.seed), static_cast<long long>(c.origin_i),
                static_cast<long long>(c.origin_j));
  return b;
}

struct Stats {
  size_t cells = 0, mismatches = 0, fallback = 0;
  double max_dev = 0;
};

// Cell c of the row as (generator lattice index, vertex) pairs, rotated so
// the smallest generator comes first (rings may start anywhere).
using Ring = std::vector<std::pair<std::pair<int64_t, int64_t>, Vec2>>;

Ring Canonical(Ring r) {
  size_t first = 0;
  for (size_t k = 1; k < r.size(); ++k)
    if (r[k].first < r[first].first) first = k;
  Ring out(r.begin() + static_cast<long>(first), r.end());
  out.insert(out.end(), r.begin(), r.begin() + static_cast<long>(first));
  return out;
}

Stats Check(const Case& c) {
  Lattice l;
  l.jitter = c.jitter, l.seed = c.seed, l.origin_i = c.origin_i, l.origin_j = c.origin_j;
  l.cell_w = l.cell_h = 1;
  SiteGrid grid(l, 0, c.nx, 0, c.ny);
  for (int64_t r = 0; r < grid.rows(); ++r) grid.FillRow(r);
  Stats st;
  RowCells rc;
  for (int64_t j = 0; j < c.ny; ++j) {
    ComputeRowCells(grid.Row(j), c.nx, rc);
    st.fallback += rc.fallback_cells;
    EXPECT_EQ(rc.start.size(), static_cast<size_t>(c.nx) + 1);
    for (int64_t i = 0; i < c.nx; ++i) {
      const LocalCell ref = ComputeLocalCell(l, i, j);
      Ring a, b;
      for (uint32_t k = rc.start[static_cast<size_t>(i)]; k < rc.start[static_cast<size_t>(i) + 1]; ++k) {
        int dx, dy;
        UnpackOffset(rc.gen[k], &dx, &dy);
        a.push_back({{i + dx, j + dy}, rc.vertex[k]});
      }
      for (size_t k = 0; k < ref.vertices.size(); ++k) b.push_back({ref.generators[k], ref.vertices[k]});
      a = Canonical(a), b = Canonical(b);
      ++st.cells;
      bool same = a.size() == b.size();
      for (size_t k = 0; same && k < a.size(); ++k) {
        same = a[k].first == b[k].first;
        st.max_dev = std::max(st.max_dev, Length(a[k].second - b[k].second));
      }
      if (!same && st.mismatches++ < 3)
        ADD_FAILURE() << Name(c) << ": cell (" << i << ", " << j << "): " << a.size() << " vs " << b.size()
                      << " edges, neighbours differ";
    }
  }
  EXPECT_LE(st.max_dev, 1e-9) << Name(c);
  return st;
}

TEST(FastCells, AgreesWithReferenceOnHardCases) {
  const double jitters[] = {0, 1e-12, 0.25, 2.0 / 3, 0.9, 1, 1 - 0x1p-40};
  const int64_t origins[] = {0, 1000000, 1000000000, 1000000000000LL, -1000000000000LL};
  for (double jit : jitters)
    for (int64_t o : origins)
      for (uint64_t seed : {1ull, 7ull}) {
        const Stats st = Check({jit, seed, o, -o / 3, 40, 24});
        EXPECT_EQ(st.mismatches, 0u) << Name({jit, seed, o, -o / 3, 40, 24});
      }
  // Rows shorter than a SIMD group, and 13 = one group plus an overlapping one.
  for (int64_t nx : {1, 5, 13}) EXPECT_EQ(Check({1, 9, 0, 0, nx, 9}).mismatches, 0u) << nx << " cells a row";
}

TEST(FastCells, EverySimdTargetGivesTheSameCells) {
  // The binary picks its target at run time; each compiled target this CPU
  // runs (AVX-512, AVX2, SSE4, emulated 128-bit) must give exact cells.
  const int64_t targets = hwy::SupportedTargets() & HWY_TARGETS;
  int tried = 0;
  for (int64_t t = targets; t != 0; t &= t - 1) {
    const int64_t target = t & -t;
    hwy::SetSupportedTargetsForTest(target);
    for (double jit : {0.0, 1e-12, 1.0}) {
      const Stats st = Check({jit, 3, 999, 5, 37, 30});
      EXPECT_EQ(st.mismatches, 0u) << hwy::TargetName(target) << " jitter " << jit;
    }
    ++tried;
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(tried, 2);
}

TEST(FastCells, ManyFullJitterCellsIncludingOnesBeyondTheBlock) {
  // ~400 in 1e6 cells have a neighbour outside 5x5-minus-corners: 1.2e5
  // cells exercise the disc test and the 7x7 redo.
  size_t fallback = 0;
  for (uint64_t seed : {1ull, 2ull, 3ull}) {
    const Stats st = Check({1, seed, 12345, -678, 200, 200});
    EXPECT_EQ(st.mismatches, 0u) << "seed " << seed;
    fallback += st.fallback;
  }
  EXPECT_GT(fallback, 0u);
}

TEST(FastCells, TopologyOnlyGivesTheSameRings) {
  Lattice l;
  l.seed = 5;
  SiteGrid grid(l, 0, 300, 0, 40);
  for (int64_t r = 0; r < grid.rows(); ++r) grid.FillRow(r);
  RowCells a, b;
  b.with_vertices = false;
  for (int64_t j = 0; j < 40; ++j) {
    ComputeRowCells(grid.Row(j), 300, a);
    ComputeRowCells(grid.Row(j), 300, b);
    ASSERT_EQ(a.start, b.start) << "row " << j;
    ASSERT_EQ(a.gen, b.gen) << "row " << j;
    EXPECT_TRUE(b.vertex.empty());
  }
}

TEST(FastCells, JitterZeroGivesSquares) {
  Lattice l;
  l.jitter = 0;
  SiteGrid grid(l, 0, 19, 0, 3);
  for (int64_t r = 0; r < grid.rows(); ++r) grid.FillRow(r);
  RowCells rc;
  ComputeRowCells(grid.Row(1), 19, rc);
  for (int64_t i = 0; i < 19; ++i) {
    ASSERT_EQ(rc.start[static_cast<size_t>(i) + 1] - rc.start[static_cast<size_t>(i)], 4u) << "cell " << i;
    for (uint32_t k = rc.start[static_cast<size_t>(i)]; k < rc.start[static_cast<size_t>(i) + 1]; ++k) {
      EXPECT_TRUE(rc.vertex[k].x == 0 || rc.vertex[k].x == 1);
      EXPECT_TRUE(rc.vertex[k].y == 0 || rc.vertex[k].y == 1);
    }
  }
  std::printf("fast cells: SIMD target %s\n", FastCellsTarget());
}

}  // namespace
}  // namespace glassgen
