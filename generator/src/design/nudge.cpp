#include "design/nudge.h"

#include <algorithm>
#include <cmath>

#include "cells/delaunay.h"
#include "design/nudge_local.h"
#include "design/pieces.h"
#include "util/parallel.h"

namespace glassgen {
namespace {

using nudge::Frame;
using nudge::Hood;

// Points in the metric's frame (x / ax, y / ay), where the diagram is Euclidean.
std::vector<Vec2> InMetric(const std::vector<Vec2>& pts, const NudgeOptions& o) {
  if (o.axis_scale.x == 1 && o.axis_scale.y == 1) return pts;
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (Vec2 p : pts) out.push_back({p.x / o.axis_scale.x, p.y / o.axis_scale.y});
  return out;
}

// Candidates for the cells of `near`: their 2-ring in the Delaunay graph.
std::vector<int> TwoRing(const SiteDelaunay& dt, const std::vector<int>& near) {
  std::vector<int> out(near);
  for (int c : near)
    for (const int* q = dt.NeighborsBegin(c); q != dt.NeighborsEnd(c); ++q) {
      out.push_back(*q);
      for (const int* r = dt.NeighborsBegin(*q); r != dt.NeighborsEnd(*q); ++r) out.push_back(*r);
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Where a site may go: the caller's rule, else inside `keep_in`.
struct Allowed {
  const NudgeOptions& o;
  const Polygon& keep_in;
  bool operator()(int k, Vec2 p) const { return o.allowed ? o.allowed(k, p) : ContainsConvex(keep_in, p); }
};

// One least-norm step on the sites of `hood`'s cells, kept in `hood`.
bool Step(const Frame& f, const Allowed& keep_in, std::vector<Vec2>& sites, Hood& hood, double scale) {
  const double v0 = hood.Total();
  if (v0 <= 0) return false;
  const double h = 1e-4 * scale;
  const std::vector<int>& movable = hood.cells();
  std::vector<Vec2> g(movable.size()), before(movable.size());
  double g2 = 0;
  for (size_t m = 0; m < movable.size(); ++m) {
    const Vec2 s = before[m] = sites[size_t(movable[m])];
    g[m].x = (hood.With(sites, movable[m], {s.x + h, s.y}) - v0) / h;
    g[m].y = (hood.With(sites, movable[m], {s.x, s.y + h}) - v0) / h;
    g2 += Dot(g[m], g[m]);
  }
  if (!(g2 > 0)) return false;
  // Least-norm step to V = 0, at most a fifth of the spacing for any site.
  double t = v0 / g2, longest = 0;
  for (const Vec2& d : g) longest = std::max(longest, t * Length(d));
  if (longest > 0.2 * scale) t *= 0.2 * scale / longest;
  for (int half = 0; half < 6; ++half, t *= 0.5) {
    for (size_t m = 0; m < movable.size(); ++m) {
      Vec2 p = before[m] - t * g[m];
      sites[size_t(movable[m])] = keep_in(movable[m], p) ? p : before[m];
    }
    if (hood.Refresh(sites) < v0) return true;
  }
  for (size_t m = 0; m < movable.size(); ++m) sites[size_t(movable[m])] = before[m];
  hood.Refresh(sites);
  return false;
}

// Moves site k by `dist` straight away from its nearest Delaunay neighbour;
// false when that is not allowed (or there is no neighbour).
bool Escape(const SiteDelaunay& dt, int k, double dist, const Allowed& keep_in, std::vector<Vec2>& sites) {
  const Vec2 p = sites[size_t(k)];
  int best = -1;
  for (const int* q = dt.NeighborsBegin(k); q != dt.NeighborsEnd(k); ++q)
    if (best < 0 || Length(sites[size_t(*q)] - p) < Length(sites[size_t(best)] - p)) best = *q;
  if (best < 0) return false;
  const Vec2 d = p - sites[size_t(best)];
  const double l = Length(d);
  if (!(l > 0)) return false;
  const Vec2 to = p + (dist / l) * d;
  if (!keep_in(k, to)) return false;
  sites[size_t(k)] = to;
  return true;
}

// Where that is not allowed (a lattice site near its cell's edge) or there
// is a local minimum with V > 0 (a kink: forward differences see no way
// down): a single move of one site of the hood's cells (16 directions,
// distances dist/4 up to 2 dist), the shortest that clears V, else the one
// that lowers V most.
void EscapeSearch(const Allowed& keep_in, std::vector<Vec2>& sites, const Hood& hood, double dist) {
  double best = hood.Total();
  int best_site = -1;
  Vec2 best_at;
  for (double f : {0.25, 0.5, 1.0, 2.0}) {
    for (int k : hood.cells()) {
      const Vec2 p = sites[size_t(k)];
      for (int a = 0; a < 16; ++a) {
        const double ang = a * (M_PI / 8);
        const Vec2 to{p.x + f * dist * std::cos(ang), p.y + f * dist * std::sin(ang)};
        if (!keep_in(k, to)) continue;
        const double v = hood.With(sites, k, to);
        if (v < best) best = v, best_site = k, best_at = to;
      }
    }
    if (best <= 0) break;
  }
  if (best_site >= 0) sites[size_t(best_site)] = best_at;
}

// Site k and its Delaunay neighbours, the cells a move of k is judged on.
std::vector<int> Ring(const SiteDelaunay& dt, int k) {
  std::vector<int> cells{k};
  for (const int* q = dt.NeighborsBegin(k); q != dt.NeighborsEnd(k); ++q) cells.push_back(*q);
  return cells;
}

// Moves the end result does not need go back: each moved site, smallest
// move first, returns to its start (else half way) when its neighbourhood's
// violation gets no worse. Returns whether any site moved back.
bool PullBack(const Frame& f, std::vector<Vec2>& sites, const std::vector<Vec2>& start) {
  const SiteDelaunay dt(InMetric(sites, f.o), InMetric(f.outline.polygon, f.o));
  std::vector<std::pair<double, int>> order;
  for (size_t k = 0; k < sites.size(); ++k)
    if (!(sites[k] == start[k])) order.push_back({Length(sites[k] - start[k]), static_cast<int>(k)});
  std::sort(order.begin(), order.end());
  bool any = false;
  for (const auto& [d, k] : order) {
    std::vector<int> cells = Ring(dt, k);
    std::vector<int> cand = TwoRing(dt, cells);
    Hood hood(f, std::move(cells), std::move(cand));
    const double v0 = hood.Refresh(sites);
    const Vec2 moved = sites[size_t(k)];
    for (double t : {0.0, 0.5}) {
      const Vec2 to = t == 0 ? start[size_t(k)] : start[size_t(k)] + t * (moved - start[size_t(k)]);
      if (hood.With(sites, k, to) <= v0) {
        sites[size_t(k)] = to;
        any = true;
        break;
      }
    }
  }
  return any;
}

// Which earlier flagged sites each one must follow: those whose moves it
// reads (its candidates hold their cells) and those whose reads its moves
// would change (their candidates hold its cells). Sites this leaves
// unordered touch disjoint sites: any schedule that keeps these orders
// gives what running the list in turn gives.
std::vector<std::vector<int64_t>> After(const std::vector<std::vector<int>>& reads,
                                        const std::vector<std::vector<int>>& writes, size_t sites) {
  std::vector<int64_t> last_write(sites, -1);
  std::vector<std::vector<int64_t>> readers(sites);  // since the last write (earlier ones precede that)
  std::vector<std::vector<int64_t>> after(reads.size());
  for (size_t i = 0; i < reads.size(); ++i) {
    std::vector<int64_t>& a = after[i];
    for (int s : reads[i])
      if (last_write[size_t(s)] >= 0) a.push_back(last_write[size_t(s)]);
    for (int s : writes[i]) a.insert(a.end(), readers[size_t(s)].begin(), readers[size_t(s)].end());
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    for (int s : reads[i]) readers[size_t(s)].push_back(int64_t(i));
    for (int s : writes[i]) last_write[size_t(s)] = int64_t(i), readers[size_t(s)].assign(1, int64_t(i));
  }
  return after;
}

// Steps, then escapes, for flagged site k's neighbourhood; returns the steps taken.
int FixSite(const Frame& f, const SiteDelaunay& dt, const Allowed& keep_in, std::vector<Vec2>& sites, int k,
            std::vector<int> cells, std::vector<int> cand, double scale) {
  Hood hood(f, std::move(cells), std::move(cand));
  const double v_before = hood.Refresh(sites);
  int steps = 0;
  while (steps < 4 && Step(f, keep_in, sites, hood, scale)) ++steps;
  // Stuck on a plateau (e.g. a vanished cell): step away from the nearest site. Stuck at a
  // kink or a bound (steps that gain under 10%): the best nearby position.
  const double v_after = hood.Total();
  if (v_after > 0 && (steps == 0 || v_after > 0.9 * v_before) && !(steps == 0 && Escape(dt, k, 0.25 * scale, keep_in, sites)))
    EscapeSearch(keep_in, sites, hood, 0.25 * scale);
  return steps;
}

}  // namespace

double LocalViolation(const Outline& outline, const std::vector<Vec2>& sites, int k, const std::vector<int>& near,
                      const NudgeOptions& o) {
  const Polygon inner = nudge::InnerOutline(outline, o);
  const Frame f{outline, inner, o};
  return nudge::CellViolation(f, nudge::NearCell(f, sites, k, near));
}

std::vector<int> FlaggedCells(const Layout& layout, const PieceOptions& pieces, const CutOptions& cut) {
  PieceOptions po = pieces;
  po.merge_small = false;
  const PieceSet set = BuildPieces(layout, po);
  const CutReport report = CheckCuttability(set, cut);
  std::vector<int> bad;
  for (size_t p = 0; p < set.pieces.size(); ++p)
    if (report.pieces[p].flags) bad.insert(bad.end(), set.pieces[p].cells.begin(), set.pieces[p].cells.end());
  std::sort(bad.begin(), bad.end());
  return bad;
}

NudgeResult NudgeSites(const Outline& outline, std::vector<Vec2>& sites, const NudgeOptions& o,
                       const std::function<std::vector<int>(const std::vector<Vec2>&)>& flagged) {
  NudgeResult r;
  if (sites.empty()) return r;
  const std::vector<Vec2> start = sites;
  const Polygon inner = nudge::InnerOutline(outline, o);
  const Frame f{outline, inner, o};
  const double scale = o.spacing > 0 ? o.spacing : std::sqrt(outline.Area() / static_cast<double>(sites.size()));
  // Sites stay a hair inside the outline (a cell needs its site inside).
  Polygon keep_in_poly = InsetConvex(outline.polygon, 1e-3 * scale);
  if (keep_in_poly.size() < 3) keep_in_poly = outline.polygon;
  const Allowed keep_in{o, keep_in_poly};
  for (r.rounds = 1;; ++r.rounds) {
    const std::vector<int> bad = flagged(sites);
    r.flagged_left = bad.size();
    if (bad.empty() || r.rounds >= o.max_rounds) break;
    const SiteDelaunay dt(InMetric(sites, o), InMetric(outline.polygon, o));
    std::vector<std::vector<int>> cells(bad.size()), cand(bad.size());
    for (size_t i = 0; i < bad.size(); ++i) cells[i] = Ring(dt, bad[i]), cand[i] = TwoRing(dt, cells[i]);
    std::vector<int> steps(bad.size());
    ParallelAfter(static_cast<int64_t>(bad.size()), o.threads, After(cand, cells, sites.size()), [&](int64_t i) {
      steps[size_t(i)] = FixSite(f, dt, keep_in, sites, bad[size_t(i)], cells[size_t(i)], cand[size_t(i)], scale);
    });
    for (int n : steps) r.moves += n;
  }
  // Undone when the exact check disagrees with the local one.
  if (o.pull_back && r.flagged_left == 0) {
    const std::vector<Vec2> nudged = sites;
    if (PullBack(f, sites, start)) {
      ++r.rounds;
      if (!flagged(sites).empty()) sites = nudged;
    }
  }
  for (size_t k = 0; k < sites.size(); ++k) r.max_shift = std::max(r.max_shift, Length(sites[k] - start[k]));
  return r;
}

}  // namespace glassgen
