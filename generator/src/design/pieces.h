// Cut pieces of a window: the lead network (each shared edge once), the
// glass templates (cells inset by half the heart, border pieces also kept
// clear of the border came) and the numbering path through them.
//
// Contract: millimetres, y up, window lower-left at the origin, polygons
// counter-clockwise without a repeated closing vertex (as in cells.h).
//   - A piece is one cell, or with MergeSmall a small cell merged into a
//     neighbour when the union stays convex (the lead between them is dropped).
//   - piece.cut = { x in piece.polygon : dist(x, line of interior edge k) >= joint
//                   for every interior edge, and dist(x, line of outline edge e)
//                   >= border_allowance for every outline edge }.
//     border_allowance = (border_came + heart) / 2: the pattern's outer edge
//     is the outside of the border came, whose heart is centred border_came/2
//     in, and the glass stops at that heart (e.g. 12 mm lead, 2 mm heart
//     -> 7 mm). The cut may be empty (a piece entirely under lead).
//     joint = heart/2 for lead came; with copper foil kFoilAllowance: foil
//     pattern shears take ~0.75 mm between pieces (the usual craft figures), where
//     lead shears take ~1.5 mm. The border came stays lead (or zinc) either way;
//     without one (border_came 0) border_allowance is the joint's.
//   - Numbers are 1..N, a permutation; consecutive numbers are neighbours
//     wherever the greedy path (Warnsdorff's rule) finds one.
#pragma once
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "cells/cells.h"

namespace glassgen {

// Copper foil: what each piece loses at an interior edge, mm per side.
constexpr double kFoilAllowance = 0.4;
// A cut template thinner than this (mm; 2 area / perimeter) is no glass: the
// piece counts as under the lead (PieceSet: covered).
constexpr double kScoreWidth = 0.005;

struct PieceOptions {
  double heart = 1.6;         // mm, gap between pieces (lead), the border came's heart
  double joint_allowance = -1;  // mm per side at interior edges; < 0: heart / 2 (lead came)
  double border_came = 12.7;  // mm, border came face width (0: none)
  bool merge_small = false;   // --fix-small merge
  double min_piece = 0;       // mm^2, cut area below which a piece is merged (with merge_small)
};

// The insets per side (the rules above): at interior edges, and at the outline.
double JointAllowance(const PieceOptions& o);
double BorderAllowance(const PieceOptions& o);

struct Piece {
  std::vector<int> cells;            // layout cell ids, cells[0] names the piece
  Polygon polygon;                   // the cell (or convex union), mm, CCW
  std::vector<int> edge_neighbors;   // per edge: neighbouring CELL id or kBorder
  Polygon cut;                       // the glass template, may be empty
  // --lines curved: bulge of the template's edge k (cut[k] -> cut[k+1],
  // geom/arc.h), the inset of the cell's arcs; empty when every edge is straight.
  std::vector<double> cut_bulges;
  double cut_area = 0;               // mm^2
  std::vector<int> neighbors;        // piece indices sharing lead, sorted (covered ones left out)
  int number = 0;                    // 1..N along the numbering path; 0 when covered
  bool covered = false;              // the cut is empty: all under lead, no glass, no number
};

// One stretch of lead between two pieces (each shared edge once), clipped
// to the border came's heart line, where it ends under the border came.
struct LeadEdge {
  Vec2 a, b;        // the clipped cell edge, mm
  // --lines curved: the path a -> joints -> b, one bulge per arc; empty: the segment a -> b.
  std::vector<Vec2> joints;
  std::vector<double> bulges;
  int va = 0, vb = 0;  // PieceSet::vertices ids: the subdivision's, or an end on the border heart line
  int piece_a = 0, piece_b = 0;
};

struct PieceSet {
  std::vector<Piece> pieces;        // in cell order of their first cell
  std::vector<int> piece_of_cell;   // cell id -> piece index
  std::vector<LeadEdge> lead;       // interior lead, each shared edge once
  std::vector<Vec2> vertices;       // the subdivision's vertices (same ids), then clipped ends
  std::vector<bool> on_border;      // vertex is a lead end clipped to inner_outline (meets the border came)
  Polygon inner_outline;            // outline inset by border_came / 2 (the border heart's centre line)
  double border_allowance = 0;      // mm
  std::vector<std::string> changes; // what MergeSmall did, one line each
  std::vector<int> order;           // uncovered piece indices in numbering order (order[n-1] has number n)
  int neighbor_steps = 0;           // consecutive pairs along `order` that are neighbours
};

PieceSet BuildPieces(const Layout& layout, const PieceOptions& options);

// The template as a ring of arcs (straight edges have bulge 0).
ArcRing CutRing(const Piece& p);
// The lead edge as arcs from a to b (one segment when straight).
std::vector<Arc> LeadArcs(const LeadEdge& l);
double LeadLength(const LeadEdge& l);

// Convex polygon clipped by inward-shifted half-planes: edge k of `poly`
// moved in by dist[k], then every edge of `outline` moved in by outline_dist.
Polygon InsetPiece(const Polygon& poly, const std::vector<double>& dist, const Polygon& outline,
                   double outline_dist);

namespace detail {
// Greedy path through a graph: Warnsdorff's rule (fewest unvisited
// neighbours first, ties to the vertex farther from `centre`), jumping to the
// nearest unvisited vertex when stuck. Returns the visiting order.
std::vector<int> NumberingPath(const std::vector<std::vector<int>>& adjacency, const std::vector<Vec2>& pos,
                               Vec2 centre);
}  // namespace detail

}  // namespace glassgen
