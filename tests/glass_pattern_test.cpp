// The pattern knows the glass: NAME.svg has a grain layer with an arrow
// inside every piece whose glass has a grain, along it; the legend names
// glasses by code and name; the bill of materials (CSV, JSON, the PDF)
// adds up: glass area = the pieces' templates, cost = sheets x sheet area x
// price per glass, plus pieces x --price-per-piece.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include "support/support.h"

namespace {

const std::string kBin = GLASSGEN_BIN;

// Two glasses with a grain (streaky, rippled), one without; priced.
const char* kCatalog =
    "code,name,maker,type,surface,color,color2,price_m2,sheet_mm\n"
    "S1,sunset,test,streaky,smooth,#a8201a,#e39a2b,120,300x200\n"
    "R1,river,test,cathedral,rippled,#3b62b0,,80,300x300\n"
    "K1,amber,test,cathedral,smooth,#c47a19,,60.5,250x250\n";

struct Made {
  std::string dir;
  nlohmann::json json;
  std::string svg, csv;
};

Made Make(const glassgen_test::Scratch& s, const std::string& extra, const std::string& formats = "json,svg,bom,pdf") {
  Made r;
  r.dir = s.path();
  EXPECT_TRUE(glassgen_test::WriteFile(r.dir + "/cat.csv", kCatalog));
  const auto g = glassgen_test::Shell(kBin + " window -q --name Gp --size 400x300 --cell 60 --seed 4 --catalog '" + r.dir +
                                      "/cat.csv' --palette catalog --formats " + formats + " --out '" + r.dir + "/out' " +
                                      extra);
  EXPECT_EQ(g.code, 0) << g.out;
  r.json = nlohmann::json::parse(glassgen_test::Slurp(r.dir + "/out/Gp.json"));
  r.svg = glassgen_test::Slurp(r.dir + "/out/Gp.svg");
  r.csv = glassgen_test::Slurp(r.dir + "/out/Gp_bom.csv");
  return r;
}

bool InsideConvex(const std::vector<std::pair<double, double>>& poly, double x, double y) {
  for (size_t k = 0; k < poly.size(); ++k) {
    auto [ax, ay] = poly[k];
    auto [bx, by] = poly[(k + 1) % poly.size()];
    if ((bx - ax) * (y - ay) - (by - ay) * (x - ax) < 0) return false;
  }
  return true;
}

TEST(GlassPattern, GrainArrowsLieInsideTheirPiecesAlongTheGrain) {
  glassgen_test::Scratch s("glass_pattern_arrows");
  const Made r = Make(s, "");
  const double H = r.json.at("window").at("height").get<double>();
  // The grain layer: its own Inkscape layer, one path per arrow.
  const size_t layer = r.svg.find("inkscape:label=\"grain\"");
  ASSERT_NE(layer, std::string::npos);
  const std::string body = r.svg.substr(layer, r.svg.find("</g>", layer) - layer);
  std::map<int, std::vector<double>> arrows;  // piece number -> 10 coordinates
  const std::regex path("id=\"grain-(\\d+)\" d=\"M([^ ]+) L([^ ]+) M([^ ]+) L([^ ]+) L([^\"]+)\"");
  for (std::sregex_iterator it(body.begin(), body.end(), path), end; it != end; ++it) {
    std::vector<double> v;
    for (int k = 2; k <= 6; ++k) {
      const std::string xy = (*it)[k];
      v.push_back(std::stod(xy.substr(0, xy.find(','))));
      v.push_back(H - std::stod(xy.substr(xy.find(',') + 1)));  // back to y up
    }
    arrows[std::stoi((*it)[1])] = v;
  }
  std::map<std::string, bool> grained;
  for (const auto& g : r.json.at("glasses")) grained[g.at("code")] = g.at("grain").get<bool>();
  int with = 0, without = 0;
  for (const auto& c : r.json.at("cells")) {
    if (c.at("cut").empty() || c.at("piece").get<int>() == 0) continue;
    const int number = c.at("piece");
    const bool want = grained.at(c.at("code"));
    if (!want) {
      EXPECT_FALSE(arrows.count(number)) << "piece " << number << " (" << c.at("code") << ") has no grain";
      ++without;
      continue;
    }
    ASSERT_TRUE(arrows.count(number)) << "piece " << number << " (" << c.at("code") << ") needs a grain arrow";
    ++with;
    std::vector<std::pair<double, double>> cut;
    for (const auto& v : c.at("cut")) cut.push_back({v[0].get<double>(), v[1].get<double>()});
    const auto& a = arrows[number];
    for (int k = 0; k < 5; ++k) EXPECT_TRUE(InsideConvex(cut, a[2 * k], a[2 * k + 1])) << "piece " << number << " point " << k;
    const double deg = std::atan2(a[3] - a[1], a[2] - a[0]) * 180 / M_PI;
    double diff = std::fmod(std::fabs(deg - c.at("grain").get<double>()) + 360, 360.0);
    diff = std::min(diff, 360 - diff);
    EXPECT_LT(diff, 0.01) << "piece " << number << ": arrow at " << deg << ", grain " << c.at("grain");
    EXPECT_GT(std::hypot(a[2] - a[0], a[3] - a[1]), 3) << "piece " << number;
  }
  std::printf("glass pattern: %d grain arrows, %d pieces without grain\n", with, without);
  EXPECT_GT(with, 5);
  EXPECT_GT(without, 2);
  EXPECT_EQ(arrows.size(), static_cast<size_t>(with));
  // The legend names glasses by code and name; the labels carry the code.
  EXPECT_NE(r.svg.find("S1 sunset: "), std::string::npos);
  EXPECT_NE(r.svg.find("K1 amber: "), std::string::npos);
}

TEST(GlassPattern, BillOfMaterialsAddsUpToThePiecesAndPrices) {
  glassgen_test::Scratch s("glass_pattern_bom");
  const Made r = Make(s, "--price-per-piece 2.5");
  const auto& bom = r.json.at("bom");
  // Per code: pieces and template area from the cells (the cut of each piece's first cell).
  std::map<std::string, double> area;
  std::map<std::string, int> pieces;
  for (const auto& c : r.json.at("cells")) {
    if (c.at("cut").empty()) continue;
    double a = 0;
    const auto& p = c.at("cut");
    for (size_t k = 0; k < p.size(); ++k)
      a += p[k][0].get<double>() * p[(k + 1) % p.size()][1].get<double>() -
           p[(k + 1) % p.size()][0].get<double>() * p[k][1].get<double>();
    area[c.at("code")] += a / 2 * 1e-6, ++pieces[c.at("code")];
  }
  std::map<std::string, std::pair<double, std::pair<double, double>>> price;  // code -> price, sheet
  price["S1"] = {120, {300, 200}}, price["R1"] = {80, {300, 300}}, price["K1"] = {60.5, {250, 250}};
  double glass_cost = 0, total_area = 0;
  int total_pieces = 0;
  for (const auto& g : bom.at("glass")) {
    const std::string code = g.at("code");
    EXPECT_NEAR(g.at("area_m2").get<double>(), area[code], 1e-12) << code;
    EXPECT_EQ(g.at("pieces").get<int>(), pieces[code]) << code;
    const auto [p, sheet] = price[code];
    const int sheets = g.at("sheets");
    EXPECT_GE(sheets * sheet.first * sheet.second * 1e-6, g.at("area_m2").get<double>()) << code << ": sheets hold the glass";
    EXPECT_NEAR(g.at("cost").get<double>(), sheets * sheet.first * sheet.second * 1e-6 * p, 1e-9) << code;
    glass_cost += g.at("cost").get<double>(), total_area += area[code], total_pieces += pieces[code];
  }
  EXPECT_NEAR(bom.at("glass_area_m2").get<double>(), total_area, 1e-12);
  EXPECT_EQ(bom.at("pieces").get<int>(), total_pieces);
  const auto& cost = bom.at("cost");
  EXPECT_NEAR(cost.at("glass").get<double>(), glass_cost, 1e-9);
  EXPECT_NEAR(cost.at("labour").get<double>(), 2.5 * total_pieces, 1e-9);
  EXPECT_NEAR(cost.at("total").get<double>(), glass_cost + 2.5 * total_pieces, 1e-9);
  // The CSV's cost rows say the same (to the cent).
  char want[64];
  std::snprintf(want, sizeof want, "cost,total,,,,,,,,,,,,%.2f\n", glass_cost + 2.5 * total_pieces);
  EXPECT_NE(r.csv.find(want), std::string::npos) << r.csv;
  // The PDF's legend page states the cost (poppler's pdftotext).
  const auto text = glassgen_test::Shell("pdftotext '" + r.dir + "/out/Gp_pattern.pdf' -");
  ASSERT_EQ(text.code, 0) << text.out;
  std::snprintf(want, sizeof want, "cost %.2f", glass_cost + 2.5 * total_pieces);
  EXPECT_NE(text.out.find(want), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("S1 sunset"), std::string::npos);
}

// One SVG and one DXF per nested sheet, read back by rsvg-convert and by
// ezdxf (Debian's): each holds the templates of its sheet, nothing else.
TEST(GlassPattern, EverySheetIsAnSvgAndADxfThatReadersOpen) {
  glassgen_test::Scratch s("glass_pattern_sheets");
  const Made r = Make(s, "", "json,svg,dxf");
  std::vector<std::string> stems;
  for (const auto& g : r.json.at("bom").at("glass")) {
    const std::string code = g.at("code");
    const int sheets = g.at("sheets");
    ASSERT_GE(sheets, 1) << code;
    for (int k = 1; k <= sheets; ++k) stems.push_back(r.dir + "/out/Gp_sheet_" + code + "_" + std::to_string(k));
    EXPECT_NE(glassgen_test::Shell("test -e '" + r.dir + "/out/Gp_sheet_" + code + "_" + std::to_string(sheets + 1) +
                                   ".svg'").code, 0) << "no sheet beyond " << sheets;
  }
  ASSERT_GE(stems.size(), 3u);
  // One python for every DXF: templates and audit errors per file.
  std::string args;
  for (const auto& st : stems) args += " '" + st + ".dxf'";
  const auto dxf = glassgen_test::Shell(
      "/usr/bin/python3 -c \"import ezdxf, sys\nfor f in sys.argv[1:]:\n d = ezdxf.readfile(f); a = d.audit(); "
      "print(len(d.modelspace().query('LWPOLYLINE')), len(a.errors))\"" + args);
  ASSERT_EQ(dxf.code, 0) << dxf.out;
  std::istringstream lines(dxf.out);
  for (const auto& st : stems) {
    const auto svg = glassgen_test::Shell("rsvg-convert -w 200 '" + st + ".svg' -o '" + st + ".png'");
    EXPECT_EQ(svg.code, 0) << st << ".svg: " << svg.out;
    int polylines = -1, errors = -1;
    ASSERT_TRUE(lines >> polylines >> errors) << dxf.out;
    EXPECT_EQ(errors, 0) << st;
    const std::string text = glassgen_test::Slurp(st + ".svg");
    int paths = 0;
    for (size_t p = text.find("<path id=\"cut-"); p != std::string::npos; p = text.find("<path id=\"cut-", p + 1)) ++paths;
    EXPECT_EQ(polylines, paths) << st << ": the DXF and the SVG hold the same templates";
    EXPECT_GT(paths, 0) << st;
  }
}

// With copper foil the foil length is the sum of the templates' perimeters.
TEST(GlassPattern, FoilIsThePiecesPerimeters) {
  glassgen_test::Scratch s("glass_pattern_foil");
  const Made r = Make(s, "--joining foil");
  double perimeter = 0;
  for (const auto& c : r.json.at("cells")) {
    const auto& p = c.at("cut");
    for (size_t k = 0; k < p.size(); ++k)
      perimeter += std::hypot(p[(k + 1) % p.size()][0].get<double>() - p[k][0].get<double>(),
                              p[(k + 1) % p.size()][1].get<double>() - p[k][1].get<double>());
  }
  EXPECT_NEAR(r.json.at("bom").at("foil").at("length_m").get<double>(), perimeter * 1e-3, 1e-9);
}

}  // namespace
