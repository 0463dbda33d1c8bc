#include "photo/photo.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cells/site_cells.h"
#include "color/palette.h"
#include "design/cuttability.h"
#include "photo/glass.h"
#include "util/error.h"
#include "util/format.h"

namespace glassgen {
namespace {

// The spacing that keeps a hexagonal piece's template above --min-width and
// --min-piece (a hexagon of width w has area 0.866 w^2), with 15% to spare.
double MinSpacing(const PhotoCut& c) {
  const double h = c.pieces.heart;
  return 1.15 * std::max(c.cut.min_width + h, std::sqrt(c.cut.min_piece / 0.866) + h);
}

// Mean area a cuttable piece needs: twice a hexagon at the minimum spacing.
double MinMeanArea(const PhotoCut& c) {
  const double s = MinSpacing(c);
  return 2 * 0.866 * s * s;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void CheckPhotoPieces(const Outline& outline, long long pieces, const PhotoCut& cut) {
  if (pieces < 1) throw InputError("--pieces: must be at least 1");
  const double mean = outline.Area() / static_cast<double>(pieces);
  if (mean < MinMeanArea(cut))
    throw InputError("--pieces: " + std::to_string(pieces) + " pieces would average " + Significant(mean, 4) +
                     " mm2; cuttable pieces (--min-piece " + Significant(cut.cut.min_piece, 4) + ", --min-width " +
                     Significant(cut.cut.min_width, 4) + ") need " + Significant(MinMeanArea(cut), 4) +
                     " mm2 on average: lower --pieces or enlarge --size");
}

std::vector<int> FlaggedSites(const Outline& outline, const std::vector<Vec2>& sites, const PhotoCut& cut) {
  const Layout layout = ComputeSiteCells(outline, sites);
  std::vector<int> bad;
  for (int c : FlaggedCells(layout, cut.pieces, cut.cut)) bad.push_back(static_cast<int>(layout.subdivision.index[size_t(c)].i));
  // A site without a cell in the window is as bad as a flagged one.
  std::vector<char> has(sites.size(), 0);
  for (const CellIndex& c : layout.subdivision.index) has[size_t(c.i)] = 1;
  for (size_t k = 0; k < sites.size(); ++k)
    if (!has[k]) bad.push_back(static_cast<int>(k));
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  return bad;
}

PhotoLayout MakePhotoLayout(const Photo& photo, const Outline& outline, const PhotoOptions& o, const PhotoCut& cut,
                            uint64_t seed) {
  CheckPhotoPieces(outline, o.pieces, cut);
  const auto t0 = std::chrono::steady_clock::now();
  const PhotoFrame frame = MakeFrame(photo.width, photo.height, outline.width, outline.height, o.framing);
  const double n = static_cast<double>(o.pieces);
  // About 2^18 working pixels (more for many pieces): 1000 pieces get ~260 each.
  const LabImage img = MakeLabImage(photo, frame, outline.width, outline.height, std::max(262144.0, 96 * n), 64 * n);
  const double spacing = std::sqrt(outline.Area() / n);
  PlacementOptions po;
  po.pieces = static_cast<int>(o.pieces);
  po.seed = seed;
  po.iterations = o.iterations;
  po.min_spacing = std::min(MinSpacing(cut), 0.75 * spacing);
  po.border_margin = std::min((cut.pieces.border_came + cut.pieces.heart) / 2 + 0.5 * po.min_spacing, 0.5 * spacing);
  po.min_edge = 1.15 * cut.cut.min_edge;
  po.inner = cut.pieces.border_came > 0 ? InsetConvex(outline.polygon, cut.pieces.border_came / 2) : outline.polygon;
  PhotoLayout out;
  std::vector<Vec2> sites = PlaceSites(img, outline.polygon, po, &out.stats);
  out.place_seconds = Seconds(t0);
  const auto t1 = std::chrono::steady_clock::now();
  NudgeOptions no;
  no.cut = cut.cut;
  no.pieces = cut.pieces;
  out.nudge = NudgeSites(outline, sites, no, [&](const std::vector<Vec2>& s) { return FlaggedSites(outline, s, cut); });
  out.nudge_seconds = Seconds(t1);
  out.layout = ComputeSiteCells(outline, sites);
  out.layout.lattice.seed = seed;
  out.layout.lattice.cell_w = out.layout.lattice.cell_h = spacing;
  out.flags_left = static_cast<unsigned>(out.nudge.flagged_left);
  return out;
}

CellColors PhotoColors(const Layout& layout, const Photo& photo, const Framing& framing, const ColorOptions& o) {
  const PhotoFrame frame = MakeFrame(photo.width, photo.height, layout.outline.width, layout.outline.height, framing);
  const std::vector<Lab> means = PieceMeans(photo, frame, layout);
  Glasses g;
  if (o.glasses > 0) {
    std::vector<double> w;
    w = layout.subdivision.areas;
    g = QuantizeKMeans(means, w, o.glasses, ColorKey(o.seed, o.color_seed, 7));
  } else if (o.palette_given) {
    g = SnapToPalette(means, ResolvePalette(o));
  } else {
    g = OwnGlasses(means);
  }
  if (o.distinct_neighbors) MakeNeighborsDistinct(layout, means, g);
  CellColors c;
  for (size_t id = 0; id < static_cast<size_t>(layout.subdivision.cell_count()); ++id) {
    const Lab& lab = g.glass[size_t(g.of_piece[id])];
    c.colors.push_back(LabToSrgb(lab));
    c.codes.push_back(g.code[size_t(g.of_piece[id])]);
    c.values.push_back(std::clamp(lab[0] / 100, 0.0, 1.0 - 1.0 / 16777216));
    c.densities.push_back(1);
  }
  return c;
}

}  // namespace glassgen
