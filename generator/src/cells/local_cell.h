// The unclipped Voronoi cell of one jittered-grid site, by incremental
// half-plane intersection with exact decisions (the engine of ComputeCells;
// internal to cells/).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "cells/cells.h"
#include "geom/predicates.h"
#include "util/error.h"

namespace glassgen {

// The unclipped Voronoi cell of site (i, j) in coordinates local to its
// lattice cell (the lattice cell is [0,1)^2), with each edge's generator as
// a window-relative lattice index: the reference the row kernel
// (fast_cells.h) is checked against in the tests.
struct LocalCell {
  Polygon vertices;                                  // CCW, local lattice units
  std::vector<std::pair<int64_t, int64_t>> generators;  // edge k's neighbour lattice index
};
LocalCell ComputeLocalCell(const Lattice& lattice, int64_t i, int64_t j,
                           NeighborSearch search = NeighborSearch::Exact);

namespace detail {

// Neighbour offsets sorted by the smallest possible distance between a
// point of lattice cell (0,0) and a point of cell (dx,dy). Every Delaunay
// circumradius of a jittered grid is below sqrt(2), so a bisector can only
// cut a cell if its site is closer than 2*sqrt(2) < 3: offsets up to 3 suffice.
struct Offset {
  int dx, dy;
  double min_dist2;
};

inline std::vector<Offset> MakeOffsets(int reach) {
  std::vector<Offset> out;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx == 0 && dy == 0) continue;
      double gx = std::max(std::abs(dx) - 1, 0), gy = std::max(std::abs(dy) - 1, 0);
      out.push_back({dx, dy, gx * gx + gy * gy});
    }
  std::stable_sort(out.begin(), out.end(), [](const Offset& a, const Offset& b) {
    if (a.min_dist2 != b.min_dist2) return a.min_dist2 < b.min_dist2;
    return std::abs(a.dx) + std::abs(a.dy) < std::abs(b.dx) + std::abs(b.dy);
  });
  return out;
}

inline const std::vector<Offset>& Offsets(NeighborSearch s) {
  static const std::vector<Offset> exact = MakeOffsets(3);
  static const std::vector<Offset> three = MakeOffsets(1);
  return s == NeighborSearch::Exact ? exact : three;
}

// Beyond the table: the smallest min_dist2 of an offset not in it.
constexpr double kExactReachDist2 = 9.0;  // offset (4, 0)

// Plain structs (no default member initialisers): the builder's arrays are
// not zeroed per cell.
struct Generator {
  double x, y;  // local coordinates (exact)
  int dx, dy;   // lattice offset from the cell's own index; virtual: dx = kVirtual
};
struct Vertex {
  double x, y;  // circumcentre relative to p
  bool ill;     // ill-conditioned: decide by the exact predicate only
};
constexpr int kVirtual = 1000;

// Circumcentre of p, a, b (a, b given relative to p), relative to p; the
// position alone (no conditioning test, whose sqrt the grid's vertex pass
// does not need), with Circumcentre's arithmetic.
inline Vec2 CircumcentreXY(double ax, double ay, double bx, double by) {
  const double d = 2 * (ax * by - ay * bx);
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  return {(by * a2 - ay * b2) / d, (ax * b2 - bx * a2) / d};
}
inline Vertex Circumcentre(double ax, double ay, double bx, double by) {
  const Vec2 c = CircumcentreXY(ax, ay, bx, by);
  const double d = 2 * (ax * by - ay * bx);
  return {c.x, c.y, std::fabs(d) < 1e-6 * std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by))};
}

// Incremental half-plane intersection with exact decisions: generator k and
// k+1 meet at vertex k. Small fixed capacity: a jittered-grid cell has at
// most ~12 edges (CHECKed).
class CellBuilder {
 public:
  static constexpr int kCap = 32;

  explicit CellBuilder(Vec2 p) { Reset(p); }
  void Reset(Vec2 p) {
    px_ = p.x, py_ = p.y;
    // Four virtual sites far away bound the start cell; they are always cut
    // away by the real neighbours (CHECKed at the end).
    const double far = 64;
    gen_[0] = {0.5 + far, 0.5, kVirtual, 0};
    gen_[1] = {0.5, 0.5 + far, kVirtual, 1};
    gen_[2] = {0.5 - far, 0.5, kVirtual, 2};
    gen_[3] = {0.5, 0.5 - far, kVirtual, 3};
    n_ = 4;
    for (int k = 0; k < n_; ++k) UpdateVertex(k);
    UpdateRadius();
  }

  double radius2() const { return r2_; }

