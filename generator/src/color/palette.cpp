// Named glass palettes and the palette file reader (format in palette.h).
#include "color/palette.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

#include "util/error.h"

namespace glassgen {
namespace detail {

// Built-in palettes in the file format, so the reader is exercised by them.
struct Named { const char* name; const char* text; };
const Named kNamed[] = {
    {"medieval",
     "glassgen-palette 1\nmode bands\nvary 0.35\n"
     "R1 #9b111e 1.0 ruby\nB1 #0f3a9e 1.0 cobalt\nA1 #d98a0b 1.0 amber\n"
     "G1 #0b7a3b 1.0 emerald\nV1 #5b2a86 1.0 violet\nC1 #e9eee6 0.25 clear\n"},
    {"cathedral",
     "glassgen-palette 1\nmode bands\nvary 0.3\n"
     "R2 #b3202a 1.0 red\nO2 #e0701a 1.0 orange\nY2 #f0c419 1.0 yellow\nG2 #3d8c40 1.0 green\n"
     "T2 #1f8a8a 1.0 teal\nB2 #2456b8 1.0 blue\nP2 #7b3fa0 1.0 purple\nW2 #f2efe4 0.3 seedy-clear\n"},
    {"pastel",
     "glassgen-palette 1\nmode bands\nvary 0.2\n"
     "P3 #f4b6c2 0.8 rose\nL3 #c9b6f4 0.8 lavender\nS3 #b6e3f4 0.8 sky\nM3 #b9f4c8 0.8 mint\n"
     "Y3 #f7efb0 0.8 butter\nC3 #f4d3b6 0.8 apricot\n"},
    {"spectrum",
     "glassgen-palette 1\nmode smooth\n"
     "S1 #d01c1c 1 red\nS2 #e8a01c 1 orange\nS3 #e8e01c 1 yellow\nS4 #2cb82c 1 green\n"
     "S5 #1c6ee8 1 blue\nS6 #7a1ce8 1 violet\n"},
    {"grey",
     "glassgen-palette 1\nmode smooth\nK0 #000000 1 black\nK9 #ffffff 1 white\n"},
};

std::string Trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace detail

double SrgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double LinearToSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
uint32_t PackSrgb(double r, double g, double b) {
  auto q = [](double c) { return static_cast<uint32_t>(std::lround(LinearToSrgb(c) * 255.0)); };
  return q(r) << 16 | q(g) << 8 | q(b);
}
void UnpackLinear(uint32_t srgb, double rgb[3]) {
  for (int k = 0; k < 3; ++k) rgb[k] = SrgbToLinear(((srgb >> (16 - 8 * k)) & 255) / 255.0);
}
std::string HexColor(uint32_t srgb) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%06x", srgb & 0xffffffu);
  return buf;
}

std::vector<std::string> PaletteNames() {
  std::vector<std::string> n;
  for (const auto& p : detail::kNamed) n.push_back(p.name);
  return n;
}

namespace {

bool IsHex(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }

// The line without its comment. A '#' that starts a colour (after a code and
// a blank) is not a comment.
std::string StripComment(const std::string& line) {
  for (size_t k = 0; k < line.size(); ++k) {
    if (line[k] != '#') continue;
    const bool colour = k > 0 && (line[k - 1] == ' ' || line[k - 1] == '\t') && k + 7 <= line.size() &&
                        std::all_of(line.begin() + k + 1, line.begin() + k + 7, IsHex);
    if (!colour) return line.substr(0, k);
  }
  return line;
}

using Fail = std::function<void(const std::string&)>;

// CODE #rrggbb [DENSITY] [name], after the code `w` was read from `ls`.
PaletteEntry ParseEntry(const std::string& w, std::istringstream& ls, const std::string& body, const Fail& fail) {
  PaletteEntry e;
  e.code = w;
  if (e.code.size() > 8 ||
      !std::all_of(e.code.begin(), e.code.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); }))
    fail("code '" + e.code + "' must be 1-8 letters or digits");
  std::string col;
  ls >> col;
  if (col.size() != 7 || col[0] != '#' || !std::all_of(col.begin() + 1, col.end(), IsHex))
    fail("expected CODE #rrggbb [DENSITY] [name], got '" + body + "'");
  e.srgb = static_cast<uint32_t>(std::stoul(col.substr(1), nullptr, 16));
  std::string rest;
  if (!(ls >> rest)) return e;
  char* end = nullptr;
  const double d = std::strtod(rest.c_str(), &end);
  if (end && *end == 0) {
    if (!(d >= 0 && d <= 1)) fail("density must be in [0, 1]");
    e.density = d;
    rest.clear();
    ls >> rest;
  }
  std::string more;
  std::getline(ls, more);
  e.name = detail::Trim(rest + more);
  return e;
}

