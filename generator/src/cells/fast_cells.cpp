#include "cells/fast_cells.h"

#include <cmath>
#include <cstdlib>

#include "geom/predicates.h"
#include "util/error.h"

namespace glassgen {
namespace detail {

// Ring 1, then ring 2 without its corners.
const int8_t kBlockDx[kBlock] = {1, 1, 0, -1, -1, -1, 0, 1, 2, 2, 2, 1, 0, -1, -2, -2, -2, -1, 0, 1};
const int8_t kBlockDy[kBlock] = {0, 1, 1, 1, 0, -1, -1, -1, -1, 0, 1, 2, 2, 2, 1, 0, -1, -2, -2, -2};
const int8_t kCornerDx[4] = {2, -2, -2, 2};
const int8_t kCornerDy[4] = {2, 2, -2, -2};

// Forward error bounds, u = 2^-53, every input coordinate exact with |x| < B = 4
// (a site offset of at most 3 cells plus a jitter difference below 1):
//   D = a x c          |D| <= 2B^2, error <= 4uB^2 (two products, one difference)
//   N = c.(c - a)      |N| <= 4B^2, error <= 8uB^2 (c - a is exact)
//   V = Nc Db - Nb Dc  error <= 2 (4B^2 4uB^2 + 2B^2 8uB^2 + 8uB^4) + 16uB^4 = 96uB^4
//   |c|^2              error <= 2u |c|^2 <= 64u; a difference of two: 128u
// with or without fused multiply-adds. Each tolerance is >= 2x its bound.
const double kTolOrient = 0x1p-46;   // 4uB^2 = 7.1e-15
const double kTolCompare = 0x1p-37;  // 96uB^4 = 2.7e-12
const double kTolDist = 0x1p-45;     // 128u = 1.4e-14

namespace {

struct Cand {
  double x, y;  // relative to the site, exact
  uint8_t gen;  // packed lattice offset
};

double Cross(const Cand& a, const Cand& b) { return a.x * b.y - a.y * b.x; }

// cross(a, c) > 0 exactly: c lies left of the line from the site through a.
bool Left(const Cand& a, const Cand& c) {
  const double d = Cross(a, c);
  if (std::fabs(d) > kTolOrient) return d > 0;
  return Orient({0, 0}, {a.x, a.y}, {c.x, c.y}) > 0;
}

// Does c (left of a) give the edge of a an earlier end than b does? That is,
// c strictly inside the circle through the site, a, b; on that circle, the
// candidate further counter-clockwise wins (no zero-length edges).
bool Better(const Cand& a, const Cand& b, const Cand& c) {
  const double db = Cross(a, b), dc = Cross(a, c);
  const double nb = b.x * (b.x - a.x) + b.y * (b.y - a.y);
  const double nc = c.x * (c.x - a.x) + c.y * (c.y - a.y);
  const double v = nc * db - nb * dc;
  if (std::fabs(v) > kTolCompare) return v < 0;
  const int s = InCircle({0, 0}, {a.x, a.y}, {b.x, b.y}, {c.x, c.y});
  return s > 0 || (s == 0 && Left(b, c));
}

// Sign of |c1|^2 - |c2|^2, exact: (c1 - c2).(c1 + c2) of exact differences.
int CompareDist(const Cand& c1, const Cand& c2) {
  const double n1 = c1.x * c1.x + c1.y * c1.y, n2 = c2.x * c2.x + c2.y * c2.y;
  if (n1 < n2 - kTolDist) return -1;
  if (n1 > n2 + kTolDist) return 1;
  const double dx = c1.x - c2.x, dy = c1.y - c2.y, sx = c1.x + c2.x, sy = c1.y + c2.y;
  return Orient({dx, dy}, {-sy, sx}, {0, 0});
}

// The 7x7 block minus the centre and the (+-3, +-3) corners: every
// neighbour any jittered site can have.
int Gather7x7(const SiteRows& rows, int64_t c, Cand* out) {
  const double px = rows.row[3][c].x, py = rows.row[3][c].y;
  int n = 0;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      if ((dx == 0 && dy == 0) || (std::abs(dx) == 3 && std::abs(dy) == 3)) continue;
      const Vec2 q = rows.row[dy + 3][c + dx];
      out[n++] = {dx + q.x - px, dy + q.y - py, PackOffset(dx, dy)};
    }
  return n;
}

Vec2 Circumcentre(const Cand& a, const Cand& b) {
  const double d2 = 2 * Cross(a, b);
  const double na = a.x * a.x + a.y * a.y, nb = b.x * b.x + b.y * b.y;
  return {(na * b.y - nb * a.y) / d2, (nb * a.x - na * b.x) / d2};
}

// The exact cell over the 7x7 block, appended to `out`.
void ExactCell(const SiteRows& rows, int64_t c, RowCells& out) {
  Cand cand[48];
  const int n = Gather7x7(rows, c, cand);
  int first = 0;
  for (int k = 1; k < n; ++k)
    if (CompareDist(cand[k], cand[first]) < 0) first = k;
  const double px = rows.row[3][c].x, py = rows.row[3][c].y;
  int a = first, steps = 0;
  do {
    int b = -1;
    for (int k = 0; k < n; ++k) {
      if (k == a || !Left(cand[a], cand[k])) continue;
      if (b < 0 || Better(cand[a], cand[b], cand[k])) b = k;
    }
    GLASSGEN_CHECK(b >= 0 && ++steps < 64);
    if (out.with_vertices) {
      const Vec2 v = Circumcentre(cand[a], cand[b]);
      out.vertex.push_back({px + v.x, py + v.y});
    }
    out.gen.push_back(cand[b].gen);
    a = b;
  } while (a != first);
}

// Whether a site outside the 5x5-minus-corners block lies in the empty disc
// of one of the ring's vertices (then the block missed a neighbour).
bool OuterSiteInDisc(const SiteRows& rows, int64_t c, const LaneRing& ring) {
  Cand cand[48];
  const int n = Gather7x7(rows, c, cand);
  for (int k = 0; k < n; ++k) {
    int dx, dy;
    UnpackOffset(cand[k].gen, &dx, &dy);
    const bool in_block = std::abs(dx) <= 2 && std::abs(dy) <= 2 && !(std::abs(dx) == 2 && std::abs(dy) == 2);
    if (in_block) continue;
    for (int s = 0; s < ring.n; ++s) {
      const double vx = ring.vx[s * ring.stride], vy = ring.vy[s * ring.stride];
      const double ex = vx - cand[k].x, ey = vy - cand[k].y;
      if (ex * ex + ey * ey < (vx * vx + vy * vy) * (1 + 1e-9) + 1e-12) return true;
    }
  }
  return false;
}

}  // namespace

void FinishCell(const SiteRows& rows, int64_t c, LaneFlag flag, const LaneRing& ring, RowCells& out) {
  if (flag == kLaneExact || (flag == kLaneDisc && OuterSiteInDisc(rows, c, ring))) {
    ExactCell(rows, c, out);
    ++out.fallback_cells;
    out.exact_cells.push_back(c);
  } else {
    const double px = rows.row[3][c].x, py = rows.row[3][c].y;
    for (int s = 0; s < ring.n; ++s) {
      const size_t at = static_cast<size_t>(s) * ring.stride;
      if (out.with_vertices) out.vertex.push_back({px + ring.vx[at], py + ring.vy[at]});
      const int k = static_cast<int>(ring.gen[at]);
      out.gen.push_back(PackOffset(kBlockDx[k], kBlockDy[k]));
    }
  }
  out.start.push_back(static_cast<uint32_t>(out.gen.size()));
}

void FinishExactCell(const SiteRows& rows, int64_t c, RowCells& out) {
  ExactCell(rows, c, out);
  ++out.fallback_cells;
  out.exact_cells.push_back(c);
  out.start.push_back(static_cast<uint32_t>(out.gen.size()));
}

}  // namespace detail

