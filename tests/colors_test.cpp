// The colour stage: UDN uniformity (Kolmogorov-Smirnov), neighbour relation,
// seeds that change colours, distinct neighbours, palettes, image colours.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "color/colors.h"
#include "color/palette.h"
#include "color/udn_noise.h"
#include "util/error.h"
#include "support/support.h"

namespace glassgen {
namespace {

Layout MakeLayout(double w, double h, double cell, uint64_t seed, int64_t oi = 0, int64_t oj = 0) {
  Lattice l;
  l.cell_w = l.cell_h = cell, l.jitter = 1, l.seed = seed, l.origin_i = oi, l.origin_j = oj;
  return ComputeCells(MakeOutline(OutlineKind::Rect, w, h, 0.1), l, CellOptions{2});
}

// Largest gap between the empirical CDF of `v` and the uniform CDF.
double KsUniform(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  double d = 0;
  for (size_t k = 0; k < v.size(); ++k) d = std::max({d, (k + 1) / n - v[k], v[k] - k / n});
  return d;
}

// The distribution compiled in at build time (udn_table_gen) is what the
// noise functions compute now, bit for bit, and sorted.
TEST(Udn, BuiltInTableIsTheComputedDistribution) {
  const std::vector<double> computed = detail::ComputeUdnTable();
  ASSERT_EQ(computed.size(), detail::kUdnTableSize);
  size_t differ = 0;
  for (size_t k = 0; k < computed.size(); ++k)
    if (std::memcmp(&computed[k], &detail::kUdnTable[k], sizeof(double)) != 0) ++differ;
  EXPECT_EQ(differ, 0u);
  EXPECT_TRUE(std::is_sorted(detail::kUdnTable, detail::kUdnTable + detail::kUdnTableSize));
  EXPECT_LT(detail::kUdnTable[0], detail::kUdnTable[detail::kUdnTableSize - 1]);
}

// UDN over a 1000 x 1000-cell window: the same function ComputeColors uses
// per cell (checked below), evaluated straight from the lattice.
std::vector<double> UdnWindow(uint64_t seed, uint64_t color_seed, int64_t oi, int64_t oj, int n = 1000) {
  Lattice l;
  l.seed = seed, l.origin_i = oi, l.origin_j = oj;
  const uint64_t key = ColorKey(seed, color_seed, 1);
  std::vector<double> v;
  v.reserve(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      Vec2 o = l.SiteOffset(i, j);
      v.push_back(UdnValue(oi + i, oj + j, o.x, o.y, key));
    }
  return v;
}

TEST(Udn, UniformOverMillionCellsKsBelow002) {
  struct Case { uint64_t seed, cseed; int64_t oi, oj; };
  for (Case c : {Case{1, 0, 0, 0}, Case{7, 3, 0, 0}, Case{2, 0, 1000000000000LL, -5000000000LL}}) {
    auto v = UdnWindow(c.seed, c.cseed, c.oi, c.oj);
    for (double x : v) ASSERT_TRUE(x >= 0 && x < 1);
    double ks = KsUniform(v);
    double mean = 0, var = 0;
    for (double x : v) mean += x / v.size();
    for (double x : v) var += (x - mean) * (x - mean) / v.size();
    std::printf("udn seed %llu color-seed %llu origin %lld,%lld: KS %.4f, mean %.4f, sd %.4f (uniform 0.2887)\n",
                (unsigned long long)c.seed, (unsigned long long)c.cseed, (long long)c.oi, (long long)c.oj, ks, mean,
                std::sqrt(var));
    EXPECT_LE(ks, 0.02) << "seed " << c.seed << " origin " << c.oi;
    EXPECT_NEAR(std::sqrt(var), 0.2887, 0.01);
  }
}

// The seed's "continuity between neighbouring regions": horizontal
// neighbours' values are correlated for udn, not for hash.
TEST(Udn, NeighboursRelatedHashIndependent) {
  const int n = 300;
  auto v = UdnWindow(1, 0, 0, 0, n);
  double sxy = 0, sxx = 0, m = 0.5;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      double a = v[static_cast<size_t>(j) * n + i] - m, b = v[static_cast<size_t>(j) * n + i + 1] - m;
      sxy += a * b, sxx += a * a;
    }
  const double corr = sxy / sxx;
  std::printf("udn neighbour correlation %.3f\n", corr);
  EXPECT_GT(corr, 0.3);
  EXPECT_LT(corr, 0.95);  // still varied
  Layout layout = MakeLayout(600, 600, 10, 1);
  ColorOptions o;
  o.source = ColorSource::Hash;
  CellColors c = ComputeColors(layout, o);
  double h_xy = 0, h_xx = 0;
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id)
    for (int nb : layout.subdivision.cell(static_cast<int>(id)).Neighbors()) {
      h_xy += (c.values[id] - 0.5) * (c.values[static_cast<size_t>(nb)] - 0.5);
      h_xx += (c.values[id] - 0.5) * (c.values[id] - 0.5);
    }
  EXPECT_LT(std::fabs(h_xy / h_xx), 0.1);
  EXPECT_LE(KsUniform(c.values), 0.05);
}

