// The independent reference: CGAL's Delaunay_triangulation_2 (exact
// predicates) of the same sites, dual cells clipped to the same outline,
// compared with a layout's cells.
#pragma once
#include <string>

#include "cells/cells.h"

namespace glassgen {

struct VerifyReport {
  size_t cells_compared = 0;
  size_t missing_cells = 0;       // in one set but not the other
  size_t site_mismatches = 0;     // layout site differs from the lattice's site
  size_t neighbor_mismatches = 0; // cells whose neighbour sets differ
  size_t vertex_count_mismatches = 0;
  double max_vertex_dev = 0;      // lattice units
  double max_area_error = 0;      // lattice units^2, per cell
  double area_sum_rel_error = 0;  // |sum of cell areas - outline area| / outline area
  std::string topology;           // CheckSubdivision's finding (shared vertices, twins), empty when sound
  std::string first_problem;      // human-readable, empty when all agree
  // --lines curved: the layout as a planar subdivision of arcs (the cells
  // above are still the straight ones, against CGAL).
  size_t curves = 0;
  size_t crossings = 0;           // pairs of edges that meet other than at a shared end
  size_t rings_not_simple = 0;    // cells whose ring of arcs crosses or touches itself
  size_t out_of_band = 0;         // curves farther from their chord than kCurveBand * chord
  size_t nonpositive_areas = 0;   // curved cells of no positive area
  double max_band = 0;            // largest distance from the chord over the chord
  double curved_area_rel_error = 0;  // |sum of curved cell areas - outline area| / outline area
  bool CurvesOk() const {
    return crossings == 0 && rings_not_simple == 0 && out_of_band == 0 && nonpositive_areas == 0 &&
           curved_area_rel_error <= 1e-9;
  }
  bool Ok(double tol) const {
    return missing_cells == 0 && site_mismatches == 0 && neighbor_mismatches == 0 &&
           vertex_count_mismatches == 0 && max_vertex_dev <= tol && topology.empty() && CurvesOk();
  }
};

// One cell of the reference, in the layout's conventions (mm, CCW).
struct ReferenceCell {
  CellIndex index;            // window-relative lattice index
  Polygon polygon;
  std::vector<int> neighbors;  // sorted reference ids
  double area = 0;
};

// Cells of the layout's lattice computed with CGAL, clipped to its outline,
// in the layout's order (lattice row, then column). Independent of
// ComputeCells: each cell on its own, vertices not shared.
std::vector<ReferenceCell> ComputeCellsCgal(const Outline& outline, const Lattice& lattice);

// Lattice layouts against CGAL; sites-mode layouts (Layout::sites, computed
// with CGAL) against half-plane clipping (cells/site_verify.h), tol then in
// mean site spacings.
VerifyReport VerifyLayout(const Layout& layout, double tol);

// The curved layout's checks (cells/curve_verify.cpp): every pair of edges
// meets only at a shared end (arcs bucketed on a grid, each close pair
// intersected in closed form), every ring simple, every curve in its band,
// the curved areas positive and summing to the outline's. Fills the curve
// fields of `r` and notes the first problem.
void VerifyCurves(const Layout& layout, VerifyReport& r);

}  // namespace glassgen
