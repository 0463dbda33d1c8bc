#include "export/dxf.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "export/bom.h"
#include "util/format.h"

namespace glassgen {

std::optional<DxfVersion> ParseDxfVersion(const std::string& s) {
  if (s == "2000") return DxfVersion::R2000;
  if (s == "r12" || s == "R12") return DxfVersion::R12;
  return std::nullopt;
}

std::optional<DxfLayers> ParseDxfLayers(const std::string& s) {
  if (s == "cut") return DxfLayers::Cut;
  if (s == "glass") return DxfLayers::Glass;
  return std::nullopt;
}

std::string DxfCutLayer(const DxfOptions& o, size_t piece) {
  if (o.layers != DxfLayers::Glass || piece >= o.codes.size() || o.codes[piece].empty()) return "CUT";
  std::string name = "CUT_";
  for (unsigned char c : o.codes[piece])
    name += (std::isalnum(c) || c == '-' || c == '_') && c < 0x80 ? static_cast<char>(c) : '_';
  return name;
}

namespace {

// ---- Group writer: one group is a code line and a value line.
struct Groups {
  std::string s;
  void G(int code, const std::string& value) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%3d\n", code);
    s += buf;
    s += value;
    s += '\n';
  }
  void I(int code, long long v) { G(code, std::to_string(v)); }
  // Shortest round-trip form; a reader gets the same double back.
  void R(int code, double v) {
    std::string t = Shortest(v == 0 ? 0.0 : v);  // never "-0"
    if (t.find_first_of(".e") == std::string::npos) t += ".0";
    G(code, t);
  }
  void P(int code, double x, double y, double z = 0) { R(code, x), R(code + 10, y), R(code + 20, z); }
  void Section(const char* name) { G(0, "SECTION"), G(2, name); }
  void EndSec() { G(0, "ENDSEC"); }
};

struct Extents {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
};

Extents WindowExtents(const PieceSet& set) {
  Extents e{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const Piece& p : set.pieces)
    for (Vec2 v : p.polygon) e.x0 = std::min(e.x0, v.x), e.y0 = std::min(e.y0, v.y), e.x1 = std::max(e.x1, v.x),
                             e.y1 = std::max(e.y1, v.y);
  if (!(e.x0 <= e.x1 && e.y0 <= e.y1)) return {};
  return e;
}

struct Layer {
  std::string name;
  int color;
};

// Layer 0 first (every DXF has it), then the cut layers in glass-code order, then NUMBERS.
std::vector<Layer> Layers(const PieceSet& set, const DxfOptions& o) {
  std::vector<std::string> cut;
  std::vector<std::string> codes;
  for (int pi : set.order) {
    const size_t k = static_cast<size_t>(pi);
    codes.push_back(k < o.codes.size() ? o.codes[k] : "");
  }
  std::sort(codes.begin(), codes.end(), CodeLess);
  for (const auto& c : codes) {
    DxfOptions one;
    one.layers = o.layers;
    one.codes = {c};
    std::string name = DxfCutLayer(one, 0);
    if (std::find(cut.begin(), cut.end(), name) == cut.end()) cut.push_back(name);
  }
  if (cut.empty()) cut.push_back("CUT");
  std::vector<Layer> out{{"0", 7}};
  for (auto& n : cut) out.push_back({n, 1});
  out.push_back({"NUMBERS", 7});
  return out;
}

constexpr double kTextHeight = 3;  // mm

// ---- R12: names, no handles.
std::string WriteR12(const PieceSet& set, const DxfOptions& o) {
  const Extents ex = WindowExtents(set);
  Groups g;
  if (!o.title.empty()) g.G(999, o.title);
  g.G(999, "units: millimetres (R12 has no $INSUNITS)");
  g.Section("HEADER");
  g.G(9, "$ACADVER"), g.G(1, "AC1009");
  g.G(9, "$INSBASE"), g.P(10, 0, 0);
  g.G(9, "$EXTMIN"), g.P(10, ex.x0, ex.y0);
  g.G(9, "$EXTMAX"), g.P(10, ex.x1, ex.y1);
  g.EndSec();
  g.Section("TABLES");
  g.G(0, "TABLE"), g.G(2, "LTYPE"), g.I(70, 1);
  g.G(0, "LTYPE"), g.G(2, "CONTINUOUS"), g.I(70, 0), g.G(3, "Solid line"), g.I(72, 65), g.I(73, 0), g.R(40, 0);
  g.G(0, "ENDTAB");
  const auto layers = Layers(set, o);
  g.G(0, "TABLE"), g.G(2, "LAYER"), g.I(70, static_cast<long long>(layers.size()));
  for (const Layer& l : layers) g.G(0, "LAYER"), g.G(2, l.name), g.I(70, 0), g.I(62, l.color), g.G(6, "CONTINUOUS");
  g.G(0, "ENDTAB");
  g.G(0, "TABLE"), g.G(2, "STYLE"), g.I(70, 1);
  g.G(0, "STYLE"), g.G(2, "STANDARD"), g.I(70, 0), g.R(40, 0), g.R(41, 1), g.R(50, 0), g.I(71, 0), g.R(42, 2.5),
      g.G(3, "txt"), g.G(4, "");
  g.G(0, "ENDTAB");
  g.EndSec();
  g.Section("BLOCKS");
  g.EndSec();
  g.Section("ENTITIES");
  for (int pi : set.order) {
    const Piece& p = set.pieces[static_cast<size_t>(pi)];
    if (p.cut.size() < 3) continue;
    const std::string layer = DxfCutLayer(o, static_cast<size_t>(pi));
    g.G(0, "POLYLINE"), g.G(8, layer), g.I(66, 1), g.P(10, 0, 0), g.I(70, 1);
    for (size_t k = 0; k < p.cut.size(); ++k) {
      g.G(0, "VERTEX"), g.G(8, layer), g.P(10, p.cut[k].x, p.cut[k].y);
      if (!p.cut_bulges.empty() && p.cut_bulges[k] != 0) g.R(42, p.cut_bulges[k]);  // the arc to the next vertex
      g.I(70, 0);
    }
    g.G(0, "SEQEND"), g.G(8, layer);
  }
  for (int pi : set.order) {
    const Piece& p = set.pieces[static_cast<size_t>(pi)];
    if (p.cut.size() < 3) continue;
    const Vec2 c = Centroid(p.cut);
    g.G(0, "TEXT"), g.G(8, "NUMBERS"), g.P(10, c.x, c.y), g.R(40, kTextHeight), g.G(1, std::to_string(p.number));
    g.I(72, 1), g.P(11, c.x, c.y), g.I(73, 2);
  }
  g.EndSec();
  g.G(0, "EOF");
  return g.s;
}

// ---- R2000: every object has a handle (group 5, hex) and its owner (330).
struct Handles {
  unsigned next = 1;
  std::string New() { return Hex(next++); }
  static std::string Hex(unsigned h) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%X", h);
    return buf;
  }
};

