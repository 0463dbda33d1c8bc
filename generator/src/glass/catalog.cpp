// Glass catalogues: parsing, the CSV writer, nearest glass (catalog.h).
#include "glass/catalog.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "color/palette.h"
#include "photo/glass.h"
#include "util/error.h"
#include "util/format.h"

namespace glassgen {

namespace {

const char* const kTypes[] = {"cathedral", "opalescent", "streaky", "wispy", "mottled", "iridescent"};
const char* const kSurfaces[] = {"smooth", "hammered", "seedy", "rippled", "granite", "glue-chip"};

}  // namespace

std::optional<GlassType> ParseGlassType(const std::string& s) {
  for (int k = 0; k < 6; ++k)
    if (s == kTypes[k]) return static_cast<GlassType>(k);
  return std::nullopt;
}
std::optional<GlassSurface> ParseGlassSurface(const std::string& s) {
  for (int k = 0; k < 6; ++k)
    if (s == kSurfaces[k]) return static_cast<GlassSurface>(k);
  return std::nullopt;
}
const char* ToString(GlassType t) { return kTypes[static_cast<int>(t)]; }
const char* ToString(GlassSurface s) { return kSurfaces[static_cast<int>(s)]; }

bool HasGrain(GlassType t, GlassSurface s) {
  return t == GlassType::Streaky || t == GlassType::Wispy || s == GlassSurface::Rippled;
}

namespace {

bool IsHex(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }

std::string Trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// One glass from its fields by column name; `fail` throws with the line.
using Fail = std::function<void(const std::string&)>;
Glass GlassFromFields(const std::map<std::string, std::string>& f, const Fail& fail) {
  auto get = [&f](const char* k) {
    auto it = f.find(k);
    return it == f.end() ? std::string() : it->second;
  };
  Glass g;
  g.code = get("code");
  if (g.code.empty() || g.code.size() > 8 ||
      !std::all_of(g.code.begin(), g.code.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); }))
    fail("code '" + g.code + "' must be 1-8 letters or digits");
  g.name = get("name");
  if (g.name.empty()) fail("glass " + g.code + " has no name");
  g.maker = get("maker");
  auto type = ParseGlassType(get("type"));
  if (!type) fail("glass " + g.code + ": unknown type '" + get("type") + "' (cathedral, opalescent, streaky, wispy, mottled, iridescent)");
  g.type = *type;
  const std::string surface = get("surface").empty() ? "smooth" : get("surface");
  auto surf = ParseGlassSurface(surface);
  if (!surf) fail("glass " + g.code + ": unknown surface '" + surface + "' (smooth, hammered, seedy, rippled, granite, glue-chip)");
  g.surface = *surf;
  auto colour = [&](const char* key, bool required, uint32_t& out) {
    const std::string c = get(key);
    if (c.empty() && !required) return;
    if (c.size() != 7 || c[0] != '#' || !std::all_of(c.begin() + 1, c.end(), IsHex))
      fail("glass " + g.code + ": " + key + " '" + c + "' is not a colour #rrggbb");
    out = static_cast<uint32_t>(std::stoul(c.substr(1), nullptr, 16));
  };
  colour("color", true, g.srgb);
  colour("color2", false, g.srgb2);
  auto number = [&](const char* key, double& out) {
    const std::string v = get(key);
    if (v.empty()) return false;
    char* end = nullptr;
    out = std::strtod(v.c_str(), &end);
    if (!end || *end || !(out >= 0) || !std::isfinite(out)) fail("glass " + g.code + ": " + key + " '" + v + "' must be a non-negative number");
    return true;
  };
  double ft2 = 0;
  if (number("price_ft2", ft2)) g.price_m2 = ft2 / 0.09290304;  // 1 ft^2 = 0.09290304 m^2
  number("price_m2", g.price_m2);
  const std::string sheet = get("sheet_mm");
  if (!sheet.empty()) {
    const size_t x = sheet.find('x');
    char *e1 = nullptr, *e2 = nullptr;
    const std::string w = sheet.substr(0, x), h = x == std::string::npos ? "" : sheet.substr(x + 1);
    g.sheet_w = std::strtod(w.c_str(), &e1), g.sheet_h = std::strtod(h.c_str(), &e2);
    if (x == std::string::npos || w.empty() || h.empty() || *e1 || *e2 || !(g.sheet_w > 0 && g.sheet_w < 1e5) ||
        !(g.sheet_h > 0 && g.sheet_h < 1e5))
      fail("glass " + g.code + ": sheet_mm '" + sheet + "' must be WxH in mm (e.g. 305x305)");
  }
  return g;
}

void CheckUnique(const Catalog& c, const Glass& g, const Fail& fail) {
  if (FindGlass(c, g.code) >= 0) fail("duplicate code " + g.code);
}

Catalog ParseCsv(const std::string& text, const std::string& source) {
  Catalog c;
  c.source = source;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    const Fail fail = [&](const std::string& why) {
      throw InputError(source + ": line " + std::to_string(no) + ": " + why);
    };
    line = Trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::string f;
    std::istringstream ls(line);
    while (std::getline(ls, f, ',')) fields.push_back(Trim(f));
    if (line.back() == ',') fields.push_back("");
    if (header.empty()) {
      header = fields;
      static const std::set<std::string> known = {"code", "name", "maker", "type", "surface", "color", "color2",
                                                  "price_m2", "price_ft2", "sheet_mm"};
      for (const auto& h : header)
        if (!known.count(h)) fail("unknown column '" + h + "' (code, name, maker, type, surface, color, color2, price_m2, price_ft2, sheet_mm)");
      for (const char* need : {"code", "name", "type", "color"})
        if (std::find(header.begin(), header.end(), need) == header.end()) fail(std::string("missing column '") + need + "'");
      continue;
    }
    if (fields.size() != header.size())
      fail(std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    std::map<std::string, std::string> m;
    for (size_t k = 0; k < fields.size(); ++k) m[header[k]] = fields[k];
    Glass g = GlassFromFields(m, fail);
    CheckUnique(c, g, fail);
    c.glasses.push_back(std::move(g));
  }
  if (header.empty()) throw InputError(source + ": no header line (code,name,maker,type,surface,color,...)");
  if (c.glasses.empty()) throw InputError(source + ": no glasses");
  return c;
}

