// Sites from a picture: N Voronoi sites whose cells, each filled with its
// mean colour, reproduce the picture as closely as possible (Dobashi et al.
// 2002; docs/benchmarks.md measures it against a grid and SLIC).
//
// Method: start from N points of a low-discrepancy (R2) sequence inside the
// outline, then move every site down the gradient of the flat-colour error
//   E = sum over cells i of the integral over cell i of |I(x) - c_i|^2
// (I the CIELAB picture, c_i the cell's mean), with Adam steps, coarse to
// fine over a raster pyramid. The exact gradient of E with respect to site
// p_i is a line integral over the cell's edges (the means' own derivative
// vanishes because they are optimal):
//   dE/dp_i = sum_j  integral over edge ij of (f_i - f_j)(x - p_i) / |p_j - p_i| ds,
//   f_i(x) = |I(x) - c_i|^2,
// sampled about once per pixel along each clipped Voronoi edge. Labelling
// the raster (needed for the means) walks the Delaunay graph from the
// previous pixel's site. After each step sites are projected back inside
// the outline (inset by border_margin), Delaunay neighbours closer than
// min_spacing are pushed apart, and the four sites of each Voronoi edge
// shorter than min_edge take the least-norm step that makes it that long
// (summed over edges; settle_rounds more rounds of these alone at the end): pieces stay cuttable (the exact checks and repairs follow in
// design/nudge.h).
//
// Deterministic: single-threaded, the seed only moves the start sequence.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geom/geometry.h"
#include "photo/image.h"

namespace glassgen {

struct PlacementOptions {
  int pieces = 1000;
  uint64_t seed = 1;
  double min_spacing = 0;    // mm
  double border_margin = 0;  // mm
  int iterations = 120;      // over all pyramid levels
  double edge_weight = 0;    // pull of piece boundaries toward picture edges (0: none)
  double min_edge = 0;       // mm: Voronoi edges inside `inner` are kept at least this long
  int settle_rounds = 60;    // constraint-only rounds after the last step
  Polygon inner;             // where short edges count (inside the border came); empty: the outline
};

struct PlacementStats {
  double error_start = 0, error_end = 0;  // mean squared Lab error per pixel
  int iterations = 0, levels = 0;
};

// N points of the R2 sequence (offset by the seed) inside `outline` inset by `margin`.
std::vector<Vec2> InitialSites(const Polygon& outline, int n, double margin, uint64_t seed);

// Per-site mean Lab colour over the raster pixels nearest to each site
// (inside the outline), and the total squared error.
struct FlatFit {
  std::vector<std::array<double, 3>> mean;
  std::vector<double> count;  // pixels
  std::vector<double> cell_error;  // per site, sum of |I - mean|^2 over its pixels
  double error = 0;                // sum over all pixels
};
FlatFit FitFlatColors(const LabImage& img, const Polygon& outline, const std::vector<Vec2>& sites);

std::vector<Vec2> PlaceSites(const LabImage& img, const Polygon& outline, const PlacementOptions& options,
                             PlacementStats* stats = nullptr);

}  // namespace glassgen
