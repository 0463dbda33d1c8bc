#include "cells/site_verify.h"

#include <algorithm>
#include <cmath>

#include "cells/site_cells.h"
#include "cells/verify.h"
#include "geom/predicates.h"

namespace glassgen {
namespace {

// Sites bucketed on a uniform grid of `size` mm squares.
struct Buckets {
  double x0, y0, size;
  int nx, ny;
  std::vector<std::vector<int>> cell;
  Buckets(const std::vector<Vec2>& s, double bucket) : size(bucket) {
    double x1 = -INFINITY, y1 = -INFINITY;
    x0 = y0 = INFINITY;
    for (Vec2 p : s) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    nx = std::max(1, static_cast<int>((x1 - x0) / size) + 1);
    ny = std::max(1, static_cast<int>((y1 - y0) / size) + 1);
    cell.resize(static_cast<size_t>(nx) * ny);
    for (size_t k = 0; k < s.size(); ++k) cell[static_cast<size_t>(Row(s[k].y)) * nx + Col(s[k].x)].push_back(static_cast<int>(k));
  }
  int Col(double x) const { return std::clamp(static_cast<int>((x - x0) / size), 0, nx - 1); }
  int Row(double y) const { return std::clamp(static_cast<int>((y - y0) / size), 0, ny - 1); }
};

// Drops edges whose generator and both neighbours are exactly cocircular
// with the site: they have zero length in the true diagram.
void DropCocircular(const std::vector<Vec2>& sites, size_t k, LabeledPolygon& poly) {
  for (bool changed = true; changed && poly.vertices.size() > 3;) {
    changed = false;
    const size_t n = poly.vertices.size();
    for (size_t e = 0; e < n; ++e) {
      const long long a = poly.labels[(e + n - 1) % n], j = poly.labels[e], b = poly.labels[(e + 1) % n];
      if (a < 0 || j < 0 || b < 0) continue;
      if (Length(poly.vertices[(e + 1) % n] - poly.vertices[e]) > 1e-6 * Length(sites[k] - sites[size_t(j)])) continue;
      const Vec2 p = sites[k], pa = sites[size_t(a)], pj = sites[size_t(j)], pb = sites[size_t(b)];
      // a, j, b run clockwise around p as seen from the cell's edge order.
      if (InCircle(p, pb, pj, pa) != 0) continue;
      poly.vertices.erase(poly.vertices.begin() + static_cast<long>((e + 1) % n));
      poly.labels.erase(poly.labels.begin() + static_cast<long>(e));
      changed = true;
      break;
    }
  }
}

}  // namespace

std::vector<ClippedCell> ClipSiteCells(const Outline& outline, const std::vector<Vec2>& sites) {
  std::vector<ClippedCell> out(sites.size());
  if (sites.empty()) return out;
  const double unit = SiteSpacing(outline, sites.size());
  const Buckets grid(sites, unit);
  const double eps = 1e-13 * std::max({1.0, outline.width, outline.height});
  LabeledPolygon poly;
  for (size_t k = 0; k < sites.size(); ++k) {
    const Vec2 p = sites[k];
    // Clipped in coordinates relative to the site.
    poly.vertices.clear();
    for (Vec2 v : outline.polygon) poly.vertices.push_back(v - p);
    poly.labels.resize(outline.polygon.size());
    for (size_t e = 0; e < poly.labels.size(); ++e) poly.labels[e] = -1 - static_cast<long long>(e);
    const int c0 = grid.Col(p.x), r0 = grid.Row(p.y);
    for (int ring = 0;; ++ring) {
      double reach = 0;  // security radius: twice the farthest vertex
      for (Vec2 v : poly.vertices) reach = std::max(reach, 2 * Length(v));
      // Ring `ring` lies at least (ring - 1) buckets away from p.
      if (poly.vertices.empty() || (ring - 1) * grid.size > reach) break;
      if (ring > grid.nx + grid.ny) break;
      for (int r = r0 - ring; r <= r0 + ring; ++r)
        for (int c = c0 - ring; c <= c0 + ring; ++c) {
          if (std::max(std::abs(r - r0), std::abs(c - c0)) != ring) continue;
          if (r < 0 || c < 0 || r >= grid.ny || c >= grid.nx) continue;
          for (int j : grid.cell[static_cast<size_t>(r) * grid.nx + c]) {
            if (static_cast<size_t>(j) == k) continue;
            const Vec2 q = sites[static_cast<size_t>(j)];
            // Relative to p: |x|^2 <= |x - n|^2  <=>  n . x <= |n|^2 / 2.
            const Vec2 n = q - p;
            ClipHalfPlane(poly, n, 0.5 * Dot(n, n), j, eps);
          }
        }
    }
    for (Vec2& v : poly.vertices) v = v + p;
    DropCocircular(sites, k, poly);
    MergeShortEdges(poly, kSiteMinEdge * unit);
    MergeSameLabelRuns(poly);
    if (poly.vertices.size() < 3 || SignedArea(poly.vertices) <= 1e-12 * unit * unit) continue;
    out[k].polygon = poly.vertices;
    out[k].across = poly.labels;
  }
  return out;
}

VerifyReport VerifySiteCells(const Layout& layout, double tol) {
  VerifyReport r;
  const std::vector<Vec2>& sites = layout.sites;
  const Outline& outline = layout.outline;
  const std::vector<ClippedCell> ref = ClipSiteCells(outline, sites);
  const double unit = SiteSpacing(outline, sites.size());
  auto note = [&](const std::string& s) {
    if (r.first_problem.empty()) r.first_problem = s;
  };
  std::vector<int> seen(sites.size(), 0);
  double area_sum = 0;
  const Subdivision& sub = layout.subdivision;
  for (CellView c : sub.cells()) {
    const int id = c.id();
    const int64_t k = c.index().i;
    const std::string name = "cell " + std::to_string(id) + " (site " + std::to_string(k) + ")";
    area_sum += c.area();
    if (k < 0 || static_cast<size_t>(k) >= sites.size() || ref[size_t(k)].polygon.empty() || seen[size_t(k)]) {
      ++r.missing_cells, note(name + " has no cell by clipping");
      continue;
    }
    seen[size_t(k)] = 1;
    ++r.cells_compared;
    const ClippedCell& rc = ref[size_t(k)];
    if (Length(c.site() - sites[size_t(k)]) > tol * unit) ++r.site_mismatches, note(name + ": site differs from the sites list");
    std::vector<long long> a, b;
    for (int nb : c.Neighbors()) a.push_back(sub.index[size_t(nb)].i);
    for (long long l : rc.across)
      if (l >= 0) b.push_back(l);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    if (a != b) ++r.neighbor_mismatches, note(name + ": neighbour sets differ");
    const Polygon poly = c.polygon();
    if (poly.size() != rc.polygon.size()) {
      ++r.vertex_count_mismatches;
      note(name + ": " + std::to_string(poly.size()) + " vertices, clipping gives " + std::to_string(rc.polygon.size()));
      continue;
    }
    const size_t n = poly.size();
    size_t shift = 0;
    double best = INFINITY;
    for (size_t s = 0; s < n; ++s)
      if (Length(poly[0] - rc.polygon[s]) < best) best = Length(poly[0] - rc.polygon[s]), shift = s;
    double dev = 0;
    for (size_t v = 0; v < n; ++v) dev = std::max(dev, Length(poly[v] - rc.polygon[(v + shift) % n]) / unit);
    r.max_vertex_dev = std::max(r.max_vertex_dev, dev);
    if (dev > tol) note(name + ": vertex deviation " + std::to_string(dev));
    r.max_area_error = std::max(r.max_area_error, std::fabs(c.area() - SignedArea(rc.polygon)) / (unit * unit));
  }
  for (size_t k = 0; k < sites.size(); ++k)
    if (!seen[k] && !ref[k].polygon.empty())
      ++r.missing_cells, note("site " + std::to_string(k) + " has a cell by clipping but none in the layout");
  r.area_sum_rel_error = std::fabs(area_sum - outline.Area()) / outline.Area();
  VerifyCurves(layout, r);
  return r;
}

}  // namespace glassgen
