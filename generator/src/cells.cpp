#include "cells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

#include "predicates.h"
#include "util/error.h"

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

struct Generator {
  Vec2 q;       // local coordinates (exact)
  int dx, dy;   // lattice offset from the cell's own index; virtual: dx = 1000
};

// Circumcentre of p, a, b (a, b given relative to p), relative to p.
inline Vec2 Circumcentre(Vec2 a, Vec2 b, bool* ill_conditioned) {
  const double d = 2 * (a.x * b.y - a.y * b.x);
  const double a2 = a.x * a.x + a.y * a.y, b2 = b.x * b.x + b.y * b.y;
  *ill_conditioned = std::fabs(d) < 1e-6 * std::sqrt(a2 * b2);
  return {(b.y * a2 - a.y * b2) / d, (a.x * b2 - b.x * a2) / d};
}

// Incremental half-plane intersection with exact decisions. Small fixed
// capacity: a jittered-grid cell has at most ~12 edges.
class CellBuilder {
 public:
  static constexpr int kCap = 48;

  explicit CellBuilder(Vec2 p) : p_(p) {
    // Four virtual sites far away bound the start cell; they are always cut
    // away by the real neighbours (CHECKed at the end).
    const double far = 64;
    gen_[0] = {{0.5 + far, 0.5}, 1000, 0};
    gen_[1] = {{0.5, 0.5 + far}, 1000, 1};
    gen_[2] = {{0.5 - far, 0.5}, 1000, 2};
    gen_[3] = {{0.5, 0.5 - far}, 1000, 3};
    n_ = 4;
    for (int k = 0; k < n_; ++k) UpdateVertex(k);
    UpdateRadius();
  }

  double radius2() const { return r2_; }

  // Adds the bisector of p and site q (local coords, lattice offset dx, dy).
  void Insert(Vec2 q, int dx, int dy) {
    std::array<bool, kCap> removed;
    int count = 0;
    for (int k = 0; k < n_; ++k) {
      removed[k] = Removes(k, q);
      count += removed[k];
    }
    if (count == 0) return;
    GLASSGEN_CHECK(count < n_);
    // Find the run start: removed[k] && !removed[k-1]. Convexity and exact
    // predicates make the removed vertices one contiguous run.
    int start = -1;
    for (int k = 0; k < n_; ++k)
      if (removed[k] && !removed[(k + n_ - 1) % n_]) {
        GLASSGEN_CHECK(start < 0);
        start = k;
      }
    GLASSGEN_CHECK(start >= 0);
    // Vertex k lies between generators k and k+1. Removing vertices
    // start..start+count-1 removes generators start+1..start+count-1 and puts
    // q between generator start and generator start+count.
    std::array<Generator, kCap> g;
    int m = 0;
    g[m++] = gen_[start];
    g[m++] = {q, dx, dy};
    for (int k = start + count; k < start + n_; ++k) g[m++] = gen_[k % n_];
    GLASSGEN_CHECK(m <= kCap);
    n_ = m;
    std::copy(g.begin(), g.begin() + m, gen_.begin());
    // Recompute all vertices (cheap, n small) keeps the code simple.
    for (int k = 0; k < n_; ++k) UpdateVertex(k);
    UpdateRadius();
  }

  // Removes generators whose edge has zero length (cocircular neighbours).
  void RemoveDegenerate() {
    bool changed = true;
    while (changed && n_ > 3) {
      changed = false;
      for (int k = 0; k < n_ && n_ > 3; ++k) {
        const Generator& prev = gen_[(k + n_ - 1) % n_];
        const Generator& next = gen_[(k + 1) % n_];
        if (InCircle(p_, prev.q, gen_[k].q, next.q) == 0) {
          std::copy(gen_.begin() + k + 1, gen_.begin() + n_, gen_.begin() + k);
          --n_;
          changed = true;
          break;
        }
      }
    }
    for (int k = 0; k < n_; ++k) UpdateVertex(k);
  }

  bool HasVirtual() const {
    for (int k = 0; k < n_; ++k)
      if (gen_[k].dx == 1000) return true;
    return false;
  }

  void Export(LocalCell& out, int64_t i, int64_t j) const {
    out.vertices.resize(n_);
    out.generators.resize(n_);
    // Edge k (vertex k-1 -> vertex k) belongs to generator k. Export edges
    // as vertex k -> k+1, i.e. generator k+1.
    for (int k = 0; k < n_; ++k) {
      out.vertices[k] = p_ + vert_[k];
      const Generator& g = gen_[(k + 1) % n_];
      out.generators[k] = {i + g.dx, j + g.dy};
    }
  }

 private:
  void UpdateVertex(int k) {
    const Generator& a = gen_[k];
    const Generator& b = gen_[(k + 1) % n_];
    vert_[k] = Circumcentre(a.q - p_, b.q - p_, &ill_[k]);
  }
  void UpdateRadius() {
    r2_ = 0;
    for (int k = 0; k < n_; ++k) r2_ = std::max(r2_, Dot(vert_[k], vert_[k]));
  }
  // Does q's half-plane cut off vertex k (strictly)?
  bool Removes(int k, Vec2 q) const {
    if (!ill_[k]) {
      const Vec2 v = vert_[k];          // relative to p
      const Vec2 qr = q - p_;
      const Vec2 d = v - qr;
      const double s = Dot(d, d) - Dot(v, v);  // < 0: q is closer to v than p
      const double margin = 1e-9 * (1 + Dot(v, v));
      if (s < -margin) return true;
      if (s > margin) return false;
    }
    const Generator& a = gen_[k];
    const Generator& b = gen_[(k + 1) % n_];
    return InCircle(p_, a.q, b.q, q) > 0;
  }

