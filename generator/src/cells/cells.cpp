#include "cells/cells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>

#include "cells/fast_cells.h"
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

// Per lattice row: x-intervals (lattice units) where a cell of that row
// surely lies inside the outline (inner) or may touch it (outer).
struct RowBand {
  double y0, y1;
  double inner_lo = 1, inner_hi = 0;  // empty by default
  double outer_lo = 1, outer_hi = 0;
};

// `reach` widens the band (lattice units) beyond the cells' own reach.
RowBand MakeBand(const Polygon& poly, double ymin, double ymax, int64_t j, double reach = 0) {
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


// ---- The grid the cells are computed on ------------------------------------
//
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

struct Topology {
  std::vector<int32_t> begin, count;  // per grid label; count 0: not computed
  std::vector<int32_t> gens;          // edge k of a cell: the neighbour across it
  // The neighbour labels of cell `label` (nullptr when not computed).
  const int32_t* Ring(int64_t label, int* n) const {
    *n = count[static_cast<size_t>(label)];
    return *n ? gens.data() + begin[static_cast<size_t>(label)] : nullptr;
  }
};

// Row j of the exact topology by the SIMD kernel (cells/fast_cells.h): the
// band's columns are one run; the grid's margin of 6 covers the kernel's 3.
void FastTopologyRow(const Grid& g, const RowBand& band, int64_t j, std::vector<int32_t>& labels,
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
  labels.reserve(labels.size() + rc.gen.size());
  cells.reserve(cells.size() + static_cast<size_t>(ib - ia));
  for (int64_t c = 0; c < ib - ia; ++c) {
    const int64_t self = g.Label(ia + c, j);
    const uint32_t k0 = rc.start[static_cast<size_t>(c)], k1 = rc.start[static_cast<size_t>(c) + 1];
    for (uint32_t k = k0; k < k1; ++k) {
      int dx, dy;
      UnpackOffset(rc.gen[k], &dx, &dy);
      labels.push_back(static_cast<int32_t>(self + dy * g.gnx + dx));
    }
    cells.push_back({self, static_cast<int32_t>(k1 - k0)});
  }
}

Topology ComputeTopology(const Grid& g, NeighborSearch search, int threads) {
  auto site = [&](int64_t a, int64_t b) { return g.Offset(a, b); };
  const int64_t r0 = g.j0 - 3, nrows = g.j1 - g.j0 + 6;
  std::vector<std::vector<int32_t>> rows(static_cast<size_t>(nrows));
  std::vector<std::vector<std::pair<int64_t, int32_t>>> cells(static_cast<size_t>(nrows));
  ParallelRows(threads, nrows, [&](int64_t r) {
    const int64_t j = r0 + r;
    const RowBand band = MakeBand(g.clip, g.ymin - 3, g.ymax + 3, j, 3);
    if (!(band.outer_lo <= band.outer_hi)) return;
    if (search == NeighborSearch::Exact) return FastTopologyRow(g, band, j, rows[static_cast<size_t>(r)],
                                                                cells[static_cast<size_t>(r)]);
    detail::CellBuilder b({0, 0});
    for (int64_t i = g.i0 - 3; i < g.i1 + 3; ++i) {
      if (static_cast<double>(i) + 2.5 < band.outer_lo || static_cast<double>(i) - 1.5 > band.outer_hi) continue;
      detail::BuildCell(site, i, j, search, b);
      const size_t before = rows[static_cast<size_t>(r)].size();
      b.ExportLabels(rows[static_cast<size_t>(r)], i, j, g.g0i, g.g0j, g.gnx);
      cells[static_cast<size_t>(r)].push_back(
          {g.Label(i, j), static_cast<int32_t>(rows[static_cast<size_t>(r)].size() - before)});
    }
  });
  Topology t;
  t.begin.assign(g.offsets.size(), 0);
  t.count.assign(g.offsets.size(), 0);
  size_t total = 0;
  for (auto& row : rows) total += row.size();
  t.gens.reserve(total);
  for (size_t r = 0; r < rows.size(); ++r) {
    size_t at = t.gens.size();
    for (auto [label, n] : cells[r]) {
      t.begin[static_cast<size_t>(label)] = static_cast<int32_t>(at);
      t.count[static_cast<size_t>(label)] = n;
      at += static_cast<size_t>(n);
    }
    t.gens.insert(t.gens.end(), rows[r].begin(), rows[r].end());
    rows[r] = {};
  }
  return t;
}

// ---- Vertices, each computed once from its canonical generators ------------

// The three smallest labels of the sites around vertex v of cell p, where v
// lies between p's edges to a and to b (CCW). Walks the cells around v:
// three for a generic vertex, more where four or more sites are cocircular,
// so every cell names v alike. Falls back to {p, a, b} where the walk leaves
// the computed cells (vertices far outside the window).
std::array<int64_t, 3> CanonicalTriple(const Topology& t, int64_t p, int64_t a, int64_t b) {
  std::array<int64_t, 3> best{p, a, b};
  std::sort(best.begin(), best.end());
  const std::array<int64_t, 3> fallback = best;
  int64_t x = b, y = p;
  for (int step = 0; step < 16; ++step) {
    int n;
    const int32_t* ring = t.Ring(x, &n);
    if (!ring) return fallback;
    int k = 0;
    while (k < n && ring[k] != y) ++k;
    if (k == n) return fallback;
    const int64_t next = ring[(k + 1) % n];
    if (next == a) return best;
    if (next == p) return fallback;
    if (next < best[2]) {
      best[2] = next;
      std::sort(best.begin(), best.end());
    }
    y = x, x = next;
  }
  return fallback;
}

// The circumcentre of three sites in the frame of the first one's lattice
// cell, then moved to window lattice units: a function of the labels only.
Vec2 VoronoiVertex(const Grid& g, const std::array<int64_t, 3>& s) {
  const int64_t i = g.I(s[0]), j = g.J(s[0]);
  const Vec2 p = g.Offset(i, j);
  auto local = [&](int64_t label) {
    const int64_t a = g.I(label), b = g.J(label);
    const Vec2 o = g.Offset(a, b);
    return Vec2{static_cast<double>(a - i) + o.x, static_cast<double>(b - j) + o.y};
  };
  const Vec2 a = local(s[1]), b = local(s[2]);
  const detail::Vertex cc = detail::Circumcentre(a.x - p.x, a.y - p.y, b.x - p.x, b.y - p.y);
  return {(p.x + cc.x) + static_cast<double>(i), (p.y + cc.y) + static_cast<double>(j)};
}

// ---- Clipping with named vertices ------------------------------------------

struct KeyedVertex {
  Vec2 pos;       // window lattice units
  VertexKey key;
  int64_t label;  // across the edge to the next vertex: a grid label or an outline edge (< 0)
};
using KeyedPolygon = std::vector<KeyedVertex>;

// Where outline edges k' (earlier) and k meet: the outline corner between
// them when adjacent, else the lines' intersection (an intermediate vertex
// that later edges cut away).
Vec2 OutlineMeet(const Polygon& clip, int kp, int k) {
  const int n = static_cast<int>(clip.size());
  if (kp == (k + n - 1) % n) return clip[static_cast<size_t>(k)];
  if (k == (kp + n - 1) % n) return clip[static_cast<size_t>(kp)];
  const Vec2 p = clip[static_cast<size_t>(kp)], d = clip[static_cast<size_t>((kp + 1) % n)] - p;
  const Vec2 a = clip[static_cast<size_t>(k)], e = clip[static_cast<size_t>((k + 1) % n)] - a;
  const double t = Cross(a - p, e) / Cross(d, e);
  return p + t * d;
}

// ClipHalfPlane (geom/geometry.h) for a cell `self` whose vertices carry
// keys. A new vertex on a cell edge is computed from the edge's endpoints in
// the order the lower-labelled cell sees them, so both cells of the edge get
// the same double; on an outline edge it is an outline corner. Exact
// duplicates are kept: the builder merges them alike in every cell.
void ClipKeyed(KeyedPolygon& poly, KeyedPolygon& out, int64_t self, const Grid& g, int k) {
  const size_t m = poly.size(), nclip = g.clip.size();
  const Vec2 a0 = g.clip[static_cast<size_t>(k)], d = g.clip[(static_cast<size_t>(k) + 1) % nclip] - a0;
  const double len = Length(d);
  const Vec2 normal{d.y / len, -d.x / len};  // outward for a CCW outline
  const double c = Dot(normal, a0);
  const int64_t edge = OutlineEdgeLabel(k);
  auto side = [&](Vec2 v) {
    const double s = Dot(normal, v) - c;
    return std::fabs(s) <= g.eps ? 0.0 : s;
  };
  bool any_out = false, any_in = false;
  for (const KeyedVertex& v : poly) {
    const double s = side(v.pos);
    any_out |= s > 0, any_in |= s < 0;
  }
  if (!any_out) return;
  out.clear();
  if (any_in) {
    for (size_t q = 0; q < m; ++q) {
      const KeyedVertex& a = poly[q];
      const KeyedVertex& b = poly[(q + 1) % m];
      const double sa = side(a.pos), sb = side(b.pos);
      if (sa <= 0) out.push_back({a.pos, a.key, sb > 0 && sa == 0 ? edge : a.label});
      if (!((sa < 0 && sb > 0) || (sa > 0 && sb < 0))) continue;
      KeyedVertex x{{}, {}, sa < 0 ? edge : a.label};
      if (a.label >= 0) {
        const bool mine = self < a.label;  // orient the edge as the lower cell does
        const KeyedVertex& u = mine ? a : b;
        const KeyedVertex& w = mine ? b : a;
        const double su = mine ? sa : sb, sw = mine ? sb : sa;
        const double t = su / (su - sw);
        x.pos = {u.pos.x + t * (w.pos.x - u.pos.x), u.pos.y + t * (w.pos.y - u.pos.y)};
        x.key = VertexKey::Of(self, a.label, edge);
      } else {
        x.pos = OutlineMeet(g.clip, static_cast<int>(-1 - a.label), k);
        x.key = VertexKey::Of(a.label, edge, kNoLabel);
      }
      out.push_back(x);
    }
  }
  if (out.size() < 3) out.clear();
  std::swap(poly, out);
}

// ---- One window cell -------------------------------------------------------

struct CellWork {
  KeyedPolygon poly, scratch;
};

// Cell (i, j) into `row` (nothing when it misses the window).
void AddWindowCell(const Grid& g, const Topology& topo, const RowBand& band, int64_t i, int64_t j,
                   CellWork& w, SubdivisionBuilder& row) {
  const int64_t self = g.Label(i, j);
  int n;
  const int32_t* ring = topo.Ring(self, &n);
  GLASSGEN_CHECK(ring != nullptr);
  w.poly.resize(static_cast<size_t>(n));
  double bx0 = INFINITY, bx1 = -INFINITY, by0 = INFINITY, by1 = -INFINITY;
  for (int k = 0; k < n; ++k) {
    const int64_t a = ring[(k + n - 1) % n], b = ring[k];
    const std::array<int64_t, 3> s = CanonicalTriple(topo, self, a, b);
    const Vec2 v = VoronoiVertex(g, s);
    w.poly[static_cast<size_t>(k)] = {v, VertexKey::Of(s[0], s[1], s[2]), b};
    bx0 = std::min(bx0, v.x), bx1 = std::max(bx1, v.x);
    by0 = std::min(by0, v.y), by1 = std::max(by1, v.y);
  }
  if (bx1 < band.outer_lo || bx0 > band.outer_hi || by1 < g.ymin || by0 > g.ymax) return;
  const bool inside = by0 >= band.y0 && by1 <= band.y1 && bx0 >= band.inner_lo && bx1 <= band.inner_hi;
  if (!inside)
    for (int k = 0; k < static_cast<int>(g.clip.size()) && !w.poly.empty(); ++k)
      ClipKeyed(w.poly, w.scratch, self, g, k);
  if (w.poly.empty()) return;
  const Vec2 off = g.Offset(i, j);
  row.BeginCell(self, {static_cast<double>(i) + off.x, static_cast<double>(j) + off.y}, {i, j});
  for (const KeyedVertex& v : w.poly) row.AddVertex(v.key, v.pos, v.label);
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

  std::vector<SubdivisionBuilder> rows(static_cast<size_t>(g.j1 - g.j0));
  ParallelRows(threads, g.j1 - g.j0, [&](int64_t r) {
    const int64_t j = g.j0 + r;
    const RowBand band = MakeBand(g.clip, g.ymin, g.ymax, j);
    if (!(band.outer_lo <= band.outer_hi)) return;
    CellWork work;
    for (int64_t i = g.i0; i < g.i1; ++i) {
      // Cheap reject by the lattice cell's reach before any geometry.
      if (static_cast<double>(i) + 2.5 < band.outer_lo || static_cast<double>(i) - 1.5 > band.outer_hi) continue;
      AddWindowCell(g, topo, band, i, j, work, rows[static_cast<size_t>(r)]);
    }
  });
  topo = {}, g.offsets = {};
  SubdivisionBuilder all;
  all.Append(std::move(rows));
  SubdivisionOptions so;
  so.to_mm = {lattice.cell_w, lattice.cell_h};
  so.min_edge = kMinEdge;
  so.min_area = 1e-12;  // lattice units^2: below this a clipped piece is dropped
  so.threads = threads;
  return Layout{outline, lattice, std::move(all).Finish(so), {}};
}

}  // namespace glassgen
