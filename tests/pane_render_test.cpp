// Renders a generated window with POV-Ray at thumbnail size, backlit and
// orthographic (1 pixel per mm), and checks the picture against the layout:
// POV-Ray exits 0 without warnings; the image is neither black nor flat; at
// cell centroids the glass has the cell's colour; pixels inside the lead
// region are lead-dark everywhere (no light leaks at joints) and edge
// midpoints are dark; pixels well inside the glass are bright (no came
// spikes over the glass). Also renders scenes/render.sh pane (draft).
//
// Tolerances (linear RGB, 0..1): centroid colour 0.10 per channel (glass
// finish: 4% reflection of the backlight, clear-glass filter 0.96); lead
// 0.06 (the lead is unlit in this render: only its reflection could show).
#include <gtest/gtest.h>

#include "support/support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "came/came.h"
#include "curves/lead_curves.h"
#include "layout_json/layout_json.h"

namespace glassgen {
namespace {

using glassgen_test::Image;
using glassgen_test::Linearized;
using glassgen_test::ReadImage;
using glassgen_test::ScratchDir;
using glassgen_test::SrgbToLinear;
using glassgen_test::Shell;
using glassgen_test::Slurp;

std::string TempDir(const std::string& tag) { return ScratchDir("pane_render_" + tag); }

// POV-Ray warnings, ignoring the banner's "Warning Stream" line and Debian's
// missing user configuration notice.
std::string Warnings(const std::string& log) {
  std::stringstream ss(log);
  std::string line, w;
  while (std::getline(ss, line))
    if ((line.find("Warning") != std::string::npos && line.find("Warning Stream") == std::string::npos) ||
        line.find("Possible") != std::string::npos)
      w += line + "\n";
  return w;
}

// Which cell, and whether lead or glass, a point of the window is in.
class Classifier {
 public:
  Classifier(const Layout& layout, const CameGeometry& geo) : layout_(layout), geo_(geo) {
    bins_.resize(kBins * kBins);
    for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      for (Vec2 v : layout.subdivision.cell(static_cast<int>(id)).polygon())
        x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
      for (int j = Bin(y0, layout.outline.height); j <= Bin(y1, layout.outline.height); ++j)
        for (int i = Bin(x0, layout.outline.width); i <= Bin(x1, layout.outline.width); ++i)
          bins_[static_cast<size_t>(j * kBins + i)].push_back(static_cast<int>(id));
    }
  }
  enum Kind { Outside, Lead, Glass };
  Kind At(Vec2 p, int* cell = nullptr) const {
    if (p.x < 0 || p.y < 0 || p.x > layout_.outline.width || p.y > layout_.outline.height) return Outside;
    for (int id : bins_[static_cast<size_t>(Bin(p.y, layout_.outline.height) * kBins + Bin(p.x, layout_.outline.width))]) {
      if (!Contains(layout_.subdivision.cell(static_cast<int>(static_cast<size_t>(id))).polygon(), p)) continue;
      if (cell) *cell = id;
      const Polygon& inset = geo_.cells[static_cast<size_t>(id)].inset;
      return !inset.empty() && Contains(inset, p) ? Glass : Lead;
    }
    return Outside;
  }
  // Convex cells as before; sampled curved cells (not convex) by crossings.
  bool Contains(const Polygon& poly, Vec2 p) const {
    if (!curved_) return ContainsConvex(poly, p, 0);
    bool in = false;
    for (size_t k = 0, j = poly.size() - 1; k < poly.size(); j = k++)
      if ((poly[k].y > p.y) != (poly[j].y > p.y) &&
          p.x < (poly[j].x - poly[k].x) * (p.y - poly[k].y) / (poly[j].y - poly[k].y) + poly[k].x)
        in = !in;
    return in;
  }
  bool curved_ = false;
  // Kind of p if every point within r of it (9 probes) has that kind, else Outside.
  Kind Solid(Vec2 p, double r) const {
    Kind k = At(p);
    for (int a = 0; a < 8 && k != Outside; ++a) {
      double t = a * M_PI / 4;
      if (At({p.x + r * std::cos(t), p.y + r * std::sin(t)}) != k) return Outside;
    }
    return k;
  }

