// The planar subdivision: THE data structure every stage after the cells
// reads. Flat arrays (Delaunator / pbrt TriangleMesh style), no per-cell heap
// allocation:
//
//   vertices[v]            position, mm, window frame; every vertex once
//   ring_begin[c]..[c+1]   cell c's half-edges, counter-clockwise (y up)
//   ring[h]                vertex where half-edge h starts; h runs from ring[h]
//                          to the ring's next vertex
//   across[h]              cell on the other side of h, or kBorder
//   twin[h]                the half-edge of across[h] running the other way,
//                          or -1 (border, or a neighbour dropped for no area)
//   sites[c], index[c], areas[c]   per cell: site (mm), lattice index, area (mm^2)
//                          of the straight cell (the Voronoi cell verify checks)
//
// Curved edges (geom/arc.h), stored once per shared edge and read by both
// cells beside it; every array empty when all edges are straight:
//   edge_curve[h]          curve id of half-edge h, or -1 (a segment)
//   curve_owner[k]         the half-edge curve k runs along (its twin runs it
//                          backwards: joints reversed, bulges negated)
//   curve_begin[k]..[k+1]  curve k's arcs, bulges in curve_bulge; the joints
//                          between them are curve_joint[curve_begin[k] - k ..
//                          curve_begin[k + 1] - k - 1) (one fewer than arcs)
// The vertices stay where the straight cells put them; a curve replaces
// only the path between its two ends.
//
// Two cells that share a vertex share its id, so equality is exact and
// "each edge once" is a loop over half-edges with across > cell or border;
// nothing downstream welds with an epsilon.
//
// Build one with SubdivisionBuilder from per-cell rings of keyed vertices: a
// key names a vertex exactly (its generators), and the builder gives equal
// keys one id. The builder serves any set of sites (the jittered grid, CGAL
// on general sites, a SIMD kernel).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "geom/arc.h"
#include "geom/geometry.h"

namespace glassgen {

constexpr int kBorder = -1;  // across label: the window outline

// Frees a vector's memory now. (`v = {}` does not: it picks the
// initializer_list assignment, which keeps the capacity.)
template <typename T>
void Release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

// Lattice index of a grid site, window-relative (absolute = origin + i).
// General (non-grid) sites store their index in the caller's list as {k, 0}.
// 32 bits: a window holds at most --max-cells (2e7) cells, and this array is
// part of every layout's memory.
struct CellIndex {
  int32_t i = 0, j = 0;
};

class Subdivision;

// A read-only view of one cell; cheap to copy.
class CellView {
 public:
  inline CellView(const Subdivision& s, int id);
  int id() const { return id_; }
  int size() const { return n_; }                  // number of vertices = edges
  int half_edge(int k) const { return begin_ + k; }  // global half-edge of edge k
  // Defined inline below Subdivision: every stage calls these per vertex.
  inline int vertex_id(int k) const;               // vertex k (0 <= k < size)
  inline Vec2 vertex(int k) const;                 // mm
  inline int across(int k) const;                  // cell across edge k (vertex k -> k+1) or kBorder
  inline int twin(int k) const;                    // half-edge across edge k, or -1
  inline Vec2 site() const;
  inline CellIndex index() const;
  inline double area() const;
  Polygon polygon() const;          // a copy of the vertex positions, CCW
  // Edge k (vertex k -> k+1) as arcs in ring order: one segment when straight.
  void EdgeArcs(int k, std::vector<Arc>& out) const;
  // The cell's boundary as a ring of arcs (a biarc's joint is smooth).
  ArcRing Ring() const;
  // One inset distance per arc of Ring(): `border` on the outline, `inner` elsewhere.
  std::vector<double> RingInsets(double inner, double border) const;
  std::vector<int> Neighbors() const;  // sorted distinct cells across an edge
  std::vector<int> Across() const;     // across(k) for every edge, a copy

