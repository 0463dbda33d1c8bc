#include "cells/cells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>

#include "cells/fast_cells.h"
#include "cells/grid.h"
#include "cells/local_cell.h"
#include "geom/predicates.h"
#include "util/error.h"
#include "util/parallel.h"

namespace glassgen {
LocalCell ComputeLocalCell(const Lattice& lattice, int64_t i, int64_t j, NeighborSearch search) {
  LocalCell out;
  detail::BuildLocalCell([&](int64_t a, int64_t b) { return lattice.SiteOffset(a, b); }, i, j, search, out);
  return out;
}


namespace {

// The x-range of a convex polygon's horizontal chord at height y.
bool ChordAt(const Polygon& poly, double y, double* xl, double* xr) {
  double lo = INFINITY, hi = -INFINITY;
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) {
    Vec2 a = poly[k], b = poly[(k + 1) % n];
    if ((a.y <= y && y <= b.y) || (b.y <= y && y <= a.y)) {
      double x = a.y == b.y ? std::min(a.x, b.x) : a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x);
      double x2 = a.y == b.y ? std::max(a.x, b.x) : x;
      lo = std::min(lo, x);
      hi = std::max(hi, x2);
    }
  }
  *xl = lo;
  *xr = hi;
  return lo <= hi;
}

}  // namespace

namespace gridcells {
// `reach` widens the band (lattice units) beyond the cells' own reach.
RowBand MakeBand(const Polygon& poly, double ymin, double ymax, int64_t j, double reach) {
  RowBand band;
  // Vertices lie within sqrt(2) of a site in [j, j+1): a margin of 1.5.
  band.y0 = static_cast<double>(j) - 1.5 - reach;
  band.y1 = static_cast<double>(j) + 2.5 + reach;
  if (band.y1 < ymin || band.y0 > ymax) return band;
  double l0, r0, l1, r1;
  if (band.y0 >= ymin && band.y1 <= ymax && ChordAt(poly, band.y0, &l0, &r0) &&
      ChordAt(poly, band.y1, &l1, &r1)) {
    band.inner_lo = std::max(l0, l1);
    band.inner_hi = std::min(r0, r1);
  }
  double lo = INFINITY, hi = -INFINITY, l, r;
  for (const Vec2& v : poly)
    if (v.y >= band.y0 && v.y <= band.y1) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
  for (double y : {band.y0, band.y1})
    if (ChordAt(poly, y, &l, &r)) lo = std::min(lo, l), hi = std::max(hi, r);
  band.outer_lo = lo - reach;
  band.outer_hi = hi + reach;
  return band;
}
}  // namespace gridcells

