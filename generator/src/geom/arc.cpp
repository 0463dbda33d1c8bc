#include "geom/arc.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glassgen {

namespace {

Vec2 Left(Vec2 v) { return {-v.y, v.x}; }
Vec2 Unit(Vec2 v) {
  const double l = Length(v);
  return l > 0 ? (1 / l) * v : Vec2{};
}
// Signed angle from u to w, in (-pi, pi].
double AngleBetween(Vec2 u, Vec2 w) { return std::atan2(Cross(u, w), Dot(u, w)); }

double SegmentDistance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 e = b - a;
  const double l2 = Dot(e, e);
  const double t = l2 > 0 ? std::clamp(Dot(p - a, e) / l2, 0.0, 1.0) : 0.0;
  return Length(p - (a + t * e));
}

// The fraction of arc's sweep at which its circle reaches direction `dir`
// from the centre, in [0, 1) going the arc's way; > 1 when the arc ends before.
double FractionAt(const Arc& arc, Vec2 centre, Vec2 dir) {
  const double sweep = ArcSweep(arc.bulge);
  double phi = AngleBetween(arc.a - centre, dir);
  if (sweep > 0 && phi < 0) phi += 2 * M_PI;
  if (sweep < 0 && phi > 0) phi -= 2 * M_PI;
  return phi / sweep;
}

// Whether point q of arc's circle lies on the arc itself.
bool OnArc(const Arc& arc, Vec2 centre, Vec2 q) {
  if (arc.bulge == 0) {
    const Vec2 e = arc.b - arc.a;
    const double t = Dot(q - arc.a, e) / Dot(e, e);
    return t >= 0 && t <= 1;
  }
  const double f = FractionAt(arc, centre, q - centre);
  return f >= 0 && f <= 1;
}

// Points where the carriers (lines or circles) of u and w cross.
struct Carrier {
  bool line;
  Vec2 p, d;        // line: point and direction
  Vec2 c;           // circle: centre, radius
  double r = 0;
};
Carrier CarrierOf(const Arc& arc) {
  if (arc.bulge == 0) return {true, arc.a, arc.b - arc.a, {}, 0};
  return {false, {}, {}, ArcCenter(arc), ArcRadius(arc)};
}

int LineCircle(Vec2 p, Vec2 d, Vec2 c, double r, Vec2 out[2]) {
  const Vec2 f = p - c;
  const double A = Dot(d, d), B = 2 * Dot(f, d), C = Dot(f, f) - r * r;
  const double disc = B * B - 4 * A * C;
  if (!(disc >= 0) || A == 0) return 0;
  const double s = std::sqrt(disc);
  out[0] = p + ((-B - s) / (2 * A)) * d;
  out[1] = p + ((-B + s) / (2 * A)) * d;
  return s == 0 ? 1 : 2;
}

int CircleCircle(Vec2 c0, double r0, Vec2 c1, double r1, Vec2 out[2]) {
  const Vec2 e = c1 - c0;
  const double dist = Length(e);
  if (dist == 0 || dist > r0 + r1 || dist < std::fabs(r0 - r1)) return 0;
  const double a = (r0 * r0 - r1 * r1 + dist * dist) / (2 * dist);
  const double h2 = std::max(0.0, r0 * r0 - a * a), h = std::sqrt(h2);
  const Vec2 u = (1 / dist) * e, m = c0 + a * u;
  out[0] = m + h * Left(u);
  out[1] = m - h * Left(u);
  return h == 0 ? 1 : 2;
}

int Crossings(const Carrier& u, const Carrier& w, Vec2 out[2]) {
  if (u.line && w.line) {
    const double den = Cross(u.d, w.d);
    if (den == 0) return 0;
    out[0] = u.p + (Cross(w.p - u.p, w.d) / den) * u.d;
    return 1;
  }
  if (u.line) return LineCircle(u.p, u.d, w.c, w.r, out);
  if (w.line) return LineCircle(w.p, w.d, u.c, u.r, out);
  return CircleCircle(u.c, u.r, w.c, w.r, out);
}

}  // namespace