 private:
  const Subdivision* s_;
  int id_, begin_, n_;
};

class Subdivision {
 public:
  std::vector<Vec2> vertices;
  std::vector<int32_t> ring_begin{0};  // cell_count() + 1 offsets
  std::vector<int32_t> ring, across, twin;
  std::vector<Vec2> sites;
  std::vector<CellIndex> index;
  std::vector<double> areas;
  std::vector<int32_t> edge_curve, curve_owner, curve_begin{0};
  std::vector<double> curve_bulge;
  std::vector<Vec2> curve_joint;

  bool curved() const { return !curve_owner.empty(); }
  int curve_count() const { return static_cast<int>(curve_owner.size()); }
  int cell_count() const { return static_cast<int>(sites.size()); }
  int vertex_count() const { return static_cast<int>(vertices.size()); }
  bool empty() const { return sites.empty(); }
  CellView cell(int c) const { return CellView(*this, c); }
  // Next half-edge of the same cell (the one starting where h ends).
  int Next(int cell, int h) const { return h + 1 < ring_begin[cell + 1] ? h + 1 : ring_begin[cell]; }

  // Range over the cells: `for (CellView c : sub.cells())`.
  class Iterator {
   public:
    Iterator(const Subdivision* s, int c) : s_(s), c_(c) {}
    CellView operator*() const { return s_->cell(c_); }
    Iterator& operator++() { ++c_; return *this; }
    bool operator!=(const Iterator& o) const { return c_ != o.c_; }
   private:
    const Subdivision* s_;
    int c_;
  };
  struct Range {
    const Subdivision* s;
    Iterator begin() const { return {s, 0}; }
    Iterator end() const { return {s, s->cell_count()}; }
  };
  Range cells() const { return {this}; }
};

inline CellView::CellView(const Subdivision& s, int id)
    : s_(&s), id_(id), begin_(s.ring_begin[static_cast<size_t>(id)]),
      n_(s.ring_begin[static_cast<size_t>(id) + 1] - begin_) {}
inline int CellView::vertex_id(int k) const { return s_->ring[static_cast<size_t>(begin_ + k)]; }
inline Vec2 CellView::vertex(int k) const { return s_->vertices[static_cast<size_t>(vertex_id(k))]; }
inline int CellView::across(int k) const { return s_->across[static_cast<size_t>(begin_ + k)]; }
inline int CellView::twin(int k) const { return s_->twin[static_cast<size_t>(begin_ + k)]; }
inline Vec2 CellView::site() const { return s_->sites[static_cast<size_t>(id_)]; }
inline CellIndex CellView::index() const { return s_->index[static_cast<size_t>(id_)]; }
inline double CellView::area() const { return s_->areas[static_cast<size_t>(id_)]; }

// Sets twin[] from across[] (readers that get rings and neighbours from a
// file use it; FinishRings does it itself). Cells in parallel.
void LinkTwins(Subdivision& s, int threads = 1);

// Stores a curve along half-edge h (and its twin, backwards): the arcs from
// ring[h] through `joints` to the next vertex, bulges.size() == joints.size()
// + 1, each |bulge| <= 1 (at most a half circle). Returns the curve id. The
// curve API serves any builder: the lattice's biarcs, or a fit of any chain.
int AddEdgeCurve(Subdivision& s, int h, const std::vector<Vec2>& joints, const std::vector<double>& bulges);
// Drops every curve (all edges straight again).
void ClearCurves(Subdivision& s);
// The curved area of every cell (areas[] keeps the straight cells').
std::vector<double> CurvedAreas(const Subdivision& s);

// A curve's band: its farthest point from the chord between its ends, over
// the chord's length, is at most this.
constexpr double kCurveBand = 0.25;
// Farthest point of curve k from its chord, over the chord's length.
double CurveBandRatio(const Subdivision& s, int k);
// Cell c's ring of arcs is simple: no two of its arcs meet but neighbours at
// their common point.
bool CellRingSimple(const Subdivision& s, int c);

// Checks the structure's own invariants (offsets, ids in range, twins
// pointing back, no vertex repeated in a ring). Returns "" or the first
// problem found; tests and verify use it.
std::string CheckSubdivision(const Subdivision& s);

// An exact name for a vertex: the labels of the three things that meet there,
// sorted. Labels >= 0 are cells (BeginCell's label); labels < 0 are
// anything else the caller numbers (outline edges: kOutlineEdge(k)).
//   Voronoi vertex: its three generators (for four or more cocircular sites
//                   the three smallest, so every cell names it alike)
//   clip vertex:    the two cells of the edge and the outline edge
//   outline corner: its two outline edges and kNoLabel
struct VertexKey {
  int64_t a, b, c;  // a <= b <= c
  static VertexKey Of(int64_t x, int64_t y, int64_t z);  // sorts
  bool operator==(const VertexKey& o) const { return a == o.a && b == o.b && c == o.c; }
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    uint64_t h = static_cast<uint64_t>(k.a) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<uint64_t>(k.b) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= static_cast<uint64_t>(k.c) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<size_t>(h);
  }
};
constexpr int64_t kNoLabel = INT64_MIN;
constexpr int64_t OutlineEdgeLabel(int k) { return -1 - static_cast<int64_t>(k); }

