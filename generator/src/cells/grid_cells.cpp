// BuildGridSubdivision (grid.h): the window's cells straight into the flat
// arrays of a Subdivision, without a builder or keys for interior vertices.
//
// Passes over the window's rows (in parallel, each row writing only its own
// results, so nothing depends on the thread count), then one serial pass over
// the O(perimeter) clip vertices:
//  1. every vertex of every cell: the walk round it (topology) gives its
//     canonical triple and its owner, the cell with the smallest label round
//     it; the owner computes the vertex and stores it in its row, the others
//     keep a pointer to the owner's topology slot. A cell whose site is
//     farther than the vertex reach from the outline is kept whole and needs
//     no position; the others are positioned and clipped (keyed vertices).
//  2. (serial) clip vertices and outline corners get ids by key, in cell order.
//  3. owned ids become global, positions go into the one vertex array.
//  4. per-cell arrays and across labels are written (topology, sites),
//     what only they read is freed, then the rings (vertex table): the peak
//     holds one step's scratch.
// FinishRings (geom/subdivision.h) then merges, drops and renumbers exactly
// as the builder does, so the result is the builder's, byte for byte.
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "cells/fast_cells.h"
#include "cells/grid.h"
#include "cells/local_cell.h"
#include "util/error.h"
#include "util/parallel.h"

namespace glassgen::gridcells {
namespace {

// Every vertex lies within sqrt(2) of its site (every Delaunay circumradius
// of a jittered grid is below sqrt(2): a larger empty disc would hold a
// whole lattice cell and its site); 1.5 leaves room for rounding.
constexpr double kVertexReach = 1.5;

// A cell near the walk's cell p: its label and lattice offset from p.
struct Member {
  int64_t label;
  int dx, dy;
};

// Vertex k of cell p, between its edges to ring[k - 1] (a) and ring[k] (b):
// the three smallest labels of the cells round it (for four or more
// cocircular sites the walk goes round all of them) and the cell with the
// smallest label, with the vertex's position in that cell's ring. Where the
// walk leaves the computed cells (vertices far outside the window): {p, a, b}
// and p itself.
struct Around {
  std::array<Member, 3> triple;
  Member owner;
  int pos;
};

// Three members in increasing label order (a sorting network: std::sort's
// set-up costs more than the sort here, once per vertex of every cell).
inline void Sort3(std::array<Member, 3>& t) {
  auto order = [](Member& x, Member& y) {
    if (x.label > y.label) std::swap(x, y);
  };
  order(t[0], t[1]);
  order(t[1], t[2]);
  order(t[0], t[1]);
}

// UnpackOffset as a table: the walk steps once or twice per vertex, and the
// division by 7 showed in its profile.
struct OffsetTable {
  int8_t dx[49], dy[49];
};
constexpr OffsetTable MakeOffsetTable() {
  OffsetTable t{};
  for (int g = 0; g < 49; ++g) t.dx[g] = static_cast<int8_t>(g % 7 - 3), t.dy[g] = static_cast<int8_t>(g / 7 - 3);
  return t;
}
constexpr OffsetTable kOffsets = MakeOffsetTable();

// The neighbour of x at packed offset g.
inline Member Step(const Topology& t, const Member& x, uint8_t g) {
  return {t.Label(x.label, g), x.dx + kOffsets.dx[g], x.dy + kOffsets.dy[g]};
}

// Position of the neighbour at offset (dx, dy) in a ring of n packed
// offsets, or n. Sixteen bytes at once (Topology::gens is padded for it):
// the hit's position is random, so a scan's early exit mispredicts.
inline int FindInRing(const uint8_t* ring, int n, int dx, int dy) {
  if (dx < -3 || dx > 3 || dy < -3 || dy > 3) return n;
  const uint8_t g = PackOffset(dx, dy);
#ifdef __SSE2__  // every x86-64
  if (n <= 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ring));
    const unsigned m = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_set1_epi8(static_cast<char>(g))))) &
                       ((1u << n) - 1);
    return m ? __builtin_ctz(m) : n;
  }
