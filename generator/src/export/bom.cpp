#include "export/bom.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "color/palette.h"
#include "util/format.h"
#include "util/json_writer.h"

namespace glassgen {

bool CodeLess(const std::string& a, const std::string& b) {
  auto split = [](const std::string& s) {
    size_t k = s.size();
    while (k > 0 && std::isdigit(static_cast<unsigned char>(s[k - 1]))) --k;
    long long n = k < s.size() && s.size() - k < 18 ? std::stoll(s.substr(k)) : -1;
    return std::make_pair(s.substr(0, k), n);
  };
  auto pa = split(a), pb = split(b);
  if (pa != pb) return pa < pb;
  return a < b;
}


namespace {

double Perimeter(const Polygon& p) {
  double s = 0;
  for (size_t k = 0; k < p.size(); ++k) s += Length(p[(k + 1) % p.size()] - p[k]);
  return s;
}

// Copper foil instead of inner came: each piece's template wrapped once.
void FoilBom(const PieceSet& set, Bom& b) {
  double mm = 0;
  int wrapped = 0;
  for (const Piece& p : set.pieces)
    if (!p.covered) mm += p.cut_bulges.empty() ? Perimeter(p.cut) : RingLength(CutRing(p)), ++wrapped;
  b.foil = true;
  b.inner_came_face = 0, b.inner_came_m = 0, b.inner_lengths = 0;
  b.foil_m = mm * 1e-3;
  b.foil_order_m = (mm + wrapped * kFoilOverlapMm) * (1 + kFoilWaste) * 1e-3;
  b.foil_rolls = static_cast<int>(std::ceil(b.foil_order_m / kFoilRollM - 1e-12));
}

}  // namespace

Bom ComputeBom(const Layout& layout, const PieceSet& set, const std::vector<std::string>& codes,
               const std::vector<uint32_t>& colors, double inner_face, double border_face, double waste, bool foil) {
  Bom b;
  b.waste = waste;
  b.inner_came_face = inner_face;
  b.border_came_face = border_face;
  std::map<std::string, BomGlass, bool (*)(const std::string&, const std::string&)> by_code(CodeLess);
  for (size_t pi = 0; pi < set.pieces.size(); ++pi) {
    if (set.pieces[pi].covered) continue;
    BomGlass& g = by_code[codes[pi]];
    if (g.pieces == 0) g.code = codes[pi], g.color = colors[pi];
    ++g.pieces;
    g.area_mm2 += set.pieces[pi].cut_area;
    b.glass_area_mm2 += set.pieces[pi].cut_area;
  }
  for (auto& [code, g] : by_code) b.glass.push_back(g);
  b.pieces = static_cast<int>(set.order.size());
  double inner = 0;
  for (const LeadEdge& l : set.lead) inner += LeadLength(l);  // along the curves
  const Polygon& out = layout.outline.polygon;
  b.inner_came_m = inner * 1e-3;
  b.border_came_m = border_face > 0 ? Perimeter(out) * 1e-3 : 0;
  b.inner_lengths = static_cast<int>(std::ceil(b.inner_came_m / kSixFeetM - 1e-12));
  b.border_lengths = static_cast<int>(std::ceil(b.border_came_m / kSixFeetM - 1e-12));
  if (foil) FoilBom(set, b);
  // Joints: every lead-network vertex an interior edge reaches (by id: the
  // subdivision shares them), plus sharp outline corners the lead does not
  // already end on.
  std::vector<char> used(set.vertices.size(), 0);
  for (const LeadEdge& l : set.lead) used[static_cast<size_t>(l.va)] = used[static_cast<size_t>(l.vb)] = 1;
  int joints = 0;
  for (char u : used) joints += u;
  const double cos15 = std::cos(15 * M_PI / 180);
  for (size_t k = 0; k < out.size(); ++k) {
    Vec2 u = out[k] - out[(k + out.size() - 1) % out.size()], w = out[(k + 1) % out.size()] - out[k];
    if (!(Dot(u, w) < cos15 * Length(u) * Length(w))) continue;
    bool on_lead = false;
    for (size_t v = 0; v < set.vertices.size() && !on_lead; ++v) on_lead = used[v] && set.vertices[v] == out[k];
    joints += !on_lead;
  }
  b.joints = joints;
  return b;
}

void SetGlassCosts(Bom& b, const std::function<GlassCostInfo(const std::string&)>& info, double price_per_piece) {
  b.glass_cost = 0;
  b.priced = price_per_piece > 0;
  for (BomGlass& g : b.glass) {
    const GlassCostInfo i = info(g.code);
    g.name = i.name, g.price_m2 = i.price_m2, g.sheet_w = i.sheet_w, g.sheet_h = i.sheet_h, g.sheets = i.sheets;
    g.cost = g.sheets * g.sheet_w * g.sheet_h * 1e-6 * g.price_m2;
    b.glass_cost += g.cost;
    b.priced = b.priced || g.price_m2 > 0;
  }
  b.price_per_piece = price_per_piece;
  b.labour_cost = b.pieces * price_per_piece;
  b.total_cost = b.glass_cost + b.labour_cost;
}

namespace {
// A CSV field: names may hold commas or quotes.
std::string Csv(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

std::string BomToCsv(const Bom& b) {
  // The last four columns (glass rows and the cost rows; the others end at
  // count): the glass's name, its sheets, its price per m^2 (labour: per
  // piece) and the cost.
  std::string s =
      "section,item,color,pieces,area_m2,waste_factor,order_area_m2,length_m,lengths_6ft,count,name,sheets,price,cost\n";
  for (const BomGlass& g : b.glass) {
    s += "glass," + g.code + "," + HexColor(g.color) + "," + std::to_string(g.pieces) + "," +
         Fixed(g.area_mm2 * 1e-6, 6) + "," + Fixed(b.waste, 2) + "," + Fixed(g.area_mm2 * 1e-6 * (1 + b.waste), 6) +
         ",,,," + Csv(g.name) + "," + (g.sheets > 0 ? std::to_string(g.sheets) : "") + "," +
         (g.price_m2 > 0 ? Fixed(g.price_m2, 2) : "") + "," + (g.price_m2 > 0 ? Fixed(g.cost, 2) : "") + "\n";
  }
  s += "glass,total,," + std::to_string(b.pieces) + "," + Fixed(b.glass_area_mm2 * 1e-6, 6) + "," +
       Fixed(b.waste, 2) + "," + Fixed(b.glass_area_mm2 * 1e-6 * (1 + b.waste), 6) + ",,,\n";
  if (b.foil) {
    s += "foil,copper foil 7/32 in (" + Fixed(kFoilWidthMm, 2) + " mm) round every piece,," + std::to_string(b.pieces) +
         ",,,," + Fixed(b.foil_m, 4) + ",,\n";
    s += "foil,order in 36 yd rolls (1/4 in lap per piece),,,," + Fixed(kFoilWaste, 2) + ",," +
         Fixed(b.foil_order_m, 3) + ",," + std::to_string(b.foil_rolls) + "\n";
  } else {
    s += "came,inner H came " + Shortest(b.inner_came_face) + " mm,,,,,," + Fixed(b.inner_came_m, 3) + "," +
         std::to_string(b.inner_lengths) + ",\n";
  }
  s += "came,border came " + Shortest(b.border_came_face) + " mm,,,,,," + Fixed(b.border_came_m, 3) + "," +
       std::to_string(b.border_lengths) + ",\n";
  s += "solder,joints,,,,,,,," + std::to_string(b.joints) + "\n";
  s += "pieces,total,,,,,,,," + std::to_string(b.pieces) + "\n";
  if (b.priced) {
    s += "cost,glass,,,,,,,,,,,," + Fixed(b.glass_cost, 2) + "\n";
    s += "cost,labour,," + std::to_string(b.pieces) + ",,,,,,,,," + Fixed(b.price_per_piece, 2) + "," +
         Fixed(b.labour_cost, 2) + "\n";
    s += "cost,total,,,,,,,,,,,," + Fixed(b.total_cost, 2) + "\n";
  }
  return s;
}

void WriteBomJson(const Bom& b, JsonWriter& w) {
  w.Raw("{").Key("glass", false).Raw("[");
  for (size_t k = 0; k < b.glass.size(); ++k) {
    const BomGlass& g = b.glass[k];
    w.Raw(k ? ", {" : "{").Key("code", false).String(g.code).Key("color").String(HexColor(g.color));
    w.Key("pieces").Int(g.pieces).Key("area_m2").Number(g.area_mm2 * 1e-6);
    w.Key("order_area_m2").Number(g.area_mm2 * 1e-6 * (1 + b.waste));
    if (!g.name.empty()) w.Key("name").String(g.name);
    if (g.sheets > 0) w.Key("sheets").Int(g.sheets).Key("sheet_mm").Raw("[").Number(g.sheet_w).Raw(", ").Number(g.sheet_h).Raw("]");
    if (g.price_m2 > 0) w.Key("price_m2").Number(g.price_m2).Key("cost").Number(g.cost);
    w.Raw("}");
  }
  w.Raw("]").Key("waste_factor").Number(b.waste).Key("glass_area_m2").Number(b.glass_area_mm2 * 1e-6);
  if (b.foil) {
    w.Key("foil").Raw("{").Key("width_mm", false).Number(kFoilWidthMm).Key("length_m").Number(b.foil_m);
    w.Key("lap_mm").Number(kFoilOverlapMm).Key("waste_factor").Number(kFoilWaste);
    w.Key("order_m").Number(b.foil_order_m).Key("roll_m").Number(kFoilRollM).Key("rolls").Int(b.foil_rolls).Raw("}");
    w.Key("came").Raw("{").Key("border", false);  // no inner came
  } else {
    w.Key("came").Raw("{").Key("inner", false).Raw("{").Key("face_mm", false).Number(b.inner_came_face);
    w.Key("length_m").Number(b.inner_came_m).Key("lengths_6ft").Int(b.inner_lengths).Raw("}");
    w.Key("border");
  }
  w.Raw("{").Key("face_mm", false).Number(b.border_came_face);
  w.Key("length_m").Number(b.border_came_m).Key("lengths_6ft").Int(b.border_lengths).Raw("}}");
  w.Key("solder_joints").Int(b.joints).Key("pieces").Int(b.pieces);
  if (b.priced) {
    w.Key("cost").Raw("{").Key("glass", false).Number(b.glass_cost).Key("price_per_piece").Number(b.price_per_piece);
    w.Key("labour").Number(b.labour_cost).Key("total").Number(b.total_cost).Raw("}");
  }
  w.Raw("}");
}

}  // namespace glassgen
