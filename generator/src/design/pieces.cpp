#include "design/pieces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "util/error.h"

namespace glassgen {

Polygon InsetPiece(const Polygon& poly, const std::vector<double>& dist, const Polygon& outline,
                   double outline_dist) {
  LabeledPolygon work;
  work.vertices = poly;
  work.labels.assign(poly.size(), 0);
  auto clip = [&](Vec2 a, Vec2 b, double d) {
    Vec2 e = b - a;
    double len = Length(e);
    if (len == 0 || work.vertices.empty()) return;
    Vec2 normal{e.y / len, -e.x / len};  // outward for CCW
    ClipHalfPlane(work, normal, Dot(normal, a) - d, 0, 0.0);
  };
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) clip(poly[k], poly[(k + 1) % n], dist[k]);
  const size_t m = outline.size();
  for (size_t k = 0; k < m; ++k) clip(outline[k], outline[(k + 1) % m], outline_dist);
  // A border edge and its outline edge are one line clipped twice: drop the
  // near-duplicate and straight vertices that leaves (cutters want no extra nodes).
  Polygon& p = work.vertices;
  double scale = 0;
  for (Vec2 v : p) scale = std::max(scale, std::max(std::fabs(v.x), std::fabs(v.y)));
  const double eps = 1e-12 * std::max(1.0, scale);
  for (bool changed = true; changed && p.size() >= 3;) {
    changed = false;
    for (size_t k = 0; k < p.size() && p.size() >= 3; ++k) {
      Vec2 prev = p[(k + p.size() - 1) % p.size()], cur = p[k], next = p[(k + 1) % p.size()];
      Vec2 u = cur - prev, w = next - cur;
      bool dup = Length(u) <= eps;
      bool straight = !dup && Length(w) > eps && std::fabs(Cross(u, w)) <= 1e-12 * Length(u) * Length(w) && Dot(u, w) > 0;
      if (dup || straight) {
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(k));
        changed = true;
        break;
      }
    }
  }
  if (p.size() < 3 || !(SignedArea(p) > 0)) p.clear();
  // What is left where three insets nearly meet can be a triangle microns
  // across: thinner than a score line, it is no glass but a piece under the
  // lead. 2 area / perimeter bounds a convex polygon's width from below and
  // its inradius from above, so this drops templates under ~0.02 mm wide.
  if (!p.empty()) {
    double perimeter = 0;
    for (size_t k = 0; k < p.size(); ++k) perimeter += Length(p[(k + 1) % p.size()] - p[k]);
    if (2 * SignedArea(p) < kScoreWidth * perimeter) p.clear();
  }
  return p;
}

ArcRing CutRing(const Piece& p) {
  ArcRing r;
  r.points = p.cut;
  r.bulges = p.cut_bulges.empty() ? std::vector<double>(p.cut.size(), 0.0) : p.cut_bulges;
  return r;
}

std::vector<Arc> LeadArcs(const LeadEdge& l) {
  if (l.bulges.empty()) return {{l.a, l.b, 0}};
  std::vector<Arc> out;
  Vec2 from = l.a;
  for (size_t i = 0; i < l.bulges.size(); ++i) {
    const Vec2 to = i < l.joints.size() ? l.joints[i] : l.b;
    out.push_back({from, to, l.bulges[i]});
    from = to;
  }
  return out;
}

double LeadLength(const LeadEdge& l) {
  double len = 0;
  for (const Arc& a : LeadArcs(l)) len += ArcLength(a);
  return len;
}

namespace detail {

std::vector<int> NumberingPath(const std::vector<std::vector<int>>& adjacency, const std::vector<Vec2>& pos,
                               Vec2 centre) {
  const int n = static_cast<int>(adjacency.size());
  std::vector<int> order;
  order.reserve(static_cast<size_t>(n));
  if (n == 0) return order;
  std::vector<char> visited(static_cast<size_t>(n), 0);
  std::vector<int> free_degree(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) free_degree[static_cast<size_t>(v)] = static_cast<int>(adjacency[static_cast<size_t>(v)].size());
  auto far = [&](int v) { return Length(pos[static_cast<size_t>(v)] - centre); };
  // Start top-left (as a page is read): largest y - x.
  int cur = 0;
  for (int v = 1; v < n; ++v) {
    Vec2 a = pos[static_cast<size_t>(v)], b = pos[static_cast<size_t>(cur)];
    if (a.y - a.x > b.y - b.x) cur = v;
  }
  for (;;) {
    visited[static_cast<size_t>(cur)] = 1;
    order.push_back(cur);
    for (int w : adjacency[static_cast<size_t>(cur)]) --free_degree[static_cast<size_t>(w)];
    if (static_cast<int>(order.size()) == n) break;
    int best = -1;
    for (int w : adjacency[static_cast<size_t>(cur)]) {
      if (visited[static_cast<size_t>(w)]) continue;
      if (best < 0) { best = w; continue; }
      int dw = free_degree[static_cast<size_t>(w)], db = free_degree[static_cast<size_t>(best)];
      // Warnsdorff: fewest onward moves; ties go to the rim (keeps the rest connected), then id.
      if (dw < db || (dw == db && (far(w) > far(best) + 1e-9 || (std::fabs(far(w) - far(best)) <= 1e-9 && w < best))))
        best = w;
    }
    if (best < 0) {  // stuck: jump to the nearest unvisited piece
      double bd = std::numeric_limits<double>::infinity();
      for (int w = 0; w < n; ++w) {
        if (visited[static_cast<size_t>(w)]) continue;
        double d = Length(pos[static_cast<size_t>(w)] - pos[static_cast<size_t>(cur)]);
        if (d < bd) bd = d, best = w;
      }
    }
    cur = best;
  }
  return order;
}

}  // namespace detail

