#include "geom/geometry.h"

#include <algorithm>
#include <cmath>

namespace glassgen {

double SignedArea(const Polygon& poly) {
  double a = 0;
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) a += Cross(poly[k], poly[(k + 1) % n]);
  return 0.5 * a;
}

Vec2 Centroid(const Polygon& poly) {
  double a = 0, cx = 0, cy = 0;
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) {
    Vec2 p = poly[k], q = poly[(k + 1) % n];
    double c = Cross(p, q);
    a += c;
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
  }
  if (std::fabs(a) > 1e-300 && n >= 3) return {cx / (3 * a), cy / (3 * a)};
  Vec2 m;
  for (Vec2 p : poly) m = m + p;
  return n ? (1.0 / static_cast<double>(n)) * m : m;
}

bool IsConvexCcw(const Polygon& poly, double eps) {
  const size_t n = poly.size();
  if (n < 3) return false;
  for (size_t k = 0; k < n; ++k) {
    Vec2 a = poly[k], b = poly[(k + 1) % n], c = poly[(k + 2) % n];
    double scale = Length(b - a) * Length(c - b);
    if (Cross(b - a, c - b) < -eps * scale) return false;
  }
  return SignedArea(poly) > 0;
}

bool ContainsConvex(const Polygon& poly, Vec2 p, double eps) {
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) {
    Vec2 a = poly[k], b = poly[(k + 1) % n];
    if (Cross(b - a, p - a) < -eps * Length(b - a)) return false;
  }
  return true;
}

