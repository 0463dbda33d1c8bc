// Exact Voronoi cells of arbitrary sites (e.g. placed on a photo), clipped
// to the window outline: the layout's "sites" mode (Layout::sites).
//
// Contract: cells are in site order; index[c] = {k, 0}, k the site's index;
// a site whose cell has no area in the window is left out. Vertices are
// keyed exactly (VertexKey): a Voronoi vertex by the three smallest site
// indices on its circle, a clip vertex by its two cells and the outline
// edge, an outline corner by its two outline edges. Topology comes
// from CGAL's Delaunay triangulation with exact predicates (cells/delaunay.h):
// neighbours are those of the true diagram, four or more cocircular sites
// give one vertex. Positions are rounded circumcentres (computed in one
// order for every cell that shares them) and line intersections. Edges
// shorter than kSiteMinEdge mean spacings are merged, as verify does.
// Throws InputError when two sites coincide or one is not finite.
#pragma once
#include <vector>

#include "cells/cells.h"

namespace glassgen {

Layout ComputeSiteCells(const Outline& outline, const std::vector<Vec2>& sites);

constexpr double kSiteMinEdge = 1e-9;  // mean site spacings

// Mean spacing of n sites over the outline, sqrt(area / n): the length unit
// of verify's tolerance for site layouts.
double SiteSpacing(const Outline& outline, size_t n);

}  // namespace glassgen
