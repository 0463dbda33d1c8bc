// The ring operations of geom/arc.h that cut or move rings: the exact inset,
// half-plane clips and their areas, clipping open paths to a convex polygon.
#include "geom/arc.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/arc_internal.h"

namespace glassgen {

using namespace arc_detail;

namespace {

// One element of a ring being inset: its source arc, its moved carrier.
struct Moved {
  Arc arc;
  Carrier carrier;
  double dist = 0;
  bool smooth_start = false;  // tangent-continuous with the element before
  bool gone = false;          // swallowed (radius <= 0)
};

Moved MoveArc(const Arc& arc, double d, bool smooth_start) {
  Moved m{arc, CarrierOf(arc), d, smooth_start, false};
  if (m.carrier.line) {
    m.carrier.p = arc.a + d * Unit(Left(arc.b - arc.a));
  } else {
    m.carrier.r += arc.bulge > 0 ? -d : d;  // the centre lies to the left of a counter-clockwise arc
    m.gone = !(m.carrier.r > 0);
  }
  return m;
}

// The meeting point of element u and the next one, w, near their old corner.
bool Corner(const Moved& u, const Moved& w, Vec2* out) {
  const Vec2 at = w.arc.a;
  if (w.smooth_start && u.dist == w.dist) {
    *out = at + w.dist * Left(ArcTangent(w.arc, 0));
    return true;
  }
  Vec2 q[2];
  const int n = Crossings(u.carrier, w.carrier, q);
  if (n == 0) return false;
  *out = n == 2 && Length(q[1] - at) < Length(q[0] - at) ? q[1] : q[0];
  return true;
}

// The moved element between corners s and e, or false when the inset has
// turned it round (it is swallowed).
bool Trim(const Moved& m, Vec2 s, Vec2 e, Arc* out) {
  if (m.carrier.line) {
    if (!(Dot(e - s, m.arc.b - m.arc.a) > 0)) return false;
    *out = {s, e, 0};
    return true;
  }
  const double sweep = ArcSweep(m.arc.bulge);
  const double got = AngleBetween(s - m.carrier.c, e - m.carrier.c);
  if (!(got * sweep > 0) || std::fabs(got) > std::fabs(sweep) + M_PI / 2) return false;
  *out = {s, e, std::tan(got / 4)};
  return true;
}

}  // namespace

ArcRing InsetRing(const ArcRing& ring, const std::vector<double>& dist, const Polygon& outline, double outline_dist) {
  const size_t n = ring.size();
  std::vector<Moved> live;
  for (size_t k = 0; k < n; ++k) {
    Moved m = MoveArc(ring.arc(k), dist[k], !ring.smooth.empty() && ring.smooth[k]);
    if (!m.gone) live.push_back(m);
  }
  ArcRing out;
  for (size_t round = 0; round <= n && live.size() >= 3; ++round) {
    const size_t m = live.size();
    std::vector<Vec2> corner(m);
    std::vector<char> keep(m, 1);
    bool all = true;
    // Moved neighbours that no longer meet (an arc curling away from a
    // wider inset): the one moved less lies wholly in the other's margin.
    for (size_t k = 0; k < m; ++k) {
      const size_t u = (k + m - 1) % m;
      if (Corner(live[u], live[k], &corner[k])) continue;
      const bool drop_u = live[u].dist != live[k].dist ? live[u].dist < live[k].dist
                                                       : ArcLength(live[u].arc) < ArcLength(live[k].arc);
      keep[drop_u ? u : k] = 0;
      all = false;
    }
    std::vector<Arc> trimmed(m);
    for (size_t k = 0; k < m && all; ++k) {
      keep[k] = Trim(live[k], corner[k], corner[(k + 1) % m], &trimmed[k]);
      all = all && keep[k];
    }
    if (all) {
      for (size_t k = 0; k < m; ++k) {
        out.points.push_back(trimmed[k].a);
        out.bulges.push_back(trimmed[k].bulge);
        out.smooth.push_back(live[k].smooth_start && live[(k + m - 1) % m].dist == live[k].dist);
      }
      break;
    }
    std::vector<Moved> next;
    for (size_t k = 0; k < m; ++k)
      if (keep[k]) {
        next.push_back(live[k]);
        if (!keep[(k + m - 1) % m]) next.back().smooth_start = false;
      }
    live = std::move(next);
  }
  if (out.size() < 3) return {};
  const size_t no = outline.size();
  for (size_t k = 0; k < no && out.size() >= 3; ++k) {
    const Vec2 a = outline[k], e = outline[(k + 1) % no] - a;
    if (Length(e) == 0) continue;
    const Vec2 nrm = Unit(Vec2{e.y, -e.x});  // outward for a counter-clockwise outline
    out = ClipRingHalfPlane(out, nrm, Dot(nrm, a) - outline_dist);
  }
  if (out.size() < 3 || !(RingArea(out) > 0)) return {};
  return out;
}

namespace {

// Fractions in (0, 1) where arc crosses the line Dot(n, x) = c, increasing
// (at most two: no allocation, this runs per texel row).
struct Crossed {
  int n = 0;
  double t[2];
};
Crossed LineCrossings(const Arc& arc, Vec2 n, double c) {
  Crossed out;
  if (arc.bulge == 0) {
    const double fa = Dot(n, arc.a) - c, fb = Dot(n, arc.b) - c;
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) out.t[out.n++] = fa / (fa - fb);
    return out;
  }
  const Vec2 centre = ArcCenter(arc);
  const double r = ArcRadius(arc), kappa = (c - Dot(n, centre)) / r;
  if (!(std::fabs(kappa) < 1)) return out;
  const double psi = std::atan2(n.y, n.x), off = std::acos(kappa);
  for (double phi : {psi + off, psi - off}) {
    const double t = FractionAt(arc, centre, {std::cos(phi), std::sin(phi)});
    if (t > 0 && t < 1) out.t[out.n++] = t;
  }
  if (out.n == 2 && out.t[1] < out.t[0]) std::swap(out.t[0], out.t[1]);
  return out;
}

// Cheap bounds on Dot(n, x) over the arc: its ends, widened by its sagitta
// (the arc lies within that of its chord).
struct Span {
  double lo, hi;
};
Span CheapSpan(const Arc& arc, Vec2 n) {
  const double pa = Dot(n, arc.a), pb = Dot(n, arc.b), pad = ArcSagitta(arc);
  return {std::min(pa, pb) - pad, std::max(pa, pb) + pad};
}

// Largest Dot(n, x) over the arc.
double Reach(const Arc& arc, Vec2 n) {
  double best = std::max(Dot(n, arc.a), Dot(n, arc.b));
  if (arc.bulge != 0) {
    const Vec2 c = ArcCenter(arc);
    const double t = FractionAt(arc, c, n);
    if (t >= 0 && t <= 1) best = std::max(best, Dot(n, c) + ArcRadius(arc));
  }
  return best;
}

// Calls emit(part, first) for each stretch of arc with Dot(n, x) <= c, in
// order (first: the stretch starts at arc.a).
template <typename Emit>
void InsideParts(const Arc& arc, Vec2 n, double c, Emit&& emit) {
  const Span span = CheapSpan(arc, n);
  if (span.hi <= c) return emit(arc, true);
  if (span.lo > c) return;
  const Crossed x = LineCrossings(arc, n, c);
  if (x.n == 0) {  // wholly on one side: the arc itself, bit for bit
    if (Dot(n, ArcPoint(arc, 0.5)) <= c) emit(arc, true);
    return;
  }
  double ts[4] = {0, 0, 0, 0};
  int m = 0;
  ts[m++] = 0;
  for (int i = 0; i < x.n; ++i) ts[m++] = x.t[i];
  ts[m++] = 1;
  const double sweep = ArcSweep(arc.bulge);
  Vec2 start = arc.a;
  for (int i = 0; i + 1 < m; ++i) {
    const Vec2 end = ts[i + 1] >= 1 ? arc.b : ArcPoint(arc, ts[i + 1]);
    if (Dot(n, ArcPoint(arc, 0.5 * (ts[i] + ts[i + 1]))) <= c)
      emit(Arc{start, end, arc.bulge == 0 ? 0 : std::tan(sweep * (ts[i + 1] - ts[i]) / 4)}, i == 0);
    start = end;
  }
}

}  // namespace

