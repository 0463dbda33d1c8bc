// The grain arrow of a piece (grain_arrow.h).
#include "export/grain_arrow.h"

#include <algorithm>
#include <cmath>

namespace glassgen {

std::vector<Vec2> GrainArrow(const Polygon& cut, Vec2 at, double deg) {
  if (cut.size() < 3) return {};
  const double a = deg * M_PI / 180;
  const Vec2 u{std::cos(a), std::sin(a)};
  // The chord at + t u, t in [t0, t1], clipped by every edge's half-plane.
  double t0 = -1e300, t1 = 1e300;
  for (size_t k = 0; k < cut.size(); ++k) {
    const Vec2 p = cut[k], e = cut[(k + 1) % cut.size()] - p;
    const double s = Cross(e, at - p), ds = Cross(e, u);  // inside: s + t ds >= 0
    if (ds > 0) t0 = std::max(t0, -s / ds);
    else if (ds < 0) t1 = std::min(t1, -s / ds);
    else if (s < 0) return {};
  }
  if (!(t1 > t0)) return {};
  const Vec2 mid = at + 0.5 * (t0 + t1) * u;
  double half = std::min(0.35 * (t1 - t0), 30.0);
  for (int tries = 0; tries < 12 && half >= 1.5; ++tries, half *= 0.8) {
    const Vec2 tail = mid - half * u, tip = mid + half * u;
    const double w = std::min(0.5 * half, 4.0), c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    const Vec2 back{-u.x, -u.y};
    const Vec2 w1 = tip + w * Vec2{back.x * c - back.y * s, back.x * s + back.y * c};
    const Vec2 w2 = tip + w * Vec2{back.x * c + back.y * s, -back.x * s + back.y * c};
    std::vector<Vec2> arrow = {tail, tip, w1, tip, w2};
    if (std::all_of(arrow.begin(), arrow.end(), [&cut](Vec2 p) { return ContainsConvex(cut, p); })) return arrow;
  }
  return {};
}

}  // namespace glassgen