#endif
  int q = 0;
  while (q < n && ring[q] != g) ++q;
  return q;
}

// In x's ring the vertex is the end of x's edge to the previous cell of the
// walk, y: position (index of y) + 1.
Around WalkVertex(const Topology& t, int64_t p, const uint8_t* ring_p, int n_p, int k) {
  const Member self{p, 0, 0};
  const Member a = Step(t, self, ring_p[(k + n_p - 1) % n_p]), b = Step(t, self, ring_p[k]);
  Around r{{self, a, b}, self, k};
  Sort3(r.triple);
  const std::array<Member, 3> first = r.triple;
  auto fallback = [&] { return Around{first, self, k}; };
  Member x = b, y = self;
  for (int step = 0; step < 16; ++step) {
    int n;
    const uint8_t* ring = t.Ring(x.label, &n);
    if (!ring) return fallback();
    const int q = FindInRing(ring, n, y.dx - x.dx, y.dy - x.dy);
    if (q == n) return fallback();
    const int at = q + 1 < n ? q + 1 : 0;
    const Member next = Step(t, x, ring[at]);
    if (x.label < r.owner.label) r.owner = x, r.pos = at;
    if (next.label == a.label) {
      // In a's ring the vertex starts a's edge to p.
      if (a.label < r.owner.label) {
        const uint8_t* ra = t.Ring(a.label, &n);
        if (!ra) return {r.triple, self, k};
        const int qa = FindInRing(ra, n, -a.dx, -a.dy);
        if (qa == n) return {r.triple, self, k};
        r.owner = a, r.pos = qa;
      }
      return r;
    }
    if (next.label == p) return fallback();
    if (next.label < r.triple[2].label) {
      r.triple[2] = next;
      Sort3(r.triple);
    }
    y = x, x = next;
  }
  return fallback();
}

// The circumcentre of three sites in the frame of the first one's lattice
// cell, then moved to window lattice units: a function of the labels only.
// Offsets are from cell (i, j), the walk's cell.
Vec2 VoronoiVertex(const Grid& g, const std::array<Member, 3>& s, int64_t i, int64_t j) {
  const Vec2 p = g.offsets[static_cast<size_t>(s[0].label)];
  auto local = [&](const Member& m) {
    const Vec2 o = g.offsets[static_cast<size_t>(m.label)];
    return Vec2{static_cast<double>(m.dx - s[0].dx) + o.x, static_cast<double>(m.dy - s[0].dy) + o.y};
  };
  const Vec2 a = local(s[1]), b = local(s[2]);
  const detail::Vertex cc = detail::Circumcentre(a.x - p.x, a.y - p.y, b.x - p.x, b.y - p.y);
  return {(p.x + cc.x) + static_cast<double>(i + s[0].dx), (p.y + cc.y) + static_cast<double>(j + s[0].dy)};
}

struct CellWork {
  KeyedPolygon poly, scratch;
};

// ---- Pass 1: one row ---------------------------------------------------------

// Window cells of the row that have a ring: a run of `size` whole cells
// from column i (their topology rings), or one clipped cell (`size` keyed
// vertices from `first` in RowOut::keyed). Runs keep this a few entries a
// row instead of one per cell.
struct Emit {
  int32_t i;
  int32_t first;  // -1: a run of whole cells
  int32_t size;
  bool whole() const { return first < 0; }
  int32_t cells() const { return whole() ? size : 1; }
};

struct RowOut {
  std::vector<Vec2> owned;  // positions of the vertices the row's cells own, by local id
  std::vector<Emit> cells;
  KeyedPolygon keyed;       // the clipped rings, one after the other
  size_t cell_count = 0, half_edges = 0;
};

