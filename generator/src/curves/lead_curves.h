// --lines curved: every interior edge of the cells becomes a flowing curve,
// a biarc (geom/arc.h) stored once in the subdivision.
//
// Contract:
//   - Each vertex away from the outline turns every lead line leaving it by
//     one angle (omega, from a hash of --seed and the vertex's absolute
//     lattice position, at most kMaxTurn * --curve): the angles between the
//     lines meeting there are the straight layout's, so a junction bends
//     without closing up. Where the straight angles are below --min-angle,
//     the lines are spread to it first (when the room allows). Vertices on
//     the outline keep their lines' angles: the border follows the outline.
//   - A vertex's turn is capped so that no arc of its edges is tighter than
//     min_radius (short edges bend less): a biarc's arcs turn through at
//     most twice the larger end turn, over half the chord.
//   - Edge a -> b is the biarc leaving a turned by a's angle and reaching b
//     turned by b's (an S where they agree, one arc where they oppose).
//   - No two curves cross or touch except at their shared ends, and each
//     stays within its band: no point farther than kBand * chord from the
//     chord. A cell whose ring breaks either rule has the turn at its
//     vertices halved, and the whole net is bent again (at most
//     kRounds times; then those vertices get straight lines).
//   - --curve 0 leaves every edge straight: the straight layout, exactly.
#pragma once
#include <cstdint>
#include <vector>

#include "cells/cells.h"

namespace glassgen {

// Largest turn at a vertex at --curve 1 (radians): 40 degrees.
constexpr double kMaxTurn = 40 * M_PI / 180;
constexpr int kRounds = 6;

struct CurveOptions {
  double amount = 0.8;    // --curve, 0..1
  double min_angle = 30;  // --min-angle, degrees: junction angles spread to at least this
  double min_radius = 15; // --min-inside-radius, mm: no arc of the lead tighter than this
};

struct CurveStats {
  int curves = 0;         // curved edges
  int rounds = 0;         // bends needed (1: the first was clean)
  int eased = 0;          // vertices whose turn had to be lowered
  int fix_rounds = 0;     // --fix-small rounds that eased flagged pieces (app/window.cpp)
};

// Per vertex, the share of its turn kept (1: all; the --fix-small loop lowers
// it where the glass would break). Empty: 1 everywhere.
CurveStats CurveLayout(Layout& layout, const CurveOptions& options, const std::vector<double>& keep = {});

}  // namespace glassgen

namespace glassgen {

// The curved layout as straight lines for the came geometry: every curve
// sampled into a polyline whose chords stray at most `tol` mm from it
// (NAME.inc models only what the scene shows: tol from --max-screen-px),
// each sample point a vertex shared by both cells beside it (so the came of
// neighbours meets at the same points, watertight). Cells keep their ids;
// the result has no curves. `insets` gets each cell's glass: its ring of
// arcs inset exactly by face / 2 at shared edges and `border` along the
// outline, sampled alike (empty: all lead).
Layout SampleCurves(const Layout& layout, double tol, double face, double border, std::vector<Polygon>* insets);

}  // namespace glassgen
