// Window outlines, all convex, in millimetres with the lower-left corner of
// the bounding box at the origin, y up. Curves become polygons whose chords
// stay within `tolerance` mm of the true curve.
#pragma once
#include <optional>
#include <string>

#include "geom/geometry.h"

namespace glassgen {

enum class OutlineKind { Rect, Arch, Lancet, Rose };
std::optional<OutlineKind> ParseOutlineKind(const std::string& s);
std::string ToString(OutlineKind k);

struct Outline {
  OutlineKind kind = OutlineKind::Rect;
  double width = 0, height = 0;  // bounding box, mm
  Polygon polygon;               // counter-clockwise
  double Area() const { return SignedArea(polygon); }
};

// Throws InputError naming --size / --tolerance when the shape is impossible
// (e.g. an arch lower than its semicircle, a lancet lower than its arcs).
Outline MakeOutline(OutlineKind kind, double width, double height, double tolerance);

// Number of chords for an arc of `angle` radians and radius r within `tolerance`.
int ArcSegments(double radius, double angle, double tolerance);

}  // namespace glassgen
