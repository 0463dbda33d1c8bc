// Helpers shared by geom/arc.cpp and geom/arc_clip.cpp (not an API).
#pragma once
#include <algorithm>
#include <cmath>

#include "geom/arc.h"

namespace glassgen {
namespace arc_detail {

inline Vec2 Left(Vec2 v) { return {-v.y, v.x}; }
inline Vec2 Unit(Vec2 v) {
  const double l = Length(v);
  return l > 0 ? (1 / l) * v : Vec2{};
}
// Signed angle from u to w, in (-pi, pi].
inline double AngleBetween(Vec2 u, Vec2 w) { return std::atan2(Cross(u, w), Dot(u, w)); }

inline double SegmentDistance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 e = b - a;
  const double l2 = Dot(e, e);
  const double t = l2 > 0 ? std::clamp(Dot(p - a, e) / l2, 0.0, 1.0) : 0.0;
  return Length(p - (a + t * e));
}

// The fraction of arc's sweep at which its circle reaches direction `dir`
// from the centre, in [0, 1) going the arc's way; > 1 when the arc ends before.
inline double FractionAt(const Arc& arc, Vec2 centre, Vec2 dir) {
  const double sweep = ArcSweep(arc.bulge);
  double phi = AngleBetween(arc.a - centre, dir);
  if (sweep > 0 && phi < 0) phi += 2 * M_PI;
  if (sweep < 0 && phi > 0) phi -= 2 * M_PI;
  return phi / sweep;
}

// Whether point q of arc's circle lies on the arc itself.
inline bool OnArc(const Arc& arc, Vec2 centre, Vec2 q) {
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
inline Carrier CarrierOf(const Arc& arc) {
  if (arc.bulge == 0) return {true, arc.a, arc.b - arc.a, {}, 0};
  return {false, {}, {}, ArcCenter(arc), ArcRadius(arc)};
}

inline int LineCircle(Vec2 p, Vec2 d, Vec2 c, double r, Vec2 out[2]) {
  const Vec2 f = p - c;
  const double A = Dot(d, d), B = 2 * Dot(f, d), C = Dot(f, f) - r * r;
  const double disc = B * B - 4 * A * C;
  if (!(disc >= 0) || A == 0) return 0;
  const double s = std::sqrt(disc);
  out[0] = p + ((-B - s) / (2 * A)) * d;
  out[1] = p + ((-B + s) / (2 * A)) * d;
  return s == 0 ? 1 : 2;
}

inline int CircleCircle(Vec2 c0, double r0, Vec2 c1, double r1, Vec2 out[2]) {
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

inline int Crossings(const Carrier& u, const Carrier& w, Vec2 out[2]) {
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

}  // namespace arc_detail
}  // namespace glassgen
