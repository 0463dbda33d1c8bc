// Exact geometric predicates on double inputs: a floating-point evaluation
// with a static error bound (Shewchuk's stage A), and CGAL's exact
// predicates when the bound cannot decide.
#pragma once
#include "geom/geometry.h"

namespace glassgen {

// Sign of the in-circle determinant: > 0 when d lies strictly inside the
// circle through a, b, c (a, b, c counter-clockwise), 0 when cocircular.
int InCircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

// Sign of the orientation of a, b, c: > 0 counter-clockwise.
int Orient(Vec2 a, Vec2 b, Vec2 c);

}  // namespace glassgen
