// --fix-small nudge for a jittered lattice: the nudge (design/nudge.h) over
// the lattice's sites, each kept inside its own lattice cell, the moves
// recorded in Lattice::moved. The cells stay the exact Voronoi cells of the
// moved sites: ComputeCells, the SIMD kernel and verify all read sites
// through Lattice::SiteOffset, and a site in its own cell is all their
// exactness arguments need (cells/lattice.h).
#pragma once
#include <cstddef>

#include "cells/cells.h"
#include "design/nudge.h"

namespace glassgen {

struct LatticeNudge {
  NudgeResult nudge;
  size_t moved = 0;      // sites off their hashed position
  double max_mm = 0;     // largest move, mm
  double mean_mm = 0;    // mean move over the moved sites, mm
};

// The smallest lattice cell (mm^2) the nudge takes on: twice a hexagon whose
// template clears --min-width and --min-piece with 15% to spare (as photo
// layouts need per piece). Smaller cells cannot all be cut whatever moves.
double MinNudgeCellArea(const CutOptions& cut, double heart);

// Moves sites of `layout` (a lattice layout, no moves yet) and recomputes
// its cells. `o.allowed` and `o.border_may_vanish` are set here.
LatticeNudge NudgeLattice(Layout& layout, const PieceOptions& pieces, NudgeOptions o, const CellOptions& cells);

}  // namespace glassgen
