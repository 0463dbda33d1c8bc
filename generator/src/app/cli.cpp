// `glassgen window` and `glassgen verify`: the command line, parsed once per
// call into options owned by the call, and the exit codes (README: Exit codes).
#include "app/cli.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/overrides.h"
#include "app/window.h"
#include "cells/verify.h"
#include "layout_json/layout_json.h"
#include "util/error.h"
#include "util/format.h"
#include "util/parse.h"

namespace glassgen {
namespace {

// The command line for file headers, as a shell would take it back. Options
// that cannot change any output (--threads, -q, -v) are left out so files are
// byte-identical whatever they are, and control characters are escaped so
// the line stays one comment line in NAME.inc (a CR would end a POV-Ray
// comment and let SDL in).
std::string JoinCommandLine(const std::vector<std::string>& args) {
  std::string s = "glassgen";
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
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

int RunVerify(const RawVerify& v, std::ostream& out, std::ostream& err) {
  double tol = ParseDouble("--tol", v.tol);
  if (!(tol >= 0)) throw InputError("--tol: must be non-negative");
  auto t0 = std::chrono::steady_clock::now();
  int64_t max_cells = ParseInt("--max-cells", v.max_cells);
  if (max_cells <= 0) throw InputError("--max-cells: must be positive");
  Layout layout = ReadLayoutJson(v.layout);
  // Every cell of the window is recomputed: check the budget first.
  const bool sites = !layout.sites.empty();
  const double cells = sites ? static_cast<double>(layout.sites.size())
                             : (layout.outline.width / layout.lattice.cell_w + 4) * (layout.outline.height / layout.lattice.cell_h + 4);
  if (!(cells <= static_cast<double>(max_cells)))
    throw InputError(v.layout + ": its window has about " + ApproxCount(cells) + " cells, over the budget of " +
                     std::to_string(max_cells) + " cells (raise it with --max-cells)");
  VerifyReport r = VerifyLayout(layout, tol);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%zu cells compared, %zu missing, %zu neighbour-set mismatches, "
                "%zu vertex-count mismatches, max vertex deviation %.3g %s (tol %.3g), "
                "max cell area error %.3g, area sum relative error %.3g (%.2f s)",
                r.cells_compared, r.missing_cells, r.neighbor_mismatches, r.vertex_count_mismatches, r.max_vertex_dev,
                sites ? "site spacings" : "lattice units", tol, r.max_area_error, r.area_sum_rel_error, secs);
  std::string curved;
  if (layout.subdivision.curved()) {
    char cbuf[400];
    std::snprintf(cbuf, sizeof cbuf,
                  "; %zu curves: %zu crossings, %zu rings not simple, %zu out of band (largest %.3g of the chord, "
                  "band %.3g), curved area sum relative error %.3g",
                  r.curves, r.crossings, r.rings_not_simple, r.out_of_band, r.max_band, kCurveBand,
                  r.curved_area_rel_error);
    curved = cbuf;
  }
  out << "verify " << v.layout << ": " << buf << curved << "\n" << std::flush;
  if (!r.CurvesOk()) {
    PrintMessage(err, "verify: " + v.layout + ": not a valid curved subdivision: " + r.first_problem);
    return static_cast<int>(ExitCode::VerifyMismatch);
  }
  if (!r.Ok(tol)) {
    PrintMessage(err, "verify: " + v.layout + ": disagrees with " + (sites ? "half-plane clipping: " : "CGAL: ") +
                          r.first_problem);
    return static_cast<int>(ExitCode::VerifyMismatch);
  }
  return 0;
}

void CheckVerifyArgs(const RawVerify& v) {
  double tol = ParseDouble("--tol", v.tol);
  if (!(tol >= 0)) throw InputError("--tol: must be non-negative");
  if (ParseInt("--max-cells", v.max_cells) <= 0) throw InputError("--max-cells: must be positive");
}

// After parsing: runs the command, or with `dry_run` makes every check made
// before computing and stops.
int Execute(const CommandLine& c, const std::vector<std::string>& args, bool dry_run, WindowOptions* parsed,
            FileBytes* memory, std::ostream& out, std::ostream& err) {
  if (c.kind == CommandLine::Kind::Verify) {
    if (dry_run) {
      CheckVerifyArgs(c.verify);
      return 0;
    }
    return RunVerify(c.verify, out, err);
  }
  WindowOptions o = ParseWindowOptions(c.window, JoinCommandLine(args));
  o.args = DesignArgs(args);
  if (!dry_run) {
    RunWindow(o, out, err, memory);
    return 0;
  }
  CheckWindow(o);
  if (parsed) *parsed = o;
  return 0;
}

int RunCommandImpl(const std::vector<std::string>& given, bool dry_run, WindowOptions* parsed, FileBytes* memory,
                   std::ostream& out, std::ostream& err) {
  if (!given.empty() && (given[0].empty() || given[0][0] != '-') && given[0] != "window" && given[0] != "verify") {
    PrintMessage(err, "unknown command '" + given[0] + "' (window, verify, studio; see glassgen --help)");
    return static_cast<int>(ExitCode::BadInput);
  }
  std::vector<std::string> args;
  try {
    args = !given.empty() && given[0] == "window" ? ExpandDesign(given) : given;
  } catch (const InputError& e) {
    PrintMessage(err, e.what());
    return static_cast<int>(ExitCode::BadInput);
  }
  const CommandLine c = ParseCommandLine(args, dry_run, out, err);
  if (c.kind == CommandLine::Kind::Done) return c.exit_code;
  try {
    return Execute(c, args, dry_run, parsed, memory, out, err);
  } catch (const InputError& e) {
    PrintMessage(err, e.what());
    return static_cast<int>(ExitCode::BadInput);
  } catch (const OutputError& e) {
    PrintMessage(err, e.what());
    return static_cast<int>(ExitCode::OutputFailed);
  } catch (const std::bad_alloc&) {
    PrintMessage(err, "out of memory (lower --size, raise --cell or lower the image resolution)");
    return static_cast<int>(ExitCode::BadInput);
  } catch (const std::exception& e) {
    // A bug, not bad input; the stack has unwound, so temp files are gone.
    PrintMessage(err, std::string("internal error: ") + e.what());
    return static_cast<int>(ExitCode::Internal);
  }
}

}  // namespace

int RunCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, FileBytes* memory) {
  return RunCommandImpl(args, false, nullptr, memory, out, err);
}

int Main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return RunCommand(args, std::cout, std::cerr);
}

namespace detail {
int DryRun(const std::vector<std::string>& args, std::string* messages, WindowOptions* parsed) {
  std::ostringstream sink;
  const int code = RunCommandImpl(args, true, parsed, nullptr, sink, sink);
  if (messages) *messages += sink.str();
  return code;
}
}  // namespace detail

}  // namespace glassgen
