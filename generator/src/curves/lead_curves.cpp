#include "curves/lead_curves.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "util/hash.h"

namespace glassgen {

namespace {

// Per vertex: whether it lies on the outline (a border edge starts or ends there).
std::vector<char> BorderVertices(const Subdivision& s) {
  std::vector<char> on(s.vertices.size(), 0);
  for (CellView c : s.cells())
    for (int k = 0; k < c.size(); ++k)
      if (c.across(k) == kBorder)
        on[static_cast<size_t>(c.vertex_id(k))] = on[static_cast<size_t>(c.vertex_id((k + 1) % c.size()))] = 1;
  return on;
}

// A vertex's turn in [-1, 1]: a hash of the seed and its absolute lattice
// position (2^-20 of a cell), so windows tiled from one lattice agree.
double VertexTurn(const Lattice& l, Vec2 p) {
  const double scale = 1048576.0;  // 2^20
  const int64_t i = static_cast<int64_t>(std::llround((p.x / l.cell_w + static_cast<double>(l.origin_i)) * scale));
  const int64_t j = static_cast<int64_t>(std::llround((p.y / l.cell_h + static_cast<double>(l.origin_j)) * scale));
  return 2 * UnitFromBits(HashLattice(i, j, l.seed, /*stream=*/7)[0]) - 1;
}

double Direction(const Subdivision& s, int h, int next) {
  const Vec2 d = s.vertices[static_cast<size_t>(s.ring[static_cast<size_t>(next)])] -
                 s.vertices[static_cast<size_t>(s.ring[static_cast<size_t>(h)])];
  return std::atan2(d.y, d.x);
}

// The extra turn of each line leaving a vertex that spreads its angles to at
// least min_angle: gaps below it grow to it, the others give up the room in
// proportion to their excess, the lines keep their mean direction. Zero when
// there is not room for it (or nothing to spread).
std::vector<double> Spread(std::vector<double> dirs, double min_angle) {
  const size_t n = dirs.size();
  std::vector<double> out(n, 0);
  if (n < 2 || !(min_angle > 0)) return out;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return dirs[a] < dirs[b]; });
  std::vector<double> gap(n);
  double deficit = 0, excess = 0;
  for (size_t k = 0; k < n; ++k) {
    const double a = dirs[order[k]], b = k + 1 < n ? dirs[order[k + 1]] : dirs[order[0]] + 2 * M_PI;
    gap[k] = b - a;
    if (gap[k] < min_angle) deficit += min_angle - gap[k];
    else excess += gap[k] - min_angle;
  }
  if (deficit == 0 || excess < deficit) return out;
  double at = dirs[order[0]], shift = 0;
  std::vector<double> moved(n);
  for (size_t k = 0; k < n; ++k) {
    moved[order[k]] = at;
    const double g = gap[k] < min_angle ? min_angle : gap[k] - (gap[k] - min_angle) * deficit / excess;
    at += g;
  }
  for (size_t k = 0; k < n; ++k) shift += dirs[k] - moved[k];
  shift /= static_cast<double>(n);
  for (size_t k = 0; k < n; ++k) out[k] = moved[k] + shift - dirs[k];
  return out;
}

// The largest turn at a vertex that keeps every arc of its edges at least
// min_radius: an arc turning through t over chord c has radius
// c / (2 sin(t / 2)); a biarc's arcs have chords of about half the edge and
// turn through at most twice the larger end turn.
double TurnCap(const Subdivision& s, const std::vector<int>& leaving, const std::vector<int>& cell_of, double min_radius) {
  double shortest = INFINITY;
  for (int h : leaving) {
    const int next = s.Next(cell_of[static_cast<size_t>(h)], h);
    shortest = std::min(shortest, Length(s.vertices[static_cast<size_t>(s.ring[static_cast<size_t>(next)])] -
                                         s.vertices[static_cast<size_t>(s.ring[static_cast<size_t>(h)])]));
  }
  if (!(min_radius > 0)) return kMaxTurn;
  const double half_chord = 0.5 * shortest;
  return std::min(kMaxTurn, std::asin(std::min(1.0, half_chord / (2 * min_radius))));
}

