// The cutting-pattern stage: pieces, the cuttability report and the bill of
// materials from the cells and their colours, and the files made of them:
// NAME.svg, NAME.dxf, NAME_bom.csv (with svg or bom), NAME_pattern.pdf and,
// with --print, the tiled pages NAME_page_NN.svg. NAME.json gets "bom", "cuttability" and per
// cell "piece" (number), "cut" (template polygon, on the piece's first cell)
// and "cut_flags".
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "came/came_spec.h"
#include "cells/cells.h"
#include "export/bom.h"
#include "design/cuttability.h"
#include "export/dxf.h"
#include "design/pieces.h"
#include "export/sheets.h"
#include "glass/glass.h"

namespace glassgen {

class JsonWriter;
class OutputSet;

struct PatternOptions {
  PieceOptions pieces;       // heart, border came, --fix-small merge, --min-piece
  CutOptions cut;            // --min-piece, --min-width, --min-angle, --min-edge
  CameSpec came;             // the bill of materials' came, or foil (pieces.joint_allowance)
  double waste_factor = 0.25;  // --glass-waste
  std::string print;         // --print paper ("" : no pages)
  DxfOptions dxf;            // --dxf-version, --dxf-layers (codes and title are the run's)
  bool nudge = false;        // --fix-small nudge (or auto with svg, dxf, pdf): sites moved before the cells are final
  double price_per_piece = 0;  // --price-per-piece: labour in the cost
  double cut_spacing = 3;      // --cut-spacing: mm between templates nested on a sheet
};

struct Pattern {
  PieceSet set;
  CutReport report;
  Bom bom;
  std::vector<std::string> codes;  // per piece, from its first cell ("G" without colours)
  std::vector<uint32_t> colors;    // per piece, sRGB
  std::vector<std::vector<Vec2>> arrows;  // per piece: its grain arrow (GrainArrow), empty when its glass has none
  std::vector<GlassSheets> sheets;        // per glass: its templates nested on its sheets (with a catalogue)
};

// cell_codes / cell_colors are per cell (CellColors); empty gives grey "G".
// With `glass` (the glass stage's result) the pieces whose glass has a
// grain get an arrow, and the bill of materials names, prices and counts
// the sheets of each glass.
Pattern BuildPattern(const Layout& layout, const std::vector<std::string>& cell_codes,
                     const std::vector<uint32_t>& cell_colors, const PatternOptions& options,
                     const WindowGlass* glass = nullptr);

struct PatternFiles { bool svg = false, dxf = false, bom = false, pdf = false; };

// Stages the pattern's files in `out`; returns the number of --print pages.
// pdf: NAME_pattern.pdf, tiled with --print, else one 1:1 page; the page
// SVGs are written with --print unless pdf is asked for without svg.
int WritePatternFiles(const Layout& layout, const Pattern& pattern, const PatternOptions& options,
                      PatternFiles files, const std::string& name, OutputSet& out);

// NAME.json: the "cuttability" section, and the per-cell fields of cell `id`.
void WriteCuttabilityJson(const Pattern& pattern, const PatternOptions& options, JsonWriter& w);
void WritePieceFields(const Pattern& pattern, int id, JsonWriter& w);

// Pieces of the final summary line.
std::vector<std::string> PatternSummary(const Pattern& pattern, const PatternOptions& options, int pages);

}  // namespace glassgen
