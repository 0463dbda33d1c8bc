// `glassgen window` and `glassgen verify`: option parsing, the pipeline
// run, the summary line and exit codes (README: Exit codes).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include "cells/cells.h"
#include "app/cli.h"
#include "layout/layout_json.h"
#include "app/pipeline.h"
#include "util/error.h"
#include "util/parse.h"
#include "cells/verify.h"

namespace glassgen {

namespace {
std::vector<Stage>& Registry() {
  static std::vector<Stage> stages;
  return stages;
}
}  // namespace

bool RegisterStage(Stage stage) {
  auto& r = Registry();
  r.push_back(std::move(stage));
  std::stable_sort(r.begin(), r.end(), [](const Stage& a, const Stage& b) { return a.order < b.order; });
  return true;
}
const std::vector<Stage>& Stages() { return Registry(); }

namespace {

const char* kReserved[] = {
    // POV-Ray 3.7 reserved words that a generated identifier could collide with
    // are all lower case; identifiers must start with an upper-case letter
    // (the include-file convention), which rules every one of them out.
    nullptr};

void CheckName(const std::string& name) {
  if (name.empty() || name.size() > 32)
    throw InputError("--name: must be 1 to 32 characters (it prefixes POV-Ray identifiers)");
  if (!(name[0] >= 'A' && name[0] <= 'Z'))
    throw InputError("--name: '" + name +
                     "' must start with an upper-case letter A-Z (POV-Ray identifiers; lower-case "
                     "words can clash with reserved words)");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw InputError("--name: '" + name + "' may contain only letters, digits and '_'");
  (void)kReserved;
}

// When set (DryRun), messages go here instead of stderr.
thread_local std::string* g_capture = nullptr;

// One line on stderr whatever the user typed: control characters in echoed
// values are escaped.
void PrintError(const std::string& what) {
  std::string line = "glassgen: ";
  for (unsigned char c : what) {
    if (c == '\n') line += "\\n";
    else if (c < 0x20 || c == 0x7f) line += '?';
    else line += static_cast<char>(c);
  }
  line += '\n';
  if (g_capture) *g_capture += line;
  else std::fputs(line.c_str(), stderr);
}

std::string Approx2(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The command line for file headers, as a shell would take it back. Options
// that cannot change any output (--threads, -q, -v) are left out so files are
// byte-identical whatever they are, and control characters are escaped so
// the line stays one comment line in NAME.inc (a CR would end a POV-Ray
// comment and let SDL in).
std::string JoinCommandLine(int argc, char** argv) {
  std::string s = "glassgen";
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    if (a == "--threads") {
      ++k;
      continue;
    }
    if (a.rfind("--threads=", 0) == 0 || a == "-q" || a == "--quiet" || a == "-v" || a == "--verbose") continue;
    s += ' ';
    bool plain = !a.empty() && a.find_first_of(" \t\n'\"\\$`*?;&|<>()#") == std::string::npos;
    for (unsigned char c : a)
      if (c < 0x20 || c >= 0x7f) plain = false;
    if (plain) {
      s += a;
      continue;
    }
    s += "$'";  // ANSI-C quoting: every byte printable
    for (unsigned char c : a) {
      if (c == '\'' || c == '\\') {
        s += '\\';
        s += static_cast<char>(c);
      } else if (c < 0x20 || c >= 0x7f) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", c);
        s += buf;
      } else {
        s += static_cast<char>(c);
      }
    }
    s += '\'';
  }
  return s;
}

// Cells the window will have, roughly, before computing anything.
double EstimateCells(const CoreOptions& o) {
  return (o.width / o.cell_w + 4) * (o.height / o.cell_h + 4);
}

// Peak bytes per cell, measured (1M cells: 0.56 GB without the JSON text,
// 1.12 GB with it), rounded up.
double EstimateBytesPerCell(const CoreOptions& o) { return 640.0 + (o.formats.count("json") ? 640.0 : 0.0); }

std::string Approx(double v) {
  char buf[64];
  if (v < 1e15) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Budgets are checked before anything is allocated: refusing is better than
// being killed by the OOM killer half way through.
void CheckBudgets(const CoreOptions& o, long long max_memory_mb) {
  const double cells = EstimateCells(o);
  if (!(cells <= static_cast<double>(o.max_cells)))
    throw InputError("--size/--cell: about " + Approx(cells) + " cells exceed the budget of " +
                     std::to_string(o.max_cells) + " cells (raise it with --max-cells)");
  const double mb = cells * EstimateBytesPerCell(o) / (1024.0 * 1024.0);
  if (!(mb <= static_cast<double>(max_memory_mb)))
    throw InputError("--size/--cell: about " + Approx(cells) + " cells need about " + Approx(mb) +
                     " MB, over the budget of " + std::to_string(max_memory_mb) +
                     " MB (raise it with --max-memory)");
}

// A came face at least as wide as a lattice cell covers every piece of a
// square grid; after computing, any piece the face covers entirely (its
// inset by half the face is empty) is refused by name.
void CheckCameFitsCells(const CoreOptions& o) {
  if (o.came > 0 && o.came_style != "none" && o.came >= std::min(o.cell_w, o.cell_h))
    throw InputError("--came: a " + Approx2(o.came) + " mm came face is as wide as the cells (--cell " +
                     Approx2(o.cell_w) + "x" + Approx2(o.cell_h) +
                     "): every piece would vanish under the lead (lower --came or raise --cell)");
}

// Interior pieces the came face covers entirely (their inset by half the
// face is empty). Border pieces are left out: the border came covers them.
std::vector<int> PiecesUnderCame(const CoreOptions& o, const Layout& layout) {
  std::vector<int> gone;
  if (!(o.came > 0) || o.came_style == "none") return gone;
  for (CellView c : layout.subdivision.cells()) {
    bool border = false;
    for (int k = 0; k < c.size(); ++k) border = border || c.across(k) == kBorder;
    if (border) continue;
    Polygon glass = InsetConvex(c.polygon(), o.came / 2);
    if (glass.size() < 3 || !(SignedArea(glass) > 0)) gone.push_back(c.id());
  }
  return gone;
}

std::string IdList(const std::vector<int>& ids, size_t most) {
  std::string s;
  for (size_t k = 0; k < ids.size() && k < most; ++k) s += (k ? ", " : "") + std::to_string(ids[k]);
  if (ids.size() > most) s += ", ...";
  return s;
}

// More than 5% of the pieces under lead is refused; fewer are kept in the
// layout, listed in NAME.json ("covered_by_came") and named in a warning.
void CheckPiecesUnderCame(const CoreOptions& o, const Layout& layout, const std::vector<int>& gone) {
  const size_t cells = static_cast<size_t>(layout.subdivision.cell_count());
  if (gone.size() * 20 <= cells) return;
  throw InputError("--came: the " + Approx2(o.came) + " mm came face covers " + std::to_string(gone.size()) +
                   " of " + std::to_string(cells) + " pieces entirely (cells " + IdList(gone, 5) +
                   "): lower --came, raise --cell or lower --jitter");
}

// Raw string values of the core options, validated after parsing.
struct RawCore {
  std::string outline = "rect", size = "600x900", cell = "50", jitter = "1", seed = "1", origin = "0,0",
              tolerance = "0.1", formats = "json", came = "6.35", heart = "1.6", came_depth = "6",
              border_came = "12.7", max_cells = "20000000", max_memory = "8192";
  long long max_memory_mb = 8192;  // parsed --max-memory
};

void FinishCore(RawCore& raw, CoreOptions& o) {
  CheckName(o.name);
  auto kind = ParseOutlineKind(raw.outline);
  if (!kind) throw InputError("--outline: unknown outline '" + raw.outline + "' (rect, arch, lancet, rose)");
  o.outline = *kind;
  const double kMaxMm = 1e7;  // 10 km: beyond any window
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
  o.jitter = ParseDouble("--jitter", raw.jitter);
  CheckRange("--jitter", o.jitter, 0, 1);
  int64_t seed = ParseInt("--seed", raw.seed);
  if (seed < 0) throw InputError("--seed: must be a non-negative integer");
  o.seed = static_cast<uint64_t>(seed);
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
    throw InputError("--tolerance: " + Approx2(o.tolerance) + " mm is too coarse for a " +
                     Approx2(std::min(o.width, o.height)) + " mm curved window (at most a 20th of its size)");
  o.came = ParseDouble("--came", raw.came);
  CheckRange("--came", o.came, 0, 1000);
  o.heart = ParseDouble("--heart", raw.heart);
  CheckRange("--heart", o.heart, 0, 100);
  if (o.came > 0 && o.heart > o.came) throw InputError("--heart: the heart (" + raw.heart + " mm) is wider than the came face (--came " + raw.came + " mm)");
  o.came_depth = ParseDouble("--came-depth", raw.came_depth);
  CheckRange("--came-depth", o.came_depth, 0, 1000);
  o.border_came = ParseDouble("--border-came", raw.border_came);
  CheckRange("--border-came", o.border_came, 0, 1000);
  if (o.came_style != "geometry" && o.came_style != "painted" && o.came_style != "none")
    throw InputError("--came-style: unknown style '" + o.came_style + "' (geometry, painted, none)");
  int64_t mc = ParseInt("--max-cells", raw.max_cells);
  if (mc <= 0) throw InputError("--max-cells: must be positive");
  o.max_cells = mc;
  raw.max_memory_mb = ParseInt("--max-memory", raw.max_memory);
  if (raw.max_memory_mb <= 0) throw InputError("--max-memory: must be a positive number of MB");
  if (o.threads < 0 || o.threads > 256) throw InputError("--threads: must be in [0, 256]");
  // Formats.
  std::set<std::string> known = {"json", "none"};
  for (const Stage& st : Stages())
    for (const auto& f : st.formats) known.insert(f);
  o.formats.clear();
  std::stringstream ss(raw.formats);
  std::string f;
  while (std::getline(ss, f, ',')) {
    if (!known.count(f)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--formats: unknown format '" + f + "' (" + list + ")");
    }
    if (f != "none") o.formats.insert(f);
  }
  if (raw.formats.empty()) throw InputError("--formats: empty list");
}

struct VerifyArgs {
  std::string layout;
  std::string tol = "1e-9";
  std::string max_cells = "20000000";
};

int RunVerify(const VerifyArgs& v) {
  double tol = ParseDouble("--tol", v.tol);
  if (!(tol >= 0)) throw InputError("--tol: must be non-negative");
  auto t0 = std::chrono::steady_clock::now();
  int64_t max_cells = ParseInt("--max-cells", v.max_cells);
  if (max_cells <= 0) throw InputError("--max-cells: must be positive");
  Layout layout = ReadLayoutJson(v.layout);
  // CGAL recomputes every cell of the window: check the budget first.
  const double cells = (layout.outline.width / layout.lattice.cell_w + 4) * (layout.outline.height / layout.lattice.cell_h + 4);
  if (!(cells <= static_cast<double>(max_cells)))
    throw InputError(v.layout + ": its window has about " + Approx(cells) + " cells, over the budget of " +
                     std::to_string(max_cells) + " cells (raise it with --max-cells)");
  VerifyReport r = VerifyLayout(layout, tol);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("verify %s: %zu cells compared, %zu missing, %zu neighbour-set mismatches, "
              "%zu vertex-count mismatches, max vertex deviation %.3g lattice units (tol %.3g), "
              "max cell area error %.3g, area sum relative error %.3g (%.2f s)\n",
              v.layout.c_str(), r.cells_compared, r.missing_cells, r.neighbor_mismatches,
              r.vertex_count_mismatches, r.max_vertex_dev, tol, r.max_area_error, r.area_sum_rel_error, secs);
  if (!r.Ok(tol)) {
    PrintError("verify: " + v.layout + ": disagrees with CGAL: " + r.first_problem);
    return static_cast<int>(ExitCode::VerifyMismatch);
  }
  return 0;
}

int RunWindow(CoreOptions& o, long long max_memory_mb) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckBudgets(o, max_memory_mb);
  CheckCameFitsCells(o);
  for (const Stage& st : Stages())
    if (st.check) st.check(o);
  Outline outline = MakeOutline(o.outline, o.width, o.height, o.tolerance);
  Lattice lattice;
  lattice.cell_w = o.cell_w, lattice.cell_h = o.cell_h, lattice.jitter = o.jitter, lattice.seed = o.seed;
  lattice.origin_i = o.origin_i, lattice.origin_j = o.origin_j;
  CellOptions co;
  co.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Outputs are staged before any computing so an unwritable --out fails fast.
  std::unique_ptr<OutputSet> out;
  if (!o.formats.empty()) out = std::make_unique<OutputSet>(o.out);
  Layout layout = ComputeCells(outline, lattice, co);
  if (layout.subdivision.empty()) throw InputError("--size/--cell: the window has no cells");
  const std::vector<int> under_came = PiecesUnderCame(o, layout);
  CheckPiecesUnderCame(o, layout, under_came);
  const auto t_cells = std::chrono::steady_clock::now();
  RunContext ctx{o, layout, out.get(), {}, {}, {}, {}, {}, {}, {}};
  if (!under_came.empty()) {
    std::string ids = "[" + IdList(under_came, under_came.size()) + "]";
    ctx.json.top_level.push_back({"covered_by_came", ids});
    PrintError("warning: --came: the " + Approx2(o.came) + " mm came face covers " +
               std::to_string(under_came.size()) + " piece" + (under_came.size() > 1 ? "s" : "") +
               " entirely (cells " + IdList(under_came, 8) +
               (o.formats.count("json") ? "; listed in " + o.name + ".json as covered_by_came)" : ")"));
  }
  for (const Stage& st : Stages()) {
    // --formats none computes the cells only (benchmarks): no stage runs.
    if (!st.run || o.formats.empty()) continue;
    st.run(ctx);
  }
  if (out) out->Commit();
  const auto t1 = std::chrono::steady_clock::now();
  if (!o.quiet) {
    std::string extra;
    for (const auto& s : ctx.summary) extra += ", " + s;
    std::printf("glassgen: %s: %zu cells (%.3f s cells, %.3f s total)%s\n", o.name.c_str(), static_cast<size_t>(layout.subdivision.cell_count()),
                std::chrono::duration<double>(t_cells - t0).count(), std::chrono::duration<double>(t1 - t0).count(),
                extra.c_str());
  }
  return 0;
}

}  // namespace