// The columns [ia, ib) of each window row whose cells may reach the outline
// (the others are never looked at), and the row's band.
struct RowSpan {
  RowBand band;
  int64_t ia = 0, ib = 0;
};

struct Pass {
  const Grid& g;
  const Topology& topo;
  std::vector<RowSpan> spans;     // per window row r (j = g.j0 + r)
  std::vector<int32_t> vid;       // per topology slot: >= 0 an owned id, < 0 -1 - the owner's slot
  std::vector<RowOut> rows;

  // Whether the cell at offset d from cell (i, j) is looked at in pass 1.
  bool Processed(int64_t i, int64_t j, int dx, int dy) const {
    const int64_t r = j + dy - g.j0;
    if (r < 0 || r >= static_cast<int64_t>(spans.size())) return false;
    return i + dx >= spans[static_cast<size_t>(r)].ia && i + dx < spans[static_cast<size_t>(r)].ib;
  }
  int64_t Slot(int64_t label, int pos) const { return topo.begin[static_cast<size_t>(label)] + pos; }
  int32_t Resolve(int64_t slot) const {
    const int32_t v = vid[static_cast<size_t>(slot)];
    if (v >= 0) return v;
    const int32_t owned = vid[static_cast<size_t>(-1 - static_cast<int64_t>(v))];
    GLASSGEN_CHECK(owned >= 0);  // the owner's walk names itself
    return owned;
  }
};

// Cell (i, j): owns or points to each vertex; kept whole, clipped, or dropped.
void RowCell(Pass& P, int64_t r, int64_t i, std::vector<std::array<Member, 3>>& triples, CellWork& w) {
  const Grid& g = P.g;
  const int64_t j = g.j0 + r, self = g.Label(i, j);
  RowOut& out = P.rows[static_cast<size_t>(r)];
  int n;
  const uint8_t* ring = P.topo.Ring(self, &n);
  GLASSGEN_CHECK(ring != nullptr);
  const RowBand& band = P.spans[static_cast<size_t>(r)].band;
  const Vec2 off = g.Offset(i, j);
  const Vec2 site{static_cast<double>(i) + off.x, static_cast<double>(j) + off.y};
  const bool whole = site.x - kVertexReach >= band.inner_lo && site.x + kVertexReach <= band.inner_hi &&
                     site.y - kVertexReach >= band.y0 && site.y + kVertexReach <= band.y1;
  if (!whole) triples.resize(static_cast<size_t>(n));  // the keys of the clipped ring
  for (int k = 0; k < n; ++k) {
    Around v = WalkVertex(P.topo, self, ring, n, k);
    if (v.owner.label != self && !P.Processed(i, j, v.owner.dx, v.owner.dy)) v.owner = {self, 0, 0}, v.pos = k;
    int32_t& slot = P.vid[static_cast<size_t>(P.Slot(self, k))];
    if (v.owner.label == self) {
      slot = static_cast<int32_t>(out.owned.size());
      out.owned.push_back(VoronoiVertex(g, v.triple, i, j));
    } else {
      slot = static_cast<int32_t>(-1 - P.Slot(v.owner.label, v.pos));
    }
    if (!whole) triples[static_cast<size_t>(k)] = v.triple;
  }
  if (whole) {
    if (!out.cells.empty() && out.cells.back().whole() && out.cells.back().i + out.cells.back().size == i)
      ++out.cells.back().size;
    else
      out.cells.push_back({static_cast<int32_t>(i), -1, 1});
    ++out.cell_count;
    out.half_edges += static_cast<size_t>(n);
    return;
  }
  // Near the outline: positions, the bounding box and clipping, as keyed vertices.
  w.poly.resize(static_cast<size_t>(n));
  double bx0 = INFINITY, bx1 = -INFINITY, by0 = INFINITY, by1 = -INFINITY;
  for (int k = 0; k < n; ++k) {
    const std::array<Member, 3>& s = triples[static_cast<size_t>(k)];
    const int64_t slot = P.Slot(self, k);
    const int32_t own = P.vid[static_cast<size_t>(slot)];
    const Vec2 v = own >= 0 ? out.owned[static_cast<size_t>(own)] : VoronoiVertex(g, s, i, j);
    w.poly[static_cast<size_t>(k)] = {v, VertexKey::Of(s[0].label, s[1].label, s[2].label), P.topo.Label(self, ring[k]), slot};
    bx0 = std::min(bx0, v.x), bx1 = std::max(bx1, v.x);
    by0 = std::min(by0, v.y), by1 = std::max(by1, v.y);
  }
  if (bx1 < band.outer_lo || bx0 > band.outer_hi || by1 < g.ymin || by0 > g.ymax) return;
  const bool inside = by0 >= band.y0 && by1 <= band.y1 && bx0 >= band.inner_lo && bx1 <= band.inner_hi;
  if (!inside)
    for (int k = 0; k < static_cast<int>(g.clip.size()) && !w.poly.empty(); ++k)
      ClipKeyed(w.poly, w.scratch, self, g, k);
  if (w.poly.empty()) return;
  out.cells.push_back({static_cast<int32_t>(i), static_cast<int32_t>(out.keyed.size()),
                       static_cast<int32_t>(w.poly.size())});
  out.keyed.insert(out.keyed.end(), w.poly.begin(), w.poly.end());
  ++out.cell_count;
  out.half_edges += w.poly.size();
}

