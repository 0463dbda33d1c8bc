// Pipeline stage 40, cutting patterns: formats svg (NAME.svg), dxf (NAME.dxf)
// and bom (NAME_bom.csv, also written with svg); --print adds tiled pages
// NAME_page_NN.svg. Adds "bom" and "cuttability" to NAME.json and per cell
// "piece" (number), "cut" (template polygon, on the piece's first cell) and
// "cut_flags".
#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "pattern/bom.h"
#include "pattern/cuttability.h"
#include "pattern/dxf.h"
#include "pattern/svg.h"
#include "pattern/pieces.h"
#include "app/pipeline.h"
#include "util/error.h"
#include "util/json_writer.h"
#include "util/parse.h"

namespace glassgen {
namespace {

struct PatternArgs {
  std::string min_piece = "200", min_width = "12", min_angle = "30", min_edge = "auto";
  std::string fix_small = "none", print, waste = "0.25";
  std::string dxf_version = "2000", dxf_layers = "cut";
  // Parsed in Check.
  CutOptions cut;
  bool merge = false;
  double waste_factor = 0.25;
  DxfOptions dxf;
};
PatternArgs& Args() {
  static PatternArgs a;
  return a;
}

void AddOptions(CLI::App& app) {
  PatternArgs& a = Args();
  app.add_option("--min-piece", a.min_piece, "flag cut pieces smaller than this, mm^2 (about a 14 mm square)")
      ->type_name("MM2")->capture_default_str();
  app.add_option("--min-width", a.min_width, "flag pieces narrower than this, mm (slivers under 1/2\" are nibbled)")
      ->type_name("MM")->capture_default_str();
  app.add_option("--min-angle", a.min_angle, "flag pieces with an interior angle under this, degrees (tips snap)")
      ->type_name("DEG")->capture_default_str();
  app.add_option("--min-edge", a.min_edge, "flag lead edges shorter than this, mm (near-crossings); auto = --came, 3 if 0")
      ->type_name("MM")->capture_default_str();
  app.add_option("--fix-small", a.fix_small, "merge: join pieces under --min-piece to a neighbour when the union stays convex")
      ->type_name("merge|none")->capture_default_str();
  app.add_option("--print", a.print, "also write the 1:1 pattern tiled over pages NAME_page_NN.svg")
      ->type_name("a4|letter");
  app.add_option("--dxf-version", a.dxf_version, "NAME.dxf as AutoCAD 2000 (LWPOLYLINE) or R12 (POLYLINE, old lasers and routers)")
      ->type_name("2000|r12")->capture_default_str();
  app.add_option("--dxf-layers", a.dxf_layers, "cut: every template on layer CUT; glass: one layer CUT_<code> per glass code")
      ->type_name("cut|glass")->capture_default_str();
  app.add_option("--glass-waste", a.waste, "waste factor added to glass areas in the bill of materials")
      ->type_name("F")->capture_default_str();
}

void Check(const CoreOptions& core) {
  PatternArgs& a = Args();
  a.cut.min_piece = ParseDouble("--min-piece", a.min_piece);
  CheckRange("--min-piece", a.cut.min_piece, 0, 1e12);
  a.cut.min_width = ParseDouble("--min-width", a.min_width);
  CheckRange("--min-width", a.cut.min_width, 0, 1e7);
  a.cut.min_angle = ParseDouble("--min-angle", a.min_angle);
  CheckRange("--min-angle", a.cut.min_angle, 0, 180);
  if (a.min_edge == "auto") {
    a.cut.min_edge = core.came > 0 ? core.came : 3;
  } else {
    a.cut.min_edge = ParseDouble("--min-edge", a.min_edge);
    CheckRange("--min-edge", a.cut.min_edge, 0, 1e7);
  }
  if (a.fix_small != "merge" && a.fix_small != "none")
    throw InputError("--fix-small: unknown mode '" + a.fix_small + "' (merge, none)");
  a.merge = a.fix_small == "merge";
  if (!a.print.empty() && !FindPaper(a.print))
    throw InputError("--print: unknown paper '" + a.print + "' (a4, letter)");
  auto version = ParseDxfVersion(a.dxf_version);
  if (!version) throw InputError("--dxf-version: unknown version '" + a.dxf_version + "' (2000, r12)");
  auto layers = ParseDxfLayers(a.dxf_layers);
  if (!layers) throw InputError("--dxf-layers: unknown choice '" + a.dxf_layers + "' (cut, glass)");
  a.dxf.version = *version;
  a.dxf.layers = *layers;
  a.waste_factor = ParseDouble("--glass-waste", a.waste);
  CheckRange("--glass-waste", a.waste_factor, 0, 10);
}

void Run(RunContext& ctx) {
  const PatternArgs& a = Args();
  const bool svg = ctx.WantsFormat("svg"), dxf = ctx.WantsFormat("dxf"), bom_csv = ctx.WantsFormat("bom");
  const bool print = !a.print.empty();
  if (!ctx.out || !(svg || dxf || bom_csv || print)) return;
  const CoreOptions& core = ctx.core;
  PieceOptions po;
  po.heart = core.heart;
  po.border_came = core.border_came;
  po.merge_small = a.merge;
  po.min_piece = a.cut.min_piece;
  auto set = std::make_shared<PieceSet>(BuildPieces(ctx.layout, po));
  auto report = std::make_shared<CutReport>(CheckCuttability(*set, a.cut));
  // Colour per piece from its first cell; grey "G" without the colour stage.
  std::vector<std::string> codes(set->pieces.size(), "G");
  std::vector<uint32_t> colors(set->pieces.size(), 0x808080u);
  for (size_t pi = 0; pi < set->pieces.size(); ++pi) {
    size_t c = static_cast<size_t>(set->pieces[pi].cells[0]);
    if (c < ctx.color_codes.size() && !ctx.color_codes[c].empty()) codes[pi] = ctx.color_codes[c];
    if (c < ctx.colors.size()) colors[pi] = ctx.colors[c];
  }
  auto bom = std::make_shared<Bom>(ComputeBom(ctx.layout, *set, codes, colors, core.came, core.border_came,
                                              a.waste_factor));
  PatternDoc doc;
  doc.layout = &ctx.layout;
  doc.set = set.get();
  doc.report = report.get();
  doc.bom = bom.get();
  doc.codes = codes;
  doc.colors = colors;
  doc.name = core.name;
  doc.heart = core.heart;
  doc.border_came = core.border_came;
  const std::string& n = core.name;
  if (svg) ctx.out->WriteFile(n + ".svg", PatternSvg(doc));
  if (svg || bom_csv) ctx.out->WriteFile(n + "_bom.csv", BomToCsv(*bom));
  if (dxf) {
    DxfOptions dxf_options = a.dxf;
    dxf_options.codes = codes;
    // Not the command line: it names --out, and the bytes must not depend on where they go.
    dxf_options.title = "glassgen " GLASSGEN_VERSION ": " + n + " cutting templates, millimetres";
    ctx.out->WriteFile(n + ".dxf", PatternDxf(*set, dxf_options));
  }
  int page_count = 0;
  if (print) {
    auto pages = PrintPages(doc, *FindPaper(a.print));
    page_count = static_cast<int>(pages.size());
    for (size_t k = 0; k < pages.size(); ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "_page_%02zu.svg", k + 1);
      ctx.out->WriteFile(n + buf, pages[k]);
    }
  }
  // NAME.json: bom, cuttability, per-cell piece data.
  ctx.json.top_level.push_back({"bom", BomToJson(*bom)});
  {
    JsonWriter w;
    w.Raw("{").Key("min_piece_mm2", false).Number(a.cut.min_piece).Key("min_width_mm").Number(a.cut.min_width);
    w.Key("min_angle_deg").Number(a.cut.min_angle).Key("min_edge_mm").Number(a.cut.min_edge);
    w.Key("small").Int(report->small).Key("narrow").Int(report->narrow).Key("acute").Int(report->acute);
    w.Key("short_edges").Int(static_cast<int64_t>(report->short_edges.size()));
    w.Key("hinges").Int(static_cast<int64_t>(report->hinges.size()));
    w.Key("neighbor_steps").Int(set->neighbor_steps).Key("steps").Int(static_cast<int64_t>(set->order.size()) - 1);
    w.Key("changes").Raw("[");
    for (size_t k = 0; k < set->changes.size(); ++k) {
      if (k) w.Raw(", ");
      w.String(set->changes[k]);
    }
    w.Raw("]}");
    ctx.json.top_level.push_back({"cuttability", w.str()});
  }
  auto previous = ctx.json.per_cell;
  ctx.json.per_cell = [previous, set, report](int id, JsonWriter& w) {
    if (previous) previous(id, w);
    const int pi = set->piece_of_cell[static_cast<size_t>(id)];
    const Piece& p = set->pieces[static_cast<size_t>(pi)];
    w.Key("piece").Int(p.number);
    if (p.cells[0] == id) {
      w.Key("cut").Raw("[");
      for (size_t k = 0; k < p.cut.size(); ++k) {
        if (k) w.Raw(", ");
        w.Point(p.cut[k].x, p.cut[k].y);
      }
      w.Raw("]");
    }
    w.Key("cut_flags").String(CutFlagNames(report->pieces[static_cast<size_t>(pi)].flags));
  };
  char buf[160];
  const int steps = std::max<int>(1, static_cast<int>(set->order.size()) - 1);
  std::snprintf(buf, sizeof buf, "%zu pieces (%zu cells all under lead; %.0f%% of numbering steps to a neighbour)",
                set->order.size(), set->pieces.size() - set->order.size(),
                set->order.size() > 1 ? 100.0 * set->neighbor_steps / steps : 100.0);
  ctx.summary.push_back(buf);
  ctx.summary.push_back(report->Summary());
  if (!set->changes.empty()) ctx.summary.push_back("--fix-small merged " + std::to_string(set->changes.size()) + " pieces");
  if (page_count) ctx.summary.push_back(std::to_string(page_count) + " " + a.print + " pages");
  if (!core.quiet)
    for (const auto& c : set->changes) std::printf("glassgen: %s: --fix-small: %s\n", n.c_str(), c.c_str());
}

}  // namespace

GLASSGEN_REGISTER_STAGE(Stage{"patterns", 40, AddOptions, Check, Run, {"svg", "dxf", "bom"}});

}  // namespace glassgen
