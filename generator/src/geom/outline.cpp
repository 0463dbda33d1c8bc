#include "geom/outline.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace glassgen {

std::optional<OutlineKind> ParseOutlineKind(const std::string& s) {
  if (s == "rect") return OutlineKind::Rect;
  if (s == "arch") return OutlineKind::Arch;
  if (s == "lancet") return OutlineKind::Lancet;
  if (s == "rose") return OutlineKind::Rose;
  return std::nullopt;
}

std::string ToString(OutlineKind k) {
  switch (k) {
    case OutlineKind::Rect: return "rect";
    case OutlineKind::Arch: return "arch";
    case OutlineKind::Lancet: return "lancet";
    case OutlineKind::Rose: return "rose";
  }
  return "?";
}

int ArcSegments(double radius, double angle, double tolerance) {
  // Chord error of a segment spanning phi: r (1 - cos(phi / 2)).
  double ratio = std::clamp(1.0 - tolerance / radius, -1.0, 1.0);
  double phi_max = 2.0 * std::acos(ratio);
  if (!(phi_max > 0)) return 1 << 20;
  return std::max(1, static_cast<int>(std::ceil(angle / phi_max - 1e-9)));
}

namespace {

// Appends points of the arc centred at c from angle a0 to a1 (CCW), excluding
// the start point, including the end point.
void AppendArc(Polygon& poly, Vec2 c, double r, double a0, double a1, double tolerance) {
  int n = ArcSegments(r, a1 - a0, tolerance);
  for (int k = 1; k <= n; ++k) {
    double a = a0 + (a1 - a0) * k / n;
    poly.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
}

}  // namespace

Outline MakeOutline(OutlineKind kind, double w, double h, double tolerance) {
  Outline o;
  o.kind = kind;
  o.width = w;
  o.height = kind == OutlineKind::Rose ? w : h;
  const double kPi = 3.14159265358979323846;
  const int kMaxVertices = 1 << 16;
  switch (kind) {
    case OutlineKind::Rect:
      o.polygon = {{0, 0}, {w, 0}, {w, h}, {0, h}};
      break;
    case OutlineKind::Arch: {
      const double r = w / 2, spring = h - r;
      if (spring < 0)
        throw InputError("--size: an arch of width " + std::to_string(w) +
                         " mm needs a height of at least " + std::to_string(r) + " mm");
      if (ArcSegments(r, kPi, tolerance) > kMaxVertices)
        throw InputError("--tolerance: too fine for this window (over 65536 vertices)");
      o.polygon = {{0, 0}, {w, 0}};
      if (spring > 0) o.polygon.push_back({w, spring});
      AppendArc(o.polygon, {r, spring}, r, 0, kPi, tolerance);
      if (spring == 0) o.polygon.pop_back();  // the arc ends at the origin
      break;
    }
    case OutlineKind::Lancet: {
      // Equilateral pointed arch: arcs of radius w centred on the opposite
      // springing points meet at height w*sqrt(3)/2 above the springing line.
      const double rise = w * std::sqrt(3.0) / 2, spring = h - rise;
      if (spring < 0)
        throw InputError("--size: a lancet of width " + std::to_string(w) +
                         " mm needs a height of at least " + std::to_string(rise) + " mm");
      if (ArcSegments(w, kPi / 3, tolerance) > kMaxVertices)
        throw InputError("--tolerance: too fine for this window (over 65536 vertices)");
      o.polygon = {{0, 0}, {w, 0}};
      if (spring > 0) o.polygon.push_back({w, spring});
      // Right arc: centre (0, spring), from angle 0 to 60 degrees (the apex).
      AppendArc(o.polygon, {0, spring}, w, 0, kPi / 3, tolerance);
      o.polygon.back() = {w / 2, h};  // the apex exactly
      // Left arc: centre (w, spring), from 120 to 180 degrees.
      AppendArc(o.polygon, {w, spring}, w, 2 * kPi / 3, kPi, tolerance);
      o.polygon.back() = {0, spring};
      if (spring == 0) o.polygon.pop_back();
      break;
    }
    case OutlineKind::Rose: {
      const double r = w / 2;
      int n = std::max(8, ArcSegments(r, 2 * kPi, tolerance));
      if (n > kMaxVertices) throw InputError("--tolerance: too fine for this window (over 65536 vertices)");
      for (int k = 0; k < n; ++k) {
        double a = -kPi / 2 + 2 * kPi * k / n;
        o.polygon.push_back({r + r * std::cos(a), r + r * std::sin(a)});
      }
      break;
    }
  }
  return o;
}

}  // namespace glassgen