// The turn of every half-edge's line where it starts: its vertex's turn plus
// its share of the spreading.
std::vector<double> HalfEdgeTurns(const Layout& layout, const CurveOptions& o, const std::vector<double>& keep) {
  const Subdivision& s = layout.subdivision;
  const std::vector<char> border = BorderVertices(s);
  std::vector<std::vector<int>> leaving(s.vertices.size());
  for (CellView c : s.cells())
    for (int k = 0; k < c.size(); ++k) leaving[static_cast<size_t>(c.vertex_id(k))].push_back(c.half_edge(k));
  std::vector<int> cell_of(s.ring.size());
  for (CellView c : s.cells())
    for (int k = 0; k < c.size(); ++k) cell_of[static_cast<size_t>(c.half_edge(k))] = c.id();
  std::vector<double> turn(s.ring.size(), 0);
  for (size_t v = 0; v < s.vertices.size(); ++v) {
    if (border[v] || leaving[v].empty()) continue;
    const double share = keep.empty() ? 1.0 : keep[v];
    const double cap = TurnCap(s, leaving[v], cell_of, o.min_radius);
    const double omega = share * std::min(o.amount * kMaxTurn, cap) * VertexTurn(layout.lattice, s.vertices[v]);
    std::vector<double> dirs;
    for (int h : leaving[v]) dirs.push_back(Direction(s, h, s.Next(cell_of[static_cast<size_t>(h)], h)));
    std::vector<double> extra = Spread(dirs, o.min_angle * M_PI / 180);
    for (double e : extra)
      if (std::fabs(e) > kMaxTurn) extra.assign(extra.size(), 0.0);
    for (size_t k = 0; k < leaving[v].size(); ++k)
      turn[static_cast<size_t>(leaving[v][k])] = std::clamp(omega + (share > 0 ? extra[k] : 0.0), -cap, cap);
  }
  return turn;
}

void Bend(Subdivision& s, const std::vector<double>& turn) {
  ClearCurves(s);
  for (CellView c : s.cells())
    for (int k = 0; k < c.size(); ++k) {
      const int nb = c.across(k), h = c.half_edge(k), t = c.twin(k);
      if (nb == kBorder || nb < c.id() || t < 0) continue;
      const double alpha = turn[static_cast<size_t>(h)], beta = turn[static_cast<size_t>(t)];
      if (alpha == 0 && beta == 0) continue;
      const Vec2 a = c.vertex(k), b = c.vertex((k + 1) % c.size());
      const Biarc arc = MakeBiarc(a, b, alpha, beta);
      AddEdgeCurve(s, h, {arc.joint}, {arc.bulge1, arc.bulge2});
    }
}

// Cells whose ring is not simple or one of whose curves leaves its band.
std::vector<int> BadCells(const Subdivision& s) {
  std::vector<char> bad(static_cast<size_t>(s.cell_count()), 0);
  for (int k = 0; k < s.curve_count(); ++k)
    if (!(CurveBandRatio(s, k) <= kCurveBand)) {
      const int h = s.curve_owner[static_cast<size_t>(k)];
      const int c = static_cast<int>(std::upper_bound(s.ring_begin.begin(), s.ring_begin.end(), h) - s.ring_begin.begin()) - 1;
      bad[static_cast<size_t>(c)] = 1;
      bad[static_cast<size_t>(s.across[static_cast<size_t>(h)])] = 1;
    }
  std::vector<int> out;
  for (int c = 0; c < s.cell_count(); ++c)
    if (bad[static_cast<size_t>(c)] || !CellRingSimple(s, c)) out.push_back(c);
  return out;
}

}  // namespace

CurveStats CurveLayout(Layout& layout, const CurveOptions& o, const std::vector<double>& keep_in) {
  Subdivision& s = layout.subdivision;
  CurveStats stats;
  ClearCurves(s);
  if (!(o.amount > 0)) return stats;
  std::vector<double> keep = keep_in.empty() ? std::vector<double>(s.vertices.size(), 1.0) : keep_in;
  std::vector<char> eased(s.vertices.size(), 0);
  for (int round = 0;; ++round) {
    Bend(s, HalfEdgeTurns(layout, o, keep));
    stats.rounds = round + 1;
    const std::vector<int> bad = BadCells(s);
    if (bad.empty()) break;
    for (int c : bad)
      for (int k = 0; k < s.cell(c).size(); ++k) {
        const size_t v = static_cast<size_t>(s.cell(c).vertex_id(k));
        keep[v] = round + 1 < kRounds ? 0.5 * keep[v] : 0.0;
        eased[v] = 1;
      }
  }
  stats.curves = s.curve_count();
  stats.eased = static_cast<int>(std::count(eased.begin(), eased.end(), 1));
  return stats;
}

}  // namespace glassgen

