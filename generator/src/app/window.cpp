// `glassgen window`: checks before computing and the pipeline (window.h).
#include "app/window.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <sstream>

#include "geom/outline.h"
#include "util/error.h"
#include "util/format.h"
#include "util/output_set.h"

namespace glassgen {

void PrintMessage(std::ostream& err, const std::string& what) {
  std::string line = "glassgen: ";
  for (unsigned char c : what) {
    if (c == '\n') line += "\\n";
    else if (c < 0x20 || c == 0x7f) line += '?';
    else line += static_cast<char>(c);
  }
  line += '\n';
  err << line << std::flush;
}

std::string IdList(const std::vector<int>& ids, size_t most) {
  std::string s;
  for (size_t k = 0; k < ids.size() && k < most; ++k) s += (k ? ", " : "") + std::to_string(ids[k]);
  if (ids.size() > most) s += ", ...";
  return s;
}

namespace {

// ---- Checks before computing.

// Cells the window will have, roughly, before computing anything.
double EstimateCells(const CoreOptions& o) { return (o.width / o.cell_w + 4) * (o.height / o.cell_h + 4); }

// Peak bytes per cell, measured with /usr/bin/time -v (peak RSS over cells),
// rounded up. Grid cells (make bench, docs/benchmarks.md): 144 B at 4e6 cells with
// `--formats none`, 202 B at 1e6 with json (NAME.json is streamed to its
// file, never held whole); 250 leaves room for the other writers' buffers.
// Photo sites still go through SubdivisionBuilder's keyed corners: the
// builder's figure (0.56 GB for 1e6 cells).
double EstimateBytesPerCell(bool photo_sites) { return photo_sites ? 640.0 : 250.0; }

// Budgets are checked before anything is allocated: refusing is better than
// being killed by the OOM killer half way through.
void CheckBudgets(const CoreOptions& o, const PhotoOptions& photo) {
  const double cells = photo.sites ? static_cast<double>(photo.pieces) : EstimateCells(o);
  if (!(cells <= static_cast<double>(o.max_cells)))
    throw InputError("--size/--cell: about " + ApproxCount(cells) + " cells exceed the budget of " +
                     std::to_string(o.max_cells) + " cells (raise it with --max-cells)");
  const double mb = cells * EstimateBytesPerCell(photo.sites) / (1024.0 * 1024.0);
  if (!(mb <= static_cast<double>(o.max_memory_mb)))
    throw InputError("--size/--cell: about " + ApproxCount(cells) + " cells need about " + ApproxCount(mb) +
                     " MB, over the budget of " + std::to_string(o.max_memory_mb) +
                     " MB (raise it with --max-memory)");
}

// A came face at least as wide as a lattice cell covers every piece of a
// square grid; after computing, any piece the face covers entirely (its
// inset by half the face is empty) is refused by name.
void CheckCameFitsCells(const CoreOptions& o) {
  if (o.came.Shown() && o.came.face >= std::min(o.cell_w, o.cell_h))
    throw InputError("--came: a " + Significant(o.came.face, 6) + " mm came face is as wide as the cells (--cell " +
                     Significant(o.cell_w, 6) + "x" + Significant(o.cell_h, 6) +
                     "): every piece would vanish under the lead (lower --came or raise --cell)");
}

// --fix-small nudge on cells too small for the limits could never clear them all.
void CheckNudgeFits(const WindowOptions& o) {
  if (!o.pattern.nudge || o.photo.sites) return;
  const double need = MinNudgeCellArea(o.pattern.cut, o.core.came.heart), have = o.core.cell_w * o.core.cell_h;
  if (have < need)
    throw InputError("--fix-small: nudge needs lattice cells of at least " + ApproxCount(need) + " mm2 for --min-piece " +
                     Significant(o.pattern.cut.min_piece, 6) + " and --min-width " + Significant(o.pattern.cut.min_width, 6) +
                     " (--cell gives " + Significant(have, 6) + " mm2): raise --cell, lower the limits or use --fix-small none");
}

// --lines curved: the stages that draw it.
void CheckCurvedLines(const WindowOptions& o) {
  if (!o.core.curved) return;
  if ((o.Wants("png") || o.Wants("inc")) && !o.core.came.Shown())
    throw InputError("--lines curved: without lead (--came 0 or --came-style none) the image layers blend colours "
                     "across straight edges; curved lines need lead");
  if (o.pattern.pieces.merge_small)
    throw InputError("--fix-small merge: not with --lines curved (merging needs convex pieces; use nudge)");
}

void CheckCameDepth(const CoreOptions& o) {
  // A came of no depth would lie in the glass plane (coincident surfaces).
  if (o.came.Geometry() && !(o.came.depth > 0))
    throw InputError("--came-depth: must be positive with --came-style geometry (use --came-style painted for flat lead)");
}

// ---- Stages.

PhotoCut CutLimits(const WindowOptions& o) { return {o.pattern.cut, o.pattern.pieces}; }

// --fix-small nudge: the pieces' limits (photo layouts nudge as they are placed).
NudgeOptions LatticeNudgeOptions(const WindowOptions& w) {
  NudgeOptions no;
  no.cut = w.pattern.cut;
  no.pieces = w.pattern.pieces;
  return no;
}

// --lines curved with --fix-small nudge: the nudge left the straight pieces
// unflagged, so what the cuttability report flags now the bend made. Each
// flagged piece's vertices bow half as much, round after round, the last
// round not at all (its straight, nudged lines): a designer easing a curve.
CurveStats CurveAndFix(Layout& layout, const WindowOptions& w) {
  const CurveOptions co{w.core.curve, w.pattern.cut.min_angle, w.pattern.cut.min_inside_radius};
  CurveStats stats = CurveLayout(layout, co);
  if (!w.pattern.nudge || !layout.subdivision.curved()) return stats;
  std::vector<double> keep(layout.subdivision.vertices.size(), 1.0);
  constexpr int kFixRounds = 5;
  for (int round = 0; round < kFixRounds; ++round) {
    const PieceSet set = BuildPieces(layout, w.pattern.pieces);
    const CutReport report = CheckCuttability(set, w.pattern.cut);
    bool any = false;
    for (size_t pi = 0; pi < set.pieces.size(); ++pi) {
      if (!report.pieces[pi].flags) continue;
      any = true;
      for (int c : set.pieces[pi].cells)
        for (int k = 0; k < layout.subdivision.cell(c).size(); ++k) {
          double& share = keep[static_cast<size_t>(layout.subdivision.cell(c).vertex_id(k))];
          share = round + 1 < kFixRounds ? 0.5 * share : 0.0;
        }
    }
    if (!any) break;
    stats = CurveLayout(layout, co, keep);
    stats.fix_rounds = round + 1;
    stats.eased = static_cast<int>(std::count_if(keep.begin(), keep.end(), [](double k) { return k < 1; }));
  }
  return stats;
}

Layout ComputeWindowCells(const WindowOptions& w, WindowResults& r) {
  const CoreOptions& o = w.core;
  if (!w.photo.path.empty()) r.photo = ReadPhoto("--photo", w.photo.path);
  if (w.photo.sites) {
    const Outline outline = MakeOutline(o.outline, o.width, o.height, o.tolerance);
    PhotoOptions po = w.photo;
    po.threads = ThreadCount(o);
    r.photo_run = MakePhotoLayout(*r.photo, outline, po, CutLimits(w), o.seed);
    return std::move(r.photo_run->layout);
  }
  Outline outline = MakeOutline(o.outline, o.width, o.height, o.tolerance);
  Lattice lattice;
  lattice.cell_w = o.cell_w, lattice.cell_h = o.cell_h, lattice.jitter = o.jitter, lattice.seed = o.seed;
  lattice.origin_i = o.origin_i, lattice.origin_j = o.origin_j;
  CellOptions co;
  co.threads = ThreadCount(o);
  Layout layout = ComputeCells(outline, lattice, co);
  if (layout.subdivision.empty()) throw InputError("--size/--cell: the window has no cells");
  if (w.pattern.nudge) r.nudge = NudgeLattice(layout, w.pattern.pieces, LatticeNudgeOptions(w), co);
  if (o.curved) r.curves = CurveAndFix(layout, w);
  return layout;
}

// Whether the site lies farther than d (plus a rounding margin) from every
// edge line of its cell: then the inset by d holds a disc around the site, is
// not empty, and InsetConvex (allocations, clipping) is not needed. Almost
// every cell passes; the others take the exact inset below.
bool SiteClearOfCame(const CellView& c, double d) {
  const Vec2 s = c.site();
  const double margin = 1e-9 * (1 + d + std::fabs(s.x) + std::fabs(s.y));
  const int n = c.size();
  for (int k = 0; k < n; ++k) {
    const Vec2 a = c.vertex(k), e = c.vertex((k + 1) % n) - a;
    const double len2 = Dot(e, e);  // sqrt, not hypot (Length): the margin covers its rounding
    if (len2 == 0) continue;
    if (!(Cross(e, s - a) > (d + margin) * std::sqrt(len2))) return false;  // inward distance, CCW
  }
  return true;
}

// Interior pieces the came face covers entirely (their inset by half the
// face is empty). Border pieces are left out: the border came covers them.
std::vector<int> PiecesUnderCame(const CoreOptions& o, const Layout& layout) {
  std::vector<int> gone;
  if (!o.came.Shown()) return gone;
  for (CellView c : layout.subdivision.cells()) {
    bool border = false;
    for (int k = 0; k < c.size() && !border; ++k) border = c.across(k) == kBorder;
    if (border || SiteClearOfCame(c, o.came.face / 2)) continue;
    Polygon glass = InsetConvex(c.polygon(), o.came.face / 2);
    if (glass.size() < 3 || !(SignedArea(glass) > 0)) gone.push_back(c.id());
  }
  return gone;
}

// More than 5% of the pieces under lead is refused; fewer are kept in the
// layout, listed in NAME.json ("covered_by_came") and named in a warning.
std::vector<int> CheckPiecesUnderCame(const CoreOptions& o, const Layout& layout, std::ostream& err) {
  std::vector<int> gone = PiecesUnderCame(o, layout);
  const size_t cells = layout.subdivision.sites.size();
  if (gone.size() * 20 > cells)
    throw InputError("--came: the " + Significant(o.came.face, 6) + " mm came face covers " + std::to_string(gone.size()) +
                     " of " + std::to_string(cells) + " pieces entirely (cells " + IdList(gone, 5) +
                     "): lower --came, raise --cell or lower --jitter");
  if (!gone.empty())
    PrintMessage(err, "warning: --came: the " + Significant(o.came.face, 6) + " mm came face covers " +
                          std::to_string(gone.size()) + " piece" + (gone.size() > 1 ? "s" : "") + " entirely (cells " +
                          IdList(gone, 8) +
                          (o.formats.count("json") ? "; listed in " + o.name + ".json as covered_by_came)" : ")"));
  return gone;
}

LayerSize ImageSize(const WindowOptions& o, double width_mm, double height_mm) {
  return ChooseLayerSize(width_mm, height_mm, o.images.px_per_mm, o.images.max_screen_px, o.images.max_image_mb);
}

Layers RasterizeWindow(const WindowOptions& o, const WindowResults& r) {
  if (r.layout.subdivision.cell_count() > 65534)
    throw InputError("--formats: png: the 16-bit id layer holds at most 65534 cells (this window has " +
                     std::to_string(r.layout.subdivision.cell_count()) + "); raise --cell or drop png");
  return RasterizeLayers(r.layout, r.colors.colors, r.colors.densities, *r.image_size, o.images.layer);
}

bool WantsPattern(const WindowOptions& o) {
  return o.Wants("svg") || o.Wants("dxf") || o.Wants("bom") || o.Wants("pdf") || !o.pattern.print.empty();
}

// -v: each stage's time on stderr as it ends ("glassgen: NAME: colours 0.012 s").
class StageClock {
 public:
  StageClock(const CoreOptions& o, std::ostream& err) : o_(o), err_(err), t_(std::chrono::steady_clock::now()) {}
  void Done(const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    if (o_.verbose) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " %.3f s", std::chrono::duration<double>(now - t_).count());
      err_ << "glassgen: " << o_.name << ": " << stage << buf << "\n" << std::flush;
    }
    t_ = now;
  }