// `mode` and `vary` lines; false when `w` is neither.
bool ParseDirective(const std::string& w, std::istringstream& ls, Palette& p, const Fail& fail) {
  if (w == "mode") {
    std::string m;
    ls >> m;
    if (m == "bands") p.mode = PaletteMode::Bands;
    else if (m == "smooth") p.mode = PaletteMode::Smooth;
    else if (m == "discrete") p.mode = PaletteMode::Discrete;
    else fail("unknown mode '" + m + "' (bands, smooth, discrete)");
    return true;
  }
  if (w == "vary") {
    if (!(ls >> p.vary) || !(p.vary >= 0 && p.vary <= 1)) fail("vary must be a number in [0, 1]");
    return true;
  }
  return false;
}

}  // namespace

Palette ParsePalette(const std::string& text, const std::string& source) {
  Palette p;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool header = false;
  const Fail fail = [&](const std::string& why) {
    throw InputError(source + ": line " + std::to_string(lineno) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++lineno;
    const std::string body = detail::Trim(StripComment(line));
    if (body.empty()) continue;
    std::istringstream ls(body);
    std::string w;
    ls >> w;
    if (!header) {
      int version = 0;
      if (w != "glassgen-palette" || !(ls >> version) || version != 1)
        fail("not a palette file (first line must be 'glassgen-palette 1')");
      header = true;
    } else if (!ParseDirective(w, ls, p, fail)) {
      p.entries.push_back(ParseEntry(w, ls, body, fail));
    }
  }
  if (!header) throw InputError(source + ": empty palette file (first line must be 'glassgen-palette 1')");
  if (p.entries.empty()) throw InputError(source + ": palette has no entries");
  if (p.entries.size() > 4096) throw InputError(source + ": more than 4096 entries");
  return p;
}

Palette LoadPalette(const std::string& flag, const std::string& name_or_file) {
  for (const auto& n : detail::kNamed)
    if (name_or_file == n.name) {
      Palette p = ParsePalette(n.text, n.name);
      p.name = n.name;
      return p;
    }
  std::ifstream in(name_or_file, std::ios::binary);
  if (!in) {
    std::string list;
    for (const auto& n : detail::kNamed) list += (list.empty() ? "" : ", ") + std::string(n.name);
    throw InputError(flag + ": '" + name_or_file + "' is neither a palette name (" + list + ") nor a readable file");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  Palette p = ParsePalette(ss.str(), name_or_file);
  p.name = name_or_file;
  return p;
}

PaletteColor PaletteLookup(const Palette& p, double v) {
  const int n = static_cast<int>(p.entries.size());
  v = std::clamp(v, 0.0, std::nextafter(1.0, 0.0));
  PaletteColor out;
  const double x = v * n;
  out.entry = std::min(n - 1, static_cast<int>(x));
  const PaletteEntry& e = p.entries[static_cast<size_t>(out.entry)];
  double c[3];
  UnpackLinear(e.srgb, c);
  switch (p.mode) {
    case PaletteMode::Discrete:
      out.srgb = e.srgb;
      out.density = e.density;
      break;
    case PaletteMode::Bands: {
      const double t = x - out.entry;
      const double s = 1 + p.vary * (0.5 - t);
      out.srgb = PackSrgb(c[0] * s, c[1] * s, c[2] * s);
      out.density = e.density;
      break;
    }
    case PaletteMode::Smooth: {
      double y = std::clamp(x - 0.5, 0.0, n - 1.0);
      int a = std::min(n - 1, static_cast<int>(y)), b = std::min(n - 1, a + 1);
      double t = y - a, ca[3], cb[3];
      UnpackLinear(p.entries[static_cast<size_t>(a)].srgb, ca);
      UnpackLinear(p.entries[static_cast<size_t>(b)].srgb, cb);
      out.srgb = PackSrgb(ca[0] + t * (cb[0] - ca[0]), ca[1] + t * (cb[1] - ca[1]), ca[2] + t * (cb[2] - ca[2]));
      out.density = p.entries[static_cast<size_t>(a)].density * (1 - t) + p.entries[static_cast<size_t>(b)].density * t;
      break;
    }
  }
  return out;
}

int NearestEntry(const Palette& p, uint32_t srgb) {
  double c[3];
  UnpackLinear(srgb, c);
  int best = 0;
  double bd = 1e300;
  for (size_t k = 0; k < p.entries.size(); ++k) {
    double e[3];
    UnpackLinear(p.entries[k].srgb, e);
    double d = (e[0] - c[0]) * (e[0] - c[0]) + (e[1] - c[1]) * (e[1] - c[1]) + (e[2] - c[2]) * (e[2] - c[2]);
    if (d < bd) bd = d, best = static_cast<int>(k);
  }
  return best;
}

}  // namespace glassgen
