// `glassgen window` options: CLI11 bindings grouped by stage, and the
// per-stage parsers (options.h).
#include "app/options.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include "app/window.h"
#include "color/palette.h"
#include "design/nudge_lattice.h"
#include "geom/outline.h"
#include "export/svg.h"
#include "util/error.h"
#include "util/format.h"
#include "util/parse.h"

namespace glassgen {

const char* const kFormats[] = {"bom", "dxf", "inc", "json", "none", "pdf", "png", "svg", nullptr};

namespace {

// ---- CLI11 bindings, one group per stage in --help.

// A text option with its value name and default shown in --help.
CLI::Option* Opt(CLI::App& cmd, const std::string& group, const char* flag, std::string& value,
                 const std::string& help, const char* type) {
  return cmd.add_option(flag, value, help)->type_name(type)->capture_default_str()->group(group);
}

void AddCoreOptions(CLI::App& cmd, RawCore& r) {
  const std::string window = "Window", run = "Output and limits", came = "Lead came";
  Opt(cmd, window, "--name", r.name, "identifier prefix and file stem (upper-case first letter)", "NAME");
  Opt(cmd, run, "--out", r.out, "output directory, created if missing", "DIR");
  Opt(cmd, window, "--outline", r.outline, "window outline: rect, arch, lancet, rose", "KIND");
  Opt(cmd, window, "--size", r.size, "window size in mm (rose: diameter W)", "WxH");
  Opt(cmd, window, "--cell", r.cell, "lattice cell size in mm, S or SxT", "S[xT]");
  Opt(cmd, window, "--jitter", r.jitter, "site jitter, 0 (square grid) to 1", "J");
  Opt(cmd, window, "--lines", r.lines, "lead lines: straight (Voronoi edges) or curved (each edge a flowing biarc)",
      "straight|curved");
  Opt(cmd, window, "--curve", r.curve, "with --lines curved: how far the lines bow, 0 (straight) to 1", "C");
  Opt(cmd, window, "--seed", r.seed, "pattern seed (sites and colours)", "N");
  Opt(cmd, window, "--origin", r.origin, "lattice index of the window's lower-left corner", "I,J");
  Opt(cmd, window, "--tolerance", r.tolerance, "largest chord error of curved outlines, mm", "MM");
  Opt(cmd, run, "--formats", r.formats, "files to write: comma list of json, png, inc, svg, dxf, pdf, bom or none", "LIST");
  cmd.add_option("--threads", r.threads, "worker threads (0: all cores); output does not depend on it")
      ->type_name("N")->capture_default_str()->group(run);
  Opt(cmd, run, "--max-cells", r.max_cells, "refuse windows with more cells than this", "N");
  Opt(cmd, run, "--max-memory", r.max_memory, "refuse windows whose cells and layout need more memory than this, MB", "MB");
  Opt(cmd, came, "--joining", r.joining,
      "lead (H came between pieces) or foil (copper foil and a solder bead; pieces cut 0.4 mm per side)", "lead|foil");
  Opt(cmd, came, "--came", r.came,
      "face width, mm: lead came (auto 6.35 = 1/4\"), with foil the solder bead (auto 3.2); 0: no lead, blended regions",
      "MM");
  Opt(cmd, came, "--heart", r.heart, "came heart (gap between pieces; with foil the border came's only), mm", "MM");
  Opt(cmd, came, "--came-depth", r.came_depth,
      "depth across the glass, mm: lead came (auto 6), with foil the solder beads front to back (auto 5.4)", "MM");
  Opt(cmd, came, "--border-came", r.border_came, "border came face width, mm", "MM");
  Opt(cmd, came, "--came-style", r.came_style, "geometry (real came), painted (lead layer only), none", "STYLE");
  cmd.add_flag("-q,--quiet", r.quiet, "no summary line")->group(run);
  cmd.add_flag("-v,--verbose", r.verbose, "progress and timings per stage")->group(run);
}

void AddColorOptions(CLI::App& cmd, RawColor& r) {
  const std::string group = "Colours";
  Opt(cmd, group, "--colors", r.colors,
      "cell colours: udn (related neighbours, uniform values), hash, image:PATH, photo (mean CIELAB of --photo)",
      "SOURCE");
  Opt(cmd, group, "--glasses", r.glasses, "with --colors photo: quantise to K glasses (k-means in CIELAB; 0: every piece its own)", "K");
  std::string names;
  for (const auto& n : PaletteNames()) names += (names.empty() ? "" : ", ") + n;
  Opt(cmd, group, "--palette", r.palette,
      "glass palette: " + names + ", or a palette file (see palette.h); default medieval; with --colors photo each "
      "piece snaps to its nearest glass",
      "NAME|FILE");
  Opt(cmd, group, "--color-seed", r.color_seed, "changes the colours only (sites stay)", "N");
  cmd.add_flag("--distinct-neighbors", r.distinct, "no two neighbouring cells share a palette entry")->group(group);
  cmd.add_option("--override", r.overrides,
                 "piece N (its pattern number) in another glass: a --palette code or #rrggbb; repeatable")
      ->type_name("N=GLASS")->group(group);
  cmd.add_option("--design", r.design_unused,
                 "the arguments and overrides a NAME.json records, then the flags given after it")
      ->type_name("NAME.json")->group(group);
}

void AddPhotoOptions(CLI::App& cmd, RawPhoto& r) {
  const std::string group = "Photo (--sites photo, --colors photo)";
  Opt(cmd, group, "--photo", r.photo, "picture to follow, any format OpenImageIO reads", "PATH");
  Opt(cmd, group, "--sites", r.sites, "grid: the jittered lattice; photo: pieces placed on --photo", "grid|photo");
  Opt(cmd, group, "--pieces", r.pieces, "with --sites photo: number of pieces (default: window area / --cell area)", "N");
  Opt(cmd, group, "--fit", r.fit, "framing: cover (crop, keep aspect), contain (pad with clear glass), stretch",
      "MODE");
  Opt(cmd, group, "--focus", r.focus, "point of the photo kept in view when cropping: X,Y in [0,1], 0,0 top-left", "X,Y");
}

void AddImageOptions(CLI::App& cmd, RawImages& r) {
  const std::string group = "Image layers (png, inc)";
  cmd.add_option("--px-per-mm", r.px_per_mm, "image-layer resolution, texels per mm (overrides --max-screen-px)")
      ->type_name("R")->group(group);
  Opt(cmd, group, "--max-screen-px", r.max_screen_px,
      "largest on-screen size of the window in pixels: maps get 2 texels per pixel over the larger side", "N");
  Opt(cmd, group, "--max-image-mb", r.max_image_mb, "refuse image layers needing more working memory than this", "MB");
  Opt(cmd, group, "--border-falloff", r.border_falloff, "lead edge blend width, mm (0: exact antialiased edge)", "MM");
  Opt(cmd, group, "--blend", r.blend, "with --came 0: colour blend width across cell edges, mm", "MM");
  Opt(cmd, group, "--glass-amount", r.amount, "glass look: most clear glass mixed into the pigment, 0 (flat) to 1", "A");
  Opt(cmd, group, "--glass-scale", r.scale, "glass look: turbulence scale, mm", "MM");
  Opt(cmd, group, "--glass-octaves", r.octaves, "glass look: turbulence octaves", "N");
  Opt(cmd, group, "--glass-clouding", r.clouding, "glass look: pull of extreme mixes toward the even mix, 0 to 1", "C");
  Opt(cmd, group, "--glass-seed", r.glass_seed, "glass look: noise seed (with --seed)", "N");
}

void AddCameOptions(CLI::App& cmd, RawCame& r) {
  cmd.add_option("--came-repr", r.repr,
                 "advanced: POV-Ray representation of the came (mesh2, meshes, prism, box); see generator/bench/came_repr.sh")
      ->type_name("REPR")
      ->capture_default_str()
      ->group("");  // hidden: for re-running the representation comparison
}

void AddGlassOptions(CLI::App& cmd, RawGlass& r) {
  const std::string group = "Glass (catalogue, grain)";
  Opt(cmd, group, "--catalog", r.catalog,
      "glass catalogue: builtin or a CSV/JSON file (docs/glass.md); every piece snaps to its nearest glass in CIELAB, "
      "--palette catalog picks from it",
      "builtin|FILE");
  Opt(cmd, group, "--grain", r.grain, "grain of every piece, degrees from +x; auto: each piece's longest direction",
      "auto|ANGLE");
}

void AddPatternOptions(CLI::App& cmd, RawPattern& r) {
  const std::string group = "Cutting patterns (svg, dxf, pdf, bom)";
  Opt(cmd, group, "--min-piece", r.min_piece, "flag cut pieces smaller than this, mm^2 (about a 14 mm square)", "MM2");
  Opt(cmd, group, "--min-width", r.min_width, "flag pieces narrower than this, mm (slivers under 1/2\" are nibbled)", "MM");
  Opt(cmd, group, "--min-angle", r.min_angle, "flag pieces with an interior angle under this, degrees (tips snap)", "DEG");
  Opt(cmd, group, "--min-inside-radius", r.min_inside_radius,
      "flag inside (concave) curves of a cut template tighter than this radius, mm (they snap or need a saw)", "MM");
  Opt(cmd, group, "--min-edge", r.min_edge, "flag lead edges shorter than this, mm (near-crossings); auto = --came, 3 if 0", "MM");
  Opt(cmd, group, "--fix-small", r.fix_small,
      "nudge: move the sites of flagged pieces the least needed until no piece is flagged (the cells stay exact "
      "Voronoi cells); merge: join pieces under --min-piece to a neighbour when the union stays convex; "
      "auto: nudge with --formats svg, dxf or pdf where the cells are large enough for the limits, else none",
      "auto|nudge|merge|none");
  cmd.add_option("--print", r.print,
                 "tile the 1:1 pattern over pages: NAME_page_NN.svg and, with pdf, NAME_pattern.pdf "
                 "(pdf without svg: the PDF only)")
      ->type_name("a4|letter")->group(group);
  Opt(cmd, group, "--dxf-version", r.dxf_version,
      "NAME.dxf as AutoCAD 2000 (LWPOLYLINE) or R12 (POLYLINE, old lasers and routers)", "2000|r12");
  Opt(cmd, group, "--dxf-layers", r.dxf_layers,
      "cut: every template on layer CUT; glass: one layer CUT_<code> per glass code", "cut|glass");
  Opt(cmd, group, "--glass-waste", r.waste, "waste factor added to glass areas in the bill of materials", "F");
  Opt(cmd, group, "--price-per-piece", r.price_per_piece, "labour per piece in the cost (with catalogue prices)", "PRICE");
  Opt(cmd, group, "--cut-spacing", r.cut_spacing, "space between templates nested on a glass sheet, mm", "MM");
}

// ---- Core options.

void CheckName(const std::string& name) {
  if (name.empty() || name.size() > 32)
    throw InputError("--name: must be 1 to 32 characters (it prefixes POV-Ray identifiers)");
  // POV-Ray's reserved words are all lower case: an upper-case first letter
  // (the include-file convention) rules every one of them out.
  if (!(name[0] >= 'A' && name[0] <= 'Z'))
    throw InputError("--name: '" + name +
                     "' must start with an upper-case letter A-Z (POV-Ray identifiers; lower-case "
                     "words can clash with reserved words)");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw InputError("--name: '" + name + "' may contain only letters, digits and '_'");
}

constexpr double kMaxMm = 1e7;  // 10 km: beyond any window

uint64_t NonNegativeInt(const char* flag, const std::string& text) {
  int64_t v = ParseInt(flag, text);
  if (v < 0) throw InputError(std::string(flag) + ": must be a non-negative integer");
  return static_cast<uint64_t>(v);
}

void ParseWindowShape(const RawCore& raw, CoreOptions& o) {
  auto kind = ParseOutlineKind(raw.outline);
  if (!kind) throw InputError("--outline: unknown outline '" + raw.outline + "' (rect, arch, lancet, rose)");
  o.outline = *kind;
  if (o.outline == OutlineKind::Rose && raw.size.find('x') == std::string::npos) {
    o.width = o.height = ParseDouble("--size", raw.size);
  } else {
    auto [w, h] = ParsePair("--size", raw.size, 'x', false);
    if (o.outline == OutlineKind::Rose && w != h)
      throw InputError("--size: a rose window is round: give one diameter D (or DxD), not '" + raw.size + "'");
    o.width = w;
    o.height = h;
  }
  CheckPositive("--size", o.width, kMaxMm);
  CheckPositive("--size", o.height, kMaxMm);
  auto [s, t] = ParsePair("--cell", raw.cell, 'x', true);
  CheckPositive("--cell", s, kMaxMm);
  CheckPositive("--cell", t, kMaxMm);
  o.cell_w = s, o.cell_h = t;
}

void ParseLattice(const RawCore& raw, CoreOptions& o) {
  o.jitter = ParseDouble("--jitter", raw.jitter);
  CheckRange("--jitter", o.jitter, 0, 1);
  if (raw.lines != "straight" && raw.lines != "curved")
    throw InputError("--lines: unknown lines '" + raw.lines + "' (straight, curved)");
  o.curved = raw.lines == "curved";
  o.curve = ParseDouble("--curve", raw.curve);
  CheckRange("--curve", o.curve, 0, 1);
  o.seed = NonNegativeInt("--seed", raw.seed);
  auto comma = raw.origin.find(',');
  if (comma == std::string::npos || raw.origin.find(',', comma + 1) != std::string::npos)
    throw InputError("--origin: '" + raw.origin + "' must look like I,J (two integers)");
  o.origin_i = ParseInt("--origin", raw.origin.substr(0, comma));
  o.origin_j = ParseInt("--origin", raw.origin.substr(comma + 1));
  const int64_t kMaxOrigin = int64_t(1) << 60;
  if (o.origin_i > kMaxOrigin || o.origin_i < -kMaxOrigin || o.origin_j > kMaxOrigin || o.origin_j < -kMaxOrigin)
    throw InputError("--origin: at most 2^60 in magnitude");
  o.tolerance = ParseDouble("--tolerance", raw.tolerance);
  CheckPositive("--tolerance", o.tolerance, kMaxMm);
  if (o.outline != OutlineKind::Rect && o.tolerance > std::min(o.width, o.height) / 20)
    throw InputError("--tolerance: " + Significant(o.tolerance, 6) + " mm is too coarse for a " +
                     Significant(std::min(o.width, o.height), 6) + " mm curved window (at most a 20th of its size)");
}

void ParseCame(const RawCore& raw, CoreOptions& core) {
  CameSpec& o = core.came;
  const auto joining = ParseJoining(raw.joining);
  if (!joining) throw InputError("--joining: unknown joining '" + raw.joining + "' (lead, foil)");
  o.joining = *joining;
  const bool foil = o.Foil();
  o.face = raw.came == "auto" ? (foil ? kSolderBeadWidth : 6.35) : ParseDouble("--came", raw.came);
  CheckRange("--came", o.face, 0, 1000);
  o.heart = ParseDouble("--heart", raw.heart);
  CheckRange("--heart", o.heart, 0, 100);
  // With foil the heart is the border came's: the bead has none.
  if (!foil && o.face > 0 && o.heart > o.face)
    throw InputError("--heart: the heart (" + raw.heart + " mm) is wider than the came face (--came " + Significant(o.face, 6) +
                     " mm)");
  o.depth = raw.came_depth == "auto" ? (foil ? kSolderBeadDepth : 6.0) : ParseDouble("--came-depth", raw.came_depth);
  CheckRange("--came-depth", o.depth, 0, 1000);
  o.border = ParseDouble("--border-came", raw.border_came);
  CheckRange("--border-came", o.border, 0, 1000);
  const auto style = ParseCameStyle(raw.came_style);
  if (!style) throw InputError("--came-style: unknown style '" + raw.came_style + "' (geometry, painted, none)");
  o.style = *style;
}

void ParseRun(const RawCore& raw, CoreOptions& o) {
  int64_t mc = ParseInt("--max-cells", raw.max_cells);
  if (mc <= 0) throw InputError("--max-cells: must be positive");
  o.max_cells = mc;
  o.max_memory_mb = ParseInt("--max-memory", raw.max_memory);
  if (o.max_memory_mb <= 0) throw InputError("--max-memory: must be a positive number of MB");
  o.threads = raw.threads;
  if (o.threads < 0 || o.threads > 256) throw InputError("--threads: must be in [0, 256]");
  o.quiet = raw.quiet, o.verbose = raw.verbose;
  o.formats.clear();
  std::stringstream ss(raw.formats);
  std::string f;
  while (std::getline(ss, f, ',')) {
    bool known = false;
    std::string list;
    for (const char* const* k = kFormats; *k; ++k) {
      known = known || f == *k;
      list += (list.empty() ? "" : ", ") + std::string(*k);
    }
    if (!known) throw InputError("--formats: unknown format '" + f + "' (" + list + ")");
    if (f != "none") o.formats.insert(f);
  }
  if (raw.formats.empty()) throw InputError("--formats: empty list");
}

void AddWindowOptions(CLI::App& cmd, RawWindowOptions& raw) {
  AddCoreOptions(cmd, raw.core);
  AddColorOptions(cmd, raw.color);
  AddImageOptions(cmd, raw.images);
  AddCameOptions(cmd, raw.came);
  AddPatternOptions(cmd, raw.pattern);
  AddGlassOptions(cmd, raw.glass);
  AddPhotoOptions(cmd, raw.photo);
}

}  // namespace

CoreOptions ParseCoreOptions(const RawCore& raw) {
  CoreOptions o;
  o.name = raw.name;
  o.out = raw.out;
  CheckName(o.name);
  ParseWindowShape(raw, o);
  ParseLattice(raw, o);
  ParseCame(raw, o);
  ParseRun(raw, o);
  return o;
}

int ThreadCount(const CoreOptions& core) {
  return core.threads > 0 ? core.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

ColorOptions ParseColorOptions(const RawColor& r, const CoreOptions& core) {
  ColorOptions o;
  if (r.colors == "udn") o.source = ColorSource::Udn;
  else if (r.colors == "hash") o.source = ColorSource::Hash;
  else if (r.colors.rfind("image:", 0) == 0 && r.colors.size() > 6) {
    o.source = ColorSource::Image;
    o.image_path = r.colors.substr(6);
  } else if (r.colors == "photo") {
    o.source = ColorSource::Photo;
  } else {
    throw InputError("--colors: unknown source '" + r.colors + "' (udn, hash, image:PATH, photo)");
  }
  o.palette_given = !r.palette.empty();
  o.palette = o.palette_given ? r.palette : "medieval";
  const uint64_t k = NonNegativeInt("--glasses", r.glasses);
  if (k > 4096) throw InputError("--glasses: at most 4096");
  o.glasses = static_cast<int>(k);
  if (o.glasses > 0 && o.source != ColorSource::Photo) throw InputError("--glasses: needs --colors photo");
  if (o.glasses > 0 && o.palette_given)
    throw InputError("--glasses: give either --glasses K (glasses from the photo) or --palette (its glasses), not both");
  o.distinct_neighbors = r.distinct;
  o.color_seed = NonNegativeInt("--color-seed", r.color_seed);
  o.seed = core.seed;
  if (o.distinct_neighbors && o.source == ColorSource::Image)
    throw InputError("--distinct-neighbors: cannot be combined with --colors image:PATH (colours come from the picture)");
  return o;
}

ImageOptions ParseImageOptions(const RawImages& r, const CoreOptions& core) {
  ImageOptions p;
  if (!r.px_per_mm.empty()) {
    p.px_per_mm = ParseDouble("--px-per-mm", r.px_per_mm);
    CheckPositive("--px-per-mm", p.px_per_mm, 1000);
  }
  int64_t msp = ParseInt("--max-screen-px", r.max_screen_px);
  if (msp <= 0 || msp > 1000000) throw InputError("--max-screen-px: must be in [1, 1000000]");
  p.max_screen_px = static_cast<int>(msp);
  p.max_image_mb = ParseDouble("--max-image-mb", r.max_image_mb);
  CheckPositive("--max-image-mb", p.max_image_mb, 1e7);
  LayerOptions& o = p.layer;
  o.came = core.came.style == CameStyle::None ? 0 : core.came.face;
  o.border_came = core.came.style == CameStyle::None ? 0 : core.came.border;
  o.border_falloff = ParseDouble("--border-falloff", r.border_falloff);
  CheckRange("--border-falloff", o.border_falloff, 0, 1000);
  o.blend = ParseDouble("--blend", r.blend);
  CheckRange("--blend", o.blend, 0, 1000);
  // auto: 0.25, or 0 when colours come from a picture (ParseWindowOptions).
  o.look.amount = r.amount == "auto" ? 0.25 : ParseDouble("--glass-amount", r.amount);
  CheckRange("--glass-amount", o.look.amount, 0, 1);
  o.look.scale = ParseDouble("--glass-scale", r.scale);
  CheckPositive("--glass-scale", o.look.scale, 1e6);
  int64_t oct = ParseInt("--glass-octaves", r.octaves);
  if (oct < 0 || oct > 12) throw InputError("--glass-octaves: must be in [0, 12]");
  o.look.octaves = static_cast<int>(oct);
  o.look.clouding = ParseDouble("--glass-clouding", r.clouding);
  CheckRange("--glass-clouding", o.look.clouding, 0, 1);
  o.look.seed = ColorKey(core.seed, NonNegativeInt("--glass-seed", r.glass_seed), 3);
  o.threads = ThreadCount(core);
  return p;
}

CameOptions ParseCameOptions(const RawCame& r, const CoreOptions& core) {
  CameOptions o;
  auto repr = ParseCameRepr(r.repr);
  if (!repr) throw InputError("--came-repr: unknown representation '" + r.repr + "' (mesh2, meshes, prism, box)");
  o.repr = *repr;
  o.spec = core.came;
  o.params = CameParams{core.came.face, core.came.border, core.came.depth};
  if (o.spec.Foil()) o.params.rounding = kSolderBeadRounding;
  return o;
}

PatternOptions ParsePatternOptions(const RawPattern& r, const CoreOptions& core) {
  PatternOptions o;
  o.cut.min_piece = ParseDouble("--min-piece", r.min_piece);
  CheckRange("--min-piece", o.cut.min_piece, 0, 1e12);
  o.cut.min_width = ParseDouble("--min-width", r.min_width);
  CheckRange("--min-width", o.cut.min_width, 0, 1e7);
  o.cut.min_angle = ParseDouble("--min-angle", r.min_angle);
  CheckRange("--min-angle", o.cut.min_angle, 0, 180);
  o.cut.min_inside_radius = ParseDouble("--min-inside-radius", r.min_inside_radius);
  CheckRange("--min-inside-radius", o.cut.min_inside_radius, 0, 1e7);
  if (r.min_edge == "auto") {
    o.cut.min_edge = core.came.face > 0 ? core.came.face : 3;
  } else {
    o.cut.min_edge = ParseDouble("--min-edge", r.min_edge);
    CheckRange("--min-edge", o.cut.min_edge, 0, 1e7);
  }
  if (r.fix_small != "auto" && r.fix_small != "nudge" && r.fix_small != "merge" && r.fix_small != "none")
    throw InputError("--fix-small: unknown mode '" + r.fix_small + "' (auto, nudge, merge, none)");
  const bool cutting = core.formats.count("svg") || core.formats.count("dxf") || core.formats.count("pdf");
  // auto: only where the cells are large enough for the limits (else nothing could clear every flag).
  const bool fits = core.cell_w * core.cell_h >= MinNudgeCellArea(o.cut, core.came.heart);
  o.nudge = r.fix_small == "nudge" || (r.fix_small == "auto" && cutting && fits);
  if (!r.print.empty() && !FindPaper(r.print)) throw InputError("--print: unknown paper '" + r.print + "' (a4, letter)");
  o.print = r.print;
  auto version = ParseDxfVersion(r.dxf_version);
  if (!version) throw InputError("--dxf-version: unknown version '" + r.dxf_version + "' (2000, r12)");
  auto layers = ParseDxfLayers(r.dxf_layers);
  if (!layers) throw InputError("--dxf-layers: unknown choice '" + r.dxf_layers + "' (cut, glass)");
  o.dxf.version = *version;
  o.dxf.layers = *layers;
  o.waste_factor = ParseDouble("--glass-waste", r.waste);
  CheckRange("--glass-waste", o.waste_factor, 0, 10);
  o.price_per_piece = ParseDouble("--price-per-piece", r.price_per_piece);
  CheckRange("--price-per-piece", o.price_per_piece, 0, 1e9);
  o.cut_spacing = ParseDouble("--cut-spacing", r.cut_spacing);
  CheckRange("--cut-spacing", o.cut_spacing, 0, 100);
  o.came = core.came;
  o.pieces.heart = core.came.heart;
  if (o.came.Foil()) o.pieces.joint_allowance = kFoilAllowance;
  o.pieces.border_came = core.came.border;
  o.pieces.merge_small = r.fix_small == "merge";
  o.pieces.min_piece = o.cut.min_piece;
  return o;
}

WindowOptions ParseWindowOptions(const RawWindowOptions& raw, const std::string& command_line) {
  WindowOptions o;
  o.core = ParseCoreOptions(raw.core);
  o.core.command_line = command_line;
  o.color = ParseColorOptions(raw.color, o.core);
  o.images = ParseImageOptions(raw.images, o.core);
  o.came = ParseCameOptions(raw.came, o.core);
  o.pattern = ParsePatternOptions(raw.pattern, o.core);
  o.photo = ParsePhotoOptions(raw.photo, o.core);
  o.glass = ParseGlassOptions(raw.glass);
  if (o.color.palette == "catalog") {
    if (!o.glass.catalog) throw InputError("--palette: catalog needs --catalog builtin|FILE");
    o.color.palette_data = CatalogPalette(*o.glass.catalog);
  }
  o.overrides = ParseOverrides(raw.color.overrides);
  // The glass look mixes clear glass in: a photo's colours would wash out.
  if (raw.images.amount == "auto" && (o.color.source == ColorSource::Photo || o.color.source == ColorSource::Image))
    o.images.layer.look.amount = 0;
  if (o.color.source == ColorSource::Photo && o.photo.path.empty())
    throw InputError("--colors: photo needs --photo PATH");
  return o;
}

GlassOptions ParseGlassOptions(const RawGlass& r) {
  GlassOptions o;
  if (!r.catalog.empty()) o.catalog = LoadCatalog("--catalog", r.catalog);
  if (r.grain != "auto") {
    const double g = ParseDouble("--grain", r.grain);
    CheckRange("--grain", g, -360, 360);
    o.grain_deg = std::fmod(g + 360, 180.0);
  }
  return o;
}

PhotoOptions ParsePhotoOptions(const RawPhoto& r, const CoreOptions& core) {
  PhotoOptions o;
  o.path = r.photo;
  if (r.sites != "grid" && r.sites != "photo") throw InputError("--sites: unknown mode '" + r.sites + "' (grid, photo)");
  o.sites = r.sites == "photo";
  if (o.sites && o.path.empty()) throw InputError("--sites: photo needs --photo PATH");
  if (!r.pieces.empty() && !o.sites) throw InputError("--pieces: needs --sites photo");
  if (!r.pieces.empty()) {
    const int64_t n = ParseInt("--pieces", r.pieces);
    if (n <= 0) throw InputError("--pieces: must be at least 1");
    o.pieces = n;
  } else {
    // The grid's piece count: window area over cell area (the outline's, for arches and roses).
    o.pieces = std::max<long long>(1, std::llround(MakeOutline(core.outline, core.width, core.height, core.tolerance).Area() /
                                                   (core.cell_w * core.cell_h)));
  }
  if (o.sites && o.pieces > core.max_cells)
    throw InputError("--pieces: " + std::to_string(o.pieces) + " pieces exceed the budget of " +
                     std::to_string(core.max_cells) + " cells (raise it with --max-cells)");
  o.framing.fit = ParseFit(r.fit);
  ParseFocus(r.focus, &o.framing.focus_x, &o.framing.focus_y);
  return o;
}

// ---- The command line: `glassgen window|verify ...`.

namespace {

// The subcommands bound to `c`'s fields; `c` must outlive the parse.
void AddCommands(CLI::App& app, CommandLine& c, CLI::App** window, CLI::App** verify) {
  app.require_subcommand(1);
  app.set_version_flag("--version", "glassgen " GLASSGEN_VERSION);
  app.footer("Exit codes: 0 success, 1 verify disagreement, 2 bad arguments or input, 3 output cannot be written, "
             "4 internal error.");
  *window = app.add_subcommand("window", "compute a window's cells and write its files");
  AddWindowOptions(**window, c.window);
  *verify = app.add_subcommand("verify", "recompute a layout's cells with CGAL and compare");
  (*verify)->add_option("layout", c.verify.layout, "layout file NAME.json")->required()->type_name("LAYOUT.json");
  (*verify)->add_option("--tol", c.verify.tol, "largest vertex deviation allowed, lattice units")
      ->type_name("X")->capture_default_str();
  (*verify)->add_option("--max-cells", c.verify.max_cells, "refuse layouts whose window has more cells than this")
      ->type_name("N")->capture_default_str();
}

}  // namespace

CommandLine ParseCommandLine(const std::vector<std::string>& args, bool quiet, std::ostream& out, std::ostream& err) {
  CommandLine c;
  CLI::App app{"glassgen " GLASSGEN_VERSION ": stained-glass patterns for POV-Ray and for cutting"};
  CLI::App *window = nullptr, *verify = nullptr;
  AddCommands(app, c, &window, &verify);
  std::vector<std::string> argv_text = {"glassgen"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  try {
    app.parse(static_cast<int>(argv_text.size()), argv.data());
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    c.exit_code = quiet ? 0 : app.exit(e, out, err);
    return c;
  } catch (const CLI::ParseError& e) {
    PrintMessage(err, e.what());
    c.exit_code = static_cast<int>(ExitCode::BadInput);
    return c;
  }
  c.kind = *verify ? CommandLine::Kind::Verify : CommandLine::Kind::Window;
  return c;
}

}  // namespace glassgen
