// NAME.json's and NAME.inc's glass sections (glass_sections.h).
#include "export/glass_sections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "export/bom.h"
#include "geom/geometry.h"
#include "util/format.h"
#include "util/json_writer.h"

namespace glassgen {

void WriteGlassesJson(const WindowGlass& w, JsonWriter& j) {
  std::vector<int> used(w.glasses.glasses.size(), 0);
  for (int g : w.glass) used[static_cast<size_t>(g)] = 1;
  std::vector<size_t> order;
  for (size_t k = 0; k < used.size(); ++k)
    if (used[k]) order.push_back(k);
  std::sort(order.begin(), order.end(),
            [&w](size_t a, size_t b) { return CodeLess(w.glasses.glasses[a].code, w.glasses.glasses[b].code); });
  j.Raw("[");
  for (size_t i = 0; i < order.size(); ++i) {
    const Glass& g = w.glasses.glasses[order[i]];
    j.Raw(i ? ", {" : "{").Key("code", false).String(g.code).Key("name").String(g.name).Key("maker").String(g.maker);
    j.Key("type").String(ToString(g.type)).Key("surface").String(ToString(g.surface));
    j.Key("color").String(HexColor(g.srgb)).Key("color2").String(HexColor(g.srgb2));
    j.Key("grain").Raw(HasGrain(g.type, g.surface) ? "true" : "false");
    if (g.price_m2 > 0) j.Key("price_m2").Number(g.price_m2);
    j.Key("sheet_mm").Raw("[").Number(g.sheet_w).Raw(", ").Number(g.sheet_h).Raw("]}");
  }
  j.Raw("]");
}


namespace {

std::string LinearRgb(uint32_t srgb) {
  double c[3];
  UnpackLinear(srgb, c);
  char buf[96];
  std::snprintf(buf, sizeof buf, "<%.5g,%.5g,%.5g>", c[0], c[1], c[2]);
  return buf;
}

}  // namespace

std::string GlassDataInc(const std::string& n, const Layout& layout, const CellColors& colors, const WindowGlass& w,
                         double heart) {
  const auto& gl = w.glasses.glasses;
  std::string s;
  s += "// " + n + "_glass.inc: the glass of each piece of window " + n + " as data, included by\n"
       "// " + n + ".inc (pov/glass_types.inc renders it): the glasses by index, then per\n"
       "// piece its cell, glass, colour (linear rgb), grain (degrees from +x) and\n"
       "// outline (mm): the cell inset by half the heart, points\n"
       "// " + n + "_Piece_Points[" + n + "_Piece_Start[I]] up to the next start.\n";
  s += "#declare " + n + "_Glass_Count = " + std::to_string(gl.size()) + ";\n";
  auto table = [&](const std::string& id, const std::function<std::string(const Glass&)>& f) {
    s += "#declare " + n + id + " = array[" + std::to_string(gl.size()) + "] {";
    for (size_t k = 0; k < gl.size(); ++k) s += (k ? ", " : " ") + f(gl[k]);
    s += " }\n";
  };
  table("_Glass_Codes", [](const Glass& g) { return "\"" + g.code + "\""; });
  table("_Glass_Types", [](const Glass& g) { return std::string("\"") + ToString(g.type) + "\""; });
  table("_Glass_Surfaces", [](const Glass& g) { return std::string("\"") + ToString(g.surface) + "\""; });
  table("_Glass_Colors", [](const Glass& g) { return LinearRgb(g.srgb); });
  table("_Glass_Color2", [](const Glass& g) { return LinearRgb(g.srgb2); });
  std::vector<int> cells;
  std::vector<Polygon> outlines;
  for (CellView c : layout.subdivision.cells()) {
    Polygon p = InsetConvex(c.polygon(), heart / 2);
    if (p.size() < 3 || !(SignedArea(p) > 0)) continue;
    cells.push_back(c.id());
    outlines.push_back(std::move(p));
  }
  const std::string count = std::to_string(cells.size());
  s += "#declare " + n + "_Piece_Count = " + count + ";\n";
  auto per_piece = [&](const std::string& id, const std::function<std::string(size_t)>& f) {
    s += "#declare " + n + id + " = array[" + count + "] {\n";
    for (size_t k = 0; k < cells.size(); ++k) s += f(k) + (k + 1 < cells.size() ? ((k + 1) % 16 ? ", " : ",\n") : "\n");
    s += "}\n";
  };
  per_piece("_Piece_Cell", [&](size_t k) { return std::to_string(cells[k]); });
  per_piece("_Piece_Glass", [&](size_t k) { return std::to_string(w.glass[static_cast<size_t>(cells[k])]); });
  per_piece("_Piece_Color", [&](size_t k) { return LinearRgb(colors.colors[static_cast<size_t>(cells[k])]); });
  per_piece("_Piece_Grain", [&](size_t k) { return Shortest(std::round(w.grain[static_cast<size_t>(cells[k])] * 100) / 100); });
  size_t total = 0;
  std::string starts = "#declare " + n + "_Piece_Start = array[" + std::to_string(cells.size() + 1) + "] { 0";
  for (const auto& p : outlines) total += p.size(), starts += ", " + std::to_string(total);
  s += starts + " }\n";
  s += "#declare " + n + "_Piece_Points = array[" + std::to_string(total) + "] {\n";
  size_t written = 0;
  for (const auto& p : outlines)
    for (Vec2 v : p) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "<%.6g,%.6g>", v.x, v.y);
      s += buf;
      ++written;
      s += written < total ? (written % 8 ? ", " : ",\n") : "\n";
    }
  s += "}\n";
  return s;
}

std::string GlassInc(const std::string& n) {
  std::string s = "#include \"glass_types.inc\"\n#include \"" + n + "_glass.inc\"  // the pieces' glass as data\n";
  s += "// " + n + "_Glass_Pieces: every piece in its own glass (glass_types.inc);\n"
       "// " + n + "_Real: the same with the came, the window made of real glass.\n"
       "#macro " + n + "_Glass_Pieces()\n"
       "  union {\n"
       "    #for (I, 0, " + n + "_Piece_Count - 1)\n"
       "      #local S = " + n + "_Piece_Start[I];\n"
       "      #local P = array[" + n + "_Piece_Start[I + 1] - S];\n"
       "      #for (K, 0, dimension_size(P, 1) - 1) #local P[K] = " + n + "_Piece_Points[S + K]; #end\n"
       "      #local G = " + n + "_Piece_Glass[I];\n"
       "      object { SG_Glass_Piece(P, " + n + "_Glass_Types[G], " + n + "_Glass_Surfaces[G], " + n + "_Piece_Color[I],\n"
       "        " + n + "_Glass_Color2[G], " + n + "_Piece_Grain[I]) }\n"
       "    #end\n"
       "  }\n"
       "#end\n"
       "#macro " + n + "_Real()\n"
       "  union { " + n + "_Glass_Pieces() #if (" + n + "_Has_Came) object { " + n + "_Came } #end }\n"
       "#end\n";
  return s;
}

}  // namespace glassgen