struct SubdivisionOptions {
  Vec2 to_mm{1, 1};      // positions are given in builder units; mm = unit * to_mm
  double min_edge = 0;   // builder units: shorter edges are merged into a vertex
  double min_area = 0;   // builder units^2: cells with no more area are dropped
  int threads = 1;
};

// The passes that end every build, on flat arrays: `s` holds rings of
// provisional vertex ids (equal ids, one vertex; any numbering), positions
// in builder units, across as cell ids of these cells (or kBorder), sites
// (mm) and index. Merges edges shorter than min_edge (the same way in every
// cell: each run collapses into the vertex used first in ring order), drops
// cells with fewer than 3 vertices or no more than min_area (across them:
// kBorder), numbers vertices in first-use order, converts them to mm, sets
// areas and twins. Cells in parallel where nothing needs fixing.
void FinishRings(Subdivision& s, const SubdivisionOptions& options);

// Collects cells (in increasing label order) and turns them into a
// Subdivision. Builders filled in parallel (one per row) are joined in order
// with Append, so the result does not depend on the thread count.
class SubdivisionBuilder {
 public:
  // Starts a cell. `label` >= 0 names it in keys and in across labels; labels
  // increase with the order cells are added (the final cell order).
  void BeginCell(int64_t label, Vec2 site, CellIndex index);
  // The next vertex of the current cell, counter-clockwise: its key, its
  // position (builder units; equal keys must come with equal positions), and
  // the label of the cell across the edge from it to the next vertex
  // (< 0: border). Equal keys get one vertex id.
  void AddVertex(const VertexKey& key, Vec2 pos, int64_t across_label);
  // Drops the current cell (e.g. it came out empty).
  void CancelCell();
  void Append(SubdivisionBuilder&& other);
  // Appends all of `parts` in order, freeing each as it goes (one copy of the
  // data at a time).
  void Append(std::vector<SubdivisionBuilder>&& parts);
  size_t cell_count() const { return labels_.size(); }

  // Dedups by key, merges edges shorter than min_edge (the same way in every
  // cell: each run collapses to its first vertex id), drops cells with fewer
  // than 3 vertices or no more than min_area, resolves across labels to cell
  // ids (kBorder for a label that names no kept cell), finds twins.
  Subdivision Finish(const SubdivisionOptions& options) &&;

 private:
  std::vector<int64_t> labels_;
  std::vector<Vec2> sites_;
  std::vector<CellIndex> index_;
  std::vector<uint32_t> begin_{0};
  std::vector<VertexKey> keys_;
  std::vector<Vec2> pos_;
  std::vector<int64_t> across_;
};

}  // namespace glassgen
