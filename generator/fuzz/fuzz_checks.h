// What the fuzz targets check, shared with tests/fuzz_regression_test.cpp so
// every corpus and regression input also runs in the ordinary test suite.
// Each Check* takes raw bytes and returns "" when every invariant holds,
// otherwise what broke. Bad input is fine (an InputError with a one-line
// message); crashes, other exceptions and broken invariants are not.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "cells/cells.h"
#include "app/cli.h"
#include "layout_json/layout_json.h"
#include "geom/outline.h"
#include "color/palette.h"
#include "util/error.h"
#include "cells/verify.h"

namespace glassgen {
namespace fuzz {
namespace detail {

// Little-endian reader that yields zeros past the end.
struct Bytes {
  const uint8_t* p;
  size_t n, at = 0;
  uint64_t U(int bytes) {
    uint64_t v = 0;
    for (int k = 0; k < bytes; ++k) v |= uint64_t(at < n ? p[at++] : 0) << (8 * k);
    return v;
  }
  double Unit() { return static_cast<double>(U(2)) / 65535.0; }  // [0, 1]
};

inline bool OneLine(const std::string& m) {
  return !m.empty() && m.back() == '\n' && std::count(m.begin(), m.end(), '\n') == 1 && m.rfind("glassgen: ", 0) == 0;
}

}  // namespace detail

// ---- Options: NUL-separated arguments (without the program name).
// False when the arguments name files the option target leaves alone.
inline bool OptionArgs(const uint8_t* data, size_t size, std::vector<std::string>& args) {
  args.assign(1, "");
  for (size_t k = 0; k < size && args.size() <= 32; ++k) {
    if (data[k] == 0) args.emplace_back();
    else if (args.back().size() < 256) args.back() += static_cast<char>(data[k]);
  }
  // Options that read files could block on devices; the file readers have
  // their own targets.
  for (const auto& a : args)
    if (a.find("image:") != std::string::npos || a.find("/dev") != std::string::npos ||
        a.find("/proc") != std::string::npos || a.find("/sys") != std::string::npos)
      return false;
  return true;
}

// What accepted options must satisfy ("" when they do).
inline std::string CheckParsedOptions(const CoreOptions& o) {
  if (!(o.width > 0 && o.width <= 1e7 && o.height > 0 && o.height <= 1e7)) return "accepted a bad --size";
  if (!(o.cell_w > 0 && o.cell_w <= 1e7 && o.cell_h > 0 && o.cell_h <= 1e7)) return "accepted a bad --cell";
  if (!(o.jitter >= 0 && o.jitter <= 1)) return "accepted a bad --jitter";
  if (!(o.tolerance > 0)) return "accepted a bad --tolerance";
  const CameSpec& came = o.came;
  if (!(came.face >= 0 && came.heart >= 0 && came.depth >= 0 && came.border >= 0)) return "accepted a bad came size";
  if (came.Shown() && !(came.face < std::min(o.cell_w, o.cell_h))) return "accepted a came wider than the cells";
  if ((o.width / o.cell_w + 4) * (o.height / o.cell_h + 4) > static_cast<double>(o.max_cells))
    return "accepted a window over the cell budget";
  if (o.name.empty() || !(o.name[0] >= 'A' && o.name[0] <= 'Z')) return "accepted a bad --name";
  for (char c : o.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return "accepted --name with '" + std::string(1, c) + "'";
  return "";
}

inline std::string CheckOptions(const uint8_t* data, size_t size) {
  std::vector<std::string> args;
  if (!OptionArgs(data, size, args)) return "";
  std::string messages;
  WindowOptions parsed;
  int code;
  try {
    code = glassgen::detail::DryRun(args, &messages, &parsed);
  } catch (const std::exception& e) {
    return std::string("exception escaped DryRun: ") + e.what();
  }
  if (code == 2) return detail::OneLine(messages) ? "" : "exit 2 without exactly one 'glassgen: ' line: " + messages;
  if (code != 0) return "exit code " + std::to_string(code) + ": " + messages;
  if (!messages.empty()) return "exit 0 with messages: " + messages;
  return CheckParsedOptions(parsed.core);
}

// ---- Palette files.
// What a parsed palette must satisfy ("" when it does).
inline std::string CheckPaletteInvariants(const Palette& p) {
  if (p.entries.empty() || p.entries.size() > 4096) return "entry count out of range";
  if (!(p.vary >= 0 && p.vary <= 1)) return "vary out of range";
  for (const auto& e : p.entries) {
    if (e.code.empty() || e.code.size() > 8) return "bad code length";
    if (!(e.density >= 0 && e.density <= 1)) return "density out of range";
    if (e.srgb > 0xffffffu) return "colour out of range";
  }
  for (double v : {0.0, 0.1, 0.25, 0.5, 0.75, 0.999999}) {
    PaletteColor c = PaletteLookup(p, v);
    if (c.entry < 0 || c.entry >= static_cast<int>(p.entries.size())) return "lookup entry out of range";
    if (!(c.density >= 0 && c.density <= 1)) return "lookup density out of range";
    if (c.srgb > 0xffffffu) return "lookup colour out of range";
  }
  return "";
}

inline std::string CheckPalette(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  Palette p;
  try {
    p = ParsePalette(text, "fuzz.pal");
  } catch (const InputError& e) {
    std::string m = std::string("glassgen: ") + e.what() + "\n";
    if (std::string(e.what()).rfind("fuzz.pal", 0) != 0) return std::string("error does not name the file: ") + e.what();
    return "";
  } catch (const std::exception& e) {
    return std::string("non-InputError exception: ") + e.what();
  }
  return CheckPaletteInvariants(p);
}

// ---- Layout JSON as `glassgen verify` reads it.
inline std::string CheckLayout(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  Layout layout;
  try {
    layout = ParseLayoutJson(text, "fuzz.json");
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind("fuzz.json", 0) != 0) return std::string("error does not name the file: ") + e.what();
    return "";
  } catch (const std::exception& e) {
    return std::string("non-InputError exception: ") + e.what();
  }
  // Written back and read again, it is the same layout.
  try {
    Layout again = ParseLayoutJson(LayoutToJson(layout), "again.json");
    if (again.subdivision.sites.size() != layout.subdivision.sites.size()) return "round trip changed the cell count";
  } catch (const std::exception& e) {
    return std::string("a layout read from JSON does not read back: ") + e.what();
  }
  // verify on small windows must not crash (the budget guards large ones).
  const double est = (layout.outline.width / layout.lattice.cell_w + 4) * (layout.outline.height / layout.lattice.cell_h + 4);
  size_t verts = layout.outline.polygon.size();
  verts += layout.subdivision.ring.size();
  if (est <= 400 && layout.subdivision.sites.size() <= 400 && verts <= 4000) {
    try {
      (void)VerifyLayout(layout, 1e-9);
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      return std::string("VerifyLayout threw: ") + e.what();
    }
  }
  return "";
}

// What the cells of any window must satisfy ("" when they do): they tile
// the outline, each convex and counter-clockwise with its site inside it,
// neighbours symmetric and sorted. `where` prefixes what broke.
inline std::string CheckCellInvariants(const Layout& layout, const std::string& where) {
  if (layout.subdivision.empty()) return where + "no cells";
  const Lattice& l = layout.lattice;
  Polygon win;
  for (Vec2 v : layout.outline.polygon) win.push_back(l.FromMm(v));
  double sum = 0;
  const int n = static_cast<int>(layout.subdivision.sites.size());
  for (int id = 0; id < n; ++id) {
    const CellView c = layout.subdivision.cell(static_cast<int>(id));
    const std::string cid = where + "cell " + std::to_string(id) + ": ";
    sum += c.area();
    if (c.polygon().size() < 3) return cid + "fewer than 3 vertices";
    if (c.Across().size() != c.polygon().size()) return cid + "edge_neighbors and polygon differ in size";
    Polygon lat;
    for (Vec2 v : c.polygon()) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) return cid + "non-finite vertex";
      lat.push_back(l.FromMm(v));
    }
    if (!IsConvexCcw(lat, 1e-9)) return cid + "not convex and counter-clockwise";
    for (size_t k = 0; k < lat.size(); ++k)
      if (lat[k] == lat[(k + 1) % lat.size()]) return cid + "repeated vertex";
    for (Vec2 v : lat)
      if (!ContainsConvex(win, v, 1e-7)) return cid + "vertex outside the window";
    const std::vector<int> nbs = c.Neighbors();
    if (!std::is_sorted(nbs.begin(), nbs.end())) return cid + "neighbours not sorted";
    for (int k : nbs) {
      if (k < 0 || k >= n || k == id) return cid + "bad neighbour id " + std::to_string(k);
      const auto& nn = layout.subdivision.cell(static_cast<int>(k)).Neighbors();
      if (!std::binary_search(nn.begin(), nn.end(), id)) return cid + "asymmetric neighbour " + std::to_string(k);
    }
    for (int k : c.Across())
      if (k != kBorder && !std::binary_search(nbs.begin(), nbs.end(), k))
        return cid + "edge neighbour " + std::to_string(k) + " not in neighbours";
    Vec2 site = l.FromMm(c.site());
    if (ContainsConvex(win, site, -1e-9) && !ContainsConvex(lat, site, 1e-9)) return cid + "site outside its cell";
  }
  if (!(std::fabs(sum / layout.outline.Area() - 1.0) <= 1e-9))
    return where + "cell areas sum to " + std::to_string(sum / layout.outline.Area()) + " of the window";
  return "";
}