double JointAllowance(const PieceOptions& o) { return o.joint_allowance >= 0 ? o.joint_allowance : 0.5 * o.heart; }
double BorderAllowance(const PieceOptions& o) {
  return o.border_came > 0 ? 0.5 * (o.border_came + o.heart) : JointAllowance(o);
}

namespace {

std::vector<double> EdgeInsets(const Piece& p, double half_heart, double allowance) {
  std::vector<double> d(p.edge_neighbors.size());
  for (size_t k = 0; k < d.size(); ++k) d[k] = p.edge_neighbors[k] == kBorder ? allowance : half_heart;
  return d;
}

void Recut(Piece& p, double half_heart, double allowance, const Polygon& outline) {
  p.cut = InsetPiece(p.polygon, EdgeInsets(p, half_heart, allowance), outline, allowance);
  p.cut_area = p.cut.size() >= 3 ? SignedArea(p.cut) : 0;
}

// A curved cell's template: its ring of arcs inset exactly (geom/arc.h),
// dropped when thinner than a score line (as InsetPiece does).
void RecutCurved(Piece& p, const CellView& cell, double half_heart, double allowance, const Polygon& outline) {
  const ArcRing ring = cell.Ring();
  ArcRing cut = InsetRing(ring, cell.RingInsets(half_heart, allowance), outline, allowance);
  const double area = cut.size() >= 3 ? RingArea(cut) : 0;
  if (!(area > 0) || 2 * area < kScoreWidth * RingLength(cut)) cut = {};
  p.cut = std::move(cut.points);
  p.cut_bulges = std::move(cut.bulges);
  p.cut_area = p.cut.size() >= 3 ? area : 0;
}

// Union of single-cell piece p and piece q across their one shared edge, or
// false when they share not exactly one edge or the union is not convex.
bool ConvexUnion(const Piece& p, const Piece& q, const std::vector<int>& piece_of_cell, int qi, Polygon& poly,
                 std::vector<int>& labels) {
  const size_t np = p.polygon.size(), nq = q.polygon.size();
  int k = -1, shared = 0;
  for (size_t e = 0; e < np; ++e) {
    int c = p.edge_neighbors[e];
    if (c != kBorder && piece_of_cell[static_cast<size_t>(c)] == qi) k = static_cast<int>(e), ++shared;
  }
  if (shared != 1) return false;
  int m = -1, back = 0;
  for (size_t e = 0; e < nq; ++e)
    if (q.edge_neighbors[e] == p.cells[0]) m = static_cast<int>(e), ++back;
  if (back != 1) return false;
  poly.clear();
  labels.clear();
  for (size_t t = 0; t < np; ++t) {
    size_t v = (static_cast<size_t>(k) + 1 + t) % np;
    poly.push_back(p.polygon[v]);
    if (t + 1 < np) labels.push_back(p.edge_neighbors[v]);
  }
  for (size_t t = 0; t + 2 < nq; ++t) poly.push_back(q.polygon[(static_cast<size_t>(m) + 2 + t) % nq]);
  for (size_t t = 0; t + 1 < nq; ++t) labels.push_back(q.edge_neighbors[(static_cast<size_t>(m) + 1 + t) % nq]);
  return IsConvexCcw(poly, 1e-9);
}

}  // namespace

