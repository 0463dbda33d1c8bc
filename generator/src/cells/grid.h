// Internal to cells/: the grid ComputeCells works on, its exact topology,
// and the window's subdivision built straight from them (grid_cells.cpp).
#pragma once
#include <cstdint>
#include <vector>

#include "geom/geometry.h"
#include "geom/subdivision.h"

namespace glassgen::gridcells {

// Per lattice row: x-intervals (lattice units) where a cell of that row
// surely lies inside the outline (inner) or may touch it (outer).
struct RowBand {
  double y0, y1;
  double inner_lo = 1, inner_hi = 0;  // empty by default
  double outer_lo = 1, outer_hi = 0;
};

// `reach` widens the band (lattice units) beyond the cells' own reach.
RowBand MakeBand(const Polygon& poly, double ymin, double ymax, int64_t j, double reach = 0);

// Labels are row-major indices into one grid of lattice cells: the cells that
// may reach the window (margin 3), their topology neighbours (3 more, so the
// walk around any vertex of a window cell finds every cell there), and the
// sites those need (3 more).
struct Grid {
  int64_t i0, i1, j0, j1;  // window cells: [i0, i1) x [j0, j1)
  int64_t g0i, g0j, gnx, gny;
  Polygon clip;            // outline, lattice units
  double ymin, ymax, eps;
  std::vector<Vec2> offsets;  // site offset of every grid cell
  int64_t Label(int64_t i, int64_t j) const { return (j - g0j) * gnx + (i - g0i); }
  int64_t I(int64_t label) const { return g0i + label % gnx; }
  int64_t J(int64_t label) const { return g0j + label / gnx; }
  Vec2 Offset(int64_t i, int64_t j) const { return offsets[static_cast<size_t>(Label(i, j))]; }
};

// Every cell's neighbours, counter-clockwise, each as its lattice offset
// packed in a byte (cells/fast_cells.h's PackOffset: a quarter of a label's
// memory, and the kernel's own output).
struct Topology {
  std::vector<int32_t> begin;   // per grid label
  std::vector<uint8_t> count;   // per grid label; 0: not computed
  std::vector<uint8_t> gens;    // edge k of a cell: the packed offset of the neighbour across it,
                                // then kPad bytes so any ring can be read 16 bytes at a time
  static constexpr size_t kPad = 16;
  int64_t delta[49] = {};       // packed offset -> label difference (dy * gnx + dx)
  explicit Topology(int64_t gnx = 0) {
    for (int g = 0; g < 49; ++g) delta[g] = (g / 7 - 3) * gnx + (g % 7 - 3);
  }
  // The packed neighbours of cell `label` (nullptr when not computed).
  const uint8_t* Ring(int64_t label, int* n) const {
    *n = count[static_cast<size_t>(label)];
    return *n ? gens.data() + begin[static_cast<size_t>(label)] : nullptr;
  }
  int64_t Label(int64_t self, uint8_t g) const { return self + delta[g]; }
};

// ---- Clipping with named vertices (grid_clip.cpp) ---------------------------

constexpr int64_t kNoSlot = INT64_MIN;

struct KeyedVertex {
  Vec2 pos;       // window lattice units
  VertexKey key;
  int64_t label;  // across the edge to the next vertex: a grid label or an outline edge (< 0)
  // A Voronoi vertex: its topology slot (Topology::gens index of the cell's
  // ring position); a clip vertex or corner: kNoSlot, then -1 - its id.
  int64_t slot;
};
using KeyedPolygon = std::vector<KeyedVertex>;

// ClipHalfPlane (geom/geometry.h) for a cell `self` whose vertices carry
// keys, against outline edge k of g.clip; `out` is scratch.
void ClipKeyed(KeyedPolygon& poly, KeyedPolygon& out, int64_t self, const Grid& g, int k);

// The window's cells (rows [j0, j1), columns [i0, i1) that reach the
// outline) clipped to g.clip, as a Subdivision in mm. Each Voronoi vertex is
// computed and stored once, by its owner (the smallest lattice label among
// the cells around it), and found by the other cells through the topology;
// only the O(perimeter) clip vertices go through a key table. Frees `topo`
// and g.offsets.
Subdivision BuildGridSubdivision(Grid& g, Topology& topo, const SubdivisionOptions& options);

}  // namespace glassgen::gridcells
