// `glassgen window`: the pipeline over one WindowOptions, in the order the
// data needs:
//
//   cells -> colours -> glass -> image layers, came geometry, pieces -> files
//
// Each stage is a plain call with typed inputs and outputs (WindowResults);
// each file is written by a function of those results (window_writers.cpp).
// Files are staged in an OutputSet and appear only when the whole run has
// succeeded.
#pragma once
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "app/options.h"
#include "came/came.h"
#include "cells/cells.h"
#include "color/colors.h"
#include "curves/lead_curves.h"
#include "design/nudge_lattice.h"
#include "export/stage.h"
#include "glass/glass.h"
#include "photo/photo.h"
#include "export/inc_writer.h"
#include "raster/layers.h"
#include "util/json_writer.h"
#include "util/output_set.h"

namespace glassgen {

// What the stages made, in data order.
struct WindowResults {
  Layout layout;
  std::optional<LatticeNudge> nudge;    // --fix-small nudge on a lattice: what moved
  std::optional<CurveStats> curves;     // --lines curved
  std::vector<int> under_came;          // interior pieces the came face covers entirely
  CellColors colors;
  WindowGlass glass;                    // each cell's glass and grain
  std::optional<LayerSize> image_size;  // with png or inc (NAME.inc's texture needs it)
  std::optional<CameGeometry> came;     // with inc and --came-style geometry
  std::optional<Layout> came_layout;    // --lines curved: the curves sampled for the came (its cells and vertices)
  std::optional<Pattern> pattern;       // with svg, dxf, bom or --print
  int pages = 0;                        // --print pages written
  std::optional<Photo> photo;           // --photo, read once for sites and colours
  std::optional<PhotoLayout> photo_run; // --sites photo: placement figures (its layout moved to `layout`)
};

// Every check made before computing: budgets, the came against the cells,
// the stages' inputs (palette, picture header, image-layer size, came depth)
// and the outline. Throws InputError naming the flag.
void CheckWindow(const WindowOptions& o);

// Computes what --formats needs and writes it into --out, or with `memory`
// into that map by file name (--out is not touched). Warnings go to `err`,
// the --fix-small report and the summary line to `out`. Throws InputError
// (bad input, nothing written) or OutputError.
void RunWindow(const WindowOptions& o, std::ostream& out, std::ostream& err, FileBytes* memory = nullptr);

// ---- Writers (window_writers.cpp), functions of the results.
void WriteWindowJson(const WindowOptions& o, const WindowResults& r, JsonWriter& w);  // NAME.json
std::vector<IncSection> WindowIncSections(const WindowOptions& o, const WindowResults& r);  // NAME.inc
// Stages NAME.inc, NAME.json and the pattern's files (the PNGs are written
// as soon as they are made: they are the largest result).
void WriteWindowFiles(const WindowOptions& o, WindowResults& r, OutputSet& files);
// The final line's pieces after the cell count ("png 512x768", "came ...").
std::vector<std::string> WindowSummary(const WindowOptions& o, const WindowResults& r);

// "glassgen: <what>\n" on `err` as one line whatever the user typed:
// control characters in echoed values are escaped.
void PrintMessage(std::ostream& err, const std::string& what);

// "1, 2, 3, ..." of the first `most` ids.
std::string IdList(const std::vector<int>& ids, size_t most);

}  // namespace glassgen
