// The grain arrow of a piece: a straight arrow in the grain's direction
// that lies inside the piece's cut template, on the cutting patterns.
#pragma once
#include <vector>

#include "geom/geometry.h"

namespace glassgen {

// The arrow through `at` (a point inside the convex CCW template `cut`)
// at `deg` degrees from +x: the polyline tail, tip, wing, tip, wing, every
// point inside `cut` (an arrow that would not fit 3 mm long: empty). The
// shaft is 70% of the chord through `at`, centred on the chord, at most
// 60 mm; the wings are 30 degrees off the shaft, a quarter of it, at most 4 mm.
std::vector<Vec2> GrainArrow(const Polygon& cut, Vec2 at, double deg);

}  // namespace glassgen
