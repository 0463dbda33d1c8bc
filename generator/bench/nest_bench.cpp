// Nesting against the bounding-box shelf packing (nest/nest.h), on the
// bench windows: every window's cut templates on 305 x 305 mm sheets with
// 3 mm spacing, once as glass without grain (8 turns allowed) and once all
// streaky (grain along the pieces' longest direction, 0 or 180 only).
// Prints a markdown table: sheets and utilisation of both, nesting time.
// Exit 1 if nesting does not beat the shelf packing's utilisation on a
// window (the aim make bench states).
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "cells/cells.h"
#include "design/pieces.h"
#include "geom/outline.h"
#include "glass/glass.h"
#include "nest/nest.h"

namespace {

struct BenchWindow {
  const char* name;
  glassgen::OutlineKind outline;
  double w, h, cell;
  uint64_t seed;
};

}  // namespace

int main() {
  using namespace glassgen;
  const BenchWindow windows[] = {{"pane 420x600, 62 mm", OutlineKind::Rect, 420, 600, 62, 11},
                                 {"lancet 1000x3800, 70 mm", OutlineKind::Lancet, 1000, 3800, 70, 101},
                                 {"arch 1500x3400, 105 mm", OutlineKind::Arch, 1500, 3400, 105, 202},
                                 {"rose 650, 40 mm", OutlineKind::Rose, 650, 650, 40, 1893},
                                 {"rect 600x900, 50 mm", OutlineKind::Rect, 600, 900, 50, 1}};
  std::printf("| window | grain | pieces | sheets nest / shelf | utilisation nest / shelf | nest time |\n");
  std::printf("|---|---|---|---|---|---|\n");
  bool beats = true;
  for (const BenchWindow& bw : windows) {
    Lattice lattice;
    lattice.cell_w = lattice.cell_h = bw.cell, lattice.jitter = 1, lattice.seed = bw.seed;
    const Layout layout = ComputeCells(MakeOutline(bw.outline, bw.w, bw.h, 0.1), lattice, CellOptions{});
    const PieceSet set = BuildPieces(layout, PieceOptions{});
    for (bool grain : {false, true}) {
      std::vector<NestItem> items;
      for (const Piece& p : set.pieces)
        if (!p.covered && p.cut.size() >= 3) items.push_back({p.cut, grain, LongestDirection(p.cut)});
      NestOptions o;
      const auto t0 = std::chrono::steady_clock::now();
      const NestResult nest = Nest(items, o);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const NestResult shelf = ShelfPack(items, o);
      beats = beats && nest.utilisation > shelf.utilisation;
      std::printf("| %s | %s | %zu | %d / %d | %.1f%% / %.1f%% | %.2f s |\n", bw.name, grain ? "0/180" : "none",
                  items.size(), nest.sheets, shelf.sheets, 100 * nest.utilisation, 100 * shelf.utilisation, dt);
    }
  }
  std::printf("\nNesting %s the shelf packing's utilisation on every window.\n", beats ? "beats" : "does NOT beat");
  return beats ? 0 : 1;
}
