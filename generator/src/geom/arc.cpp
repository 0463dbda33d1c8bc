#include "geom/arc.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/arc_internal.h"

namespace glassgen {

using namespace arc_detail;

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