ArcRing ClipRingHalfPlane(const ArcRing& ring, Vec2 n, double c) {
  const size_t m = ring.size();
  // Points within rounding of the line count as on it: an inset edge that
  // lies along the clip line (a border edge moved in by the same allowance)
  // is kept whole.
  double scale = 1;
  for (Vec2 p : ring.points) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y)});
  c += 1e-9 * scale;
  bool inside = true;
  for (size_t k = 0; k < m && inside; ++k) {
    const Arc arc = ring.arc(k);
    inside = CheapSpan(arc, n).hi <= c || Reach(arc, n) <= c;
  }
  if (inside) return ring;
  // The arcs' inside stretches in order; a gap between two of them is closed
  // by a chord along the line.
  std::vector<Arc> kept;
  std::vector<char> from_vertex;  // kept[i].a is a ring vertex (keeps its smooth flag)
  std::vector<size_t> vertex_of;
  for (size_t k = 0; k < m; ++k)
    InsideParts(ring.arc(k), n, c, [&](const Arc& part, bool first) {
      kept.push_back(part);
      from_vertex.push_back(first);
      vertex_of.push_back(k);
    });
  ArcRing out;
  for (size_t i = 0; i < kept.size(); ++i) {
    out.points.push_back(kept[i].a);
    out.bulges.push_back(kept[i].bulge);
    out.smooth.push_back(from_vertex[i] && !ring.smooth.empty() && ring.smooth[vertex_of[i]]);
    const Vec2 next = kept[(i + 1) % kept.size()].a;
    if (!(kept[i].b == next)) {
      out.points.push_back(kept[i].b);
      out.bulges.push_back(0);
      out.smooth.push_back(0);
    }
  }
  if (out.size() < 3) return {};
  return out;
}

