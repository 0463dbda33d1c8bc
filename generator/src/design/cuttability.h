// Cuttability report: which glass templates a glass maker will struggle to
// cut, and which lead lines make a weak panel.
//
// Contract: measured on the cut templates (PieceSet::cut) and on the lead
// network (PieceSet::lead), millimetres and degrees. Defaults and why:
//   --min-piece 200 mm^2  about a 14 mm square: smaller pieces cannot be held
//                         safely at the grinder and are avoided for stability.
//   --min-width 12 mm     slivers under ~1/2" must be nibbled (a craft rule of thumb);
//                         width = the convex template's least caliper width.
//   --min-angle 30 deg    no published number; narrower tips snap on the
//                         score or the grinder. Clipped border cells make them.
//   --min-edge = --came   (3 mm when --came is 0) two junctions closer than a
//                         came face overlap into one lump (a staggered
//                         near-crossing). Interior lead only.
//   --lines curved, measured on the curved templates (after the heart inset,
//   which moves an inside curve of radius r to r + d and an outside one to
//   r - d; arcs stay arcs, so the radii are exact):
//   --min-inside-radius 15 mm  an inside (concave) curve tighter than this
//                         snaps on the score or needs grozing or a saw. No
//                         craft source publishes a number; 15 mm is the one
//                         design-rule set we found (a stained-glass design
//                         app's own synthesis: warn under 15, refuse under 6).
//   deep curves           an inside curve (a run of concave arcs between
//                         corners) deeper than max_curve_depth (1/4) of its
//                         chord cracks at the apex unless cut in relief bites
//                         (glass-craft advice: add a lead line there instead).
//   necks                 the template narrower than --min-width between two
//                         stretches of its boundary that are far apart along
//                         it (more than 4x the gap: not a corner) breaks there.
//                         Measured between boundary points at most 1 mm apart
//                         (the gap is found within 0.5 mm).
//   hinges                curved lead is no hinge: only straight edges chain.
//   hinges                a chain of lead edges, straight within 2 degrees at
//                         every joint, from border to border and at least a
//                         third of the window's smaller side long: the panel
//                         bends there (jitter 0 makes every grid line one);
//                         shorter chains cut off a corner and do not bend it.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "design/pieces.h"

namespace glassgen {

struct CutOptions {
  double min_piece = 200;   // mm^2
  double min_width = 12;    // mm
  double min_angle = 30;    // degrees
  double min_edge = 6.35;   // mm
  double min_inside_radius = 15;  // mm, inside curves of a template
  double max_curve_depth = 0.25;  // an inside curve's depth over its chord
  double hinge_degrees = 2; // largest bend along a hinge, degrees
  double hinge_fraction = 1.0 / 3;  // shortest hinge, share of the smaller window side
};

enum CutFlag : unsigned {
  kCutSmall = 1, kCutNarrow = 2, kCutAcute = 4, kCutShortEdge = 8,
  kCutTightCurve = 16, kCutDeepCurve = 32, kCutNeck = 64,  // curved templates only
};
// "small,narrow" etc. (empty for 0).
std::string CutFlagNames(unsigned flags);

struct PieceCut {
  unsigned flags = 0;
  double width = 0;      // least caliper width of the cut, mm (0 when empty)
  double min_angle = 180;  // smallest interior angle of the cut, degrees
  // Curved templates: tightest inside curve (mm; infinite when none), deepest
  // inside curve (depth over chord), narrowest neck (mm; infinite when none).
  double inside_radius = INFINITY, curve_depth = 0, neck = INFINITY;
};

struct Hinge {
  std::vector<int> lead_edges;  // indices into PieceSet::lead, in order along the line
  Vec2 a, b;                    // ends on the border
};

struct CutReport {
  std::vector<PieceCut> pieces;      // per piece
  std::vector<int> short_edges;      // lead edge indices shorter than min_edge
  std::vector<Hinge> hinges;
  int small = 0, narrow = 0, acute = 0;
  int tight = 0, deep = 0, necks = 0;  // curved templates
  bool curved = false;                 // any template has curves: the summary names their rules
  CutOptions options;
  // "3 small (< 200 mm2), 1 narrow (< 12 mm), ..." for the summary line.
  std::string Summary() const;
};

CutReport CheckCuttability(const PieceSet& set, const CutOptions& options);

namespace detail {
double CaliperWidth(const Polygon& convex);   // least width of a convex polygon
double MinInteriorAngle(const Polygon& poly); // degrees, 180 for < 3 vertices
}  // namespace detail

}  // namespace glassgen