// ---- Passes 2-4 --------------------------------------------------------------


// Clip vertices and corners, in cell order: one id per key, the position of
// its first use. Row r's vertex ids are [vbase[r], vbase[r + 1]): its owned
// vertices, then the clip vertices it uses first, so that ids are nearly in
// first-use order already (FinishRings' renumbering moves them locally).
std::vector<std::pair<int32_t, Vec2>> NumberClipVertices(std::vector<RowOut>& rows, std::vector<int64_t>& vbase) {
  std::unordered_map<VertexKey, int64_t, VertexKeyHash> ids;
  std::vector<std::pair<int32_t, Vec2>> clip;
  vbase.assign(rows.size() + 1, 0);
  for (size_t r = 0; r < rows.size(); ++r) {
    int64_t next = vbase[r] + static_cast<int64_t>(rows[r].owned.size());
    for (KeyedVertex& v : rows[r].keyed) {
      if (v.slot != kNoSlot) continue;
      auto it = ids.emplace(v.key, next).first;
      if (it->second == next) clip.push_back({static_cast<int32_t>(next++), v.pos});
      v.slot = -1 - it->second;
    }
    vbase[r + 1] = next;
  }
  GLASSGEN_CHECK(vbase.back() < INT32_MAX);
  return clip;
}

// Row r's cells into the per-cell arrays and `across`, from cell `cell` and
// half-edge `h` on.
void WriteCells(const Pass& P, int64_t r, const std::vector<int32_t>& cell_of, int32_t cell, int32_t h,
                const Vec2 to_mm, Subdivision& s) {
  const Grid& g = P.g;
  const int64_t j = g.j0 + r;
  const RowOut& row = P.rows[static_cast<size_t>(r)];
  auto across = [&](int64_t label) { return label < 0 ? kBorder : cell_of[static_cast<size_t>(label)]; };
  auto begin_cell = [&](int64_t i) {
    const Vec2 off = g.Offset(i, j);
    s.sites[static_cast<size_t>(cell)] = {(static_cast<double>(i) + off.x) * to_mm.x,
                                          (static_cast<double>(j) + off.y) * to_mm.y};
    s.index[static_cast<size_t>(cell)] = {i, j};
  };
  for (const Emit& e : row.cells) {
    if (e.whole()) {
      for (int64_t i = e.i; i < e.i + e.size; ++i) {
        begin_cell(i);
        const int64_t self = g.Label(i, j);
        int n;
        const uint8_t* ring = P.topo.Ring(self, &n);
        for (int k = 0; k < n; ++k, ++h) s.across[static_cast<size_t>(h)] = across(P.topo.Label(self, ring[k]));
        s.ring_begin[static_cast<size_t>(++cell)] = h;
      }
      continue;
    }
    begin_cell(e.i);
    for (int32_t k = 0; k < e.size; ++k, ++h)
      s.across[static_cast<size_t>(h)] = across(row.keyed[static_cast<size_t>(e.first + k)].label);
    s.ring_begin[static_cast<size_t>(++cell)] = h;
  }
}