TEST(Udn, ComputeColorsUsesUdnAtEachSite) {
  Layout layout = MakeLayout(300, 200, 10, 5, 17, -4);
  ColorOptions o;
  o.seed = 5;
  CellColors c = ComputeColors(layout, o);
  ASSERT_EQ(c.values.size(), layout.subdivision.sites.size());
  const uint64_t key = ColorKey(5, 0, 1);
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
    const CellView cell = layout.subdivision.cell(static_cast<int>(id));
    Vec2 off = layout.lattice.SiteOffset(cell.index().i, cell.index().j);
    EXPECT_EQ(c.values[id], UdnValue(17 + cell.index().i, -4 + cell.index().j, off.x, off.y, key)) << id;
    EXPECT_EQ(c.colors[id], PaletteLookup(LoadPalette("--palette", "medieval"), c.values[id]).srgb);
  }
}

// Colour of each lattice index (i, j) present in the window.
std::map<std::pair<int64_t, int64_t>, uint32_t> ColorsByIndex(const Layout& layout, const CellColors& c) {
  std::map<std::pair<int64_t, int64_t>, uint32_t> m;
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) m[{layout.subdivision.cell(static_cast<int>(id)).index().i, layout.subdivision.cell(static_cast<int>(id)).index().j}] = c.colors[id];
  return m;
}

double ChangedFraction(const std::map<std::pair<int64_t, int64_t>, uint32_t>& a,
                       const std::map<std::pair<int64_t, int64_t>, uint32_t>& b) {
  size_t same = 0, n = 0;
  for (const auto& [k, v] : a) {
    auto it = b.find(k);
    if (it == b.end()) continue;
    ++n;
    same += it->second == v;
  }
  return n ? 1.0 - static_cast<double>(same) / n : 0;
}

TEST(Seeds, SeedAndColorSeedEachChangeAtLeast95Percent) {
  for (ColorSource src : {ColorSource::Udn, ColorSource::Hash}) {
    for (const char* pal : {"medieval", "cathedral", "spectrum"}) {
      SCOPED_TRACE(std::string(pal) + (src == ColorSource::Udn ? " udn" : " hash"));
      Layout a = MakeLayout(800, 800, 20, 1), b = MakeLayout(800, 800, 20, 2);
      ColorOptions o;
      o.source = src, o.palette = pal, o.seed = 1;
      auto base = ColorsByIndex(a, ComputeColors(a, o));
      ColorOptions os = o;
      os.seed = 2;
      double seed_changed = ChangedFraction(base, ColorsByIndex(b, ComputeColors(b, os)));
      ColorOptions oc = o;
      oc.color_seed = 1;
      double cseed_changed = ChangedFraction(base, ColorsByIndex(a, ComputeColors(a, oc)));
      oc.color_seed = 123456789;
      double cseed_changed2 = ChangedFraction(base, ColorsByIndex(a, ComputeColors(a, oc)));
      std::printf("%s %s: --seed changes %.1f%%, --color-seed 1 %.1f%%, 123456789 %.1f%%\n", pal,
                  src == ColorSource::Udn ? "udn" : "hash", 100 * seed_changed, 100 * cseed_changed, 100 * cseed_changed2);
      EXPECT_GE(seed_changed, 0.95);
      EXPECT_GE(cseed_changed, 0.95);
      EXPECT_GE(cseed_changed2, 0.95);
    }
  }
}

