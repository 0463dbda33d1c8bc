#include "pattern/dxf.h"

#include <algorithm>
#include <charconv>

namespace glassgen {
namespace {

std::string Num(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v == 0 ? 0.0 : v);
  return std::string(buf, r.ptr);
}

// One group: code line, value line.
void G(std::string& s, int code, const std::string& value) {
  s += std::to_string(code);
  s += '\n';
  s += value;
  s += '\n';
}

void LayerEntry(std::string& s, const char* name, int color) {
  G(s, 0, "LAYER");
  G(s, 2, name);
  G(s, 70, "0");
  G(s, 62, std::to_string(color));
  G(s, 6, "CONTINUOUS");
}

}  // namespace

std::string PatternDxf(const PieceSet& set) {
  std::string s;
  G(s, 0, "SECTION");
  G(s, 2, "HEADER");
  G(s, 9, "$ACADVER");
  G(s, 1, "AC1014");
  G(s, 9, "$INSUNITS");
  G(s, 70, "4");
  G(s, 9, "$MEASUREMENT");
  G(s, 70, "1");
  G(s, 0, "ENDSEC");
  G(s, 0, "SECTION");
  G(s, 2, "TABLES");
  G(s, 0, "TABLE");
  G(s, 2, "LAYER");
  G(s, 70, "2");
  LayerEntry(s, "CUT", 1);
  LayerEntry(s, "NUMBERS", 7);
  G(s, 0, "ENDTAB");
  G(s, 0, "ENDSEC");
  G(s, 0, "SECTION");
  G(s, 2, "ENTITIES");
  for (int pi : set.order) {
    const Piece& p = set.pieces[static_cast<size_t>(pi)];
    if (p.cut.size() < 3) continue;
    G(s, 0, "LWPOLYLINE");
    G(s, 8, "CUT");
    G(s, 62, "1");
    G(s, 90, std::to_string(p.cut.size()));
    G(s, 70, "1");
    for (Vec2 v : p.cut) {
      G(s, 10, Num(v.x));
      G(s, 20, Num(v.y));
    }
  }
  for (int pi : set.order) {
    const Piece& p = set.pieces[static_cast<size_t>(pi)];
    if (p.cut.size() < 3) continue;
    Vec2 c = Centroid(p.cut);
    G(s, 0, "TEXT");
    G(s, 8, "NUMBERS");
    G(s, 10, Num(c.x));
    G(s, 20, Num(c.y));
    G(s, 30, "0");
    G(s, 40, "3");
    G(s, 1, std::to_string(p.number));
    G(s, 72, "1");  // centred
    G(s, 11, Num(c.x));
    G(s, 21, Num(c.y));
    G(s, 31, "0");
  }
  G(s, 0, "ENDSEC");
  G(s, 0, "EOF");
  return s;
}

}  // namespace glassgen