// A symbol table's head; returns its handle. DIMSTYLE has an extra subclass.
std::string TableHead(Groups& g, Handles& h, const char* name, int count) {
  const std::string th = h.New();
  g.G(0, "TABLE"), g.G(2, name), g.G(5, th), g.G(330, "0"), g.G(100, "AcDbSymbolTable"), g.I(70, count);
  if (std::string(name) == "DIMSTYLE") g.G(100, "AcDbDimStyleTable"), g.I(71, 0);
  return th;
}

// A table record's common groups.
void Record(Groups& g, Handles& h, const char* type, const std::string& table, const char* subclass,
            const std::string& name, int handle_code = 5) {
  g.G(0, type), g.G(handle_code, h.New()), g.G(330, table), g.G(100, "AcDbSymbolTableRecord"), g.G(100, subclass);
  g.G(2, name), g.I(70, 0);
}

struct Spaces {
  std::string model, paper;  // BLOCK_RECORD handles
};

Spaces WriteTables(Groups& g, Handles& h, const PieceSet& set, const DxfOptions& o, const Extents& ex) {
  g.Section("TABLES");
  std::string t = TableHead(g, h, "VPORT", 1);
  Record(g, h, "VPORT", t, "AcDbViewportTableRecord", "*ACTIVE");
  const double w = ex.x1 - ex.x0, hh = ex.y1 - ex.y0;
  g.R(10, 0), g.R(20, 0), g.R(11, 1), g.R(21, 1);
  g.R(12, 0.5 * (ex.x0 + ex.x1)), g.R(22, 0.5 * (ex.y0 + ex.y1));
  g.R(13, 0), g.R(23, 0), g.R(14, 10), g.R(24, 10), g.R(15, 10), g.R(25, 10);
  g.P(16, 0, 0, 1), g.P(17, 0, 0, 0);
  g.R(40, 1.1 * std::max(hh, 1.0)), g.R(41, std::clamp(w / std::max(hh, 1e-9), 0.1, 10.0)), g.R(42, 50);
  g.R(43, 0), g.R(44, 0), g.R(50, 0), g.R(51, 0);
  g.I(71, 0), g.I(72, 100), g.I(73, 1), g.I(74, 3), g.I(75, 0), g.I(76, 0), g.I(77, 0), g.I(78, 0);
  g.G(0, "ENDTAB");

  t = TableHead(g, h, "LTYPE", 3);
  for (const char* name : {"ByBlock", "ByLayer", "Continuous"}) {
    Record(g, h, "LTYPE", t, "AcDbLinetypeTableRecord", name);
    g.G(3, std::string(name) == "Continuous" ? "Solid line" : ""), g.I(72, 65), g.I(73, 0), g.R(40, 0);
  }
  g.G(0, "ENDTAB");

  const auto layers = Layers(set, o);
  t = TableHead(g, h, "LAYER", static_cast<int>(layers.size()));
  for (const Layer& l : layers) {
    Record(g, h, "LAYER", t, "AcDbLayerTableRecord", l.name);
    g.I(62, l.color), g.G(6, "Continuous"), g.I(370, -3);
    if (l.name == "NUMBERS") g.I(290, 0);  // not plotted: the numbers are never cut
  }
  g.G(0, "ENDTAB");

  t = TableHead(g, h, "STYLE", 1);
  Record(g, h, "STYLE", t, "AcDbTextStyleTableRecord", "Standard");
  g.R(40, 0), g.R(41, 1), g.R(50, 0), g.I(71, 0), g.R(42, 2.5), g.G(3, "txt"), g.G(4, "");
  g.G(0, "ENDTAB");

  TableHead(g, h, "VIEW", 0);
  g.G(0, "ENDTAB");
  TableHead(g, h, "UCS", 0);
  g.G(0, "ENDTAB");

  t = TableHead(g, h, "APPID", 1);
  Record(g, h, "APPID", t, "AcDbRegAppTableRecord", "ACAD");
  g.G(0, "ENDTAB");

  t = TableHead(g, h, "DIMSTYLE", 1);
  Record(g, h, "DIMSTYLE", t, "AcDbDimStyleTableRecord", "Standard", 105);
  g.G(0, "ENDTAB");

  t = TableHead(g, h, "BLOCK_RECORD", 2);
  Spaces sp;
  sp.model = Handles::Hex(h.next);
  Record(g, h, "BLOCK_RECORD", t, "AcDbBlockTableRecord", "*Model_Space");
  sp.paper = Handles::Hex(h.next);
  Record(g, h, "BLOCK_RECORD", t, "AcDbBlockTableRecord", "*Paper_Space");
  g.G(0, "ENDTAB");
  g.EndSec();
  return sp;
}

