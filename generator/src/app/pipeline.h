// The `glassgen window` pipeline: cells, then stages that each own some
// options and outputs (colours, image layers, came, cutting patterns, the
// POV-Ray include, the layout JSON). Stages register themselves with
// GLASSGEN_REGISTER_STAGE in their own .cpp and run in ascending `order`.
//
//   order  10 colours   20 image layers   30 came geometry
//          40 patterns (svg, dxf, bom)    90 include (NAME.inc)   95 json
#pragma once
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "cells/cells.h"
#include "layout/layout_json.h"
#include "geom/outline.h"
#include "util/output_set.h"

namespace CLI { class App; }

namespace glassgen {

// Options every stage may read (the core issue's CLI contract plus the lead
// dimensions that image layers, came geometry and cutting patterns share).
struct CoreOptions {
  std::string name = "Window";
  std::string out = ".";
  OutlineKind outline = OutlineKind::Rect;
  double width = 600, height = 900;  // mm; rose: width only
  double tolerance = 0.1;            // mm chord error of curves
  double cell_w = 50, cell_h = 50;   // mm
  double jitter = 1;
  uint64_t seed = 1;
  int64_t origin_i = 0, origin_j = 0;
  std::set<std::string> formats = {"json"};
  int threads = 0;                    // 0: all cores
  long long max_cells = 20000000;     // budget, --max-cells
  bool quiet = false, verbose = false;
  // Lead came, shared by image layers, came geometry and cutting patterns.
  double came = 6.35;        // face width, mm (0: no lead)
  double heart = 1.6;        // heart (gap between pieces), mm
  double came_depth = 6.0;   // overall came depth, mm
  double border_came = 12.7; // border came face width, mm
  std::string came_style = "geometry";  // geometry | painted | none
  std::string command_line;  // for file headers
};

// Where a window's outputs go, and what stages hand to later stages.
struct RunContext {
  const CoreOptions& core;
  Layout& layout;
  OutputSet* out;  // null with --formats none
  LayoutJsonExtras json;
  // Per cell, set by the colour stage.
  std::vector<double> values;      // in [0, 1)
  std::vector<uint32_t> colors;    // sRGB 0xRRGGBB
  std::vector<std::string> color_codes;  // palette code per cell (e.g. "R1"), may be empty
  // Sections of NAME.inc, assembled by the include stage in `order`.
  struct IncSection { int order; std::string title; std::string text; };
  std::vector<IncSection> inc_sections;
  // Pieces of the final summary line ("1234 cells", "png 512x768", ...).
  std::vector<std::string> summary;
  // Pigment density per cell (1 full pigment, 0 clear glass), set by the colour stage; may be empty.
  std::vector<double> densities;
  bool WantsFormat(const std::string& f) const { return core.formats.count(f) > 0; }
};

struct Stage {
  const char* name;
  int order;
  // Adds the stage's options to `glassgen window`; validation of their
  // values goes in `check` (throw InputError naming the flag).
  std::function<void(CLI::App&)> add_options;
  std::function<void(const CoreOptions&)> check;
  std::function<void(RunContext&)> run;
  // Formats (for --formats) this stage writes, e.g. {"png"}.
  std::vector<std::string> formats;
};

bool RegisterStage(Stage stage);
const std::vector<Stage>& Stages();  // sorted by order

#define GLASSGEN_CONCAT_(a, b) a##b
#define GLASSGEN_CONCAT(a, b) GLASSGEN_CONCAT_(a, b)
#define GLASSGEN_REGISTER_STAGE(...) \
  static const bool GLASSGEN_CONCAT(glassgen_stage_, __LINE__) = ::glassgen::RegisterStage(__VA_ARGS__)

// The command line: parses argv, runs, prints, returns the exit code.
int Main(int argc, char** argv);

}  // namespace glassgen
