// The options of one `glassgen window` run, parsed once (app/cli.cpp) into a
// WindowOptions owned by the call: no option state outlives the run.
//
// On the command line every option is first bound as text (RawWindowOptions)
// so that its value can be checked with a message naming the flag; the
// Parse* functions below turn the text into each stage's own options struct
// and throw InputError("--flag: why") on bad values. Checks that need more
// than the text (files, budgets, the outline) are CheckWindow (window.h).
#pragma once
#include <cstdint>
#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include "app/overrides.h"
#include "came/came.h"
#include "color/colors.h"
#include "geom/outline.h"
#include "export/stage.h"
#include "glass/glass.h"
#include "photo/photo.h"
#include "raster/layers.h"


namespace glassgen {

// Options every stage may read: the window, the run, and the came that
// image layers, came geometry and cutting patterns share.
struct CoreOptions {
  std::string name = "Window";
  std::string out = ".";
  OutlineKind outline = OutlineKind::Rect;
  double width = 600, height = 900;  // mm; rose: width only
  double tolerance = 0.1;            // mm chord error of curves
  double cell_w = 50, cell_h = 50;   // mm
  double jitter = 1;
  bool curved = false;               // --lines curved: lead lines bent into biarcs (curves/lead_curves.h)
  double curve = 0.8;                // --curve, 0..1
  uint64_t seed = 1;
  int64_t origin_i = 0, origin_j = 0;
  std::set<std::string> formats = {"json"};
  int threads = 0;                    // 0: all cores
  long long max_cells = 20000000;     // budget, --max-cells
  long long max_memory_mb = 8192;     // budget, --max-memory
  bool quiet = false, verbose = false;
  // The came, shared by image layers, came geometry and cutting patterns.
  CameSpec came;
  std::string command_line;  // for file headers
};

struct WindowOptions {
  CoreOptions core;
  ColorOptions color;
  ImageOptions images;
  CameOptions came;
  PatternOptions pattern;
  PhotoOptions photo;
  GlassOptions glass;
  std::vector<GlassOverride> overrides;  // --override, sorted by piece
  std::vector<std::string> args;         // the window's arguments as NAME.json records them (DesignArgs)
  bool Wants(const std::string& format) const { return core.formats.count(format) > 0; }
};

// Every value of --formats ("none": cells only, no stage runs).
extern const char* const kFormats[];

// ---- The command line's text, bound by AddWindowOptions.
struct RawCore {
  std::string name = "Window", out = ".", came_style = "geometry", joining = "lead";
  // came and came_depth "auto": the lead came's or the solder bead's (--joining).
  std::string outline = "rect", size = "600x900", cell = "50", jitter = "1", seed = "1", origin = "0,0",
              tolerance = "0.1", formats = "json", lines = "straight", curve = "0.8", came = "auto", heart = "1.6", came_depth = "auto",
              border_came = "12.7", max_cells = "20000000", max_memory = "8192";
  int threads = 0;
  bool quiet = false, verbose = false;
};
struct RawColor {
  std::string colors = "udn", palette, color_seed = "0", glasses = "0";  // palette "": medieval
  bool distinct = false;
  std::vector<std::string> overrides;  // --override N=GLASS
  std::string design_unused;           // --design: expanded before parsing (ExpandDesign)
};
struct RawImages {
  std::string px_per_mm, max_screen_px = "1024", max_image_mb = "1024", border_falloff = "0", blend = "10";
  std::string amount = "auto", scale = "30", octaves = "4", clouding = "0.5", glass_seed = "0";
};
struct RawCame {
  std::string repr = "mesh2";
};
struct RawPattern {
  std::string min_piece = "200", min_width = "12", min_angle = "30", min_edge = "auto", min_inside_radius = "15";
  std::string fix_small = "auto", print, waste = "0.25", price_per_piece = "0", cut_spacing = "3";
  std::string dxf_version = "2000", dxf_layers = "cut";
};
struct RawPhoto {
  std::string photo, sites = "grid", pieces, fit = "cover", focus = "0.5,0.5";
};
struct RawGlass {
  std::string catalog, grain = "auto";
};
struct RawWindowOptions {
  RawCore core;
  RawGlass glass;
  RawColor color;
  RawImages images;
  RawCame came;
  RawPattern pattern;
  RawPhoto photo;
};

// `glassgen verify`'s text.
struct RawVerify {
  std::string layout;
  std::string tol = "1e-9";
  std::string max_cells = "20000000";
};

// The command line split into its command and that command's text. CLI11
// lives behind this call only (one translation unit pays for its templates).
struct CommandLine {
  enum class Kind { Window, Verify, Done } kind = Kind::Done;
  int exit_code = 0;  // Done: 0 after --help/--version, 2 (bad input) after a parse error
  RawWindowOptions window;
  RawVerify verify;
};

// Parses `args` (without the program name). Help and version text go to
// `out` unless `quiet`; a parse error is one line on `err`.
CommandLine ParseCommandLine(const std::vector<std::string>& args, bool quiet, std::ostream& out, std::ostream& err);

// The parsed options; `command_line` goes into file headers.
WindowOptions ParseWindowOptions(const RawWindowOptions& raw, const std::string& command_line);

// Per stage: text to options, throwing InputError naming the flag.
CoreOptions ParseCoreOptions(const RawCore& raw);
ColorOptions ParseColorOptions(const RawColor& raw, const CoreOptions& core);
ImageOptions ParseImageOptions(const RawImages& raw, const CoreOptions& core);
CameOptions ParseCameOptions(const RawCame& raw, const CoreOptions& core);
PatternOptions ParsePatternOptions(const RawPattern& raw, const CoreOptions& core);
PhotoOptions ParsePhotoOptions(const RawPhoto& raw, const CoreOptions& core);
// --catalog (read here: its errors name the file and line) and --grain.
GlassOptions ParseGlassOptions(const RawGlass& raw);

// Worker threads for --threads N (0: every core).
int ThreadCount(const CoreOptions& core);

}  // namespace glassgen
