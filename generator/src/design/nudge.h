// Cuttable by construction: moves Voronoi sites, each as little as it can,
// until their pieces pass the cuttability checks (cuttability.h). Used for
// photo layouts (photo/), open to any site set (e.g. --fix-small nudge).
//
// Method: the caller's exact check (cells, pieces, CheckCuttability) names
// the flagged sites; for each, a local violation
//   V = sum over the site's cell and its neighbours' cells of
//       max(0, 1 - cut area / (1.05 min_piece)) + max(0, 1 - width / (1.05 min_width))
//     + max(0, 1 - min angle / (1.05 min_angle))
//     + per interior lead edge shorter than 1.05 min_edge: its shortfall / min_edge
//       (an edge the border came cuts may instead vanish under it)
// is recomputed from local cells (half-planes of the 2-ring of Delaunay
// neighbours, clipped to the outline, inset like the glass templates), and
// the site and its neighbours take the least-norm Gauss-Newton step that
// drives V to zero (forward-difference gradient), halved until V drops.
// Rounds repeat until the exact check passes or max_rounds is reached. A
// site stuck at a kink or plateau steps away from its nearest neighbour, or
// (where that is not allowed) to the best of a few nearby positions.
// Cost (design/nudge_local.h): a cell takes its candidates nearest first
// and stops where no farther bisector can reach it; a trial move of one
// site recomputes only the cells whose bisectors it can change. The
// flagged sites of a round run in parallel, each after the earlier ones
// whose neighbourhoods overlap its own: the result is the in-order one for
// any thread count.
// Lattice sites may vanish under the border came and are pulled back
// afterwards (NudgeOptions::pull_back), so the moves are the ones needed.
#pragma once
#include <functional>
#include <vector>

#include "geom/outline.h"
#include "design/cuttability.h"
#include "design/pieces.h"

namespace glassgen {

struct NudgeOptions {
  CutOptions cut;
  PieceOptions pieces;  // the insets of the glass templates (lead or foil), the border came
  int max_rounds = 40;
  // Where site k may go (default: a hair inside the outline). A lattice
  // keeps each site in its own lattice cell (design/nudge_lattice.h).
  std::function<bool(int k, Vec2 p)> allowed;
  // Cells on the outline may vanish or lie all under the border came (a
  // lattice's sites outside the window): no violation when their glass is
  // gone, and a violation that shrinks with the glass when there is little.
  bool border_may_vanish = false;
  double spacing = 0;  // mm, the length scale of steps; 0: sqrt(outline area / sites)
  // The cells are Voronoi cells with x and y divided by these (a lattice of
  // S x T cells: proportional to S and T); 1, 1: plain distances.
  Vec2 axis_scale{1, 1};
  // When nothing is flagged: moves the result does not need go back (each
  // site to its start or half way, where the local violation is no worse).
  bool pull_back = false;
  // Threads for the local moves (same result for any count).
  int threads = 1;
};

struct NudgeResult {
  int rounds = 0;          // exact checks made
  int moves = 0;           // local steps taken
  double max_shift = 0;    // mm, largest distance a site moved in total
  size_t flagged_left = 0; // sites the last exact check flagged
};

// `flagged(sites)` runs the exact check and returns the flagged site indices.
NudgeResult NudgeSites(const Outline& outline, std::vector<Vec2>& sites, const NudgeOptions& options,
                       const std::function<std::vector<int>(const std::vector<Vec2>&)>& flagged);

// The cells of the layout's pieces (one per cell, no merging) that the
// cuttability check flags, ascending: what the exact check of a nudge names.
std::vector<int> FlaggedCells(const Layout& layout, const PieceOptions& pieces, const CutOptions& cut);

// The local violation of site k's neighbourhood (exposed for tests).
double LocalViolation(const Outline& outline, const std::vector<Vec2>& sites, int k, const std::vector<int>& near,
                      const NudgeOptions& options);

}  // namespace glassgen