// ---- Cells: random outlines, sizes, jitters, origins, seeds; the cells'
// invariants (they tile the outline, neighbours are symmetric, ...).
inline std::string CheckCells(const uint8_t* data, size_t size) {
  detail::Bytes b{data, size};
  const OutlineKind kinds[] = {OutlineKind::Rect, OutlineKind::Arch, OutlineKind::Lancet, OutlineKind::Rose};
  OutlineKind kind = kinds[b.U(1) % 4];
  double w = std::pow(10.0, b.Unit() * 7 - 3);          // 1e-3 .. 1e4 mm
  double h = w * std::pow(10.0, b.Unit() * 4 - 1);      // aspect 0.1 .. 1000
  if (kind == OutlineKind::Rose) h = w;
  if (kind == OutlineKind::Arch) h = std::max(h, w / 2 * 1.0000001);
  if (kind == OutlineKind::Lancet) h = std::max(h, w * 0.8660254037844387 * 1.0000001);
  Lattice l;
  l.cell_w = std::max(w, h) * std::pow(10.0, -b.Unit() * 2);  // a cell or up to 100 across
  l.cell_h = l.cell_w * std::pow(10.0, b.Unit() * 2 - 1);
  const int jmode = static_cast<int>(b.U(1) % 4);
  l.jitter = jmode == 0 ? 0.0 : jmode == 1 ? 1.0 : b.Unit();
  l.seed = b.U(8);
  const int64_t lim = int64_t(1) << 60;
  l.origin_i = static_cast<int64_t>(b.U(8) % (2 * static_cast<uint64_t>(lim) + 1)) - lim;
  l.origin_j = static_cast<int64_t>(b.U(8) % (2 * static_cast<uint64_t>(lim) + 1)) - lim;
  if (b.U(1) & 1) l.origin_i %= 1000, l.origin_j %= 1000;  // small origins too
  const bool two_threads = b.U(1) & 1;
  if ((w / l.cell_w + 4) * (h / l.cell_h + 4) > 1500) return "";
  Outline outline;
  try {
    outline = MakeOutline(kind, w, h, std::min(w, h) * 1e-3);
  } catch (const InputError&) {
    return "";
  }
  Layout layout = ComputeCells(outline, l, CellOptions{1});
  char ctx[256];
  std::snprintf(ctx, sizeof ctx, "[%s %.17gx%.17g cell %.17gx%.17g jitter %.17g seed %llu origin %lld,%lld] ",
                ToString(kind).c_str(), w, h, l.cell_w, l.cell_h, l.jitter, static_cast<unsigned long long>(l.seed),
                static_cast<long long>(l.origin_i), static_cast<long long>(l.origin_j));
  const std::string where = ctx;
  if (std::string broken = CheckCellInvariants(layout, where); !broken.empty()) return broken;
  const int n = static_cast<int>(layout.subdivision.sites.size());
  if (two_threads) {
    Layout again = ComputeCells(outline, l, CellOptions{2});
    if (again.subdivision.sites.size() != layout.subdivision.sites.size()) return where + "threads 2 gives another cell count";
    for (int id = 0; id < n; ++id) {
      const CellView a = layout.subdivision.cell(static_cast<int>(id)); const CellView c = again.subdivision.cell(static_cast<int>(id));
      if (a.Neighbors() != c.Neighbors() || a.Across() != c.Across() || a.polygon().size() != c.polygon().size())
        return where + "threads 2 differs at cell " + std::to_string(id);
      for (size_t k = 0; k < a.polygon().size(); ++k)
        if (!(a.polygon()[k] == c.polygon()[k])) return where + "threads 2 moves a vertex of cell " + std::to_string(id);
    }
  }
  return "";
}

}  // namespace fuzz
}  // namespace glassgen