// Row r's rings (vertex ids) from half-edge `h` on: only the vertex table
// and the topology's ring offsets are read.
void WriteRings(const Pass& P, int64_t r, int32_t h, Subdivision& s) {
  const Grid& g = P.g;
  const int64_t j = g.j0 + r;
  const RowOut& row = P.rows[static_cast<size_t>(r)];
  for (const Emit& e : row.cells) {
    if (e.whole()) {
      for (int64_t i = e.i; i < e.i + e.size; ++i) {
        const int64_t self = g.Label(i, j);
        const int n = P.topo.count[static_cast<size_t>(self)];
        for (int k = 0; k < n; ++k, ++h) s.ring[static_cast<size_t>(h)] = P.Resolve(P.Slot(self, k));
      }
      continue;
    }
    for (int32_t k = 0; k < e.size; ++k, ++h) {
      const KeyedVertex& v = row.keyed[static_cast<size_t>(e.first + k)];
      s.ring[static_cast<size_t>(h)] = v.slot >= 0 ? P.Resolve(v.slot) : static_cast<int32_t>(-1 - v.slot);
    }
  }
}

// Gives free heap pages back (the rows' buffers are small blocks, freed but
// kept by malloc) before the next big arrays are allocated.
void ReturnFreePages() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

}  // namespace

