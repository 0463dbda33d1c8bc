// glass/: the catalogue (parsing, errors with line numbers, the built-in one
// round-tripping), nearest glass in CIELAB against an independent Lab
// formula, and the piece's longest direction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "glass/catalog.h"
#include "glass/glass.h"
#include "util/error.h"

namespace glassgen {
namespace {

// The message of the InputError `f` throws ("" if none).
template <class F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Catalog, BuiltinRoundTripsThroughItsCsv) {
  const Catalog a = BuiltinCatalog();
  const Catalog b = ParseCatalog(CatalogCsv(a), "round trip");
  ASSERT_EQ(a.glasses.size(), b.glasses.size());
  for (size_t k = 0; k < a.glasses.size(); ++k) {
    const Glass &x = a.glasses[k], &y = b.glasses[k];
    EXPECT_EQ(x.code, y.code);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.maker, y.maker);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.surface, y.surface);
    EXPECT_EQ(x.srgb, y.srgb);
    EXPECT_EQ(x.srgb2, y.srgb2);
    EXPECT_EQ(x.price_m2, y.price_m2);
    EXPECT_EQ(x.sheet_w, y.sheet_w);
    EXPECT_EQ(x.sheet_h, y.sheet_h);
  }
  // Every type and surface is in it, each glass by a generic maker.
  std::set<GlassType> types;
  std::set<GlassSurface> surfaces;
  for (const Glass& g : a.glasses) {
    types.insert(g.type), surfaces.insert(g.surface);
    EXPECT_EQ(g.maker, "generic");
  }
  EXPECT_EQ(types.size(), 6u);
  EXPECT_EQ(surfaces.size(), 6u);
}

TEST(Catalog, CsvAndJsonGiveTheSameGlasses) {
  const std::string csv =
      "# a comment\n"
      "code,name,type,color,surface,price_ft2,sheet_mm,color2\n"
      "\n"
      "R1,ruby,streaky,#9b111e,rippled,10,610x305,#ffcc00\n";
  const std::string json =
      "{\"format\": \"glassgen-catalog\", \"version\": 1, \"glasses\": [\n"
      "  {\"code\": \"R1\", \"name\": \"ruby\", \"type\": \"streaky\", \"color\": \"#9b111e\", \"surface\": \"rippled\",\n"
      "   \"price_ft2\": 10, \"sheet_mm\": [610, 305], \"color2\": \"#ffcc00\"}]}\n";
  for (const std::string& text : {csv, json}) {
    const Catalog c = ParseCatalog(text, "mine");
    ASSERT_EQ(c.glasses.size(), 1u);
    const Glass& g = c.glasses[0];
    EXPECT_EQ(g.type, GlassType::Streaky);
    EXPECT_EQ(g.surface, GlassSurface::Rippled);
    EXPECT_EQ(g.srgb, 0x9b111eu);
    EXPECT_EQ(g.srgb2, 0xffcc00u);
    EXPECT_NEAR(g.price_m2, 10 / 0.09290304, 1e-9);
    EXPECT_EQ(g.sheet_w, 610);
    EXPECT_EQ(g.sheet_h, 305);
    EXPECT_TRUE(HasGrain(g.type, g.surface));
  }
}