namespace {

using gridcells::Grid;
using gridcells::MakeBand;
using gridcells::RowBand;
using gridcells::Topology;

// ---- The grid the cells are computed on ------------------------------------
//
Grid MakeGrid(const Outline& outline, const Lattice& lattice) {
  Grid g;
  g.ymin = INFINITY, g.ymax = -INFINITY;
  for (Vec2 v : outline.polygon) {
    g.clip.push_back(lattice.FromMm(v));
    g.ymin = std::min(g.ymin, g.clip.back().y);
    g.ymax = std::max(g.ymax, g.clip.back().y);
  }
  const double nx_f = outline.width / lattice.cell_w, ny_f = outline.height / lattice.cell_h;
  g.i0 = -3, g.i1 = static_cast<int64_t>(std::ceil(nx_f)) + 3;
  g.j0 = -3, g.j1 = static_cast<int64_t>(std::ceil(ny_f)) + 3;
  g.g0i = g.i0 - 6, g.g0j = g.j0 - 6;
  g.gnx = g.i1 - g.i0 + 12, g.gny = g.j1 - g.j0 + 12;
  g.eps = 1e-13 * std::max({1.0, nx_f, ny_f});
  g.offsets.resize(static_cast<size_t>(g.gnx * g.gny));
  return g;
}

// Rows are independent (util's one pool hands them out); results are kept
// per row and joined in row order, so nothing depends on the thread count.
void ParallelRows(int threads, int64_t nrows, const std::function<void(int64_t)>& body) {
  ParallelFor(nrows, threads, body);
}

// ---- Topology: every cell's neighbour labels, CCW --------------------------

// Row j of the exact topology by the SIMD kernel (cells/fast_cells.h): the
// band's columns are one run; the grid's margin of 6 covers the kernel's 3.
void FastTopologyRow(const Grid& g, const RowBand& band, int64_t j, std::vector<uint8_t>& gens,
                     std::vector<std::pair<int64_t, int32_t>>& cells) {
  int64_t ia = g.i0 - 3, ib = g.i1 + 3;
  while (ia < ib && static_cast<double>(ia) + 2.5 < band.outer_lo) ++ia;
  while (ib > ia && static_cast<double>(ib - 1) - 1.5 > band.outer_hi) --ib;
  if (ia == ib) return;
  SiteRows rows;
  for (int dy = -3; dy <= 3; ++dy) rows.row[dy + 3] = &g.offsets[static_cast<size_t>(g.Label(ia, j + dy))];
  thread_local RowCells rc;
  rc.with_vertices = false;  // positions come from the canonical triples below
  ComputeRowCells(rows, ib - ia, rc);
  gens.insert(gens.end(), rc.gen.begin(), rc.gen.end());
  cells.reserve(cells.size() + static_cast<size_t>(ib - ia));
  for (int64_t c = 0; c < ib - ia; ++c)
    cells.push_back({g.Label(ia + c, j), static_cast<int32_t>(rc.start[static_cast<size_t>(c) + 1] -
                                                              rc.start[static_cast<size_t>(c)])});
}

Topology ComputeTopology(const Grid& g, NeighborSearch search, int threads) {
  auto site = [&](int64_t a, int64_t b) { return g.Offset(a, b); };
  const int64_t r0 = g.j0 - 3, nrows = g.j1 - g.j0 + 6;
  std::vector<std::vector<uint8_t>> rows(static_cast<size_t>(nrows));
  std::vector<std::vector<std::pair<int64_t, int32_t>>> cells(static_cast<size_t>(nrows));
  ParallelRows(threads, nrows, [&](int64_t r) {
    const int64_t j = r0 + r;
    const RowBand band = MakeBand(g.clip, g.ymin - 3, g.ymax + 3, j, 3);
    if (!(band.outer_lo <= band.outer_hi)) return;
    if (search == NeighborSearch::Exact) return FastTopologyRow(g, band, j, rows[static_cast<size_t>(r)],
                                                                cells[static_cast<size_t>(r)]);
    detail::CellBuilder b({0, 0});
    std::vector<int32_t> labels;
    for (int64_t i = g.i0 - 3; i < g.i1 + 3; ++i) {
      if (static_cast<double>(i) + 2.5 < band.outer_lo || static_cast<double>(i) - 1.5 > band.outer_hi) continue;
      detail::BuildCell(site, i, j, search, b);
      labels.clear();
      b.ExportLabels(labels, i, j, g.g0i, g.g0j, g.gnx);
      const int64_t self = g.Label(i, j);
      for (int32_t l : labels) {  // 3x3 neighbours: one row and column at most
        const int64_t d = l - self, dy = d > 1 ? 1 : d < -1 ? -1 : 0;
        rows[static_cast<size_t>(r)].push_back(PackOffset(static_cast<int>(d - dy * g.gnx), static_cast<int>(dy)));
      }
      cells[static_cast<size_t>(r)].push_back({self, static_cast<int32_t>(labels.size())});
    }
  });
  Topology t(g.gnx);
  t.begin.assign(g.offsets.size(), 0);
  t.count.assign(g.offsets.size(), 0);
  size_t total = 0;
  for (auto& row : rows) total += row.size();
  t.gens.reserve(total + Topology::kPad);
  for (size_t r = 0; r < rows.size(); ++r) {
    size_t at = t.gens.size();
    for (auto [label, n] : cells[r]) {
      t.begin[static_cast<size_t>(label)] = static_cast<int32_t>(at);
      GLASSGEN_CHECK(n < 256);
      t.count[static_cast<size_t>(label)] = static_cast<uint8_t>(n);
      at += static_cast<size_t>(n);
    }
    t.gens.insert(t.gens.end(), rows[r].begin(), rows[r].end());
    Release(rows[r]);
  }
  t.gens.resize(total + Topology::kPad, 0);
  return t;
}

}  // namespace

const double kMinEdge = 1e-9;  // lattice units; see SubdivisionOptions::min_edge

Layout ComputeCells(const Outline& outline, const Lattice& lattice, const CellOptions& options) {
  const int threads = std::max(1, options.threads);
  Grid g = MakeGrid(outline, lattice);
  // Site offsets hashed once instead of once per neighbour query.
  ParallelRows(threads, g.gny, [&](int64_t r) {
    for (int64_t c = 0; c < g.gnx; ++c)
      g.offsets[static_cast<size_t>(r * g.gnx + c)] = lattice.SiteOffset(g.g0i + c, g.g0j + r);
  });
  Topology topo = ComputeTopology(g, options.search, threads);

  SubdivisionOptions so;
  so.to_mm = {lattice.cell_w, lattice.cell_h};
  so.min_edge = kMinEdge;
  so.min_area = 1e-12;  // lattice units^2: below this a clipped piece is dropped
  so.threads = threads;
  Subdivision sub = gridcells::BuildGridSubdivision(g, topo, so);
  Release(g.offsets);
  return Layout{outline, lattice, std::move(sub), {}};
}

}  // namespace glassgen
