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

Layout ComputeSiteCells(const Outline& outline, const std::vector<Vec2>& sites) {
  CheckSites(sites);
  Layout layout{outline, Lattice{}, {}, {}};
  layout.sites = sites;
  if (sites.empty()) return layout;
  const double unit = SiteSpacing(outline, sites.size());
  const SiteDelaunay dt(sites, outline.polygon);
  SiteDelaunay::RawCell raw;
  LabeledPolygon poly;
  const double eps = 1e-13 * std::max({1.0, outline.width, outline.height});
  std::vector<int> id_of(sites.size(), -1);
  for (size_t k = 0; k < sites.size(); ++k) {
    dt.Cell(static_cast<int>(k), raw);
    poly.vertices = raw.vertices;
    poly.labels.assign(raw.across.begin(), raw.across.end());
    ClipConvex(poly, outline.polygon, -1, eps);
    MergeShortEdges(poly, kSiteMinEdge * unit);
    if (poly.vertices.size() < 3 || SignedArea(poly.vertices) <= 1e-12 * unit * unit) continue;
    Cell c;
    c.i = static_cast<int64_t>(k);
    c.site = sites[k];
    c.polygon = poly.vertices;
    // Site labels for now; >= sites.size() are the virtual sites (never in the window).
    for (long long l : poly.labels) c.edge_neighbors.push_back(l >= 0 && static_cast<size_t>(l) < sites.size() ? static_cast<int>(l) : kBorder);
    c.area = SignedArea(c.polygon);
    id_of[k] = static_cast<int>(layout.cells.size());
    layout.cells.push_back(std::move(c));
  }
  for (Cell& c : layout.cells) {
    for (int& nb : c.edge_neighbors) {
      if (nb != kBorder) nb = id_of[static_cast<size_t>(nb)];  // -1 = kBorder: a neighbour with no area here
      if (nb >= 0) c.neighbors.push_back(nb);
    }
    std::sort(c.neighbors.begin(), c.neighbors.end());
    c.neighbors.erase(std::unique(c.neighbors.begin(), c.neighbors.end()), c.neighbors.end());
  }
  return layout;
}

}  // namespace glassgen
