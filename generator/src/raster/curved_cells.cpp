#include "raster/curved_cells.h"

#include <algorithm>
#include <cmath>

namespace glassgen {
namespace detail {

namespace {

double RowTop(const TexelFrame& f, int r) { return f.Hmm - r * f.sy; }  // mm, row r spans [top - sy, top]

}  // namespace

CurvedCellGeom MakeCurvedCell(const CellView& c, double ri, double rb, const Polygon& outline, const TexelFrame& f) {
  CurvedCellGeom g;
  g.ring = c.Ring();
  if (ri > 0 || rb > 0) {
    g.glass = InsetRing(g.ring, c.RingInsets(ri, rb), rb > 0 ? outline : Polygon{}, rb);
  } else {
    g.glass = g.ring;
  }
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < g.ring.size(); ++k) {
    const Arc a = g.ring.arc(k);
    const Arc turned{{-a.a.y, a.a.x}, {-a.b.y, a.b.x}, a.bulge};  // x extent of the turned arc = y extent
    double x0, x1;
    ArcXRange(turned, &x0, &x1);
    lo = std::min(lo, -x1), hi = std::max(hi, -x0);
  }
  g.y0 = (f.Hmm - hi) / f.sy, g.y1 = (f.Hmm - lo) / f.sy;
  return g;
}

void RasterizeIdCurved(const CurvedCellGeom& g, int id, int r0, int r1, const TexelFrame& f, int32_t* ids) {
  const int ra = std::max(r0, static_cast<int>(std::floor(g.y0))), rb = std::min(r1 - 1, static_cast<int>(std::ceil(g.y1)));
  std::vector<double> xs;
  for (int r = ra; r <= rb; ++r) {
    const double y = RowTop(f, r) - 0.5 * f.sy;
    xs.clear();
    for (size_t k = 0; k < g.ring.size(); ++k) ArcCrossingsAtY(g.ring.arc(k), y, xs);
    std::sort(xs.begin(), xs.end());
    int32_t* row = &ids[static_cast<size_t>(r) * static_cast<size_t>(f.W)];
    for (size_t i = 0; i + 1 < xs.size(); i += 2) {
      const int c0 = std::max(0, static_cast<int>(std::ceil(xs[i] / f.sx - 0.5)));
      const int c1 = std::min(f.W - 1, static_cast<int>(std::ceil(xs[i + 1] / f.sx - 0.5)) - 1);
      for (int col = c0; col <= c1; ++col) row[col] = id;
    }
  }
}

namespace {

// Area of the strip left of x (the strip clipped to the half-plane x' <= x).
double LeftArea(const ArcRing& strip, double x) { return RingAreaInHalfPlane(strip, {1, 0}, x); }

// Columns some boundary of the strip crosses (not its cuts along the row's edges).
std::vector<char> BoundaryColumns(const ArcRing& strip, double y_lo, double y_hi, const TexelFrame& f) {
  std::vector<char> boundary(static_cast<size_t>(f.W), 0);
  for (size_t k = 0; k < strip.size(); ++k) {
    const Arc a = strip.arc(k);
    const bool cut = a.bulge == 0 && a.a.y == a.b.y && (std::fabs(a.a.y - y_lo) < 1e-9 * f.sy || std::fabs(a.a.y - y_hi) < 1e-9 * f.sy);
    if (cut) continue;
    double x0, x1;
    ArcXRange(a, &x0, &x1);
    const int c0 = std::clamp(static_cast<int>(std::floor(x0 / f.sx)), 0, f.W - 1);
    const int c1 = std::clamp(static_cast<int>(std::floor(x1 / f.sx)), 0, f.W - 1);
    for (int c = c0; c <= c1; ++c) boundary[static_cast<size_t>(c)] = 1;
  }
  return boundary;
}

}  // namespace

void AddGlassAreaCurved(const CurvedCellGeom& g, int r0, int r1, const TexelFrame& f, float* glass) {
  if (g.glass.size() < 3) return;
  const int ra = std::max(r0, static_cast<int>(std::floor(g.y0))), rb = std::min(r1 - 1, static_cast<int>(std::ceil(g.y1)));
  const double texel = f.sx * f.sy;
  for (int r = ra; r <= rb; ++r) {
    const double y_hi = RowTop(f, r), y_lo = y_hi - f.sy;
    ArcRing strip = ClipRingHalfPlane(g.glass, {0, 1}, y_hi);
    if (strip.size() >= 3) strip = ClipRingHalfPlane(strip, {0, -1}, -y_lo);
    if (strip.size() < 3) continue;
    double x0 = INFINITY, x1 = -INFINITY;
    for (size_t k = 0; k < strip.size(); ++k) {
      double a0, a1;
      ArcXRange(strip.arc(k), &a0, &a1);
      x0 = std::min(x0, a0), x1 = std::max(x1, a1);
    }
    const int ca = std::clamp(static_cast<int>(std::floor(x0 / f.sx)), 0, f.W - 1);
    const int cb = std::clamp(static_cast<int>(std::floor(x1 / f.sx)), 0, f.W - 1);
    const std::vector<char> boundary = BoundaryColumns(strip, y_lo, y_hi, f);
    float* row = &glass[static_cast<size_t>(r) * static_cast<size_t>(f.W)];
    double prev = 0;  // area left of column ca's left edge: none
    for (int c = ca; c <= cb;) {
      if (boundary[static_cast<size_t>(c)] || c == cb) {
        const double next = c == cb ? RingArea(strip) : LeftArea(strip, (c + 1) * f.sx);
        row[c] += static_cast<float>((next - prev) / texel);
        prev = next, ++c;
        continue;
      }
      // A run of columns no boundary crosses: all glass or none, evenly.
      int e = c;
      while (e < cb && !boundary[static_cast<size_t>(e)]) ++e;
      const double next = LeftArea(strip, e * f.sx);
      const float share = static_cast<float>((next - prev) / (texel * (e - c)));
      for (int k = c; k < e; ++k) row[k] += share;
      prev = next, c = e;
    }
  }
}

double CurvedGlassDistance(const CellView& c, double ri, double rb, const Polygon& outline, double x, double y) {
  const Vec2 p{x, y};
  double s = INFINITY;
  std::vector<Arc> arcs;
  for (int k = 0; k < c.size(); ++k) {
    if (c.across(k) == kBorder) continue;
    arcs.clear();
    c.EdgeArcs(k, arcs);
    for (const Arc& a : arcs) s = std::min(s, ArcDistance(a, p) - ri);
  }
  for (size_t k = 0; k < outline.size(); ++k)  // the border came along the whole outline
    s = std::min(s, ArcDistance({outline[k], outline[(k + 1) % outline.size()], 0}, p) - rb);
  return s;
}

}  // namespace detail
}  // namespace glassgen