TEST(Colors, DistinctNeighborsNeverShareAnEntry) {
  for (uint64_t seed : {1, 2, 3}) {
    for (const char* pal : {"medieval", "cathedral"}) {
      Layout layout = MakeLayout(1000, 700, 15, seed);
      ColorOptions o;
      o.seed = seed, o.palette = pal;
      CellColors plain = ComputeColors(layout, o);
      o.distinct_neighbors = true;
      CellColors c = ComputeColors(layout, o);
      Palette p = LoadPalette("--palette", pal);
      size_t clashes_before = 0;
      for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
        ASSERT_TRUE(c.values[id] >= 0 && c.values[id] < 1);
        for (int nb : layout.subdivision.cell(static_cast<int>(id)).Neighbors()) {
          EXPECT_NE(c.codes[id], c.codes[static_cast<size_t>(nb)]) << pal << " seed " << seed << " cells " << id << ", " << nb;
          EXPECT_NE(c.colors[id], c.colors[static_cast<size_t>(nb)]);
          clashes_before += plain.codes[id] == plain.codes[static_cast<size_t>(nb)];
        }
      }
      EXPECT_GT(clashes_before, 0u);  // the option had something to do
    }
  }
}

TEST(Colors, DistinctNeighborsTooFewEntriesNamesTheFlag) {
  Layout layout = MakeLayout(400, 400, 10, 1);
  ColorOptions o;
  o.palette = "grey";  // 2 entries: a cell with a triangle of neighbours cannot be 2-coloured
  o.distinct_neighbors = true;
  try {
    ComputeColors(layout, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--distinct-neighbors"), std::string::npos) << e.what();
  }
}

TEST(Palette, NamedPalettesAndFiles) {
  for (const auto& n : PaletteNames()) {
    Palette p = LoadPalette("--palette", n);
    EXPECT_GE(p.entries.size(), 2u) << n;
  }
  Palette med = LoadPalette("--palette", "medieval");
  std::vector<std::string> names;
  for (const auto& e : med.entries) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"ruby", "cobalt", "amber", "emerald", "violet", "clear"}));
  for (const char* f : {"tiffany.palette", "dawn.palette"}) {
    Palette p = LoadPalette("--palette", std::string(GLASSGEN_SOURCE_DIR) + "/generator/palettes/" + f);
    EXPECT_GE(p.entries.size(), 5u) << f;
  }
  Palette d = ParsePalette("glassgen-palette 1\nmode discrete\nA #ff0000 red # comment\nB #0000ff 0.5\n", "x");
  ASSERT_EQ(d.entries.size(), 2u);
  EXPECT_EQ(d.entries[0].name, "red");
  EXPECT_EQ(d.entries[1].density, 0.5);
  EXPECT_EQ(PaletteLookup(d, 0.2).srgb, 0xff0000u);
  EXPECT_EQ(PaletteLookup(d, 0.7).srgb, 0x0000ffu);
  // Smooth: the midpoint between two entry centres is the linear-light mean.
  Palette s = ParsePalette("glassgen-palette 1\nmode smooth\nA #000000\nB #ffffff\n", "x");
  EXPECT_EQ(PaletteLookup(s, 0.5).srgb, PackSrgb(0.5, 0.5, 0.5));
  EXPECT_EQ(PaletteLookup(s, 0.1).srgb, 0x000000u);
  // Bands: lighter at the start of a band, darker at its end, same entry.
  Palette b = ParsePalette("glassgen-palette 1\nvary 0.4\nA #808080\n", "x");
  EXPECT_GT(PaletteLookup(b, 0.01).srgb & 255, PaletteLookup(b, 0.99).srgb & 255);
  for (const char* bad : {"", "glassgen-palette 2\n", "glassgen-palette 1\nA #12345\n", "glassgen-palette 1\nmode wavy\nA #123456\n",
                          "glassgen-palette 1\nA #123456 1.5\n", "glassgen-palette 1\n"}) {
    EXPECT_THROW(ParsePalette(bad, "bad.palette"), InputError) << bad;
  }
  try {
    ParsePalette("glassgen-palette 1\nA #123456\nB #zz0000\n", "bad.palette");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.palette: line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadPalette("--palette", "/nonexistent/palette"), InputError);
}