double RingAreaInHalfPlane(const ArcRing& ring, Vec2 n, double c) {
  // The clipped ring is its inside parts joined by chords along the line;
  // a chord p -> q on the line adds Cross(p, q) / 2 = c (t.q - t.p) / 2 with
  // t = Left(n) (Cross(n, t) = 1).
  double scale = 1;
  for (Vec2 p : ring.points) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y)});
  c += 1e-9 * scale;  // as ClipRingHalfPlane
  const Vec2 t = Left(n);
  double area = 0;
  bool any = false;
  Vec2 first{}, last{};
  for (size_t k = 0; k < ring.size(); ++k)
    InsideParts(ring.arc(k), n, c, [&](const Arc& part, bool) {
      if (!any) first = part.a, any = true;
      else if (!(part.a == last)) area += 0.5 * c * (Dot(t, part.a) - Dot(t, last));
      area += 0.5 * Cross(part.a, part.b) + ArcSegmentArea(part);
      last = part.b;
    });
  if (any && !(first == last)) area += 0.5 * c * (Dot(t, first) - Dot(t, last));
  return area;
}

bool ClipArcsConvex(std::vector<Arc>& path, const Polygon& convex) {
  const size_t m = convex.size();
  for (size_t k = 0; k < m && !path.empty(); ++k) {
    const Vec2 a = convex[k], e = convex[(k + 1) % m] - a;
    if (Length(e) == 0) continue;
    const Vec2 n = Unit(Vec2{e.y, -e.x});
    const double c = Dot(n, a);
    std::vector<Arc> kept;
    for (const Arc& arc : path) {
      if (Reach(arc, n) <= c) {
        kept.push_back(arc);
        continue;
      }
      InsideParts(arc, n, c, [&](const Arc& part, bool) { kept.push_back(part); });
    }
    path = std::move(kept);
  }
  return !path.empty();
}

}  // namespace glassgen
