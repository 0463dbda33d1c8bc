// Exact Voronoi cells of a jittered grid, clipped to a window outline.
//
// Contract: the diagram is taken in lattice units (x / S, y / T) and scaled
// to millimetres. Topology is exact: every decision is an exact in-circle
// predicate on exactly represented local coordinates, so the neighbour
// relation equals that of the true diagram, four or more cocircular sites
// give one vertex (no zero-length edges), and cells computed in different
// local frames agree. Vertices are rounded circumcentres (error ~1e-15
// lattice units). Cells are ordered by lattice row, then column; ids are
// their indices.
#pragma once
#include <cstdint>
#include <vector>

#include "geom/geometry.h"
#include "cells/lattice.h"
#include "geom/outline.h"
#include "geom/subdivision.h"

namespace glassgen {

// Edges shorter than this (lattice units) are merged into a vertex: it is
// the vertex accuracy verify checks, and glassgen and verify both apply it.
extern const double kMinEdge;

struct Cell {
  int64_t i = 0, j = 0;             // lattice index, window-relative (absolute = origin + i)
  Vec2 site;                         // mm, window frame
  Polygon polygon;                   // mm, counter-clockwise, clipped to the outline
  std::vector<int> edge_neighbors;   // per edge k (vertex k -> k+1): neighbour id or kBorder
  std::vector<int> neighbors;        // sorted ids sharing an edge of positive length
  double area = 0;                   // mm^2
};

struct Layout {
  Outline outline;
  Lattice lattice;
  std::vector<Cell> cells;
};

enum class NeighborSearch {
  Exact,      // rings up to distance 3, stopped by the security radius: exact for any jitter
  ThreeByThree  // the 8 nearest lattice cells only: fast, wrong at full jitter (benchmarks)
};

struct CellOptions {
  int threads = 1;
  NeighborSearch search = NeighborSearch::Exact;
};

Layout ComputeCells(const Outline& outline, const Lattice& lattice, const CellOptions& options = {});

// The unclipped Voronoi cell of site (i, j) in coordinates local to its
// lattice cell (the lattice cell is [0,1)^2), with each edge's generator as
// a window-relative lattice index. Exposed for tests and for the raster.
struct LocalCell {
  Polygon vertices;                                  // CCW, local lattice units
  std::vector<std::pair<int64_t, int64_t>> generators;  // edge k's neighbour lattice index
};
LocalCell ComputeLocalCell(const Lattice& lattice, int64_t i, int64_t j,
                           NeighborSearch search = NeighborSearch::Exact);

}  // namespace glassgen