TEST(Colors, ImageMeanColourPerCell) {
  // Left half red, right half blue, a grey band at the top.
  const int w = 200, h = 100;
  std::vector<uint8_t> px(w * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &px[(y * w + x) * 3];
      if (y < 20) p[0] = p[1] = p[2] = 128;
      else if (x < w / 2) p[0] = 220, p[1] = 10, p[2] = 10;
      else p[0] = 10, p[1] = 10, p[2] = 220;
    }
  glassgen_test::Scratch scratch("colors_image");
  const std::string path = scratch / "image.png";
  ASSERT_TRUE(glassgen_test::WriteImage(path, w, h, 3, glassgen_test::Stored::kUint8, [&](int x, int y, int c) {
    return px[static_cast<size_t>(y * w + x) * 3 + static_cast<size_t>(c)] / 255.0f;
  }));
  Layout layout = MakeLayout(400, 200, 25, 3);  // image stretched 2x over the window
  ColorOptions o;
  o.source = ColorSource::Image, o.image_path = path;
  CellColors c = ComputeColors(layout, o);
  int checked = 0;
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
    double x0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (Vec2 v : layout.subdivision.cell(static_cast<int>(id)).polygon()) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
    if (y1 > 155) continue;  // touches the grey band (top 40 mm)
    if (x1 < 199) {
      EXPECT_EQ(c.colors[id], 0xdc0a0au) << id;
      ++checked;
    }
    if (x0 > 201) {
      EXPECT_EQ(c.colors[id], 0x0a0adcu) << id;
      ++checked;
    }
    // A straddling cell is a mix: red and blue both present.
    if (x0 < 195 && x1 > 205) {
      EXPECT_TRUE(((c.colors[id] >> 16) & 255) > 20 && (c.colors[id] & 255) > 20) << id;
    }
    EXPECT_TRUE(c.values[id] >= 0 && c.values[id] < 1);
  }
  EXPECT_GT(checked, 40);
  o.image_path = "/nonexistent.png";
  EXPECT_THROW(ComputeColors(layout, o), InputError);
}

TEST(Colors, JsonHasValueAndColorPerCell) {
  glassgen_test::Scratch scratch("colors_json");
  const std::string dir = scratch.path();
  const std::string cmd = std::string(GLASSGEN_BIN) + " window -q --name Cj --size 200x150 --cell 30 --out " + dir +
                          " --formats json --colors hash --color-seed 4";
  ASSERT_EQ(glassgen_test::Shell(cmd).code, 0) << cmd;
  std::ifstream in(dir + "/Cj.json");
  auto j = nlohmann::json::parse(in);
  ASSERT_GT(j.at("cells").size(), 10u);
  for (const auto& c : j.at("cells")) {
    double v = c.at("value").get<double>();
    EXPECT_TRUE(v >= 0 && v < 1);
    std::string col = c.at("color").get<std::string>();
    ASSERT_EQ(col.size(), 7u);
    EXPECT_EQ(col[0], '#');
    EXPECT_EQ(col.find_first_not_of("0123456789abcdef", 1), std::string::npos) << col;
  }
  // Bad values name their flags, exit 2.
  for (const char* bad : {"--colors rainbow", "--palette nosuch", "--color-seed -1", "--colors image:/nonexistent.png"}) {
    std::string c2 = std::string(GLASSGEN_BIN) + " window -q --size 200x150 --out " + dir + " " + bad;
    EXPECT_EQ(glassgen_test::Shell(c2).code, 2) << bad;
  }
}

}  // namespace
}  // namespace glassgen
