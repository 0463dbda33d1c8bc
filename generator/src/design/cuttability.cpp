#include "design/cuttability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace glassgen {

std::string CutFlagNames(unsigned flags) {
  static const char* kNames[] = {"small", "narrow", "acute", "short-edge", "tight-curve", "deep-curve", "neck"};
  std::string s;
  for (unsigned b = 0; b < 7; ++b)
    if (flags & (1u << b)) s += (s.empty() ? "" : ",") + std::string(kNames[b]);
  return s;
}

namespace detail {

double CaliperWidth(const Polygon& p) {
  const size_t n = p.size();
  if (n < 3) return 0;
  double best = std::numeric_limits<double>::infinity();
  // For a convex polygon the least width has one side flush with an edge.
  for (size_t k = 0; k < n; ++k) {
    Vec2 a = p[k], e = p[(k + 1) % n] - a;
    double len = Length(e);
    if (len == 0) continue;
    double far = 0;
    for (Vec2 v : p) far = std::max(far, Cross(e, v - a) / len);
    best = std::min(best, far);
  }
  return std::isfinite(best) ? best : 0;
}

double MinInteriorAngle(const Polygon& p) {
  const size_t n = p.size();
  if (n < 3) return 180;
  double best = 180;
  for (size_t k = 0; k < n; ++k) {
    Vec2 u = p[(k + n - 1) % n] - p[k], w = p[(k + 1) % n] - p[k];
    if (Length(u) == 0 || Length(w) == 0) continue;
    double ang = std::atan2(std::fabs(Cross(u, w)), Dot(u, w)) * 180 / M_PI;
    best = std::min(best, ang);
  }
  return best;
}

}  // namespace detail

namespace {

// Andrew's monotone chain, counter-clockwise.
Polygon Hull(Polygon p) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  Polygon h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 1] - h[k - 2], p[i - 1] - h[k - 2]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Smallest interior angle at the ring's corners (tangent to tangent), degrees.
double MinCornerAngle(const ArcRing& ring) {
  double best = 180;
  const size_t n = ring.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2 in = ArcTangent(ring.arc((k + n - 1) % n), 1), out = ArcTangent(ring.arc(k), 0);
    const double turn = std::atan2(Cross(in, out), Dot(in, out));
    best = std::min(best, (M_PI - turn) * 180 / M_PI);
  }
  return best;
}

// Whether the ring's tangent is continuous at points[k] (within 1e-6 rad).
bool SmoothAt(const ArcRing& ring, size_t k) {
  const size_t n = ring.size();
  const Vec2 in = ArcTangent(ring.arc((k + n - 1) % n), 1), out = ArcTangent(ring.arc(k), 0);
  return Dot(in, out) > 0 && std::fabs(Cross(in, out)) < 1e-6;
}

// Inside curves: the tightest concave arc's radius and the deepest inside
// curve (a run of concave arcs joined smoothly; depth from the run's chord
// over the chord).
void InsideCurves(const ArcRing& ring, PieceCut& c) {
  const size_t n = ring.size();
  auto joined = [&](size_t k) { return ring.bulges[(k + n - 1) % n] < 0 && ring.bulges[k] < 0 && SmoothAt(ring, k); };
  size_t start = 0;
  while (start < n && joined(start)) ++start;  // a run's first arc
  if (start == n) start = 0;
  for (size_t step = 0; step < n;) {
    const size_t k = (start + step) % n;
    if (!(ring.bulges[k] < 0)) {
      ++step;
      continue;
    }
    Polygon pts{ring.points[k]};
    size_t len = 0;
    do {
      const Arc arc = ring.arc((k + len) % n);
      c.inside_radius = std::min(c.inside_radius, ArcRadius(arc));
      SampleArc(arc, 0.01, pts);
      ++len;
    } while (step + len < n && joined((k + len) % n));
    step += len;
    const Vec2 a = pts.front(), e = pts.back() - a;
    const double chord = Length(e);
    if (!(chord > 0)) continue;
    double depth = 0;
    for (Vec2 p : pts) depth = std::max(depth, std::fabs(Cross(e, p - a)) / chord);
    c.curve_depth = std::max(c.curve_depth, depth / chord);
  }
}

