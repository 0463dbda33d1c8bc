#include "cells/site_cells.h"

#include <algorithm>
#include <cmath>

#include "cells/delaunay.h"
#include "util/error.h"

namespace glassgen {

double SiteSpacing(const Outline& outline, size_t n) {
  return std::sqrt(outline.Area() / static_cast<double>(std::max<size_t>(1, n)));
}

namespace {

void CheckSites(const std::vector<Vec2>& sites) {
  for (Vec2 s : sites)
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) throw InputError("sites: a site is not finite");
  std::vector<size_t> order(sites.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto less = [&](size_t a, size_t b) { return sites[a].x != sites[b].x ? sites[a].x < sites[b].x : sites[a].y < sites[b].y; };
  std::sort(order.begin(), order.end(), less);
  for (size_t k = 1; k < order.size(); ++k)
    if (sites[order[k]] == sites[order[k - 1]])
      throw InputError("sites: sites " + std::to_string(std::min(order[k], order[k - 1])) + " and " +
                       std::to_string(std::max(order[k], order[k - 1])) + " coincide");
}

}  // namespace

namespace {

// The key of the clipped cell's vertex between edges labelled prev and next
// (labels: sites; -1 - e outline edge e): a Voronoi vertex keeps the raw
// cell's key and position, a clip vertex is named by its two cells and the
// outline edge, an outline corner by its two outline edges.
VertexKey KeyOf(int64_t cell, int64_t prev, int64_t next, const SiteDelaunay::RawCell& raw, Vec2* pos) {
  if (prev >= 0 && next >= 0) {
    const size_t n = raw.across.size();
    for (size_t j = 0; j < n; ++j)
      if (raw.across[(j + n - 1) % n] == prev && raw.across[j] == next) {
        *pos = raw.vertices[j];
        const auto& k = raw.keys[j];
        return VertexKey::Of(k[0], k[1], k[2]);
      }
    GLASSGEN_CHECK(false);  // clipping only adds vertices on the outline
  }
  if (prev < 0 && next < 0) return VertexKey::Of(prev, next, kNoLabel);
  return VertexKey::Of(cell, prev, next);
}

}  // namespace

Layout ComputeSiteCells(const Outline& outline, const std::vector<Vec2>& sites) {
  CheckSites(sites);
  Layout layout{outline, Lattice{}, {}, sites};
  if (sites.empty()) return layout;
  const double unit = SiteSpacing(outline, sites.size());
  const SiteDelaunay dt(sites, outline.polygon);
  SiteDelaunay::RawCell raw;
  LabeledPolygon poly;
  const double eps = 1e-13 * std::max({1.0, outline.width, outline.height});
  SubdivisionBuilder builder;
  for (size_t k = 0; k < sites.size(); ++k) {
    dt.Cell(static_cast<int>(k), raw);
    poly.vertices = raw.vertices;
    poly.labels.assign(raw.across.begin(), raw.across.end());
    // Outline edge e becomes label -1 - e = OutlineEdgeLabel(e).
    ClipConvex(poly, outline.polygon, -1, eps);
    const size_t m = poly.vertices.size();
    if (m < 3) continue;
    builder.BeginCell(static_cast<int64_t>(k), sites[k], {static_cast<int32_t>(k), 0});
    for (size_t v = 0; v < m; ++v) {
      const int64_t prev = poly.labels[(v + m - 1) % m], next = poly.labels[v];
      Vec2 pos = poly.vertices[v];
      const VertexKey key = KeyOf(static_cast<int64_t>(k), prev, next, raw, &pos);
      // Labels >= sites.size() are the virtual sites: they name no kept cell (border).
      builder.AddVertex(key, pos, next);
    }
  }
  SubdivisionOptions so;
  so.min_edge = kSiteMinEdge * unit;
  so.min_area = 1e-12 * unit * unit;
  layout.subdivision = std::move(builder).Finish(so);
  return layout;
}

}  // namespace glassgen