void WriteBlocks(Groups& g, Handles& h, const Spaces& sp) {
  g.Section("BLOCKS");
  for (int paper = 0; paper < 2; ++paper) {
    const std::string& owner = paper ? sp.paper : sp.model;
    const char* name = paper ? "*Paper_Space" : "*Model_Space";
    g.G(0, "BLOCK"), g.G(5, h.New()), g.G(330, owner), g.G(100, "AcDbEntity");
    if (paper) g.I(67, 1);
    g.G(8, "0"), g.G(100, "AcDbBlockBegin"), g.G(2, name), g.I(70, 0), g.P(10, 0, 0), g.G(3, name), g.G(1, "");
    g.G(0, "ENDBLK"), g.G(5, h.New()), g.G(330, owner), g.G(100, "AcDbEntity");
    if (paper) g.I(67, 1);
    g.G(8, "0"), g.G(100, "AcDbBlockEnd");
  }
  g.EndSec();
}

void WriteEntities(Groups& g, Handles& h, const PieceSet& set, const DxfOptions& o, const std::string& model) {
  g.Section("ENTITIES");
  for (int pi : set.order) {
    const Piece& p = set.pieces[static_cast<size_t>(pi)];
    if (p.cut.size() < 3) continue;
    g.G(0, "LWPOLYLINE"), g.G(5, h.New()), g.G(330, model), g.G(100, "AcDbEntity");
    g.G(8, DxfCutLayer(o, static_cast<size_t>(pi))), g.G(100, "AcDbPolyline");
    g.I(90, static_cast<long long>(p.cut.size())), g.I(70, 1), g.R(43, 0);
    for (size_t k = 0; k < p.cut.size(); ++k) {
      g.R(10, p.cut[k].x), g.R(20, p.cut[k].y);
      if (!p.cut_bulges.empty() && p.cut_bulges[k] != 0) g.R(42, p.cut_bulges[k]);  // the arc to the next vertex
    }
  }
  for (int pi : set.order) {
    const Piece& p = set.pieces[static_cast<size_t>(pi)];
    if (p.cut.size() < 3) continue;
    const Vec2 c = Centroid(p.cut);
    g.G(0, "TEXT"), g.G(5, h.New()), g.G(330, model), g.G(100, "AcDbEntity"), g.G(8, "NUMBERS");
    g.G(100, "AcDbText"), g.P(10, c.x, c.y), g.R(40, kTextHeight), g.G(1, std::to_string(p.number));
    g.I(72, 1), g.P(11, c.x, c.y), g.G(100, "AcDbText"), g.I(73, 2);
  }
  g.EndSec();
}