// The narrowest neck: the least distance between boundary points more than
// 4x as far apart along the boundary (the shorter way) as across.
double Neck(const ArcRing& ring) {
  Polygon pts = SampleRing(ring, 0.01);
  Polygon fine;
  for (size_t k = 0; k < pts.size(); ++k) {  // at most 1 mm apart
    const Vec2 a = pts[k], b = pts[(k + 1) % pts.size()];
    const int m = std::max(1, static_cast<int>(std::ceil(Length(b - a))));
    for (int i = 0; i < m; ++i) fine.push_back(a + (static_cast<double>(i) / m) * (b - a));
  }
  std::vector<double> along(fine.size() + 1, 0);
  for (size_t k = 0; k < fine.size(); ++k) along[k + 1] = along[k] + Length(fine[(k + 1) % fine.size()] - fine[k]);
  const double total = along.back();
  double best = INFINITY;
  for (size_t i = 0; i < fine.size(); ++i)
    for (size_t j = i + 1; j < fine.size(); ++j) {
      const double d = Length(fine[j] - fine[i]);
      if (!(d < best)) continue;
      const double path = std::min(along[j] - along[i], total - (along[j] - along[i]));
      if (path > 4 * d) best = d;
    }
  return best;
}

// The curved rules on a template with arcs; flags as for straight ones.
void FlagCurvedPiece(const Piece& p, const CutOptions& o, PieceCut& c) {
  const ArcRing ring = CutRing(p);
  c.width = detail::CaliperWidth(Hull(SampleRing(ring, 0.01)));
  c.min_angle = MinCornerAngle(ring);
  InsideCurves(ring, c);
  c.neck = Neck(ring);
  if (c.inside_radius < o.min_inside_radius) c.flags |= kCutTightCurve;
  if (c.curve_depth > o.max_curve_depth) c.flags |= kCutDeepCurve;
  if (c.neck < o.min_width) c.flags |= kCutNeck;
}

void FlagPieces(const PieceSet& set, const CutOptions& o, CutReport& r) {
  r.pieces.resize(set.pieces.size());
  for (size_t pi = 0; pi < set.pieces.size(); ++pi) {
    const Piece& p = set.pieces[pi];
    PieceCut& c = r.pieces[pi];
    if (p.covered) continue;  // no glass to cut
    if (!p.cut_bulges.empty()) {
      r.curved = true;
      FlagCurvedPiece(p, o, c);
    } else {
      c.width = detail::CaliperWidth(p.cut);
      c.min_angle = detail::MinInteriorAngle(p.cut);
    }
    if (p.cut_area < o.min_piece) c.flags |= kCutSmall;
    if (c.width < o.min_width) c.flags |= kCutNarrow;
    if (c.min_angle < o.min_angle) c.flags |= kCutAcute;
  }
  for (size_t e = 0; e < set.lead.size(); ++e) {
    const LeadEdge& l = set.lead[e];
    if (LeadLength(l) < o.min_edge) {
      r.short_edges.push_back(static_cast<int>(e));
      r.pieces[static_cast<size_t>(l.piece_a)].flags |= kCutShortEdge;
      r.pieces[static_cast<size_t>(l.piece_b)].flags |= kCutShortEdge;
    }
  }
  for (const PieceCut& c : r.pieces) {
    r.small += (c.flags & kCutSmall) != 0;
    r.narrow += (c.flags & kCutNarrow) != 0;
    r.acute += (c.flags & kCutAcute) != 0;
    r.tight += (c.flags & kCutTightCurve) != 0;
    r.deep += (c.flags & kCutDeepCurve) != 0;
    r.necks += (c.flags & kCutNeck) != 0;
  }
}