 private:
  static constexpr int kBins = 32;
  static int Bin(double v, double size) { return std::clamp(static_cast<int>(v / size * kBins), 0, kBins - 1); }
  const Layout& layout_;
  const CameGeometry& geo_;
  std::vector<std::vector<int>> bins_;
};

bool HasImageLayers() {
  return Shell(std::string(GLASSGEN_BIN) + " window --help").out.find("--max-screen-px") != std::string::npos;
}

const double kW = 240, kH = 300;  // window, mm; rendered at 1 px per mm
const double kCame = 6, kBorder = 10, kDepth = 6;

// Generates window "Tp" into dir and renders it backlit and orthographic.
struct Rendered {
  std::string dir, log;
  int code = -1;
  bool layers = false;
  CameParams came;
  Layout layout;
  Image img;
  nlohmann::json json;
};

Rendered RenderWindow(const std::string& tag, const std::string& extra,
                      const CameParams& came = {kCame, kBorder, kDepth}) {
  Rendered r;
  r.dir = TempDir(tag);
  r.layers = HasImageLayers();
  r.came = came;
  char size[64];
  std::snprintf(size, sizeof size, "%gx%g", kW, kH);
  std::string cmd = std::string(GLASSGEN_BIN) + " window -q --name Tp --size " + size +
                    " --cell 40 --jitter 0.9 --seed 5 --came " + std::to_string(came.face) + " --border-came " +
                    std::to_string(came.border) + " --came-depth " + std::to_string(came.depth) + " --out " + r.dir +
                    (r.layers ? " --formats inc,json,png --px-per-mm 2" : " --formats inc,json") + " " + extra;
  auto g = Shell(cmd);
  EXPECT_EQ(g.code, 0) << cmd << "\n" << g.out;
  if (g.code != 0) return r;
  r.layout = ReadLayoutJson(r.dir + "/Tp.json");
  r.json = nlohmann::json::parse(Slurp(r.dir + "/Tp.json"));
  // Without image layers the pane gets this known filter colour (a scene's
  // Tp_Texture overrides Tp.inc's).
  std::ofstream pov(r.dir + "/test.pov");
  pov << "#version 3.7;\n"
         "global_settings { assumed_gamma 1.0 ambient_light 0 }\n"
         "#include \"stainedglass.inc\"\n"
      << (r.layers ? "" : "#declare Tp_Texture = texture { pigment { rgbf <0.9, 0.45, 0.15, 1> } finish { ambient 0 diffuse 0 } }\n")
      << "#include \"Tp.inc\"\n"
         "camera { orthographic location <Tp_Width / 2, Tp_Height / 2, -100> direction z\n"
         "  right Tp_Width * x up Tp_Height * y }\n"
         "background { rgb 1 }  // the backlight\n"
         "object { Tp }\n";
  pov.close();
  char dims[64];
  std::snprintf(dims, sizeof dims, " +W%d +H%d", static_cast<int>(kW), static_cast<int>(kH));
  auto p = Shell(glassgen_test::PovrayCommand({r.dir, "test.pov", "test.png", std::string("-A +WT2 +FN") + dims, {}}));
  r.code = p.code;
  r.log = p.out;
  r.img = Linearized(ReadImage(r.dir + "/test.png"));
  return r;
}

uint32_t ParseHex(const std::string& s) { return static_cast<uint32_t>(std::stoul(s.substr(1), nullptr, 16)); }

void CheckPicture(const Rendered& r, bool check_colours) {
  ASSERT_EQ(r.code, 0) << r.log;
  EXPECT_EQ(Warnings(r.log), "");
  ASSERT_EQ(r.img.w, static_cast<int>(kW));
  ASSERT_EQ(r.img.h, static_cast<int>(kH));
  // Neither black nor flat.
  double sum = 0, sum2 = 0;
  const size_t n = static_cast<size_t>(r.img.w) * r.img.h;
  for (int y = 0; y < r.img.h; ++y)
    for (int x = 0; x < r.img.w; ++x) {
      double l = (r.img.At(x, y, 0) + r.img.At(x, y, 1) + r.img.At(x, y, 2)) / 3;
      sum += l, sum2 += l * l;
    }
  double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  EXPECT_GT(mean, 0.1);
  EXPECT_LT(mean, 0.95);
  EXPECT_GT(sd, 0.1);

  // --lines curved: the came is built on the curves sampled as NAME.inc's
  // are (a quarter pixel at 2 texels a pixel), its glass the arcs' inset.
  const bool curved = r.layout.subdivision.curved();
  std::vector<Polygon> insets;
  const Layout sampled = curved ? SampleCurves(r.layout, 0.25, r.came.face, std::max(r.came.border, r.came.face / 2), &insets)
                                : Layout{};
  const Layout& lay = curved ? sampled : r.layout;
  CameGeometry geo = curved ? BuildCame(sampled, r.came, &insets) : BuildCame(r.layout, r.came);
  Classifier cls(lay, geo);
  cls.curved_ = curved;
  auto pixel_of = [&](Vec2 p, int& x, int& y) {
    x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(kH - p.y));
    return x >= 0 && y >= 0 && x < r.img.w && y < r.img.h;
  };
  Image filter, color;
  double ppm = 0;
  if (r.layers) {
    ASSERT_TRUE(r.json.contains("images")) << "image layers without \"images\" in Tp.json";
    ppm = r.json["images"]["px_per_mm"].get<double>();
    filter = ReadImage(r.dir + "/" + r.json["images"]["filter"].get<std::string>());
    color = Linearized(ReadImage(r.dir + "/" + r.json["images"]["color"].get<std::string>()));
    ASSERT_GT(filter.w, 0);
    ASSERT_EQ(color.w, filter.w);
  }
  // What the backlit glass shows at p (linear RGB).
  auto expected_glass = [&](Vec2 p, double* want) {
    if (!r.layers) {
      want[0] = 0.9, want[1] = 0.45, want[2] = 0.15;
      return;
    }
    int fx = std::clamp(static_cast<int>(p.x * ppm), 0, filter.w - 1);
    int fy = std::clamp(static_cast<int>((kH - p.y) * ppm), 0, filter.h - 1);
    double f = filter.At(fx, fy, 0);  // 1 full pigment, 0 clear glass
    for (int ch = 0; ch < 3; ++ch) want[ch] = f * color.At(fx, fy, ch) + (1 - f) * 0.96;
  };
  // Lead region: every pixel whose centre is 1.2 px inside the lead is dark;
  // glass pixels 1.5 px inside the glass show the glass (no came over them).
  long lead = 0, leaks = 0, glass = 0, dark_glass = 0;
  std::string first_leak;
  for (int y = 0; y < r.img.h; ++y) {
    for (int x = 0; x < r.img.w; ++x) {
      Vec2 p{x + 0.5, kH - (y + 0.5)};
      float mx = std::max({r.img.At(x, y, 0), r.img.At(x, y, 1), r.img.At(x, y, 2)});
      switch (cls.Solid(p, 1.2)) {
        case Classifier::Lead:
          ++lead;
          if (mx > 0.06) {
            if (!leaks++) first_leak = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") = " + std::to_string(mx);
          }
          break;
        case Classifier::Glass:
          if (cls.Solid(p, 1.5) != Classifier::Glass) break;
          {
            ++glass;
            double want[3];
            expected_glass(p, want);
            for (int ch = 0; ch < 3; ++ch)
              if (std::fabs(r.img.At(x, y, ch) - want[ch]) > 0.12) {
                if (!dark_glass++)
                  first_leak += " glass mismatch at pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " +
                                std::to_string(ch) + " " + std::to_string(r.img.At(x, y, ch)) + " vs " + std::to_string(want[ch]);
                break;
              }
          }
          break;
        default: break;
      }
    }
  }
  EXPECT_GT(lead, 2000) << "the came should cover a good part of the window";
  EXPECT_GT(glass, 20000);
  EXPECT_EQ(leaks, 0) << "light leaks in the lead region, first at " << first_leak;
  EXPECT_EQ(dark_glass, 0) << "glass pixels not showing the glass (came over them?):" << first_leak;
  // Along edges: every edge midpoint is lead-dark.
  long edges = 0;
  for (CellView c : lay.subdivision.cells())
    for (size_t k = 0; k < c.polygon().size(); ++k) {
      Vec2 m = 0.5 * (c.polygon()[k] + c.polygon()[(k + 1) % c.polygon().size()]);
      int x, y;
      if (!pixel_of(m, x, y)) continue;
      ++edges;
      EXPECT_LT(std::max({r.img.At(x, y, 0), r.img.At(x, y, 1), r.img.At(x, y, 2)}), 0.06) << "edge midpoint " << x << "," << y;
    }
  EXPECT_GT(edges, 50);
  if (!check_colours) return;