void WriteObjects(Groups& g, Handles& h) {
  g.Section("OBJECTS");
  const std::string root = h.New(), group = h.New();
  g.G(0, "DICTIONARY"), g.G(5, root), g.G(330, "0"), g.G(100, "AcDbDictionary"), g.I(281, 1);
  g.G(3, "ACAD_GROUP"), g.G(350, group);
  g.G(0, "DICTIONARY"), g.G(5, group), g.G(330, root), g.G(100, "AcDbDictionary"), g.I(281, 1);
  g.EndSec();
}

std::string WriteR2000(const PieceSet& set, const DxfOptions& o) {
  const Extents ex = WindowExtents(set);
  Handles h;
  Groups body;
  body.Section("CLASSES");
  body.EndSec();
  const Spaces sp = WriteTables(body, h, set, o, ex);
  WriteBlocks(body, h, sp);
  WriteEntities(body, h, set, o, sp.model);
  WriteObjects(body, h);
  body.G(0, "EOF");
  // The header last: $HANDSEED is the next free handle.
  Groups g;
  if (!o.title.empty()) g.G(999, o.title);
  g.Section("HEADER");
  g.G(9, "$ACADVER"), g.G(1, "AC1015");
  g.G(9, "$DWGCODEPAGE"), g.G(3, "ANSI_1252");
  g.G(9, "$INSBASE"), g.P(10, 0, 0);
  g.G(9, "$EXTMIN"), g.P(10, ex.x0, ex.y0);
  g.G(9, "$EXTMAX"), g.P(10, ex.x1, ex.y1);
  g.G(9, "$INSUNITS"), g.I(70, 4);
  g.G(9, "$MEASUREMENT"), g.I(70, 1);
  g.G(9, "$HANDSEED"), g.G(5, Handles::Hex(h.next));
  g.EndSec();
  return g.s + body.s;
}

}  // namespace

std::string PatternDxf(const PieceSet& set, const DxfOptions& options) {
  return options.version == DxfVersion::R12 ? WriteR12(set, options) : WriteR2000(set, options);
}

}  // namespace glassgen