  Vec2 p_;
  std::array<Generator, kCap> gen_;
  std::array<Vec2, kCap> vert_;
  std::array<bool, kCap> ill_;
  int n_ = 0;
  double r2_ = 0;
};

}  // namespace detail

LocalCell ComputeLocalCell(const Lattice& lattice, int64_t i, int64_t j, NeighborSearch search) {
  using namespace detail;
  const Vec2 p = lattice.SiteOffset(i, j);
  CellBuilder b(p);
  const auto& offsets = Offsets(search);
  size_t used = 0;
  for (; used < offsets.size(); ++used) {
    const Offset& o = offsets[used];
    const double limit = 4 * b.radius2() * (1 + 1e-9) + 1e-12;
    if (o.min_dist2 >= limit) break;
    Vec2 off = lattice.SiteOffset(i + o.dx, j + o.dy);
    Vec2 q{o.dx + off.x, o.dy + off.y};
    Vec2 d = q - p;
    if (Dot(d, d) >= limit) continue;
    b.Insert(q, o.dx, o.dy);
  }
  if (search == NeighborSearch::Exact) {
    GLASSGEN_CHECK(!b.HasVirtual());
    GLASSGEN_CHECK(used < offsets.size() || 4 * b.radius2() * (1 + 1e-9) < kExactReachDist2);
  }
  b.RemoveDegenerate();
  LocalCell out;
  b.Export(out, i, j);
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

struct RawCell {
  int64_t i, j;
  Vec2 site;  // lattice units
  LabeledPolygon poly;  // lattice units; labels: packed lattice index or border
};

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

  // Rows are independent: each thread takes every T-th row, results are
  // gathered in row order, so the output does not depend on the thread count.
  std::vector<std::vector<RawCell>> rows(static_cast<size_t>(ny));
  auto work = [&](int t, int nthreads) {
    for (int64_t r = t; r < ny; r += nthreads) {
      const int64_t j = j0 + r;
      RowBand band = MakeBand(clip, ymin, ymax, j);
      if (!(band.outer_lo <= band.outer_hi)) continue;
      auto& row = rows[static_cast<size_t>(r)];
      for (int64_t i = i0; i < i1; ++i) {
        // Cheap reject by the lattice cell's reach before any geometry.
        if (static_cast<double>(i) + 2.5 < band.outer_lo || static_cast<double>(i) - 1.5 > band.outer_hi)
          continue;
        LocalCell lc = ComputeLocalCell(lattice, i, j, options.search);
        RawCell rc;
        rc.i = i;
        rc.j = j;
        Vec2 off = lattice.SiteOffset(i, j);
        rc.site = {static_cast<double>(i) + off.x, static_cast<double>(j) + off.y};
        double bx0 = INFINITY, bx1 = -INFINITY, by0 = INFINITY, by1 = -INFINITY;
        rc.poly.vertices.resize(lc.vertices.size());
        rc.poly.labels.resize(lc.vertices.size());
        for (size_t k = 0; k < lc.vertices.size(); ++k) {
          Vec2 v{lc.vertices[k].x + static_cast<double>(i), lc.vertices[k].y + static_cast<double>(j)};
          rc.poly.vertices[k] = v;
          bx0 = std::min(bx0, v.x), bx1 = std::max(bx1, v.x);
          by0 = std::min(by0, v.y), by1 = std::max(by1, v.y);
          const auto& g = lc.generators[k];
          rc.poly.labels[k] = (g.second - j0) * nx + (g.first - i0);
        }
        if (bx1 < band.outer_lo || bx0 > band.outer_hi || by1 < ymin || by0 > ymax) continue;
        const bool inside = by0 >= band.y0 && by1 <= band.y1 && bx0 >= band.inner_lo &&
                            bx1 <= band.inner_hi;
        if (!inside) ClipConvex(rc.poly, clip, kBorderLabelBase, eps);
        MergeShortEdges(rc.poly, kMinEdge);
        if (rc.poly.vertices.size() < 3 || SignedArea(rc.poly.vertices) <= min_area) continue;
        row.push_back(std::move(rc));
      }
    }
  };
  const int nthreads = std::max(1, options.threads);
  if (nthreads == 1) {
    work(0, 1);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < nthreads; ++t) pool.emplace_back(work, t, nthreads);
    for (auto& th : pool) th.join();
  }

  // Ids in row order; a dense index map turns generator labels into ids.
  std::vector<int> id_of(static_cast<size_t>(nx * ny), -1);
  size_t total = 0;
  for (auto& row : rows) total += row.size();
  layout.cells.resize(total);
  {
    int id = 0;
    for (auto& row : rows)
      for (auto& rc : row) id_of[static_cast<size_t>((rc.j - j0) * nx + (rc.i - i0))] = id++;
  }
  int id = 0;
  for (auto& row : rows) {
    for (auto& rc : row) {
      Cell& c = layout.cells[static_cast<size_t>(id++)];
      c.i = rc.i;
      c.j = rc.j;
      c.site = lattice.ToMm(rc.site);
      const size_t m = rc.poly.vertices.size();
      c.polygon.resize(m);
      c.edge_neighbors.resize(m);
      for (size_t k = 0; k < m; ++k) {
        c.polygon[k] = lattice.ToMm(rc.poly.vertices[k]);
        long long label = rc.poly.labels[k];
        int nb = label >= 0 ? id_of[static_cast<size_t>(label)] : kBorder;
        c.edge_neighbors[k] = nb;
        if (nb >= 0) c.neighbors.push_back(nb);
      }
      std::sort(c.neighbors.begin(), c.neighbors.end());
      c.neighbors.erase(std::unique(c.neighbors.begin(), c.neighbors.end()), c.neighbors.end());
      c.area = SignedArea(c.polygon);
    }
  }
  rows.clear();
  return layout;
}

}  // namespace glassgen