namespace {

// The command; with `dry_run` it parses and checks everything that is
// checked before computing (budgets, stage checks, the outline) and stops.
int RunCommand(int argc, char** argv, bool dry_run, CoreOptions* parsed) {
  CLI::App app{"glassgen " GLASSGEN_VERSION ": stained-glass patterns for POV-Ray and for cutting"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "glassgen " GLASSGEN_VERSION);
  app.footer("Exit codes: 0 success, 1 verify disagreement, 2 bad arguments or input, 3 output cannot be written, "
             "4 internal error.");

  CoreOptions o;
  RawCore raw;
  o.command_line = JoinCommandLine(argc, argv);
  CLI::App* win = app.add_subcommand("window", "compute a window's cells and write its files");
  win->add_option("--name", o.name, "identifier prefix and file stem (upper-case first letter)")->type_name("NAME")->capture_default_str();
  win->add_option("--out", o.out, "output directory, created if missing")->type_name("DIR")->capture_default_str();
  win->add_option("--outline", raw.outline, "window outline: rect, arch, lancet, rose")->type_name("KIND")->capture_default_str();
  win->add_option("--size", raw.size, "window size in mm (rose: diameter W)")->type_name("WxH")->capture_default_str();
  win->add_option("--cell", raw.cell, "lattice cell size in mm, S or SxT")->type_name("S[xT]")->capture_default_str();
  win->add_option("--jitter", raw.jitter, "site jitter, 0 (square grid) to 1")->type_name("J")->capture_default_str();
  win->add_option("--seed", raw.seed, "pattern seed (sites and colours)")->type_name("N")->capture_default_str();
  win->add_option("--origin", raw.origin, "lattice index of the window's lower-left corner")->type_name("I,J")->capture_default_str();
  win->add_option("--tolerance", raw.tolerance, "largest chord error of curved outlines, mm")->type_name("MM")->capture_default_str();
  win->add_option("--formats", raw.formats, "files to write: comma list of json, png, inc, svg, dxf, ... or none")->type_name("LIST")->capture_default_str();
  win->add_option("--threads", o.threads, "worker threads (0: all cores); output does not depend on it")->type_name("N")->capture_default_str();
  win->add_option("--max-cells", raw.max_cells, "refuse windows with more cells than this")->type_name("N")->capture_default_str();
  win->add_option("--max-memory", raw.max_memory, "refuse windows whose cells and layout need more memory than this, MB")->type_name("MB")->capture_default_str();
  win->add_option("--came", raw.came, "lead came face width, mm (0: no lead, blended regions)")->type_name("MM")->capture_default_str();
  win->add_option("--heart", raw.heart, "came heart (gap between pieces), mm")->type_name("MM")->capture_default_str();
  win->add_option("--came-depth", raw.came_depth, "came depth (thickness across the glass), mm")->type_name("MM")->capture_default_str();
  win->add_option("--border-came", raw.border_came, "border came face width, mm")->type_name("MM")->capture_default_str();
  win->add_option("--came-style", o.came_style, "geometry (real came), painted (lead layer only), none")->type_name("STYLE")->capture_default_str();
  win->add_flag("-q,--quiet", o.quiet, "no summary line");
  win->add_flag("-v,--verbose", o.verbose, "progress and timings per stage");
  for (const Stage& st : Stages())
    if (st.add_options) st.add_options(*win);

  VerifyArgs va;
  CLI::App* ver = app.add_subcommand("verify", "recompute a layout's cells with CGAL and compare");
  ver->add_option("layout", va.layout, "layout file NAME.json")->required()->type_name("LAYOUT.json");
  ver->add_option("--tol", va.tol, "largest vertex deviation allowed, lattice units")->type_name("X")->capture_default_str();
  ver->add_option("--max-cells", va.max_cells, "refuse layouts whose window has more cells than this")->type_name("N")->capture_default_str();

  if (argc >= 2 && argv[1][0] != '-' && std::string(argv[1]) != "window" && std::string(argv[1]) != "verify") {
    PrintError(std::string("unknown command '") + argv[1] + "' (window, verify; see glassgen --help)");
    return static_cast<int>(ExitCode::BadInput);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return dry_run ? 0 : app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return dry_run ? 0 : app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return dry_run ? 0 : app.exit(e);
  } catch (const CLI::ParseError& e) {
    PrintError(e.what());
    return static_cast<int>(ExitCode::BadInput);
  }
  try {
    if (*ver) {
      if (!dry_run) return RunVerify(va);
      double tol = ParseDouble("--tol", va.tol);
      if (!(tol >= 0)) throw InputError("--tol: must be non-negative");
      if (ParseInt("--max-cells", va.max_cells) <= 0) throw InputError("--max-cells: must be positive");
      return 0;
    }
    FinishCore(raw, o);
    if (!dry_run) return RunWindow(o, raw.max_memory_mb);
    CheckBudgets(o, raw.max_memory_mb);
    CheckCameFitsCells(o);
    for (const Stage& st : Stages())
      if (st.check) st.check(o);
    (void)MakeOutline(o.outline, o.width, o.height, o.tolerance);
    if (parsed) *parsed = o;
    return 0;
  } catch (const InputError& e) {
    PrintError(e.what());
    return static_cast<int>(ExitCode::BadInput);
  } catch (const OutputError& e) {
    PrintError(e.what());
    return static_cast<int>(ExitCode::OutputFailed);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "glassgen: out of memory (lower --size, raise --cell or lower the image resolution)\n");
    return static_cast<int>(ExitCode::BadInput);
  } catch (const std::exception& e) {
    // A bug, not bad input; the stack has unwound, so temp files are gone.
    PrintError(std::string("internal error: ") + e.what());
    return static_cast<int>(ExitCode::Internal);
  }
}

}  // namespace

int Main(int argc, char** argv) { return RunCommand(argc, argv, false, nullptr); }

namespace detail {
int DryRun(const std::vector<std::string>& args, std::string* messages, CoreOptions* parsed) {
  std::vector<std::string> copy = {"glassgen"};
  copy.insert(copy.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::string sink;
  g_capture = messages ? messages : &sink;
  int code = RunCommand(static_cast<int>(copy.size()), argv.data(), true, parsed);
  g_capture = nullptr;
  return code;
}
}  // namespace detail

}  // namespace glassgen
