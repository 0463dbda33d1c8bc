// The glass stage: which glass each piece is cut from, and its grain.
//
//   cells, colours -> glass per cell -> image layers, pattern, NAME.inc/json
//
// With a catalogue (--catalog) every cell's colour snaps to a catalogue
// glass: the glass whose code the cell already has (--palette catalog),
// else the nearest in CIELAB; the cell then takes the glass's colour and
// code, so the image layers, the pattern and the bill of materials agree.
// Without one each palette code is a smooth cathedral glass of the cell's
// colour. The grain (degrees in [0, 180), counter-clockwise from +x) is
// --grain ANGLE for every piece, else the piece's longest direction (the
// major axis of its area moments).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cells/cells.h"
#include "color/colors.h"
#include "glass/catalog.h"

namespace glassgen {

struct GlassOptions {
  std::optional<Catalog> catalog;   // --catalog builtin|FILE
  std::optional<double> grain_deg;  // --grain ANGLE
};

struct WindowGlass {
  Catalog glasses;           // what the cells index: the catalogue, or one glass per palette code
  std::vector<int> glass;    // per cell, an index into glasses
  std::vector<double> grain; // per cell, degrees in [0, 180)
};

// Assigns the glass of every cell; with a catalogue rewrites the cells'
// colours and codes to their glasses'.
WindowGlass AssignGlass(const Layout& layout, CellColors& colors, const GlassOptions& options);

// A polygon's major axis, degrees in [0, 180) (0 for a polygon without
// one, such as a square).
double LongestDirection(const Polygon& poly);

// A palette of the catalogue's glasses (--palette catalog): discrete, one
// entry per glass, its code and colour.
Palette CatalogPalette(const Catalog& catalog);

}  // namespace glassgen