namespace {

// One piece per cell, each cut.
void MakeCellPieces(const Layout& layout, const PieceOptions& o, PieceSet& set, std::vector<Piece>& pieces) {
  const Subdivision& sub = layout.subdivision;
  const double half = JointAllowance(o);
  pieces.resize(static_cast<size_t>(sub.cell_count()));
  for (CellView cell : sub.cells()) {
    Piece& p = pieces[static_cast<size_t>(cell.id())];
    p.cells = {cell.id()};
    p.polygon = cell.polygon();
    p.edge_neighbors.resize(static_cast<size_t>(cell.size()));
    for (int k = 0; k < cell.size(); ++k) p.edge_neighbors[static_cast<size_t>(k)] = cell.across(k);
    bool curved = false;
    for (int k = 0; k < cell.size() && sub.curved() && !curved; ++k) curved = sub.edge_curve[static_cast<size_t>(cell.half_edge(k))] >= 0;
    if (curved) RecutCurved(p, cell, half, set.border_allowance, layout.outline.polygon);
    else Recut(p, half, set.border_allowance, layout.outline.polygon);
  }
}

// --fix-small merge: small single cells into a neighbour, longest shared edge
// first. piece_of_cell maps cells to (uncompacted) pieces; alive marks the
// pieces left.
void MergeSmallPieces(const Layout& layout, const PieceOptions& o, PieceSet& set, std::vector<Piece>& pieces,
                      std::vector<int>& piece_of_cell, std::vector<char>& alive) {
  const double half = JointAllowance(o);
  for (size_t c = 0; c < pieces.size(); ++c) {
    Piece& p = pieces[c];
    // Cells all under lead have no glass to save: leave them.
    if (!alive[c] || p.cells.size() != 1 || p.cut.size() < 3 || p.cut_area >= o.min_piece) continue;
    std::vector<std::pair<double, int>> cand;
    for (size_t e = 0; e < p.polygon.size(); ++e) {
      int nb = p.edge_neighbors[e];
      if (nb == kBorder) continue;
      cand.push_back({-Length(p.polygon[(e + 1) % p.polygon.size()] - p.polygon[e]), nb});
    }
    std::sort(cand.begin(), cand.end());
    for (const auto& [neg_len, nb] : cand) {
      int qi = piece_of_cell[static_cast<size_t>(nb)];
      Piece& q = pieces[static_cast<size_t>(qi)];
      Polygon u;
      std::vector<int> labels;
      if (!ConvexUnion(p, q, piece_of_cell, qi, u, labels)) continue;
      double before = p.cut_area;
      q.polygon = std::move(u);
      q.edge_neighbors = std::move(labels);
      q.cells.push_back(p.cells[0]);
      piece_of_cell[c] = qi;
      alive[c] = 0;
      Recut(q, half, set.border_allowance, layout.outline.polygon);
      char buf[200];
      std::snprintf(buf, sizeof buf, "cell %zu (cut %.1f mm2) merged into cell %d (now %.1f mm2)", c, before,
                    q.cells[0], q.cut_area);
      set.changes.push_back(buf);
      break;
    }
  }
}

// Lead network: each shared edge of two different pieces once (from the
// lower cell of the pair, across > cell), clipped to the border came's heart
// line. Its vertices are the subdivision's (shared by id); an end moved by
// the clip is a new vertex on the heart line, its own. Without a border came
// the heart line is the outline, and the outline's own vertices meet it.
void BuildLeadNetwork(const Layout& layout, bool heart_is_outline, PieceSet& set, std::vector<std::vector<int>>& adj) {
  const Subdivision& sub = layout.subdivision;
  const double min_lead = 1e-9 * std::max(layout.outline.width, layout.outline.height);  // shorter: no lead
  set.vertices = sub.vertices;
  set.on_border.assign(set.vertices.size(), false);
  if (heart_is_outline)
    for (CellView c : sub.cells())
      for (int k = 0; k < c.size(); ++k)
        if (c.across(k) == kBorder)
          set.on_border[static_cast<size_t>(c.vertex_id(k))] = set.on_border[static_cast<size_t>(c.vertex_id((k + 1) % c.size()))] = true;
  auto end_id = [&](Vec2 clipped, int vid) {
    if (clipped == sub.vertices[static_cast<size_t>(vid)]) return vid;
    set.vertices.push_back(clipped);
    set.on_border.push_back(true);
    return static_cast<int>(set.vertices.size()) - 1;
  };
  for (CellView c : sub.cells()) {
    const int pi = set.piece_of_cell[static_cast<size_t>(c.id())];
    for (int k = 0; k < c.size(); ++k) {
      const int nb = c.across(k);
      if (nb == kBorder) continue;
      const int qi = set.piece_of_cell[static_cast<size_t>(nb)];
      if (qi == pi) continue;  // inside a merged piece: no lead
      if (!set.pieces[static_cast<size_t>(pi)].covered && !set.pieces[static_cast<size_t>(qi)].covered)
        adj[static_cast<size_t>(pi)].push_back(qi);
      if (nb < c.id()) continue;
      const int k1 = (k + 1) % c.size();
      Vec2 a = c.vertex(k), b = c.vertex(k1);
      LeadEdge lead;
      if (sub.curved() && sub.edge_curve[static_cast<size_t>(c.half_edge(k))] >= 0) {
        std::vector<Arc> arcs;
        c.EdgeArcs(k, arcs);
        if (!ClipArcsConvex(arcs, set.inner_outline)) continue;
        a = arcs.front().a, b = arcs.back().b;
        for (size_t i = 0; i < arcs.size(); ++i) {
          if (i) lead.joints.push_back(arcs[i].a);
          lead.bulges.push_back(arcs[i].bulge);
        }
      } else if (!ClipSegmentConvex(a, b, set.inner_outline)) {
        continue;
      }
      if (Length(b - a) <= min_lead) continue;
      lead.a = a, lead.b = b;
      lead.va = end_id(a, c.vertex_id(k)), lead.vb = end_id(b, c.vertex_id(k1));
      lead.piece_a = std::min(pi, qi), lead.piece_b = std::max(pi, qi);
      set.lead.push_back(std::move(lead));
    }
  }
}

// The numbering path over the pieces that have glass.
void NumberPieces(const Layout& layout, PieceSet& set, std::vector<std::vector<int>>& adj) {
  std::vector<int> live;
  std::vector<int> live_index(set.pieces.size(), -1);
  for (size_t pi = 0; pi < set.pieces.size(); ++pi)
    if (!set.pieces[pi].covered) live_index[pi] = static_cast<int>(live.size()), live.push_back(static_cast<int>(pi));
  std::vector<std::vector<int>> live_adj(live.size());
  std::vector<Vec2> pos(live.size());
  for (size_t pi = 0; pi < set.pieces.size(); ++pi) {
    auto& nb = adj[pi];
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    set.pieces[pi].neighbors = nb;
    if (live_index[pi] < 0) continue;
    for (int q : nb) live_adj[static_cast<size_t>(live_index[pi])].push_back(live_index[static_cast<size_t>(q)]);
    pos[static_cast<size_t>(live_index[pi])] = Centroid(set.pieces[pi].cut);
  }
  for (int v : detail::NumberingPath(live_adj, pos, Centroid(layout.outline.polygon)))
    set.order.push_back(live[static_cast<size_t>(v)]);
  for (size_t k = 0; k < set.order.size(); ++k) {
    set.pieces[static_cast<size_t>(set.order[k])].number = static_cast<int>(k) + 1;
    if (k > 0) {
      const auto& nb = adj[static_cast<size_t>(set.order[k - 1])];
      if (std::binary_search(nb.begin(), nb.end(), set.order[k])) ++set.neighbor_steps;
    }
  }
}

}  // namespace