  // Bounding box (relative to p) of the union of the disks centred on the
  // vertices through p: a site outside it cuts nothing (its bisector would
  // have to pass a vertex closer to it than to p). Padded for rounding.
  void FlowerBox(double* x0, double* x1, double* y0, double* y1) const {
    double a = INFINITY, b = -INFINITY, c = INFINITY, d = -INFINITY;
    for (int k = 0; k < n_; ++k) {
      const Vertex& v = vert_[k];
      const double r = std::sqrt(v.x * v.x + v.y * v.y) * (1 + 1e-9) + 1e-12;
      a = std::min(a, v.x - r), b = std::max(b, v.x + r);
      c = std::min(c, v.y - r), d = std::max(d, v.y + r);
    }
    *x0 = a, *x1 = b, *y0 = c, *y1 = d;
  }
  bool any_ill() const {
    for (int k = 0; k < n_; ++k)
      if (vert_[k].ill) return true;
    return false;
  }

  // Adds the bisector of p and site q (local coords, lattice offset dx, dy).
  // Returns whether the cell changed.
  bool Insert(Vec2 q, int dx, int dy) {
    bool removed[kCap];
    int count = 0;
    const double qx = q.x - px_, qy = q.y - py_;
    for (int k = 0; k < n_; ++k) {
      removed[k] = Removes(k, q, qx, qy);
      count += removed[k];
    }
    if (count == 0) return false;
    GLASSGEN_CHECK(count < n_);
    // The run start: removed[k] && !removed[k-1]. Convexity and exact
    // predicates make the removed vertices one contiguous run.
    int start = -1;
    for (int k = 0; k < n_; ++k)
      if (removed[k] && !removed[(k + n_ - 1) % n_]) {
        GLASSGEN_CHECK(start < 0);
        start = k;
      }
    GLASSGEN_CHECK(start >= 0);
    // Rotate so generator `start` is first; then vertices 0..count-1 go and
    // generators 1..count-1 go:
    //   generators [g_0, q, g_count, ..., g_{n-1}]
    //   vertices   [cc(g_0, q), cc(q, g_count), v_count, ..., v_{n-1}]
    std::rotate(gen_, gen_ + start, gen_ + n_);
    std::rotate(vert_, vert_ + start, vert_ + n_);
    const int m = n_ - count + 2;
    GLASSGEN_CHECK(m <= kCap);
    std::memmove(gen_ + 2, gen_ + count, sizeof(Generator) * static_cast<size_t>(n_ - count));
    std::memmove(vert_ + 2, vert_ + count, sizeof(Vertex) * static_cast<size_t>(n_ - count));
    gen_[1] = {q.x, q.y, dx, dy};
    n_ = m;
    UpdateVertex(0);
    UpdateVertex(1);
    UpdateRadius();
    return true;
  }

  // Removes generators whose edge has zero length (cocircular neighbours).
  void RemoveDegenerate() {
    const Vec2 p{px_, py_};
    bool changed = true;
    while (changed && n_ > 3) {
      changed = false;
      for (int k = 0; k < n_ && n_ > 3; ++k) {
        // Generator k's edge runs from vertex k-1 to vertex k; a clearly
        // positive float length needs no exact test.
        const Vertex& v0 = vert_[(k + n_ - 1) % n_];
        const Vertex& v1 = vert_[k];
        const double ex = v1.x - v0.x, ey = v1.y - v0.y;
        if (!v0.ill && !v1.ill && ex * ex + ey * ey > 1e-14) continue;
        const Generator& prev = gen_[(k + n_ - 1) % n_];
        const Generator& next = gen_[(k + 1) % n_];
        if (InCircle(p, {prev.x, prev.y}, {gen_[k].x, gen_[k].y}, {next.x, next.y}) == 0) {
          std::memmove(gen_ + k, gen_ + k + 1, sizeof(Generator) * static_cast<size_t>(n_ - k - 1));
          --n_;
          for (int t = 0; t < n_; ++t) UpdateVertex(t);
          changed = true;
          break;
        }
      }
    }
    for (int k = 0; k < n_; ++k) UpdateVertex(k);
  }

  bool HasVirtual() const {
    for (int k = 0; k < n_; ++k)
      if (gen_[k].dx == kVirtual) return true;
    return false;
  }

  // Generators of edges 0..n-1 (edge k: vertex k -> k+1) as labels of a
  // row-major grid of width `gnx` whose cell (0, 0) is lattice (g0i, g0j).
  void ExportLabels(std::vector<int32_t>& out, int64_t i, int64_t j, int64_t g0i, int64_t g0j, int64_t gnx) const {
    for (int k = 0; k < n_; ++k) {
      const Generator& g = gen_[(k + 1) % n_];
      out.push_back(static_cast<int32_t>((j + g.dy - g0j) * gnx + (i + g.dx - g0i)));
    }
  }