Vec2 ArcCenter(const Arc& arc) {
  const double b = arc.bulge;
  return 0.5 * (arc.a + arc.b) + ((1 - b * b) / (4 * b)) * Left(arc.b - arc.a);
}

double ArcRadius(const Arc& arc) {
  const double b = arc.bulge;
  return Length(arc.b - arc.a) * (1 + b * b) / (4 * std::fabs(b));
}

Vec2 ArcPoint(const Arc& arc, double t) {
  if (t <= 0) return arc.a;
  if (t >= 1) return arc.b;
  if (arc.bulge == 0) return arc.a + t * (arc.b - arc.a);
  const Vec2 c = ArcCenter(arc), u = arc.a - c;
  const double phi = t * ArcSweep(arc.bulge), cs = std::cos(phi), sn = std::sin(phi);
  return c + Vec2{cs * u.x - sn * u.y, sn * u.x + cs * u.y};
}

Vec2 ArcTangent(const Arc& arc, double t) {
  if (arc.bulge == 0) return Unit(arc.b - arc.a);
  const Vec2 r = Unit(ArcPoint(arc, t) - ArcCenter(arc));
  return arc.bulge > 0 ? Left(r) : Vec2{r.y, -r.x};
}

double ArcLength(const Arc& arc) {
  if (arc.bulge == 0) return Length(arc.b - arc.a);
  return std::fabs(ArcSweep(arc.bulge)) * ArcRadius(arc);
}

double ArcSegmentArea(const Arc& arc) {
  if (arc.bulge == 0) return 0;
  const double theta = ArcSweep(arc.bulge), r = ArcRadius(arc);
  return 0.5 * r * r * (theta - std::sin(theta));
}

double ArcDistance(const Arc& arc, Vec2 p) {
  if (arc.bulge == 0) return SegmentDistance(arc.a, arc.b, p);
  const Vec2 c = ArcCenter(arc);
  const double r = ArcRadius(arc);
  if (p == c) return r;
  if (OnArc(arc, c, p)) return std::fabs(Length(p - c) - r);
  return std::min(Length(p - arc.a), Length(p - arc.b));
}

bool ArcsMeet(const Arc& u, const Arc& w, Vec2 skip, double ignore) {
  const Carrier cu = CarrierOf(u), cw = CarrierOf(w);
  const Vec2 cu_c = cu.line ? Vec2{} : cu.c, cw_c = cw.line ? Vec2{} : cw.c;
  auto counts = [&](Vec2 q) { return Length(q - skip) > ignore && OnArc(u, cu_c, q) && OnArc(w, cw_c, q); };
  // Overlapping carriers (collinear segments, one circle): an end of one on the other.
  const bool same = cu.line && cw.line ? Cross(cu.d, cw.d) == 0 && Cross(cw.p - cu.p, cu.d) == 0
                                       : !cu.line && !cw.line && cu.c == cw.c && cu.r == cw.r;
  if (same) return counts(w.a) || counts(w.b) || counts(u.a) || counts(u.b);
  Vec2 q[2];
  const int n = Crossings(cu, cw, q);
  for (int k = 0; k < n; ++k)
    if (counts(q[k])) return true;
  return false;
}

Biarc MakeBiarc(Vec2 a, Vec2 b, double alpha, double beta) {
  const Vec2 chord = b - a;
  const double delta = (alpha - beta) / 4;
  Biarc out;
  out.joint = 0.5 * (a + b) + (0.5 * std::tan(delta)) * Left(chord);
  out.bulge1 = std::tan(-(3 * alpha + beta) / 8);
  out.bulge2 = std::tan((alpha + 3 * beta) / 8);
  return out;
}

double RingArea(const ArcRing& ring) {
  double a = 0;
  for (size_t k = 0; k < ring.size(); ++k) {
    const Arc arc = ring.arc(k);
    a += 0.5 * Cross(arc.a, arc.b) + ArcSegmentArea(arc);
  }
  return a;
}