PieceSet BuildPieces(const Layout& layout, const PieceOptions& o) {
  PieceSet set;
  // Without a border came the outline edge is joined like any other (lead:
  // the same heart / 2; foil: foiled and tinned all round).
  set.border_allowance = BorderAllowance(o);
  set.inner_outline = o.border_came > 0 ? InsetConvex(layout.outline.polygon, 0.5 * o.border_came)
                                        : layout.outline.polygon;
  std::vector<Piece> pieces;
  MakeCellPieces(layout, o, set, pieces);
  const size_t nc = pieces.size();
  std::vector<int> piece_of_cell(nc);
  std::iota(piece_of_cell.begin(), piece_of_cell.end(), 0);
  std::vector<char> alive(nc, 1);
  if (o.merge_small && !layout.subdivision.curved()) MergeSmallPieces(layout, o, set, pieces, piece_of_cell, alive);
  // Compact the surviving pieces.
  std::vector<int> new_index(nc, -1);
  for (size_t c = 0; c < nc; ++c)
    if (alive[c]) {
      new_index[c] = static_cast<int>(set.pieces.size());
      set.pieces.push_back(std::move(pieces[c]));
    }
  set.piece_of_cell.resize(nc);
  for (size_t c = 0; c < nc; ++c) set.piece_of_cell[c] = new_index[static_cast<size_t>(piece_of_cell[c])];
  for (Piece& p : set.pieces) p.covered = p.cut.size() < 3;
  std::vector<std::vector<int>> adj(set.pieces.size());
  BuildLeadNetwork(layout, !(o.border_came > 0), set, adj);
  NumberPieces(layout, set, adj);
  return set;
}

}  // namespace glassgen
