#include "design/nudge.h"

#include <algorithm>
#include <cmath>

#include "cells/delaunay.h"
#include "design/pieces.h"

namespace glassgen {
namespace {

constexpr double kMargin = 1.05;  // aim a little past each limit

// Site c's cell among the candidates, clipped to the outline; labels: the
// site across each edge, or -1 - e for outline edge e.
// The bisectors are those of the metric |((x - p).x / ax, (x - p).y / ay)|
// (NudgeOptions::axis_scale): a lattice's diagram is taken in lattice units.
LabeledPolygon NearCell(const Outline& outline, const std::vector<Vec2>& sites, int c, const std::vector<int>& cand,
                        const NudgeOptions& o) {
  LabeledPolygon poly;
  const Vec2 p = sites[size_t(c)];
  const Vec2 w{1 / (o.axis_scale.x * o.axis_scale.x), 1 / (o.axis_scale.y * o.axis_scale.y)};
  for (Vec2 v : outline.polygon) poly.vertices.push_back(v - p);
  for (size_t e = 0; e < outline.polygon.size(); ++e) poly.labels.push_back(-1 - static_cast<long long>(e));
  for (int j : cand) {
    if (j == c) continue;
    const Vec2 d = sites[size_t(j)] - p, n{w.x * d.x, w.y * d.y};
    ClipHalfPlane(poly, n, 0.5 * Dot(n, d), j, 0);
  }
  for (Vec2& v : poly.vertices) v = v + p;
  // A bisector through a vertex leaves a zero-length edge: not lead.
  MergeShortEdges(poly, 1e-9 * std::max(1.0, outline.width + outline.height));
  MergeSameLabelRuns(poly);
  return poly;
}

double Shortfall(double value, double limit) {
  return limit > 0 && value < kMargin * limit ? 1 - value / (kMargin * limit) : 0;
}

bool OnOutline(const LabeledPolygon& cell) {
  for (long long l : cell.labels)
    if (l < 0) return true;
  return false;
}

// The violation of one cell: its glass template and its lead edges.
double CellViolation(const LabeledPolygon& cell, const Polygon& inner, const Outline& outline, const NudgeOptions& o) {
  const bool may_vanish = o.border_may_vanish && (cell.vertices.size() < 3 || OnOutline(cell));
  if (cell.vertices.size() < 3) return may_vanish ? 0 : 3;  // a vanished cell: as bad as it gets
  std::vector<double> dist(cell.vertices.size());
  const double joint = JointAllowance(o.pieces);
  for (size_t e = 0; e < dist.size(); ++e) dist[e] = cell.labels[e] >= 0 ? joint : 0;
  const Polygon cut = InsetPiece(cell.vertices, dist, outline.polygon, BorderAllowance(o.pieces));
  const double area = cut.size() >= 3 ? SignedArea(cut) : 0;
  const double width = detail::CaliperWidth(cut);
  double v = Shortfall(area, o.cut.min_piece) + Shortfall(width, o.cut.min_width);
  if (cut.size() >= 3) v += Shortfall(detail::MinInteriorAngle(cut), o.cut.min_angle);
  // Little glass under the border came may as well go: the cheaper way out.
  if (may_vanish && v > 0 && o.cut.min_width > 0) v = std::min(v, 2 * width / (kMargin * o.cut.min_width));
  const size_t n = cell.vertices.size();
  for (size_t e = 0; e < n; ++e) {
    if (cell.labels[e] < 0) continue;
    Vec2 a = cell.vertices[e], b = cell.vertices[(e + 1) % n];
    const double full = Length(b - a);
    if (!ClipSegmentConvex(a, b, inner)) continue;
    const double len = Length(b - a);
    const double s = Shortfall(len, o.cut.min_edge);
    // An edge the border came shortens may also vanish under it.
    v += 0.5 * (len < full * (1 - 1e-9) ? std::min(s, len / (kMargin * o.cut.min_edge)) : s);
  }
  return v;
}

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

double Violation(const Outline& outline, const Polygon& inner, const std::vector<Vec2>& sites,
                 const std::vector<int>& cells, const std::vector<int>& cand, const NudgeOptions& o) {
  double v = 0;
  for (int c : cells) v += CellViolation(NearCell(outline, sites, c, cand, o), inner, outline, o);
  return v;
}

Polygon InnerOutline(const Outline& outline, const NudgeOptions& o) {
  Polygon inner = o.pieces.border_came > 0 ? InsetConvex(outline.polygon, o.pieces.border_came / 2) : outline.polygon;
  return inner.size() >= 3 ? inner : outline.polygon;
}

// Where a site may go: the caller's rule, else inside `keep_in`.
struct Allowed {
  const NudgeOptions& o;
  const Polygon& keep_in;
  bool operator()(int k, Vec2 p) const { return o.allowed ? o.allowed(k, p) : ContainsConvex(keep_in, p); }
};

// One least-norm step on the sites `movable` for the neighbourhood `cells`.
bool Step(const Outline& outline, const Polygon& inner, const Allowed& keep_in, std::vector<Vec2>& sites,
          const std::vector<int>& cells, const std::vector<int>& movable, const std::vector<int>& cand,
          double scale, const NudgeOptions& o) {
  const double v0 = Violation(outline, inner, sites, cells, cand, o);
  if (v0 <= 0) return false;
  const double h = 1e-4 * scale;
  std::vector<Vec2> g(movable.size());
  double g2 = 0;
  for (size_t m = 0; m < movable.size(); ++m) {
    Vec2& s = sites[size_t(movable[m])];
    const Vec2 keep = s;
    s.x += h;
    g[m].x = (Violation(outline, inner, sites, cells, cand, o) - v0) / h;
    s = keep;
    s.y += h;
    g[m].y = (Violation(outline, inner, sites, cells, cand, o) - v0) / h;
    s = keep;
    g2 += Dot(g[m], g[m]);
  }
  if (!(g2 > 0)) return false;
  // Least-norm step to V = 0, at most a fifth of the spacing for any site.
  double t = v0 / g2, longest = 0;
  for (const Vec2& d : g) longest = std::max(longest, t * Length(d));
  if (longest > 0.2 * scale) t *= 0.2 * scale / longest;
  const std::vector<Vec2> before = sites;
  for (int half = 0; half < 6; ++half, t *= 0.5) {
    for (size_t m = 0; m < movable.size(); ++m) {
      Vec2 p = before[size_t(movable[m])] - t * g[m];
      sites[size_t(movable[m])] = keep_in(movable[m], p) ? p : before[size_t(movable[m])];
    }
    if (Violation(outline, inner, sites, cells, cand, o) < v0) return true;
  }
  sites = before;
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
// down): a single move of one site of `cells` (16 directions, distances
// dist/4 up to 2 dist), the shortest that clears V, else the one that
// lowers V most.
void EscapeSearch(const Outline& outline, const Polygon& inner, const Allowed& keep_in, std::vector<Vec2>& sites,
                  const std::vector<int>& cells, const std::vector<int>& cand, double dist, const NudgeOptions& o) {
  double best = Violation(outline, inner, sites, cells, cand, o);
  int best_site = -1;
  Vec2 best_at;
  for (double f : {0.25, 0.5, 1.0, 2.0}) {
    for (int k : cells) {
      const Vec2 p = sites[size_t(k)];
      for (int a = 0; a < 16; ++a) {
        const double ang = a * (M_PI / 8);
        const Vec2 to{p.x + f * dist * std::cos(ang), p.y + f * dist * std::sin(ang)};
        if (!keep_in(k, to)) continue;
        sites[size_t(k)] = to;
        const double v = Violation(outline, inner, sites, cells, cand, o);
        if (v < best) best = v, best_site = k, best_at = to;
      }
      sites[size_t(k)] = p;
    }
    if (best <= 0) break;
  }
  if (best_site >= 0) sites[size_t(best_site)] = best_at;
}

// Moves the end result does not need go back: each moved site, smallest
// move first, returns to its start (else half way) when its neighbourhood's
// violation gets no worse. Returns whether any site moved back.
bool PullBack(const Outline& outline, const Polygon& inner, std::vector<Vec2>& sites, const std::vector<Vec2>& start,
              const NudgeOptions& o) {
  const SiteDelaunay dt(InMetric(sites, o), InMetric(outline.polygon, o));
  std::vector<std::pair<double, int>> order;
  for (size_t k = 0; k < sites.size(); ++k)
    if (!(sites[k] == start[k])) order.push_back({Length(sites[k] - start[k]), static_cast<int>(k)});
  std::sort(order.begin(), order.end());
  bool any = false;
  for (const auto& [d, k] : order) {
    std::vector<int> cells{k};
    for (const int* q = dt.NeighborsBegin(k); q != dt.NeighborsEnd(k); ++q) cells.push_back(*q);
    const std::vector<int> cand = TwoRing(dt, cells);
    const double v0 = Violation(outline, inner, sites, cells, cand, o);
    const Vec2 moved = sites[size_t(k)];
    bool back = false;
    for (double f : {0.0, 0.5}) {
      sites[size_t(k)] = f == 0 ? start[size_t(k)] : start[size_t(k)] + f * (moved - start[size_t(k)]);
      if ((back = Violation(outline, inner, sites, cells, cand, o) <= v0)) break;
    }
    if (!back) sites[size_t(k)] = moved;
    any |= back;
  }
  return any;
}

}  // namespace

double LocalViolation(const Outline& outline, const std::vector<Vec2>& sites, int k, const std::vector<int>& near,
                      const NudgeOptions& o) {
  return CellViolation(NearCell(outline, sites, k, near, o), InnerOutline(outline, o), outline, o);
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
  const Polygon inner = InnerOutline(outline, o);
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
    for (int k : bad) {
      std::vector<int> cells{k};
      for (const int* q = dt.NeighborsBegin(k); q != dt.NeighborsEnd(k); ++q) cells.push_back(*q);
      const std::vector<int> cand = TwoRing(dt, cells);
      const double v_before = Violation(outline, inner, sites, cells, cand, o);
      int steps = 0;
      while (steps < 4 && Step(outline, inner, keep_in, sites, cells, cells, cand, scale, o)) ++steps;
      r.moves += steps;
      // Stuck on a plateau (e.g. a vanished cell): step away from the nearest site. Stuck at a
      // kink or a bound (steps that gain under 10%): the best nearby position.
      const double v_after = Violation(outline, inner, sites, cells, cand, o);
      if (v_after > 0 && (steps == 0 || v_after > 0.9 * v_before) && !(steps == 0 && Escape(dt, k, 0.25 * scale, keep_in, sites)))
        EscapeSearch(outline, inner, keep_in, sites, cells, cand, 0.25 * scale, o);
    }
  }
  // Undone when the exact check disagrees with the local one.
  if (o.pull_back && r.flagged_left == 0) {
    const std::vector<Vec2> nudged = sites;
    if (PullBack(outline, inner, sites, start, o)) {
      ++r.rounds;
      if (!flagged(sites).empty()) sites = nudged;
    }
  }
  for (size_t k = 0; k < sites.size(); ++k) r.max_shift = std::max(r.max_shift, Length(sites[k] - start[k]));
  return r;
}

}  // namespace glassgen