 private:
  const CoreOptions& o_;
  std::ostream& err_;
  std::chrono::steady_clock::time_point t_;
};

// Colours, then what the formats need of image layers, came and pieces.
void RunStages(const WindowOptions& o, WindowResults& r, OutputSet& files, std::ostream& out, StageClock& clock) {
  r.colors = o.color.source == ColorSource::Photo ? PhotoColors(r.layout, *r.photo, o.photo.framing, o.color)
                                                  : ComputeColors(r.layout, o.color);
  ApplyOverrides(o, r.layout, r.colors);
  clock.Done("colours");
  r.glass = AssignGlass(r.layout, r.colors, o.glass);
  clock.Done("glass");
  if (o.Wants("png") || o.Wants("inc"))
    r.image_size = ImageSize(o, r.layout.outline.width, r.layout.outline.height);
  if (o.Wants("png")) {
    WriteImageLayers(RasterizeWindow(o, r), o.core.name, files, o.images.layer.threads);
    clock.Done("image layers");
  }
  // Model only what is written: the came geometry goes into NAME.inc alone.
  if (o.came.spec.Geometry() && o.Wants("inc")) {
    if (r.layout.subdivision.curved()) {
      // Sampled as finely as the screen needs: a quarter of a screen pixel,
      // which the image layers give 2 texels (--max-screen-px, --px-per-mm).
      const double px_mm = 2 / r.image_size->px_per_mm;
      std::vector<Polygon> insets;
      r.came_layout = SampleCurves(r.layout, 0.25 * px_mm, o.came.params.face,
                                   std::max(o.came.params.border, 0.5 * o.came.params.face), &insets);
      r.came = BuildCame(*r.came_layout, o.came.params, &insets);
    } else {
      r.came = BuildCame(r.layout, o.came.params);
    }
    clock.Done("came geometry");
  }
  if (WantsPattern(o)) {
    r.pattern = BuildPattern(r.layout, r.colors.codes, r.colors.colors, o.pattern, &r.glass);
    clock.Done("pieces");
    if (!o.core.quiet)
      for (const auto& c : r.pattern->set.changes) out << "glassgen: " << o.core.name << ": --fix-small: " << c << "\n";
  }
}

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void CheckWindow(const WindowOptions& o) {
  CheckBudgets(o.core, o.photo);
  CheckCameFitsCells(o.core);
  if (!o.photo.path.empty()) CheckPhotoFile("--photo", o.photo.path);
  if (o.photo.sites)
    CheckPhotoPieces(MakeOutline(o.core.outline, o.core.width, o.core.height, o.core.tolerance), o.photo.pieces,
                     CutLimits(o));
  CheckColorInputs(o.color);
  if (o.Wants("png")) (void)ImageSize(o, o.core.width, o.core.height);
  CheckCameDepth(o.core);
  CheckCurvedLines(o);
  CheckNudgeFits(o);
  (void)MakeOutline(o.core.outline, o.core.width, o.core.height, o.core.tolerance);
}

