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
  bool Ok(double tol) const {
    return missing_cells == 0 && site_mismatches == 0 && neighbor_mismatches == 0 &&
           vertex_count_mismatches == 0 && max_vertex_dev <= tol && topology.empty();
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

VerifyReport VerifyLayout(const Layout& layout, double tol);

}  // namespace glassgen