  // Centroid colours. With image layers: the pane shows the colour layer
  // mixed with clear glass by the filter layer (both read back from the PNGs
  // at the centroid texel, so this checks the maps' placement, scale and
  // orientation), and that colour is the cell's "color" mixed with white
  // (the glass look's clear patches): residual of the best mix < 0.1.
  // Without image layers: the known filter colour of the test texture.
  int checked = 0;
  for (size_t id = 0; id < lay.subdivision.sites.size(); ++id) {
    const Polygon& inset = geo.cells[id].inset;
    if (inset.empty()) continue;
    Vec2 c = Centroid(inset);
    if (cls.Solid(c, 2.5) != Classifier::Glass) continue;
    int x, y;
    if (!pixel_of(c, x, y)) continue;
    double want[3], got[3];
    expected_glass({x + 0.5, kH - (y + 0.5)}, want);
    for (int ch = 0; ch < 3; ++ch) got[ch] = r.img.At(x, y, ch);
    if (r.layers) {
      uint32_t rgb = ParseHex(r.json["cells"][id]["color"].get<std::string>());
      double cell[3], num = 0, den = 0;
      for (int ch = 0; ch < 3; ++ch) {
        cell[ch] = SrgbToLinear(((rgb >> (16 - 8 * ch)) & 255) / 255.0f);
        num += (got[ch] - 1) * (cell[ch] - 1), den += (cell[ch] - 1) * (cell[ch] - 1);
      }
      double lambda = den > 0 ? std::clamp(num / den, 0.0, 1.0) : 1;
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(got[ch], lambda * cell[ch] + (1 - lambda), 0.10) << "cell " << id << " channel " << ch << ": not its colour";
    }
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(got[ch], want[ch], 0.10) << "cell " << id << " channel " << ch << " at pixel " << x << "," << y;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(PaneRender, BacklitOrthographicMesh2) {
  Rendered r = RenderWindow("mesh2", "--came-repr mesh2");
  CheckPicture(r, true);
}

TEST(PaneRender, BacklitOrthographicFoilSolderBead) {
  // Copper foil: the narrow solder bead over every joint seals it as the
  // lead does (no light at any joint), and the glass shows up to it.
  Rendered r = RenderWindow("foil", "--joining foil --came-repr mesh2", {kSolderBeadWidth, kBorder, kSolderBeadDepth});
  ASSERT_TRUE(r.json.contains("came"));
  EXPECT_EQ(r.json["came"]["joining"], "foil");
  CheckPicture(r, true);
}

// Curved lead lines: the came swept along every curve seals the window as
// the straight came does (no light where the lead is), the glass shows up to it.
TEST(PaneRender, BacklitOrthographicCurvedLines) {
  Rendered r = RenderWindow("curved", "--lines curved --curve 1 --came-repr mesh2");
  ASSERT_TRUE(r.layout.subdivision.curved());
  CheckPicture(r, true);
}

// ... and the render can see a hole: with the came faces at one curve's
// joint replaced by copies of face 0 (the mesh keeps its size), light
// comes through where the lead was.
TEST(PaneRender, CurvedCameWithFacesRemovedLeaks) {
  Rendered r = RenderWindow("curved_hole", "--lines curved --curve 1 --came-repr mesh2");
  ASSERT_EQ(r.code, 0) << r.log;
  // A point on an interior curve's middle, inside the window away from the border came.
  const Subdivision& sub = r.layout.subdivision;
  Vec2 hole{-1, -1};
  for (int k = 0; k < sub.curve_count() && hole.x < 0; ++k) {
    const int h = sub.curve_owner[static_cast<size_t>(k)];
    const int cell = static_cast<int>(std::upper_bound(sub.ring_begin.begin(), sub.ring_begin.end(), h) - sub.ring_begin.begin()) - 1;
    std::vector<Arc> arcs;
    sub.cell(cell).EdgeArcs(h - sub.ring_begin[static_cast<size_t>(cell)], arcs);
    const Vec2 p = arcs.front().b;  // the biarc's joint
    if (p.x > 60 && p.x < kW - 60 && p.y > 60 && p.y < kH - 60 && Length(arcs.front().a - arcs.back().b) > 30) hole = p;
  }
  ASSERT_GT(hole.x, 0);
  // Rewrite Tp_came.inc: the faces at the joint's ridge vertex (front and back) become face 0.
  const std::string path = r.dir + "/Tp_came.inc";
  std::stringstream in(Slurp(path));
  std::string line, out, section;
  std::vector<Vec2> verts;
  std::string face0;
  int replaced = 0;
  while (std::getline(in, line)) {
    if (line.rfind("#declare ", 0) == 0) section = line.substr(9, line.find(' ', 9) - 9), face0.clear();
    if (section == "Tp_Came_Vertices" && line[0] == '<') {
      double x, y, z;
      if (std::sscanf(line.c_str(), "<%lf,%lf,%lf>", &x, &y, &z) == 3) verts.push_back({x, y});
    } else if ((section == "Tp_Came_Faces" || section == "Tp_Came_Face_Normals") && line[0] == '<') {
      long a, b, c;
      if (section == "Tp_Came_Faces" && std::sscanf(line.c_str(), "<%ld,%ld,%ld>", &a, &b, &c) == 3) {
        if (face0.empty()) face0 = line;
        bool near = false;
        for (long v : {a, b, c}) near = near || Length(verts[static_cast<size_t>(v)] - hole) < 0.01;
        if (near) line = face0, ++replaced;
      }
    }
    out += line + "\n";
  }
  ASSERT_GT(replaced, 0);
  // The came alone against the backlight (Tp's glass paints the lead layer
  // too): dark at the joint while whole, light through it once holed.
  std::string pov = Slurp(r.dir + "/test.pov");
  pov.replace(pov.find("object { Tp }"), 13, "object { Tp_Came }");
  glassgen_test::WriteFile(r.dir + "/came.pov", pov);
  auto brightest_at_hole = [&](const std::string& png) {
    auto p = Shell("cd " + r.dir + " && povray +Icame.pov +O" + png + " -A -D +WT2 +FN +W" +
                   std::to_string(static_cast<int>(kW)) + " +H" + std::to_string(static_cast<int>(kH)) +
                   " +L" GLASSGEN_SOURCE_DIR "/pov +L/usr/share/povray-3.7/include");
    EXPECT_EQ(p.code, 0) << p.out;
    const Image img = Linearized(ReadImage(r.dir + "/" + png));
    float brightest = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = static_cast<int>(hole.x) + dx, y = static_cast<int>(kH - hole.y) + dy;
        brightest = std::max({brightest, img.At(x, y, 0), img.At(x, y, 1), img.At(x, y, 2)});
      }
    return brightest;
  };
  EXPECT_LT(brightest_at_hole("whole.png"), 0.06) << "light through the whole came at the joint";
  glassgen_test::WriteFile(path, out);
  EXPECT_GT(brightest_at_hole("hole.png"), 0.3) << "no light through the removed came at (" << hole.x << ", " << hole.y << ")";
}

TEST(PaneRender, BacklitOrthographicPrism) {
  Rendered r = RenderWindow("prism", "--came-repr prism");
  CheckPicture(r, false);
}

TEST(PaneRender, BoxReprParsesWithoutWarnings) {
  // Boxes overlap and stick out at joints (the baseline of the comparison):
  // only a clean parse and render is required of them.
  Rendered r = RenderWindow("box", "--came-repr box");
  ASSERT_EQ(r.code, 0) << r.log;
  EXPECT_EQ(Warnings(r.log), "");
}

TEST(PaneRender, NoCameStylesRenderWithoutWarnings) {
  for (const char* style : {"painted", "none"}) {
    Rendered r = RenderWindow(style, std::string("--came-style ") + style);
    ASSERT_EQ(r.code, 0) << r.log;
    EXPECT_EQ(Warnings(r.log), "") << style;
  }
}

TEST(PaneRender, StainedglassIncParsesEverything) {
  // Every declaration and macro of pov/stainedglass.inc, placed and lit:
  // POV-Ray exits 0 without warnings, and the placed window is where
  // SG_Place_Metres puts it (bottom centre at the given point).
  Rendered w = RenderWindow("lib", "--came-repr mesh2");
  ASSERT_EQ(w.code, 0) << w.log;
  std::ofstream pov(w.dir + "/lib.pov");
  pov << "#version 3.7;\n"
         "global_settings { assumed_gamma 1.0 }\n"
         "#include \"stainedglass.inc\"\n"
         "#include \"Tp.inc\"\n"
         "#declare W = union { object { Tp } SG_Surface(Tp_Outline, SG_N_Seedy) }\n"
         "object { SG_Place_Metres(W, Tp_Width, Tp_Height, <0, 0.2, 0>) }\n"
         "object { SG_Place(Tp, Tp_Width, Tp_Height, 0.001, <0, 30, 0>, <0.6, 0.1, 0.3>) }\n"
         "box { <-0.1, 0, -0.01>, <0.1, 0.1, 0.01> texture { pigment { rgbf <0.6, 0.8, 1, 0.9> }\n"
         "  normal { SG_N_Hammered scale 0.001 } finish { SG_F_Cathedral } } interior { SG_I_Glass } translate <-0.5, 0.5, 0> }\n"
         "sphere { <-0.5, 0.2, 0>, 0.05 texture { SG_T_Lead } }\n"
         "polygon { 4, <-1, 0>, <1, 0>, <1, 0.1>, <-1, 0> pigment { rgbf 1 } finish { SG_F_Glass } normal { SG_N_Cathedral scale 0.001 } translate -0.2 * z }\n"
         "object { SG_Backlight(3, 2, 2, 1.2) translate <0, 0.5, 0> }\n"
         "light_source { <1, 2, -3> rgb 1 }\n"
         "camera { location <0, 0.4, -1.2> look_at <0, 0.35, 0> }\n";
  pov.close();
  // Bad arguments are reported by the macro's name (rendered beside lib.pov).
  std::ofstream bad2(w.dir + "/bad2.pov");
  bad2 << "#version 3.7;\n#include \"stainedglass.inc\"\n#declare S = sphere { 0, 1 }\nobject { SG_Place(S, 0, 1, 1, 0, 0) }\n";
  bad2.close();
  const auto runs = glassgen_test::ShellAll(
      {glassgen_test::PovrayCommand({w.dir, "lib.pov", "lib.png", "-A +W64 +H48 +FN", {}}),
       glassgen_test::PovrayCommand({w.dir, "bad2.pov", "", "+W8 +H8", {}})});
  const auto& p = runs[0];
  ASSERT_EQ(p.code, 0) << p.out;
  EXPECT_EQ(Warnings(p.out), "");
  Image img = Linearized(ReadImage(w.dir + "/lib.png"));
  ASSERT_EQ(img.w, 64);
  // The window, centred at x = 0 from 0.2 m to 0.5 m up, fills the middle
  // column against the bright backlight: lead-dark pixels appear there.
  int dark = 0;
  for (int y = 0; y < img.h; ++y)
    for (int x = 28; x < 36; ++x) dark += std::max({img.At(x, y, 0), img.At(x, y, 1), img.At(x, y, 2)}) < 0.05f;
  EXPECT_GT(dark, 4);
  const auto& b = runs[1];
  EXPECT_NE(b.code, 0);
  EXPECT_NE(b.out.find("SG_Place: W, H and Units must be positive"), std::string::npos) << b.out;
}

TEST(PaneRender, MakeSceneDraftThumbnail) {
  // scenes/render.sh pane, as `make scene` runs it, at thumbnail size, into
  // a scratch build directory (so `make test` leaves build/renders alone).
  std::string build = TempDir("build");
  Shell("mkdir -p " + build + "/bin && ln -s " GLASSGEN_BIN " " + build + "/bin/glassgen");
  auto s = Shell("cd " GLASSGEN_SOURCE_DIR " && QUALITY=draft SIZE=96x72 BUILD=" + build + " scenes/render.sh pane");
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_NE(s.out.find("render pane: 96x72 draft"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find(", 0 warnings"), std::string::npos) << s.out;
  // A second run reuses the generated window (same line, same binary).
  auto again = Shell("cd " GLASSGEN_SOURCE_DIR " && QUALITY=draft SIZE=96x72 BUILD=" + build + " scenes/render.sh pane");
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("generate Pane: up to date"), std::string::npos) << again.out;
  Image img = Linearized(ReadImage(build + "/renders/pane_draft.png"));
  ASSERT_EQ(img.w, 96);
  ASSERT_EQ(img.h, 72);
  double mx = 0, mn = 1e9;
  for (float v : img.px) mx = std::max<double>(mx, v), mn = std::min<double>(mn, v);
  EXPECT_GT(mx, 0.5) << "the backlit pane glows";
  EXPECT_LT(mn, 0.05) << "the lead is dark";
}

}  // namespace
}  // namespace glassgen