// The line on which each object of the top-level "glasses" array starts:
// a scan of the text that skips strings and counts braces.
std::vector<int> ObjectLines(const std::string& text) {
  std::vector<int> lines;
  int depth = 0, line = 1;
  bool in_string = false;
  for (size_t k = 0; k < text.size(); ++k) {
    const char ch = text[k];
    if (ch == '\n') ++line;
    if (in_string) {
      if (ch == '\\') ++k;
      else if (ch == '"') in_string = false;
      continue;
    }
    if (ch == '"') in_string = true;
    else if (ch == '{' || ch == '[') {
      if (ch == '{' && depth == 2) lines.push_back(line);
      ++depth;
    } else if (ch == '}' || ch == ']') --depth;
  }
  return lines;
}

Catalog ParseJson(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const size_t at = std::min(text.size(), static_cast<size_t>(e.byte));
    throw InputError(source + ": line " + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) +
                     ": not valid JSON");
  }
  if (!j.is_object() || j.value("format", "") != "glassgen-catalog" || !j.contains("glasses") || !j["glasses"].is_array())
    throw InputError(source + ": line 1: expected {\"format\": \"glassgen-catalog\", \"version\": 1, \"glasses\": [...]}");
  if (j.value("version", 0) != 1) throw InputError(source + ": line 1: unsupported version (1 is known)");
  const std::vector<int> lines = ObjectLines(text);
  Catalog c;
  c.source = source;
  for (size_t k = 0; k < j["glasses"].size(); ++k) {
    const int no = k < lines.size() ? lines[k] : 1;
    const Fail fail = [&](const std::string& why) {
      throw InputError(source + ": line " + std::to_string(no) + ": " + why);
    };
    const auto& o = j["glasses"][k];
    if (!o.is_object()) fail("each glass must be an object");
    std::map<std::string, std::string> m;
    for (auto it = o.begin(); it != o.end(); ++it) {
      const std::string& key = it.key();
      if (key == "sheet_mm" && it->is_array() && it->size() == 2 && (*it)[0].is_number() && (*it)[1].is_number())
        m[key] = Shortest((*it)[0].get<double>()) + "x" + Shortest((*it)[1].get<double>());
      else if (it->is_string()) m[key] = it->get<std::string>();
      else if (it->is_number()) m[key] = Shortest(it->get<double>());
      else fail("glass " + o.value("code", std::string("?")) + ": " + key + " has the wrong kind of value");
      static const std::set<std::string> known = {"code", "name", "maker", "type", "surface", "color", "color2",
                                                  "price_m2", "price_ft2", "sheet_mm"};
      if (!known.count(key)) fail("unknown key '" + key + "'");
    }
    for (const char* need : {"code", "name", "type", "color"})
      if (!m.count(need)) fail(std::string("missing key '") + need + "'");
    Glass g = GlassFromFields(m, fail);
    CheckUnique(c, g, fail);
    c.glasses.push_back(std::move(g));
  }
  if (c.glasses.empty()) throw InputError(source + ": no glasses");
  return c;
}

}  // namespace

Catalog ParseCatalog(const std::string& text, const std::string& source) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return ParseJson(text, source);
  return ParseCsv(text, source);
}

Catalog LoadCatalog(const std::string& flag, const std::string& name_or_file) {
  if (name_or_file == "builtin") return BuiltinCatalog();
  std::ifstream in(name_or_file, std::ios::binary);
  if (!in) throw InputError(flag + ": cannot read '" + name_or_file + "' (a catalogue file, or builtin)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ParseCatalog(ss.str(), name_or_file);
}

std::string CatalogCsv(const Catalog& catalog) {
  std::string s = "code,name,maker,type,surface,color,color2,price_m2,sheet_mm\n";
  for (const Glass& g : catalog.glasses) {
    s += g.code + "," + g.name + "," + g.maker + "," + ToString(g.type) + "," + ToString(g.surface) + "," +
         HexColor(g.srgb) + "," + HexColor(g.srgb2) + "," + (g.price_m2 > 0 ? Shortest(g.price_m2) : "") + "," +
         Shortest(g.sheet_w) + "x" + Shortest(g.sheet_h) + "\n";
  }
  return s;
}

int NearestGlass(const Catalog& catalog, uint32_t srgb) {
  const Lab want = SrgbToLab(srgb);
  int best = -1;
  double best_d = 1e300;
  for (size_t k = 0; k < catalog.glasses.size(); ++k) {
    const Lab g = SrgbToLab(catalog.glasses[k].srgb);
    const double d = (g[0] - want[0]) * (g[0] - want[0]) + (g[1] - want[1]) * (g[1] - want[1]) +
                     (g[2] - want[2]) * (g[2] - want[2]);
    if (d < best_d) best_d = d, best = static_cast<int>(k);
  }
  return best;
}

int FindGlass(const Catalog& catalog, const std::string& code) {
  for (size_t k = 0; k < catalog.glasses.size(); ++k)
    if (catalog.glasses[k].code == code) return static_cast<int>(k);
  return -1;
}

}  // namespace glassgen