  void Export(LocalCell& out, int64_t i, int64_t j) const {
    out.vertices.resize(static_cast<size_t>(n_));
    out.generators.resize(static_cast<size_t>(n_));
    // Edge k (vertex k-1 -> vertex k) belongs to generator k. Export edges
    // as vertex k -> k+1, i.e. generator k+1.
    for (int k = 0; k < n_; ++k) {
      out.vertices[static_cast<size_t>(k)] = {px_ + vert_[k].x, py_ + vert_[k].y};
      const Generator& g = gen_[(k + 1) % n_];
      out.generators[static_cast<size_t>(k)] = {i + g.dx, j + g.dy};
    }
  }

 private:
  void UpdateVertex(int k) {
    const Generator& a = gen_[k];
    const Generator& b = gen_[(k + 1) % n_];
    vert_[k] = Circumcentre(a.x - px_, a.y - py_, b.x - px_, b.y - py_);
  }
  void UpdateRadius() {
    r2_ = 0;
    for (int k = 0; k < n_; ++k) r2_ = std::max(r2_, vert_[k].x * vert_[k].x + vert_[k].y * vert_[k].y);
  }
  // Does q's half-plane cut off vertex k (strictly)? (qx, qy) = q - p.
  bool Removes(int k, Vec2 q, double qx, double qy) const {
    const Vertex& v = vert_[k];
    if (!v.ill) {
      // |v - q|^2 - |v - p|^2 = |q|^2 - 2 v.q (relative to p); < 0: q is closer.
      const double s = qx * qx + qy * qy - 2 * (v.x * qx + v.y * qy);
      const double margin = 1e-9 * (1 + v.x * v.x + v.y * v.y);
      if (s < -margin) return true;
      if (s > margin) return false;
    }
    const Generator& a = gen_[k];
    const Generator& b = gen_[(k + 1) % n_];
    return InCircle({px_, py_}, {a.x, a.y}, {b.x, b.y}, q) > 0;
  }

  double px_, py_;
  Generator gen_[kCap];
  Vertex vert_[kCap];
  int n_ = 0;
  double r2_ = 0;
};

}  // namespace detail

namespace detail {

// The cell of the site at (i, j); `site(i, j)` gives a site's offset in its
// lattice cell. Writes into `out` (reused across calls to avoid allocation).
template <class SiteFn>
void BuildCell(const SiteFn& site, int64_t i, int64_t j, NeighborSearch search, CellBuilder& b) {
  const Vec2 p = site(i, j);
  b.Reset(p);
  const auto& offsets = Offsets(search);
  size_t used = 0;
  // The flower box is computed lazily, after the first ring and after changes.
  bool box_valid = false;
  double bx0 = 0, bx1 = 0, by0 = 0, by1 = 0;
  for (; used < offsets.size(); ++used) {
    const Offset& o = offsets[used];
    const double limit = 4 * b.radius2() * (1 + 1e-9) + 1e-12;
    if (o.min_dist2 >= limit) break;
    const Vec2 off = site(i + o.dx, j + o.dy);
    const Vec2 q{o.dx + off.x, o.dy + off.y};
    const Vec2 d = q - p;
    if (Dot(d, d) >= limit) continue;
    if (o.min_dist2 > 0) {  // beyond the first ring
      if (!box_valid) {
        b.FlowerBox(&bx0, &bx1, &by0, &by1);
        // Ill-conditioned vertices are far away and rounded: no box then.
        if (b.any_ill()) bx0 = by0 = -INFINITY, bx1 = by1 = INFINITY;
        box_valid = true;
      }
      if (d.x < bx0 || d.x > bx1 || d.y < by0 || d.y > by1) continue;
    }
    if (b.Insert(q, o.dx, o.dy)) box_valid = false;
  }
  if (search == NeighborSearch::Exact) {
    GLASSGEN_CHECK(!b.HasVirtual());
    GLASSGEN_CHECK(used < offsets.size() || 4 * b.radius2() * (1 + 1e-9) < kExactReachDist2);
  }
  b.RemoveDegenerate();
}

template <class SiteFn>
void BuildLocalCell(const SiteFn& site, int64_t i, int64_t j, NeighborSearch search, LocalCell& out) {
  CellBuilder b({0, 0});
  BuildCell(site, i, j, search, b);
  b.Export(out, i, j);
}

}  // namespace detail

}  // namespace glassgen
