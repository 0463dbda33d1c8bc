// ClipKeyed (grid.h): clipping a grid cell whose vertices carry exact names
// against the window outline, for BuildGridSubdivision (grid_cells.cpp).
#include <cmath>

#include "cells/grid.h"

namespace glassgen::gridcells {
namespace {

// Where outline edges k' (earlier) and k meet: the outline corner between
// them when adjacent, else the lines' intersection (an intermediate vertex
// that later edges cut away).
Vec2 OutlineMeet(const Polygon& clip, int kp, int k) {
  const int n = static_cast<int>(clip.size());
  if (kp == (k + n - 1) % n) return clip[static_cast<size_t>(k)];
  if (k == (kp + n - 1) % n) return clip[static_cast<size_t>(kp)];
  const Vec2 p = clip[static_cast<size_t>(kp)], d = clip[static_cast<size_t>((kp + 1) % n)] - p;
  const Vec2 a = clip[static_cast<size_t>(k)], e = clip[static_cast<size_t>((k + 1) % n)] - a;
  const double t = Cross(a - p, e) / Cross(d, e);
  return p + t * d;
}

}  // namespace

// ClipHalfPlane (geom/geometry.h) for a cell `self` whose vertices carry
// keys. A new vertex on a cell edge is computed from the edge's endpoints in
// the order the lower-labelled cell sees them, so both cells of the edge get
// the same double; on an outline edge it is an outline corner. Exact
// duplicates are kept: the builder merges them alike in every cell.
void ClipKeyed(KeyedPolygon& poly, KeyedPolygon& out, int64_t self, const Grid& g, int k) {
  const size_t m = poly.size(), nclip = g.clip.size();
  const Vec2 a0 = g.clip[static_cast<size_t>(k)], d = g.clip[(static_cast<size_t>(k) + 1) % nclip] - a0;
  const double len = Length(d);
  const Vec2 normal{d.y / len, -d.x / len};  // outward for a CCW outline
  const double c = Dot(normal, a0);
  const int64_t edge = OutlineEdgeLabel(k);
  auto side = [&](Vec2 v) {
    const double s = Dot(normal, v) - c;
    return std::fabs(s) <= g.eps ? 0.0 : s;
  };
  bool any_out = false, any_in = false;
  for (const KeyedVertex& v : poly) {
    const double s = side(v.pos);
    any_out |= s > 0, any_in |= s < 0;
  }
  if (!any_out) return;
  out.clear();
  if (any_in) {
    for (size_t q = 0; q < m; ++q) {
      const KeyedVertex& a = poly[q];
      const KeyedVertex& b = poly[(q + 1) % m];
      const double sa = side(a.pos), sb = side(b.pos);
      if (sa <= 0) out.push_back({a.pos, a.key, sb > 0 && sa == 0 ? edge : a.label, a.slot});
      if (!((sa < 0 && sb > 0) || (sa > 0 && sb < 0))) continue;
      KeyedVertex x{{}, {}, sa < 0 ? edge : a.label, kNoSlot};
      if (a.label >= 0) {
        const bool mine = self < a.label;  // orient the edge as the lower cell does
        const KeyedVertex& u = mine ? a : b;
        const KeyedVertex& w = mine ? b : a;
        const double su = mine ? sa : sb, sw = mine ? sb : sa;
        const double t = su / (su - sw);
        x.pos = {u.pos.x + t * (w.pos.x - u.pos.x), u.pos.y + t * (w.pos.y - u.pos.y)};
        x.key = VertexKey::Of(self, a.label, edge);
      } else {
        x.pos = OutlineMeet(g.clip, static_cast<int>(-1 - a.label), k);
        x.key = VertexKey::Of(a.label, edge, kNoLabel);
      }
      out.push_back(x);
    }
  }
  if (out.size() < 3) out.clear();
  std::swap(poly, out);
}

}  // namespace glassgen::gridcells
