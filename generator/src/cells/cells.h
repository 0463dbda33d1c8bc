// Exact Voronoi cells of a jittered grid, clipped to a window outline.
//
// Contract: the diagram is taken in lattice units (x / S, y / T) and scaled
// to millimetres. Topology is exact: every decision is an exact in-circle
// predicate on exactly represented local coordinates, so the neighbour
// relation equals that of the true diagram, four or more cocircular sites
// give one vertex (no zero-length edges), and cells computed in different
// local frames agree. Every vertex is computed once, from its canonical
// generators in one frame, so cells that share it share its id and double:
// Voronoi vertices are rounded circumcentres (error ~1e-15 lattice units) of
// the three smallest lattice labels of the sites there, clip vertices are
// interpolated along the edge as the lower cell sees it. Cells are ordered
// by lattice row, then column; ids are their indices.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "geom/geometry.h"
#include "cells/lattice.h"
#include "geom/outline.h"
#include "geom/subdivision.h"

namespace glassgen {

// Edges shorter than this (lattice units) are merged into a vertex: it is
// the vertex accuracy verify checks, and glassgen and verify both apply it.
extern const double kMinEdge;

// The window's cells: outline, lattice and the subdivision (cell ids in
// lattice row order, then column; index[c] is the window-relative lattice
// index; vertices each once, shared by exact key).
struct Layout {
  Outline outline;
  Lattice lattice;
  Subdivision subdivision;
  // Sites mode (cells/site_cells.h): every site, mm; index[c].i names cell c's. Empty: the lattice's sites.
  std::vector<Vec2> sites;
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

}  // namespace glassgen