namespace glassgen {

namespace {

// Points of one arc chain strictly between its ends, chord error <= tol.
Polygon InteriorSamples(const std::vector<Arc>& arcs, double tol) {
  Polygon pts;
  for (size_t i = 0; i < arcs.size(); ++i) SampleArc(arcs[i], tol, pts);
  pts.pop_back();  // the chain's end vertex
  return pts;
}

}  // namespace

Layout SampleCurves(const Layout& layout, double tol, double face, double border, std::vector<Polygon>* insets) {
  const Subdivision& s = layout.subdivision;
  Layout out;
  out.outline = layout.outline, out.lattice = layout.lattice, out.sites = layout.sites;
  Subdivision& t = out.subdivision;
  t.vertices = s.vertices, t.sites = s.sites, t.index = s.index;
  // Each curve's samples once, as new vertices in curve order.
  std::vector<int32_t> first(static_cast<size_t>(s.curve_count()) + 1, 0);
  std::vector<Arc> arcs;
  for (int k = 0; k < s.curve_count(); ++k) {
    const int h = s.curve_owner[static_cast<size_t>(k)];
    const int cell = static_cast<int>(std::upper_bound(s.ring_begin.begin(), s.ring_begin.end(), h) - s.ring_begin.begin()) - 1;
    arcs.clear();
    s.cell(cell).EdgeArcs(h - s.ring_begin[static_cast<size_t>(cell)], arcs);
    first[static_cast<size_t>(k)] = static_cast<int32_t>(t.vertices.size());
    for (Vec2 p : InteriorSamples(arcs, tol)) t.vertices.push_back(p);
  }
  first.back() = static_cast<int32_t>(t.vertices.size());
  // Rings with the samples in; the pieces of one edge keep its neighbour, and
  // piece i of a half-edge is the twin of piece (count - 1 - i) of its twin.
  std::vector<int32_t> piece_start(s.ring.size());  // first new half-edge of each old one
  for (CellView c : s.cells()) {
    for (int k = 0; k < c.size(); ++k) {
      const int h = c.half_edge(k);
      piece_start[static_cast<size_t>(h)] = static_cast<int32_t>(t.ring.size());
      t.ring.push_back(c.vertex_id(k));
      t.across.push_back(c.across(k));
      const int id = s.curved() ? s.edge_curve[static_cast<size_t>(h)] : -1;
      if (id < 0) continue;
      const int32_t a = first[static_cast<size_t>(id)], b = first[static_cast<size_t>(id) + 1];
      const bool forward = s.curve_owner[static_cast<size_t>(id)] == h;
      for (int32_t q = 0; q < b - a; ++q) {
        t.ring.push_back(forward ? a + q : b - 1 - q);
        t.across.push_back(c.across(k));
      }
    }
    t.ring_begin.push_back(static_cast<int32_t>(t.ring.size()));
  }
  t.twin.assign(t.ring.size(), -1);
  for (CellView c : s.cells())
    for (int k = 0; k < c.size(); ++k) {
      const int h = c.half_edge(k), tw = c.twin(k);
      if (tw < 0) continue;
      const int id = s.curved() ? s.edge_curve[static_cast<size_t>(h)] : -1;
      const int32_t count = id < 0 ? 1 : 1 + first[static_cast<size_t>(id) + 1] - first[static_cast<size_t>(id)];
      for (int32_t i = 0; i < count; ++i)
        t.twin[static_cast<size_t>(piece_start[static_cast<size_t>(h)] + i)] = piece_start[static_cast<size_t>(tw)] + count - 1 - i;
    }
  t.areas = CurvedAreas(s);
  insets->assign(static_cast<size_t>(s.cell_count()), {});
  for (CellView c : s.cells()) {
    std::vector<double> dist;
    for (int k = 0; k < c.size(); ++k) {
      arcs.clear();
      c.EdgeArcs(k, arcs);
      dist.insert(dist.end(), arcs.size(), c.across(k) == kBorder ? border : face / 2);
    }
    const ArcRing glass = InsetRing(c.Ring(), dist, border > 0 ? layout.outline.polygon : Polygon{}, border);
    if (glass.size() >= 3) (*insets)[static_cast<size_t>(c.id())] = SampleRing(glass, tol);
  }
  return out;
}

}  // namespace glassgen