// Follows straight continuations of the lead through every joint.
class HingeWalker {
 public:
  HingeWalker(const PieceSet& set, double hinge_degrees)
      : set_(set), at_(set.vertices.size()), used_(set.lead.size(), 0), cos_tol_(std::cos(hinge_degrees * M_PI / 180)) {
    for (size_t e = 0; e < set.lead.size(); ++e) {
      at_[static_cast<size_t>(set.lead[e].va)].push_back(static_cast<int>(e));
      at_[static_cast<size_t>(set.lead[e].vb)].push_back(static_cast<int>(e));
    }
  }
  bool Used(size_t e) const { return used_[e] != 0; }
  void Release(size_t e) { used_[e] = 0; }
  // Walks from vertex v leaving along edge e; appends the edges, returns the last vertex.
  int Walk(int e, int v, std::vector<int>& chain) {
    for (;;) {
      used_[static_cast<size_t>(e)] = 1;
      chain.push_back(e);
      const Vec2 d = DirFrom(e, v);
      const int w = Other(e, v);
      int next = -1;
      double best = cos_tol_;
      for (int f : at_[static_cast<size_t>(w)]) {
        if (f == e || used_[static_cast<size_t>(f)] || !set_.lead[static_cast<size_t>(f)].bulges.empty()) continue;
        const double c = Dot(d, DirFrom(f, w));
        if (c >= best) best = c, next = f;
      }
      if (next < 0) return w;
      e = next, v = w;
    }
  }

 private:
  Vec2 DirFrom(int e, int v) const {  // unit direction of edge e leaving vertex v
    const LeadEdge& l = set_.lead[static_cast<size_t>(e)];
    const Vec2 d = l.va == v ? l.b - l.a : l.a - l.b;
    return (1.0 / Length(d)) * d;
  }
  int Other(int e, int v) const {
    const LeadEdge& l = set_.lead[static_cast<size_t>(e)];
    return l.va == v ? l.vb : l.va;
  }
  const PieceSet& set_;
  std::vector<std::vector<int>> at_;
  std::vector<char> used_;
  double cos_tol_;
};

double MinSide(const Polygon& poly) {
  if (poly.empty()) return 0;
  const double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
  for (Vec2 v : poly) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  return std::min(x1 - x0, y1 - y0);
}

// Straight lead from border to border, at least hinge_fraction of the window's smaller side.
std::vector<Hinge> FindHinges(const PieceSet& set, const CutOptions& o) {
  std::vector<Hinge> hinges;
  HingeWalker walker(set, o.hinge_degrees);
  const double min_side = MinSide(set.inner_outline);
  for (size_t e0 = 0; e0 < set.lead.size(); ++e0) {
    if (walker.Used(e0) || !set.lead[e0].bulges.empty()) continue;
    const LeadEdge& l = set.lead[e0];
    std::vector<int> fwd, back;
    const int end_b = walker.Walk(static_cast<int>(e0), l.va, fwd);
    walker.Release(e0);  // let the backward walk start through it
    const int end_a = walker.Walk(static_cast<int>(e0), l.vb, back);
    const Vec2 pa = set.vertices[static_cast<size_t>(end_a)], pb = set.vertices[static_cast<size_t>(end_b)];
    if (!set.on_border[static_cast<size_t>(end_a)] || !set.on_border[static_cast<size_t>(end_b)] ||
        !(Length(pb - pa) >= o.hinge_fraction * min_side))
      continue;
    Hinge h;
    for (size_t k = back.size(); k-- > 1;) h.lead_edges.push_back(back[k]);
    h.lead_edges.insert(h.lead_edges.end(), fwd.begin(), fwd.end());
    h.a = pa, h.b = pb;
    hinges.push_back(std::move(h));
  }
  return hinges;
}

}  // namespace

CutReport CheckCuttability(const PieceSet& set, const CutOptions& o) {
  CutReport r;
  r.options = o;
  FlagPieces(set, o, r);
  r.hinges = FindHinges(set, o);
  return r;
}

std::string CutReport::Summary() const {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "cuttability: %d small (< %g mm2), %d narrow (< %g mm), %d acute (< %g deg), %zu short edges "
                "(< %g mm), %zu hinges",
                small, options.min_piece, narrow, options.min_width, acute, options.min_angle, short_edges.size(),
                options.min_edge, hinges.size());
  std::string s = buf;
  if (curved) {
    std::snprintf(buf, sizeof buf, ", %d tight curves (< %g mm radius), %d deep curves (> %g of the chord), %d necks (< %g mm)",
                  tight, options.min_inside_radius, deep, options.max_curve_depth, necks, options.min_width);
    s += buf;
  }
  return s;
}

}  // namespace glassgen