void ClipHalfPlane(LabeledPolygon& poly, Vec2 n, double c, long long label, double eps) {
  const size_t m = poly.vertices.size();
  if (m == 0) return;
  // Side values; |s| <= eps counts as on the line.
  thread_local std::vector<double> side;
  side.resize(m);
  bool any_out = false, any_in = false;
  for (size_t k = 0; k < m; ++k) {
    double s = Dot(n, poly.vertices[k]) - c;
    if (std::fabs(s) <= eps) s = 0;
    side[k] = s;
    any_out |= s > 0;
    any_in |= s < 0;
  }
  if (!any_out) return;
  if (!any_in) {
    poly.vertices.clear();
    poly.labels.clear();
    return;
  }
  // One pass into a reused buffer (no allocation once warm); its storage
  // and the input's are swapped at the end.
  thread_local LabeledPolygon out;
  out.vertices.clear();
  out.labels.clear();
  // Exact duplicates (a vertex on the line followed by an outside run) are
  // dropped as they come: the later one's outgoing label wins.
  auto push = [&](Vec2 v, long long l) {
    if (!out.vertices.empty() && out.vertices.back() == v) {
      out.labels.back() = l;
      return;
    }
    out.vertices.push_back(v);
    out.labels.push_back(l);
  };
  for (size_t k = 0; k < m; ++k) {
    const size_t k1 = (k + 1) % m;
    const Vec2 a = poly.vertices[k], b = poly.vertices[k1];
    const double sa = side[k], sb = side[k1];
    if (sa <= 0)
      // Edge a->b leaves the half-plane: it keeps its label up to the crossing,
      // and from there the clip line runs.
      push(a, sb > 0 && sa == 0 ? label : poly.labels[k]);
    if ((sa < 0 && sb > 0) || (sa > 0 && sb < 0)) {
      const double t = sa / (sa - sb);
      push({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, sa < 0 ? label : poly.labels[k]);
    }
  }
  while (out.vertices.size() > 1 && out.vertices.front() == out.vertices.back()) {
    out.vertices.pop_back();
    out.labels.pop_back();
  }
  if (out.vertices.size() < 3) {
    out.vertices.clear();
    out.labels.clear();
  }
  poly.vertices.swap(out.vertices);
  poly.labels.swap(out.labels);
}

void ClipConvex(LabeledPolygon& poly, const Polygon& clip, long long border_label_base, double eps) {
  const size_t n = clip.size();
  for (size_t k = 0; k < n && !poly.vertices.empty(); ++k) {
    Vec2 a = clip[k], b = clip[(k + 1) % n];
    Vec2 d = b - a;
    double len = Length(d);
    Vec2 normal{d.y / len, -d.x / len};  // outward for a CCW clip polygon
    ClipHalfPlane(poly, normal, Dot(normal, a), border_label_base - static_cast<long long>(k), eps);
  }
}

void MergeShortEdges(LabeledPolygon& poly, double eps) {
  const size_t n = poly.vertices.size();
  if (n < 3) return;
  const double eps2 = eps * eps;
  auto close = [&](Vec2 a, Vec2 b) { Vec2 d = a - b; return Dot(d, d) < eps2; };
  bool any = false;
  for (size_t k = 0; k < n && !any; ++k) any = close(poly.vertices[k], poly.vertices[(k + 1) % n]);
  if (!any) return;
  // Start at a vertex that begins a long edge's successor run, so runs do not wrap.
  size_t start = 0;
  while (start < n && close(poly.vertices[(start + n - 1) % n], poly.vertices[start])) ++start;
  if (start == n) {  // everything within eps: a point
    poly.vertices.clear();
    poly.labels.clear();
    return;
  }
  LabeledPolygon out;
  for (size_t t = 0; t < n; ++t) {
    size_t k = (start + t) % n;
    if (!out.vertices.empty() && close(out.vertices.back(), poly.vertices[k])) {
      out.labels.back() = poly.labels[k];  // the merged vertex takes the outgoing edge
      continue;
    }
    out.vertices.push_back(poly.vertices[k]);
    out.labels.push_back(poly.labels[k]);
  }
  if (out.vertices.size() < 3) out.vertices.clear(), out.labels.clear();
  poly = std::move(out);
}

Polygon InsetConvex(const Polygon& poly, double d) {
  LabeledPolygon work;
  // Start from the polygon itself and clip by each edge moved inward by d.
  work.vertices = poly;
  work.labels.assign(poly.size(), 0);
  const size_t n = poly.size();
  for (size_t k = 0; k < n && !work.vertices.empty(); ++k) {
    Vec2 a = poly[k], b = poly[(k + 1) % n];
    Vec2 e = b - a;
    double len = Length(e);
    if (len == 0) continue;
    Vec2 normal{e.y / len, -e.x / len};
    ClipHalfPlane(work, normal, Dot(normal, a) - d, 0, 0.0);
  }
  return work.vertices;
}

void MergeSameLabelRuns(LabeledPolygon& poly) {
  for (size_t k = 0; poly.vertices.size() > 3 && k < poly.vertices.size();) {
    const size_t n = poly.vertices.size(), prev = (k + n - 1) % n;
    if (poly.labels[prev] == poly.labels[k]) {
      poly.vertices.erase(poly.vertices.begin() + static_cast<std::ptrdiff_t>(k));
      poly.labels.erase(poly.labels.begin() + static_cast<std::ptrdiff_t>(k));
      continue;
    }
    ++k;
  }
}

bool ClipSegmentConvex(Vec2& a, Vec2& b, const Polygon& poly) {
  double t0 = 0, t1 = 1;
  const Vec2 a0 = a, d = b - a;
  for (size_t k = 0; k < poly.size(); ++k) {
    Vec2 p = poly[k], e = poly[(k + 1) % poly.size()] - p;
    // Inside is to the left of each edge: Cross(e, x - p) >= 0.
    double num = Cross(e, a0 - p), den = Cross(e, d);
    if (den == 0) {
      if (num < 0) return false;
      continue;
    }
    double t = -num / den;
    if (den > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  if (t0 > 0) a = a0 + t0 * d;
  if (t1 < 1) b = a0 + t1 * d;
  return true;
}

}  // namespace glassgen