double RingLength(const ArcRing& ring) {
  double l = 0;
  for (size_t k = 0; k < ring.size(); ++k) l += ArcLength(ring.arc(k));
  return l;
}

void SampleArc(const Arc& arc, double tol, Polygon& out) {
  if (arc.bulge != 0) {
    const double r = ArcRadius(arc), sweep = std::fabs(ArcSweep(arc.bulge));
    const double step = tol < r ? 2 * std::acos(1 - tol / r) : M_PI;
    const int n = std::max(1, static_cast<int>(std::ceil(sweep / step)));
    for (int k = 1; k < n; ++k) out.push_back(ArcPoint(arc, static_cast<double>(k) / n));
  }
  out.push_back(arc.b);
}

Polygon SampleRing(const ArcRing& ring, double tol) {
  Polygon out;
  for (size_t k = 0; k < ring.size(); ++k) {
    out.push_back(ring.points[k]);
    const Arc arc = ring.arc(k);
    SampleArc(arc, tol, out);
    out.pop_back();  // b is the next arc's a
  }
  return out;
}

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

namespace {

// Fractions of the arc where its tangent runs along direction `axis`'s
// normal (its extremes along `axis`), in (0, 1), increasing.
std::vector<double> Extremes(const Arc& arc, Vec2 axis) {
  std::vector<double> ts;
  if (arc.bulge == 0) return ts;
  const Vec2 c = ArcCenter(arc);
  for (Vec2 d : {axis, -1.0 * axis}) {
    const double t = FractionAt(arc, c, d);
    if (t > 0 && t < 1) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  return ts;
}

}  // namespace

void ArcCrossingsAtY(const Arc& arc, double y, std::vector<double>& xs) {
  std::vector<double> ts = Extremes(arc, {0, 1});
  ts.insert(ts.begin(), 0.0);
  ts.push_back(1.0);
  const Vec2 c = arc.bulge == 0 ? Vec2{} : ArcCenter(arc);
  const double r = arc.bulge == 0 ? 0 : ArcRadius(arc);
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    const Vec2 p = ArcPoint(arc, ts[i]), q = ArcPoint(arc, ts[i + 1]);
    if (!((p.y <= y && y < q.y) || (q.y <= y && y < p.y))) continue;
    if (arc.bulge == 0) {
      xs.push_back(p.x + (y - p.y) / (q.y - p.y) * (q.x - p.x));
      continue;
    }
    // The monotone stretch lies on one side of the centre: its middle's.
    const double h = std::sqrt(std::max(0.0, r * r - (y - c.y) * (y - c.y)));
    xs.push_back(ArcPoint(arc, 0.5 * (ts[i] + ts[i + 1])).x < c.x ? c.x - h : c.x + h);
  }
}

void ArcXRange(const Arc& arc, double* x0, double* x1) {
  *x0 = std::min(arc.a.x, arc.b.x), *x1 = std::max(arc.a.x, arc.b.x);
  for (double t : Extremes(arc, {1, 0})) {
    const double x = ArcPoint(arc, t).x;
    *x0 = std::min(*x0, x), *x1 = std::max(*x1, x);
  }
}

bool RingIsSimple(const ArcRing& ring) {
  const size_t n = ring.size();
  if (n < 3) return false;
  double scale = 0;
  for (Vec2 p : ring.points) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y)});
  // Neighbours meet at their common point; rounding puts a tangential
  // meeting (a biarc's joint) up to ~1e-8 of a radius off it.
  const double ignore = 1e-6 * std::max(1.0, scale);
  const Vec2 far{std::numeric_limits<double>::infinity(), 0};
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const bool next = j == i + 1, wrap = i == 0 && j == n - 1;
      const Vec2 skip = next ? ring.points[j] : wrap ? ring.points[0] : far;
      if (ArcsMeet(ring.arc(i), ring.arc(j), skip, next || wrap ? ignore : -1)) return false;
    }
  return true;
}

}  // namespace glassgen
