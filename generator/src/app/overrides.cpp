// Per-piece glass overrides and design files (overrides.h).
#include "app/overrides.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "app/options.h"
#include "color/palette.h"
#include "design/pieces.h"
#include "util/error.h"
#include "util/json_writer.h"
#include "util/parse.h"

namespace glassgen {
namespace {

bool IsHexColor(const std::string& s) {
  return s.size() == 7 && s[0] == '#' &&
         std::all_of(s.begin() + 1, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

// Flags of `glassgen window` that take no value.
bool IsSwitch(const std::string& flag) {
  return flag == "-q" || flag == "--quiet" || flag == "-v" || flag == "--verbose" || flag == "--distinct-neighbors";
}

// The flag of an argument ("--cell=40" -> "--cell"), "" for a value.
std::string FlagOf(const std::string& a) {
  if (a.size() < 2 || a[0] != '-') return "";
  return a.substr(0, a.find('='));
}

// Arguments as (flag, its arguments) groups: "--cell 40", "--cell=40", "-q".
std::vector<std::vector<std::string>> Groups(const std::vector<std::string>& args) {
  std::vector<std::vector<std::string>> groups;
  for (size_t k = 0; k < args.size(); ++k) {
    groups.push_back({args[k]});
    const std::string flag = FlagOf(args[k]);
    if (!flag.empty() && flag == args[k] && !IsSwitch(flag) && k + 1 < args.size()) groups.back().push_back(args[++k]);
  }
  return groups;
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string DirName(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

nlohmann::json ReadDesignJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("--design " + path + ": cannot open");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError("--design " + path + ": not a JSON object");
  if (!j.contains("args") || !j["args"].is_array())
    throw InputError("--design " + path + ": has no \"args\" list (a NAME.json written by glassgen window)");
  return j;
}

// FILE's arguments and overrides as window arguments; --photo next to FILE.
std::vector<std::string> DesignFileArgs(const std::string& path) {
  const nlohmann::json j = ReadDesignJson(path);
  std::vector<std::string> out;
  for (const auto& a : j["args"]) {
    if (!a.is_string()) throw InputError("--design " + path + ": \"args\" holds a non-string");
    out.push_back(a.get<std::string>());
  }
  std::vector<std::string> fixed;
  for (auto& g : Groups(out))
    for (size_t k = 0; k < g.size(); ++k)
      fixed.push_back(FlagOf(g[0]) == "--photo" && k == 1 ? DirName(path) + "/" + g[1] : g[k]);
  if (j.contains("overrides")) {
    if (!j["overrides"].is_array()) throw InputError("--design " + path + ": \"overrides\" is not a list");
    for (const auto& o : j["overrides"]) {
      if (!o.is_object() || !o.contains("piece") || !o["piece"].is_number_integer() || !o.contains("glass") ||
          !o["glass"].is_string())
        throw InputError("--design " + path + ": each override needs \"piece\" (a number) and \"glass\" (text)");
      fixed.push_back("--override");
      fixed.push_back(std::to_string(o["piece"].get<long long>()) + "=" + o["glass"].get<std::string>());
    }
  }
  return fixed;
}

}  // namespace

std::vector<GlassOverride> ParseOverrides(const std::vector<std::string>& values) {
  std::vector<GlassOverride> out;
  for (const auto& v : values) {
    const size_t eq = v.find('=');
    if (eq == std::string::npos || eq + 1 == v.size())
      throw InputError("--override: '" + v + "' is not PIECE=GLASS (e.g. 12=R2 or 12=#a01c1c)");
    const int64_t piece = ParseInt("--override", v.substr(0, eq));
    if (piece < 1 || piece > 100000000) throw InputError("--override: piece " + v.substr(0, eq) + " must be at least 1");
    GlassOverride o{static_cast<int>(piece), v.substr(eq + 1)};
    // A later override of the same piece wins.
    out.erase(std::remove_if(out.begin(), out.end(), [&](const GlassOverride& x) { return x.piece == o.piece; }),
              out.end());
    out.push_back(o);
  }
  std::sort(out.begin(), out.end(), [](const GlassOverride& a, const GlassOverride& b) { return a.piece < b.piece; });
  return out;
}

void ApplyOverrides(const WindowOptions& o, const Layout& layout, CellColors& colors) {
  if (o.overrides.empty()) return;
  const Palette palette = ResolvePalette(o.color);  // a catalogue (--palette catalog) too
  const PieceSet set = BuildPieces(layout, o.pattern.pieces);
  for (const GlassOverride& g : o.overrides) {
    if (g.piece > static_cast<int>(set.order.size()))
      throw InputError("--override: piece " + std::to_string(g.piece) + ": the window has " +
                       std::to_string(set.order.size()) + " pieces");
    uint32_t srgb = 0;
    double density = -1;
    std::string code = g.glass;
    if (IsHexColor(g.glass)) {
      srgb = static_cast<uint32_t>(std::stoul(g.glass.substr(1), nullptr, 16));
    } else {
      auto e = std::find_if(palette.entries.begin(), palette.entries.end(),
                            [&](const PaletteEntry& p) { return p.code == g.glass; });
      if (e == palette.entries.end())
        throw InputError("--override: piece " + std::to_string(g.piece) + ": palette " + palette.name +
                         " has no glass '" + g.glass + "' (a code of --palette or #rrggbb)");
      srgb = e->srgb, density = e->density;
    }
    for (int c : set.pieces[static_cast<size_t>(set.order[static_cast<size_t>(g.piece - 1)])].cells) {
      const size_t k = static_cast<size_t>(c);
      colors.colors[k] = srgb;
      colors.codes[k] = code;
      if (density >= 0) colors.densities[k] = density;
    }
  }
}

void WriteOverridesJson(const std::vector<GlassOverride>& overrides, JsonWriter& w) {
  w.Raw("[");
  for (size_t k = 0; k < overrides.size(); ++k)
    w.Raw(k ? ", {" : "{").Key("piece", false).Int(overrides[k].piece).Key("glass").String(overrides[k].glass).Raw("}");
  w.Raw("]");
}

std::vector<std::string> DesignArgs(const std::vector<std::string>& args) {
  static const std::set<std::string> kLeftOut = {"window", "--out", "--formats", "--threads", "-q",
                                                  "--quiet", "-v", "--verbose", "--override"};
  std::vector<std::string> out;
  for (const auto& g : Groups(args)) {
    const std::string flag = FlagOf(g[0]);
    if (kLeftOut.count(flag.empty() ? g[0] : flag)) continue;
    if (flag == "--photo") {
      out.push_back("--photo");
      out.push_back(BaseName(g.size() == 2 ? g[1] : g[0].substr(g[0].find('=') + 1)));
      continue;
    }
    out.insert(out.end(), g.begin(), g.end());
  }
  return out;
}

void WriteArgsJson(const std::vector<std::string>& args, JsonWriter& w) {
  w.Raw("[");
  for (size_t k = 0; k < args.size(); ++k) (k ? w.Raw(", ") : w).String(args[k]);
  w.Raw("]");
}

std::vector<std::string> ExpandDesign(const std::vector<std::string>& args) {
  auto groups = Groups(args);
  auto at = std::find_if(groups.begin(), groups.end(), [](const auto& g) { return FlagOf(g[0]) == "--design"; });
  if (at == groups.end()) return args;
  const std::string path = at->size() == 2 ? (*at)[1] : (*at)[0].substr((*at)[0].find('=') + 1);
  if (path.empty() || path == "--design") throw InputError("--design: needs a NAME.json");
  std::set<std::string> given;
  for (const auto& g : groups)
    if (!FlagOf(g[0]).empty() && FlagOf(g[0]) != "--override") given.insert(FlagOf(g[0]));
  std::vector<std::string> out;
  for (const auto& g : Groups(DesignFileArgs(path)))
    if (!given.count(FlagOf(g[0]))) out.insert(out.end(), g.begin(), g.end());
  std::vector<std::string> rest;
  for (auto g = groups.begin(); g != groups.end(); ++g)
    if (g != at) rest.insert(rest.end(), g->begin(), g->end());
  // "window" stays first, then the design, then the rest (later flags win: --override).
  std::vector<std::string> expanded;
  size_t k = 0;
  if (!rest.empty() && rest[0] == "window") expanded.push_back(rest[k++]);
  expanded.insert(expanded.end(), out.begin(), out.end());
  expanded.insert(expanded.end(), rest.begin() + static_cast<long>(k), rest.end());
  return expanded;
}

}  // namespace glassgen
