#include "cells/cells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>

#include "geom/predicates.h"
#include "util/error.h"
#include "util/parallel.h"

namespace glassgen {
namespace detail {

// Neighbour offsets sorted by the smallest possible distance between a
// point of lattice cell (0,0) and a point of cell (dx,dy). Every Delaunay
// circumradius of a jittered grid is below sqrt(2), so a bisector can only
// cut a cell if its site is closer than 2*sqrt(2) < 3: offsets up to 3 suffice.
struct Offset {
  int dx, dy;
  double min_dist2;
};

std::vector<Offset> MakeOffsets(int reach) {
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

const std::vector<Offset>& Offsets(NeighborSearch s) {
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

// Circumcentre of p, a, b (a, b given relative to p), relative to p.
inline Vertex Circumcentre(double ax, double ay, double bx, double by) {
  const double d = 2 * (ax * by - ay * bx);
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  return {(by * a2 - ay * b2) / d, (ax * b2 - bx * a2) / d, std::fabs(d) < 1e-6 * std::sqrt(a2 * b2)};
}

// Incremental half-plane intersection with exact decisions: generator k and
// k+1 meet at vertex k. Small fixed capacity: a jittered-grid cell has at
// most ~12 edges (CHECKed).
class CellBuilder {
 public:
  static constexpr int kCap = 32;

  explicit CellBuilder(Vec2 p) : px_(p.x), py_(p.y) {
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
void BuildLocalCell(const SiteFn& site, int64_t i, int64_t j, NeighborSearch search, LocalCell& out) {
  const Vec2 p = site(i, j);
  CellBuilder b(p);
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
  b.Export(out, i, j);
}

}  // namespace detail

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

RowBand MakeBand(const Polygon& poly, double ymin, double ymax, int64_t j) {
  RowBand band;
  // Vertices lie within sqrt(2) of a site in [j, j+1): a margin of 1.5.
  band.y0 = static_cast<double>(j) - 1.5;
  band.y1 = static_cast<double>(j) + 2.5;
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
  band.outer_lo = lo;
  band.outer_hi = hi;
  return band;
}

constexpr long long kBorderLabelBase = -1;  // clip edge k -> -1 - k

}  // namespace

const double kMinEdge = 1e-9;  // lattice units; see MergeShortEdges

namespace {

}  // namespace

Layout ComputeCells(const Outline& outline, const Lattice& lattice, const CellOptions& options) {
  Layout layout{outline, lattice, {}};
  Polygon clip;
  clip.reserve(outline.polygon.size());
  double ymin = INFINITY, ymax = -INFINITY;
  for (Vec2 v : outline.polygon) {
    clip.push_back(lattice.FromMm(v));
    ymin = std::min(ymin, clip.back().y);
    ymax = std::max(ymax, clip.back().y);
  }
  const double nx_f = outline.width / lattice.cell_w, ny_f = outline.height / lattice.cell_h;
  const int64_t i0 = -3, i1 = static_cast<int64_t>(std::ceil(nx_f)) + 3;
  const int64_t j0 = -3, j1 = static_cast<int64_t>(std::ceil(ny_f)) + 3;
  const int64_t nx = i1 - i0, ny = j1 - j0;
  const double eps = 1e-13 * std::max({1.0, nx_f, ny_f});
  const double min_area = 1e-12;  // lattice units^2: below this a clipped piece is dropped

  // Site offsets of every lattice cell the search can reach (margin 3 more),
  // hashed once instead of once per neighbour query.
  const int64_t g0i = i0 - 3, g0j = j0 - 3, gnx = nx + 6, gny = ny + 6;
  std::vector<Vec2> offsets(static_cast<size_t>(gnx * gny));
  auto site = [&](int64_t a, int64_t b) {
    return offsets[static_cast<size_t>((b - g0j) * gnx + (a - g0i))];
  };
  const int nthreads = std::max(1, options.threads);
  auto parallel_rows = [&](int64_t nrows, const std::function<void(int64_t)>& body) {
    ParallelFor(nrows, nthreads, body);
  };
  parallel_rows(gny, [&](int64_t r) {
    for (int64_t c = 0; c < gnx; ++c)
      offsets[static_cast<size_t>(r * gnx + c)] = lattice.SiteOffset(g0i + c, g0j + r);
  });

  // Rows are independent: each thread takes every T-th row, results are
  // gathered in row order, so the output does not depend on the thread count.
  // Edge labels hold packed lattice indices until ids are known.
  std::vector<std::vector<Cell>> rows(static_cast<size_t>(ny));
  parallel_rows(ny, [&](int64_t r) {
    thread_local LocalCell lc;
    thread_local LabeledPolygon poly;
    const int64_t j = j0 + r;
    RowBand band = MakeBand(clip, ymin, ymax, j);
    if (!(band.outer_lo <= band.outer_hi)) return;
    auto& row = rows[static_cast<size_t>(r)];
    row.reserve(static_cast<size_t>(nx));
    for (int64_t i = i0; i < i1; ++i) {
      // Cheap reject by the lattice cell's reach before any geometry.
      if (static_cast<double>(i) + 2.5 < band.outer_lo || static_cast<double>(i) - 1.5 > band.outer_hi)
        continue;
      detail::BuildLocalCell(site, i, j, options.search, lc);
      double bx0 = INFINITY, bx1 = -INFINITY, by0 = INFINITY, by1 = -INFINITY;
      const size_t n = lc.vertices.size();
      poly.vertices.resize(n);
      poly.labels.resize(n);
      for (size_t k = 0; k < n; ++k) {
        Vec2 v{lc.vertices[k].x + static_cast<double>(i), lc.vertices[k].y + static_cast<double>(j)};
        poly.vertices[k] = v;
        bx0 = std::min(bx0, v.x), bx1 = std::max(bx1, v.x);
        by0 = std::min(by0, v.y), by1 = std::max(by1, v.y);
        const auto& g = lc.generators[k];
        poly.labels[k] = (g.second - j0) * nx + (g.first - i0);
      }
      if (bx1 < band.outer_lo || bx0 > band.outer_hi || by1 < ymin || by0 > ymax) continue;
      const bool inside = by0 >= band.y0 && by1 <= band.y1 && bx0 >= band.inner_lo && bx1 <= band.inner_hi;
      if (!inside) ClipConvex(poly, clip, kBorderLabelBase, eps);
      MergeShortEdges(poly, kMinEdge);
      if (poly.vertices.size() < 3 || SignedArea(poly.vertices) <= min_area) continue;
      Cell c;
      c.i = i;
      c.j = j;
      const Vec2 off = site(i, j);
      c.site = lattice.ToMm({static_cast<double>(i) + off.x, static_cast<double>(j) + off.y});
      const size_t m = poly.vertices.size();
      c.polygon.resize(m);
      c.edge_neighbors.resize(m);
      for (size_t k = 0; k < m; ++k) {
        c.polygon[k] = lattice.ToMm(poly.vertices[k]);
        // Packed lattice index (>= 0) or the border; ids replace it below.
        c.edge_neighbors[k] = poly.labels[k] >= 0 ? static_cast<int>(poly.labels[k]) : kBorder;
      }
      c.area = SignedArea(c.polygon);
      row.push_back(std::move(c));
    }
  });
  offsets = {};

  // Ids in row order; a dense index map turns packed lattice indices into ids.
  std::vector<int> id_of(static_cast<size_t>(nx * ny), -1);
  size_t total = 0;
  for (auto& row : rows) total += row.size();
  layout.cells.reserve(total);
  for (auto& row : rows) {
    for (auto& c : row) {
      id_of[static_cast<size_t>((c.j - j0) * nx + (c.i - i0))] = static_cast<int>(layout.cells.size());
      layout.cells.push_back(std::move(c));
    }
    row = {};
  }
  parallel_rows(static_cast<int64_t>(layout.cells.size()), [&](int64_t id) {
    Cell& c = layout.cells[static_cast<size_t>(id)];
    c.neighbors.reserve(c.edge_neighbors.size());
    for (int& nb : c.edge_neighbors) {
      if (nb != kBorder) {
        // An edge that survives clipping lies in the window, so its
        // neighbour was enumerated.
        GLASSGEN_CHECK(nb >= 0 && static_cast<size_t>(nb) < id_of.size());
        // A neighbour with no area in the window (its cell lies on the
        // outline, e.g. jitter 0 with the window on lattice lines): the edge
        // is on the border.
        nb = id_of[static_cast<size_t>(nb)];
      }
      if (nb >= 0) c.neighbors.push_back(nb);
    }
    std::sort(c.neighbors.begin(), c.neighbors.end());
    c.neighbors.erase(std::unique(c.neighbors.begin(), c.neighbors.end()), c.neighbors.end());
  });
  rows.clear();
  return layout;
}

}  // namespace glassgen
