// Fast exact Voronoi cells of one lattice row.
//
// Method: each cell gift-wraps its Delaunay neighbours around its site over
// the fixed block of candidates 5x5 lattice cells minus the centre and the
// corners (20 sites). Decisions are double evaluations with a static forward
// error bound (all coordinates are exact and below 4 in magnitude); a
// comparison the bound cannot decide, an ill-conditioned vertex or a vertex
// disc that may reach a site outside the block sends the cell to the scalar
// path: exact predicates (geom/predicates) over the 7x7 block, which holds
// every possible neighbour (every Delaunay circumradius is < sqrt(2)).
// Several consecutive cells of the row run in lockstep, one per SIMD lane
// (Google Highway, runtime dispatch: the widest target the CPU has).
//
// Contract: the result equals ComputeLocalCell's exact cells (same
// neighbour sets; cocircular sites give one vertex, no zero-length edges);
// vertices are rounded circumcentres in the site's lattice-cell frame.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cells/lattice.h"
#include "geom/geometry.h"

namespace glassgen {

// Site offsets (each coordinate in [0, 1), multiples of 2^-48) around one
// lattice row: row[dy + 3][c] is the offset of the site in column c
// (relative to the row's first cell) of row j + dy, dy in [-3, 3]. Columns
// c in [-3, count + 3) must be readable.
struct SiteRows {
  const Vec2* row[7];
};

// The site offsets of lattice cells [i0, i1) x [j0, j1) and the margin the
// kernel reads, hashed once (tests and benchmarks; ComputeCells has its own
// grid). Rows are filled
// by FillRow (independent: callers may fill them in parallel).
class SiteGrid {
 public:
  SiteGrid(const Lattice& lattice, int64_t i0, int64_t i1, int64_t j0, int64_t j1);
  int64_t rows() const { return ny_; }
  void FillRow(int64_t r);
  SiteRows Row(int64_t j) const { return Row(j, i0_ + 3); }  // c = 0 is column i0; j in [j0, j1)
  SiteRows Row(int64_t j, int64_t i) const;                    // c = 0 is column i, in [i0, i1)

 private:
  const Lattice& lattice_;
  int64_t i0_, j0_, nx_, ny_;  // storage origin (i0 - 3, j0 - 3) and size
  std::vector<Vec2> offsets_;
};

// Unclipped cells of one row, in column order. Cell c's ring is
// [start[c], start[c + 1]); vertices counter-clockwise in the frame of the
// site's lattice cell ([0, 1)^2); edge k runs from vertex k to vertex k + 1
// and is shared with the site at lattice offset UnpackOffset(gen[k]).
struct RowCells {
  std::vector<uint32_t> start;
  std::vector<Vec2> vertex;     // left empty when !with_vertices
  std::vector<uint8_t> gen;
  size_t fallback_cells = 0;    // cells that took the scalar path (statistics)
  // The cells (column c) that took the scalar path, in order. Every other
  // cell's comparisons were all decided by the filter, so no site is
  // cocircular with any of its vertices: each vertex has exactly 3 cells.
  std::vector<int64_t> exact_cells;
  bool with_vertices = true;    // false: topology only (start and gen)
};

inline uint8_t PackOffset(int dx, int dy) { return static_cast<uint8_t>((dx + 3) + 7 * (dy + 3)); }
inline void UnpackOffset(uint8_t g, int* dx, int* dy) {
  *dx = g % 7 - 3;
  *dy = g / 7 - 3;
}

// Appends the cells of `count` consecutive sites (clears `out` first).
void ComputeRowCells(const SiteRows& rows, int64_t count, RowCells& out);

// Name of the SIMD target the dispatcher picked (e.g. "AVX3"), for logs.
const char* FastCellsTarget();

namespace detail {

// The 5x5-minus-corners candidate block and the four corner sites.
constexpr int kBlock = 20;
extern const int8_t kBlockDx[kBlock], kBlockDy[kBlock];
extern const int8_t kCornerDx[4], kCornerDy[4];

// Static error bounds of the double filters (coordinates < 4, see .cpp).
extern const double kTolOrient, kTolCompare, kTolDist;

// What the SIMD path hands the scalar path for one cell.
enum LaneFlag : uint8_t { kLaneOk = 0, kLaneDisc = 1, kLaneExact = 2 };

// A lane's ring from the SIMD path: vertices relative to the site and the
// candidate index (into kBlockDx/Dy) of each edge's neighbour.
struct LaneRing {
  int n;
  const double* vx;  // stride `stride`
  const double* vy;
  const double* gen;
  size_t stride;
};

// Finishes cell c of the row: appends the SIMD ring when `flag` is kLaneOk
// or the disc check clears it, else the scalar exact 7x7 cell.
void FinishCell(const SiteRows& rows, int64_t c, LaneFlag flag, const LaneRing& ring, RowCells& out);

// The scalar exact 7x7 cell c, appended (rows shorter than a SIMD group).
void FinishExactCell(const SiteRows& rows, int64_t c, RowCells& out);

// The per-target SIMD kernel: cells [0, count) of the row.
void RowCellsSimd(const SiteRows& rows, int64_t count, RowCells& out);

}  // namespace detail
}  // namespace glassgen