SiteGrid::SiteGrid(const Lattice& lattice, int64_t i0, int64_t i1, int64_t j0, int64_t j1)
    : lattice_(lattice), i0_(i0 - 3), j0_(j0 - 3), nx_(i1 - i0 + 6), ny_(j1 - j0 + 6) {
  offsets_.resize(static_cast<size_t>(nx_ * ny_));
}

void SiteGrid::FillRow(int64_t r) {
  const size_t at = static_cast<size_t>(r * nx_);
  for (int64_t c = 0; c < nx_; ++c) offsets_[at + static_cast<size_t>(c)] = lattice_.SiteOffset(i0_ + c, j0_ + r);
}

SiteRows SiteGrid::Row(int64_t j, int64_t i) const {
  SiteRows rows;
  for (int dy = -3; dy <= 3; ++dy) {
    rows.row[dy + 3] = offsets_.data() + static_cast<size_t>((j + dy - j0_) * nx_ + (i - i0_));
  }
  return rows;
}

void ComputeRowCells(const SiteRows& rows, int64_t count, RowCells& out) {
  out.start.clear();
  out.vertex.clear();
  out.gen.clear();
  out.fallback_cells = 0;
  out.exact_cells.clear();
  out.start.reserve(static_cast<size_t>(count) + 1);
  out.start.push_back(0);
  detail::RowCellsSimd(rows, count, out);
}

}  // namespace glassgen
