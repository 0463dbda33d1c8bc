// Circular arcs and paths of them: the geometry of curved lead lines.
//
// An arc runs from a to b and bends by its bulge, tan(sweep / 4), where the
// sweep is the signed angle it turns through (positive: counter-clockwise,
// y up), the convention of DXF's LWPOLYLINE. Bulge 0 is the straight
// segment. A positive bulge bows to the right of a -> b, so on a
// counter-clockwise ring it adds area.
//
// Why arcs and not cubic Beziers: every consumer of a curve reads an arc
// exactly. DXF carries it as a bulge (R12 and R2000 alike), SVG as an "A"
// command, the heart inset of an arc is an arc (same centre, radius r +- d),
// its curvature is constant (the inside-radius rule reads it off), the
// distance from a point to it is closed-form (lead coverage), and its
// length and area are closed-form (bill of materials). A Bezier is native
// only to SVG and PDF; everything else would approximate it.
//
// A path is points p[0..n] with bulges[k] for the arc p[k] -> p[k+1]; a ring
// (closed path) has bulges[k] for p[k] -> p[(k+1) % n].
#pragma once
#include <vector>

#include "geom/geometry.h"

namespace glassgen {

struct Arc {
  Vec2 a, b;
  double bulge = 0;
};

inline double ArcSweep(double bulge) { return 4 * std::atan(bulge); }
// Centre and radius (bulge != 0).
Vec2 ArcCenter(const Arc& arc);
double ArcRadius(const Arc& arc);
// The point a fraction t of the way along (by angle), t in [0, 1].
Vec2 ArcPoint(const Arc& arc, double t);
// Unit tangent at a (t = 0) or b (t = 1), in the direction of travel.
Vec2 ArcTangent(const Arc& arc, double t);
double ArcLength(const Arc& arc);
// Signed area between the chord and the arc (positive for positive bulge:
// what the arc adds to a counter-clockwise ring).
double ArcSegmentArea(const Arc& arc);
// Largest distance of the arc from its chord (|bulge| * chord / 2).
inline double ArcSagitta(const Arc& arc) { return std::fabs(arc.bulge) * Length(arc.b - arc.a) / 2; }
// Distance from p to the arc (closed-form).
double ArcDistance(const Arc& arc, Vec2 p);
// Whether two arcs share a point, ignoring points within `ignore` of `skip`
// (their common end when they are neighbours on a path).
bool ArcsMeet(const Arc& u, const Arc& w, Vec2 skip, double ignore);

// The same arc the other way round.
inline Arc Reversed(const Arc& arc) { return {arc.b, arc.a, -arc.bulge}; }

// A biarc from a to b whose tangents leave a turned by `alpha` and arrive at
// b turned by `beta` (radians, counter-clockwise, against the chord a -> b):
// two arcs meeting tangentially on the chord's perpendicular bisector, the
// joint's tangent turned by -(alpha + beta) / 2. alpha = beta is an S,
// alpha = -beta one arc (split in two at its middle).
struct Biarc {
  Vec2 joint;
  double bulge1 = 0, bulge2 = 0;
};
Biarc MakeBiarc(Vec2 a, Vec2 b, double alpha, double beta);

// A ring of arcs (points and bulges, counter-clockwise).
struct ArcRing {
  Polygon points;
  std::vector<double> bulges;
  // smooth[k]: the tangent is continuous at points[k] (a biarc's joint).
  std::vector<char> smooth;
  size_t size() const { return points.size(); }
  Arc arc(size_t k) const { return {points[k], points[(k + 1) % points.size()], bulges[k]}; }
  bool empty() const { return points.size() < 2; }
};
double RingArea(const ArcRing& ring);
double RingLength(const ArcRing& ring);
// Points along the ring, each arc split so that the chords stray at most
// `tol` from it; every ring vertex is kept.
Polygon SampleRing(const ArcRing& ring, double tol);
// The sample points of one arc after a (b excluded), chord error <= tol.
void SampleArc(const Arc& arc, double tol, Polygon& out);

// The ring moved inward by dist[k] at arc k (offsets of arcs are arcs, of
// segments segments), each corner re-found as the meeting point of its two
// moved neighbours; an arc or segment the inset swallows (turned round, or
// no longer meeting a neighbour moved farther) is dropped and its neighbours
// meet instead. Then clipped to the convex `outline` moved in by
// outline_dist. Empty when nothing is left.
ArcRing InsetRing(const ArcRing& ring, const std::vector<double>& dist, const Polygon& outline, double outline_dist);

// The ring cut by the half-plane Dot(n, x) <= c (n a unit vector); the cut
// is a straight chord along the line.
ArcRing ClipRingHalfPlane(const ArcRing& ring, Vec2 n, double c);

// The part of an open path of arcs inside a convex counter-clockwise polygon
// (the path is taken to cross its boundary at most twice); false when none is.
bool ClipArcsConvex(std::vector<Arc>& path, const Polygon& convex);

// The x of every crossing of the line y = Y by the arc, the half-open rule
// of scanline fill (a y-monotone stretch counts where min y <= Y < max y),
// so a ring's crossings pair up into its inside spans.
void ArcCrossingsAtY(const Arc& arc, double y, std::vector<double>& xs);
// The arc's x extent.
void ArcXRange(const Arc& arc, double* x0, double* x1);

// Area of the ring's part in the half-plane Dot(n, x) <= c (n a unit
// vector): ClipRingHalfPlane's area without building the ring.
double RingAreaInHalfPlane(const ArcRing& ring, Vec2 n, double c);

// Whether the ring is simple: no two of its arcs meet but neighbours at
// their common point.
bool RingIsSimple(const ArcRing& ring);

}  // namespace glassgen
