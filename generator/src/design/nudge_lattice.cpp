#include "design/nudge_lattice.h"

#include <algorithm>
#include <cmath>

namespace glassgen {
namespace {

// The lattice cells whose sites may have cells in the window (margin 3, as
// ComputeCells), as one flat index k = (j + 3) * nx + (i + 3).
struct SiteBlock {
  int64_t nx, ny;
  int64_t I(size_t k) const { return static_cast<int64_t>(k) % nx - 3; }
  int64_t J(size_t k) const { return static_cast<int64_t>(k) / nx - 3; }
};

SiteBlock MakeBlock(const Outline& outline, const Lattice& l) {
  return {static_cast<int64_t>(std::ceil(outline.width / l.cell_w)) + 6,
          static_cast<int64_t>(std::ceil(outline.height / l.cell_h)) + 6};
}

// Offset of a position (mm) in lattice cell (i, j).
Vec2 OffsetIn(const Lattice& l, int64_t i, int64_t j, Vec2 p) {
  return {p.x / l.cell_w - static_cast<double>(i), p.y / l.cell_h - static_cast<double>(j)};
}

// The lattice with every site that differs from `start` moved there (quantised).
Lattice WithMoves(const Lattice& base, const SiteBlock& b, const std::vector<Vec2>& start,
                  const std::vector<Vec2>& sites) {
  Lattice l = base;
  l.moved.clear();
  for (size_t k = 0; k < sites.size(); ++k) {
    if (sites[k] == start[k]) continue;
    const Vec2 u = OffsetIn(base, b.I(k), b.J(k), sites[k]);
    const Vec2 q{Lattice::Quantize(u.x), Lattice::Quantize(u.y)};
    if (!(q == base.HashedOffset(b.I(k), b.J(k)))) l.moved[{b.I(k), b.J(k)}] = q;
  }
  return l;
}

}  // namespace

double MinNudgeCellArea(const CutOptions& cut, double heart) {
  const double s = 1.15 * std::max(cut.min_width + heart, std::sqrt(cut.min_piece / 0.866) + heart);
  return 2 * 0.866 * s * s;
}

LatticeNudge NudgeLattice(Layout& layout, const PieceOptions& pieces, NudgeOptions o, const CellOptions& cells) {
  const Lattice base = layout.lattice;
  const Outline outline = layout.outline;
  const SiteBlock b = MakeBlock(outline, base);
  std::vector<Vec2> sites(static_cast<size_t>(b.nx * b.ny));
  for (size_t k = 0; k < sites.size(); ++k) sites[k] = base.ToMm(base.Site(b.I(k), b.J(k)));
  const std::vector<Vec2> start = sites;
  // Inside its own lattice cell, clear of the cell's edges by 2^-20 cells.
  constexpr double kEdge = 0x1p-20;
  o.allowed = [&](int k, Vec2 p) {
    const Vec2 u = OffsetIn(base, b.I(size_t(k)), b.J(size_t(k)), p);
    return u.x >= kEdge && u.x <= 1 - kEdge && u.y >= kEdge && u.y <= 1 - kEdge;
  };
  o.border_may_vanish = true;
  o.pull_back = true;
  o.spacing = std::sqrt(base.cell_w * base.cell_h);
  o.threads = cells.threads;
  o.axis_scale = {base.cell_w / o.spacing, base.cell_h / o.spacing};  // the diagram is taken in lattice units
  auto flagged = [&](const std::vector<Vec2>& s) {
    const Layout l = ComputeCells(outline, WithMoves(base, b, start, s), cells);
    std::vector<int> bad;
    for (int c : FlaggedCells(l, pieces, o.cut)) {
      const CellIndex& ix = l.subdivision.index[size_t(c)];
      bad.push_back(static_cast<int>((ix.j + 3) * b.nx + (ix.i + 3)));
    }
    return bad;
  };
  LatticeNudge r;
  r.nudge = NudgeSites(outline, sites, o, flagged);
  layout = ComputeCells(outline, WithMoves(base, b, start, sites), cells);
  for (const auto& [ij, u] : layout.lattice.moved) {
    const Vec2 from = base.HashedOffset(ij.first, ij.second);
    const double d = std::hypot((u.x - from.x) * base.cell_w, (u.y - from.y) * base.cell_h);
    r.max_mm = std::max(r.max_mm, d);
    r.mean_mm += d;
  }
  r.moved = layout.lattice.moved.size();
  if (r.moved) r.mean_mm /= static_cast<double>(r.moved);
  return r;
}

}  // namespace glassgen
