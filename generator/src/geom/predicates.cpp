#include "geom/predicates.h"

#include <cfloat>

// The exact stage: CGAL's determinant predicates over Mpzf, the exact
// multiprecision float Epick itself falls back to (the predicates need only
// +, -, *). Measured on 2e5 exactly cocircular squares: 0.33 us per call
// against Epick's 0.44 and Gmpq's 4.9; and ~2 s less to compile than the
// Epick header.
#include <CGAL/Mpzf.h>
#include <CGAL/predicates/kernel_ftC2.h>

namespace glassgen {
namespace {

using Exact = CGAL::Mpzf;

constexpr double kEps = DBL_EPSILON / 2;  // unit roundoff
constexpr double kIccErrBoundA = (10.0 + 96.0 * kEps) * kEps;
constexpr double kCcwErrBoundA = (3.0 + 16.0 * kEps) * kEps;

int Sign(double v) { return (v > 0) - (v < 0); }

}  // namespace

int InCircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double bound = kIccErrBoundA * permanent;
  if (det > bound || -det > bound) return Sign(det);
  auto side = CGAL::side_of_oriented_circleC2(Exact(a.x), Exact(a.y), Exact(b.x), Exact(b.y), Exact(c.x), Exact(c.y),
                                              Exact(d.x), Exact(d.y));
  return side == CGAL::ON_POSITIVE_SIDE ? 1 : side == CGAL::ON_NEGATIVE_SIDE ? -1 : 0;
}

int Orient(Vec2 a, Vec2 b, Vec2 c) {
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  const double det = detleft - detright;
  const double bound = kCcwErrBoundA * (std::fabs(detleft) + std::fabs(detright));
  if (det > bound || -det > bound) return Sign(det);
  auto o = CGAL::orientationC2(Exact(a.x), Exact(a.y), Exact(b.x), Exact(b.y), Exact(c.x), Exact(c.y));
  return o == CGAL::LEFT_TURN ? 1 : o == CGAL::RIGHT_TURN ? -1 : 0;
}

}  // namespace glassgen