Subdivision BuildGridSubdivision(Grid& g, Topology& topo, const SubdivisionOptions& so) {
  const int threads = std::max(1, so.threads);
  const int64_t nrows = g.j1 - g.j0;
  GLASSGEN_CHECK(g.gnx > 12);  // a label difference of up to 6 cells each way names one offset
  Pass P{g, topo, std::vector<RowSpan>(static_cast<size_t>(nrows)), std::vector<int32_t>(topo.gens.size(), 0),
         std::vector<RowOut>(static_cast<size_t>(nrows))};
  for (int64_t r = 0; r < nrows; ++r) {
    RowSpan& sp = P.spans[static_cast<size_t>(r)];
    sp.band = MakeBand(g.clip, g.ymin, g.ymax, g.j0 + r);
    if (!(sp.band.outer_lo <= sp.band.outer_hi)) continue;
    // Cheap reject by the lattice cell's reach before any geometry: the
    // columns kept form one run, found from a guess by the exact test.
    auto keep = [&](int64_t i) {
      return !(static_cast<double>(i) + 2.5 < sp.band.outer_lo || static_cast<double>(i) - 1.5 > sp.band.outer_hi);
    };
    int64_t ia = std::clamp(static_cast<int64_t>(std::floor(sp.band.outer_lo)) - 2, g.i0, g.i1);
    while (ia > g.i0 && keep(ia - 1)) --ia;
    while (ia < g.i1 && !keep(ia)) ++ia;
    int64_t ib = std::clamp(static_cast<int64_t>(std::floor(sp.band.outer_hi)) + 2, ia, g.i1);
    while (ib < g.i1 && keep(ib)) ++ib;
    while (ib > ia && !keep(ib - 1)) --ib;
    sp.ia = ia, sp.ib = ib;
  }
  ParallelFor(nrows, threads, [&](int64_t r) {
    std::vector<std::array<Member, 3>> triples;
    CellWork work;
    const RowSpan& sp = P.spans[static_cast<size_t>(r)];
    // A cell owns two vertices on average (a vertex per three cells, six per cell).
    P.rows[static_cast<size_t>(r)].owned.reserve(static_cast<size_t>(2 * (sp.ib - sp.ia) + 16));
    for (int64_t i = sp.ia; i < sp.ib; ++i) RowCell(P, r, i, triples, work);
  });
  // Row offsets of vertices, cells and half-edges.
  std::vector<int64_t> vbase, cbase(static_cast<size_t>(nrows) + 1, 0), hbase = cbase;
  for (int64_t r = 0; r < nrows; ++r) {
    const RowOut& row = P.rows[static_cast<size_t>(r)];
    cbase[static_cast<size_t>(r) + 1] = cbase[static_cast<size_t>(r)] + static_cast<int64_t>(row.cell_count);
    hbase[static_cast<size_t>(r) + 1] = hbase[static_cast<size_t>(r)] + static_cast<int64_t>(row.half_edges);
  }
  const std::vector<std::pair<int32_t, Vec2>> clip = NumberClipVertices(P.rows, vbase);
  const int64_t cells = cbase.back(), half_edges = hbase.back();
  GLASSGEN_CHECK(half_edges < INT32_MAX);
  Subdivision s;
  s.vertices.resize(static_cast<size_t>(vbase.back()));
  for (const auto& [id, pos] : clip) s.vertices[static_cast<size_t>(id)] = pos;
  std::vector<int32_t> cell_of(g.offsets.size(), kBorder);
  ParallelFor(nrows, threads, [&](int64_t r) {
    RowOut& row = P.rows[static_cast<size_t>(r)];
    const int32_t base = static_cast<int32_t>(vbase[static_cast<size_t>(r)]);
    std::copy(row.owned.begin(), row.owned.end(), s.vertices.begin() + base);
    Release(row.owned);
    const RowSpan& sp = P.spans[static_cast<size_t>(r)];
    for (int64_t i = sp.ia; i < sp.ib; ++i) {
      const int64_t self = g.Label(i, g.j0 + r);
      const int n = topo.count[static_cast<size_t>(self)];
      for (int k = 0; k < n; ++k) {
        int32_t& v = P.vid[static_cast<size_t>(P.Slot(self, k))];
        if (v >= 0) v += base;
      }
    }
    int32_t c = static_cast<int32_t>(cbase[static_cast<size_t>(r)]);
    for (const Emit& e : row.cells)
      for (int32_t k = 0; k < e.cells(); ++k) cell_of[static_cast<size_t>(g.Label(e.i + k, g.j0 + r))] = c++;
  });
  // The output arrays in two steps, each freeing what only it needed, so
  // that the peak holds one step's scratch (memory per cell is the bench's
  // figure): per-cell arrays and across labels (sites, topology rings),
  // then the rings (vertex table).
  ReturnFreePages();
  s.across.resize(static_cast<size_t>(half_edges));
  s.ring_begin.assign(static_cast<size_t>(cells) + 1, 0);
  s.sites.resize(static_cast<size_t>(cells));
  s.index.resize(static_cast<size_t>(cells));
  ParallelFor(nrows, threads, [&](int64_t r) {
    WriteCells(P, r, cell_of, static_cast<int32_t>(cbase[static_cast<size_t>(r)]),
               static_cast<int32_t>(hbase[static_cast<size_t>(r)]), so.to_mm, s);
  });
  Release(cell_of), Release(g.offsets), Release(topo.gens);
  ReturnFreePages();
  s.ring.resize(static_cast<size_t>(half_edges));
  ParallelFor(nrows, threads, [&](int64_t r) {
    WriteRings(P, r, static_cast<int32_t>(hbase[static_cast<size_t>(r)]), s);
    P.rows[static_cast<size_t>(r)] = {};
  });
  Release(P.vid), topo = Topology();
  ReturnFreePages();  // before FinishRings allocates (44 B a cell)
  FinishRings(s, so);
  return s;
}

}  // namespace glassgen::gridcells