void RunWindow(const WindowOptions& o, std::ostream& out, std::ostream& err, FileBytes* memory) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckWindow(o);
  // Outputs are staged before any computing so an unwritable --out fails fast.
  std::unique_ptr<OutputSet> files;
  if (!o.core.formats.empty()) files = memory ? std::make_unique<OutputSet>(memory) : std::make_unique<OutputSet>(o.core.out);
  StageClock clock(o.core, err);
  WindowResults r;
  r.layout = ComputeWindowCells(o, r);
  r.under_came = CheckPiecesUnderCame(o.core, r.layout, err);
  const double cells_s = SecondsSince(t0);
  clock.Done("cells");
  // --formats none computes the cells only (benchmarks): no stage runs.
  if (files) {
    RunStages(o, r, *files, out, clock);
    WriteWindowFiles(o, r, *files);
    files->Commit();
    clock.Done("files");
  }
  if (o.core.quiet) return;
  std::string extra;
  for (const auto& s : WindowSummary(o, r)) extra += ", " + s;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%zu cells (%.3f s cells, %.3f s total)", r.layout.subdivision.sites.size(), cells_s,
                SecondsSince(t0));
  out << "glassgen: " << o.core.name << ": " << buf << extra << "\n" << std::flush;
}

}  // namespace glassgen