TEST(Catalog, BadFilesNameTheLine) {
  const std::string head = "code,name,type,color\n";
  struct Case {
    std::string text, want;
  } cases[] = {
      {"code,name,type\nR1,ruby,cathedral\n", "mine: line 1: missing column 'color'"},
      {head + "R1,ruby,cathedral,#9b111e\nR2,red,cathedral,#zz0000\n", "mine: line 3: glass R2: color '#zz0000' is not a colour"},
      {head + "R1,ruby,cathedral,#9b111e\n\nR1,red,cathedral,#ff0000\n", "mine: line 4: duplicate code R1"},
      {head + "R1,ruby,glassy,#9b111e\n", "mine: line 2: glass R1: unknown type 'glassy'"},
      {head + "R1,ruby,cathedral\n", "mine: line 2: 3 fields, the header has 4"},
      {"code,name,type,color,weight\n", "mine: line 1: unknown column 'weight'"},
      {"{\"format\": \"glassgen-catalog\", \"version\": 1, \"glasses\": [\n"
       "  {\"code\": \"A\", \"name\": \"a\", \"type\": \"cathedral\", \"color\": \"#000000\"},\n"
       "  {\"code\": \"A\", \"name\": \"b\",\n   \"type\": \"cathedral\", \"color\": \"#ffffff\"}]}\n",
       "mine: line 3: duplicate code A"},
      {"{\"format\": \"glassgen-catalog\", \"version\": 1, \"glasses\": [\n  {\"code\": \"A\",\n  \"name\": }]}",
       "mine: line 3: not valid JSON"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf([&] { ParseCatalog(c.text, "mine"); });
    EXPECT_EQ(e.substr(0, c.want.size()), c.want) << c.text;
  }
}

// CIE L*a*b* (D65) of an sRGB colour: the textbook formulas, written here
// apart from the library's.
std::array<double, 3> ReferenceLab(uint32_t srgb) {
  double lin[3];
  for (int k = 0; k < 3; ++k) {
    const double c = ((srgb >> (16 - 8 * k)) & 0xff) / 255.0;
    lin[k] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  const double X = 0.4124 * lin[0] + 0.3576 * lin[1] + 0.1805 * lin[2];
  const double Y = 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2];
  const double Z = 0.0193 * lin[0] + 0.1192 * lin[1] + 0.9505 * lin[2];
  auto f = [](double t) { return t > 216.0 / 24389 ? std::cbrt(t) : (24389.0 / 27 * t + 16) / 116; };
  const double fx = f(X / 0.95047), fy = f(Y), fz = f(Z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

TEST(Catalog, SnapsToTheNearestGlassInCielab) {
  const Catalog c = BuiltinCatalog();
  std::mt19937 rng(5);
  int checked = 0, differs_from_rgb = 0;
  for (int t = 0; t < 500; ++t) {
    const uint32_t colour = rng() & 0xffffff;
    const auto want = ReferenceLab(colour);
    double best = 1e300, second = 1e300, best_rgb = 1e300;
    int nearest = -1, nearest_rgb = -1;
    for (size_t k = 0; k < c.glasses.size(); ++k) {
      const auto g = ReferenceLab(c.glasses[k].srgb);
      const double d = std::hypot(g[0] - want[0], g[1] - want[1], g[2] - want[2]);
      if (d < best) second = best, best = d, nearest = static_cast<int>(k);
      else if (d < second) second = d;
      double drgb = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const int a = (colour >> (16 - 8 * ch)) & 0xff, b = (c.glasses[k].srgb >> (16 - 8 * ch)) & 0xff;
        drgb += (a - b) * (a - b);
      }
      if (drgb < best_rgb) best_rgb = drgb, nearest_rgb = static_cast<int>(k);
    }
    if (second - best < 0.05) continue;  // a near tie: rounding of the two Lab formulas may decide it
    EXPECT_EQ(NearestGlass(c, colour), nearest) << std::hex << colour;
    differs_from_rgb += nearest != nearest_rgb;
    ++checked;
  }
  EXPECT_GT(checked, 450);
  EXPECT_GT(differs_from_rgb, 0) << "CIELAB and sRGB distances should disagree somewhere";
}

TEST(Glass, LongestDirectionOfARotatedRectangle) {
  for (double deg : {0.0, 17.0, 45.0, 90.0, 133.0, 179.0}) {
    const double a = deg * M_PI / 180;
    const Vec2 u{std::cos(a), std::sin(a)}, v{-std::sin(a), std::cos(a)}, o{1000, -500};
    const Polygon rect = {o - 40 * u - 10 * v, o + 40 * u - 10 * v, o + 40 * u + 10 * v, o - 40 * u + 10 * v};
    EXPECT_NEAR(LongestDirection(rect), deg, 1e-6) << deg;
  }
  EXPECT_EQ(LongestDirection({{0, 0}, {10, 0}, {10, 10}, {0, 10}}), 0) << "a square has none";
}

}  // namespace
}  // namespace glassgen
