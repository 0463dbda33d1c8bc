// Plain 2-D geometry: points, convex polygons, clipping. Polygons are
// counter-clockwise (y up) without a repeated closing vertex.
#pragma once
#include <cmath>
#include <vector>

namespace glassgen {

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double Length(Vec2 a) { return std::hypot(a.x, a.y); }

using Polygon = std::vector<Vec2>;

// Signed area (positive for counter-clockwise).
double SignedArea(const Polygon& poly);

// Area centroid; the vertex mean when the area vanishes (fewer than 3
// vertices, or collinear ones), the origin for an empty polygon.
Vec2 Centroid(const Polygon& poly);

// Twice-signed-area test: every turn left (or straight within `eps`).
bool IsConvexCcw(const Polygon& poly, double eps = 1e-12);

// Point in a convex CCW polygon (boundary counts as inside within eps).
bool ContainsConvex(const Polygon& poly, Vec2 p, double eps = 0);

// A polygon whose edges carry a label (edge k runs from vertex k to k+1).
struct LabeledPolygon {
  Polygon vertices;
  std::vector<long long> labels;
};

// Clips a convex polygon to the half-plane Dot(n, x) <= c, labelling the new
// edge `label`. Vertices within `eps` of the line count as on it (no sliver
// vertices are created next to them).
void ClipHalfPlane(LabeledPolygon& poly, Vec2 n, double c, long long label, double eps);

// Clips a convex polygon to a convex CCW clip polygon; the edges the clip
// adds are labelled border_label_base - k for clip edge k.
void ClipConvex(LabeledPolygon& poly, const Polygon& clip, long long border_label_base, double eps);

// Merges runs of vertices closer than `eps` into their first vertex; the
// merged (too short) edges' labels are dropped. Edges below the vertex
// accuracy carry no geometry: glassgen and its CGAL check both apply this.
void MergeShortEdges(LabeledPolygon& poly, double eps);

// Drops vertices between two edges with the same label (a clip line that
// grazed a vertex can split one edge in two; it is still one edge).
void MergeSameLabelRuns(LabeledPolygon& poly);

// Polygon inset by distance d (convex CCW in, convex CCW out; may be empty).
Polygon InsetConvex(const Polygon& poly, double d);

// Clips segment a-b to a convex CCW polygon (Liang-Barsky); false when nothing is left.
bool ClipSegmentConvex(Vec2& a, Vec2& b, const Polygon& convex);

}  // namespace glassgen
