// pov/ library checks that render with POV-Ray at thumbnail size:
//  - SG_Opening cuts a hole of the window's outline through a wall, and the
//    wall stays there;
//  - windows mapped onto curved surfaces (a sphere cap, a cone band, the
//    turtle's dome) show their came, and a backlit render shows no light
//    through the came's joints.
// Each test generates a small window with glassgen into its own folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "support/support.h"

namespace {

using glassgen_test::ScratchDir;
using glassgen_test::Shell;
using glassgen_test::Slurp;

const std::string kSource = GLASSGEN_SOURCE_DIR;

using glassgen_test::HavePovray;

// glassgen window ARGS --out DIR; the run must succeed.
void Generate(const std::string& dir, const std::string& args) {
  auto r = Shell(std::string(GLASSGEN_BIN) + " window " + args + " --out '" + dir + "' -q");
  ASSERT_EQ(r.code, 0) << r.out;
}

float MaxChannel(const glassgen_test::Image& im, int x, int y) {
  auto c = im.Rgb(x, y);
  return std::max({c[0], c[1], c[2]});
}

struct Render {
  glassgen_test::Image image;
  std::string log;
  int warnings = 0;
};

// Renders DIR/NAME.pov (written from `pov`) in DIR with the library path,
// for every {NAME, pov} at once (glassgen_test::ShellAll), in that order.
std::vector<Render> RenderPovs(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& scenes,
                               const std::string& opts) {
  std::vector<std::string> cmds;
  for (const auto& [name, pov] : scenes) {
    EXPECT_TRUE(glassgen_test::WriteFile(dir + "/" + name + ".pov", pov)) << name;
    cmds.push_back(glassgen_test::PovrayCommand({dir, name + ".pov", name + ".png", "+FN " + opts, {}}));
  }
  const auto runs = glassgen_test::ShellAll(cmds);
  std::vector<Render> out(scenes.size());
  for (size_t k = 0; k < scenes.size(); ++k) {
    out[k].log = runs[k].out;
    EXPECT_EQ(runs[k].code, 0) << runs[k].out;
    for (size_t p = out[k].log.find("Warning:"); p != std::string::npos; p = out[k].log.find("Warning:", p + 1))
      ++out[k].warnings;
    out[k].image = glassgen_test::ReadImage(dir + "/" + scenes[k].first + ".png");
  }
  return out;
}

Render RenderPov(const std::string& dir, const std::string& name, const std::string& pov, const std::string& opts) {
  return RenderPovs(dir, {{name, pov}}, opts)[0];
}

// The outline points of NAME.inc (NAME_Outline_Points), in mm.
std::vector<std::pair<double, double>> OutlinePoints(const std::string& inc, const std::string& name) {
  std::vector<std::pair<double, double>> pts;
  size_t p = inc.find("#declare " + name + "_Outline_Points");
  if (p == std::string::npos) return pts;
  size_t end = inc.find('}', p);
  for (size_t q = inc.find('<', p); q < end; q = inc.find('<', q + 1)) {
    double x, y;
    if (std::sscanf(inc.c_str() + q, "<%lf,%lf>", &x, &y) == 2) pts.push_back({x, y});
  }
  return pts;
}

bool Inside(const std::vector<std::pair<double, double>>& poly, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    auto [xi, yi] = poly[i];
    auto [xj, yj] = poly[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

// A lancet window placed in metres in the middle of a 0.3 m wall, seen
// square-on by an orthographic camera against a black sky: the wall is lit
// white, so the hole is the black region. Every pixel centre is classified
// against the outline polygon of NAME.inc.
TEST(SgOpening, CutsTheWindowsOutlineThroughAWall) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  const std::string dir = ScratchDir("sg_opening");
  Generate(dir, "--name Arch --outline lancet --size 300x600 --cell 60 --formats inc");
  auto poly = OutlinePoints(Slurp(dir + "/Arch.inc"), "Arch");
  ASSERT_GE(poly.size(), 8u) << "no Arch_Outline_Points in Arch.inc";
  // View: x in [-0.25, 0.25] m, y in [0.9, 1.8] m; window bottom centre at
  // <0, 1, 0>, so the window spans x [-0.15, 0.15], y [1, 1.6].
  const int W = 100, H = 180;
  const std::string pov = R"(#version 3.7;
global_settings { assumed_gamma 1 }
#include "stainedglass.inc"
#include "Arch.inc"
camera { orthographic location <0, 1.35, -2> direction z right 0.5 * x up 0.9 * y }
difference {
  box { <-1, 0, -0.15>, <1, 3, 0.15> }
  SG_Place_Metres(SG_Opening("Arch", 500), Arch_Width, Arch_Height, <0, 1, 0>)
  texture { pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } }
}
)";
  Render r = RenderPov(dir, "wall", pov, "-A +W" + std::to_string(W) + " +H" + std::to_string(H));
  ASSERT_EQ(r.image.w, W);
  EXPECT_EQ(r.warnings, 0) << r.log;
  int hole = 0, wall = 0, wrong = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      double x = -0.25 + (i + 0.5) * 0.5 / W, y = 1.8 - (j + 0.5) * 0.9 / H;
      bool in = Inside(poly, (x + 0.15) * 1000, (y - 1) * 1000);
      bool dark = MaxChannel(r.image, i, j) < 0.5;
      (in ? hole : wall) += 1;
      if (in != dark) ++wrong;
    }
  std::printf("SG_Opening: %d hole and %d wall pixels, %d of them the wrong colour\n", hole, wall, wrong);
  EXPECT_GT(hole, 0.15 * W * H);
  // Only pixel centres within rounding of the outline may differ.
  EXPECT_LE(wrong, 0.01 * hole) << wrong << " pixels disagree with the outline";
}

// Every declaration a scene may make before NAME.inc (its header's override
// list) takes effect: one render per override against the same view without
// it. The window is backlit by a white sky and lit from the front; a red
// wall behind the camera is what a reflective glass would show.
std::string OverrideScene(const std::string& decl, bool glass_only) {
  return "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n" + decl +
         "\n#include \"stainedglass.inc\"\n#include \"Ov.inc\"\n"
         "camera { orthographic location <100, 150, -300> direction z right 200 * x up 300 * y }\n"
         "background { rgb 1 }\n"
         "light_source { <100, 150, -1000>, rgb 1 }\n"
         "plane { z, -2000 pigment { rgb <1, 0, 0> } finish { ambient 0 diffuse 0 emission 1 } no_shadow }\n"
         "object { " + std::string(glass_only ? "Ov_Glass" : "Ov") + " }\n";
}

// Mean of channel `ch` (3: the largest) over pixels where `mask` holds.
template <typename M>
double MeanWhere(const glassgen_test::Image& im, M mask, int ch) {
  double sum = 0;
  long n = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x)
      if (mask(x, y)) sum += ch == 3 ? MaxChannel(im, x, y) : im.Rgb(x, y)[ch], ++n;
  return n ? sum / n : -1;
}

TEST(IncOverrides, EveryDeclarationAScenesMayMakeFirstTakesEffect) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  const std::string dir = ScratchDir("inc_overrides");
  Generate(dir, "--name Ov --size 200x300 --cell 50 --came 8 --glass-amount 1 --formats inc,png --px-per-mm 1");
  struct Case {
    const char* decl;
    bool glass_only;
    int where;  // 0 came, 1 clear glass (base), 2 painted lead, 3 lit glass (glass only)
    int ch;
    double min_change;  // of the mean of channel ch there, against the base
  };
  const Case cases[] = {
      {"#declare Ov_Texture = texture { pigment { rgb <0, 1, 0> } finish { ambient 0 diffuse 0 emission 1 } }", false,
       1, 0, -0.5},
      {"#declare Ov_Came_Texture = texture { pigment { rgb <1, 0, 0> } finish { ambient 0 diffuse 0 emission 1 } }",
       false, 0, 0, 0.5},
      {"#declare SG_T_Lead = texture { pigment { rgb <0, 0, 1> } finish { ambient 0 diffuse 0 emission 1 } }", false,
       0, 2, 0.5},
      {"#declare Ov_Lead_Color = rgb <1, 0, 1>;", true, 2, 0, 0.2},
      {"#declare Ov_Lead_Finish = finish { ambient 0 diffuse 20 }", true, 2, 3, 0.2},
      {"#declare Ov_Finish = finish { ambient 0 diffuse 0 reflection 1 }", false, 1, 1, -0.1},
      {"#declare Ov_Clear_Color = rgb 0;", true, 3, 3, -0.1},
  };
  // The two base views and one render per override, side by side.
  std::vector<std::pair<std::string, std::string>> scenes = {{"base", OverrideScene("", false)},
                                                             {"base_glass", OverrideScene("", true)}};
  for (const Case& c : cases)
    scenes.push_back({"override" + std::to_string(scenes.size() - 2), OverrideScene(c.decl, c.glass_only)});
  const std::vector<Render> renders = RenderPovs(dir, scenes, "-A +W100 +H150");
  const Render &base = renders[0], &glass = renders[1];
  ASSERT_EQ(base.image.w, 100);
  ASSERT_EQ(glass.image.w, 100);
  EXPECT_EQ(base.warnings + glass.warnings, 0) << base.log << glass.log;
  const glassgen_test::Image& b = base.image;
  const glassgen_test::Image& g = glass.image;
  // Lead (came or painted) is grey in the front light, the glass bright.
  const std::function<bool(int, int)> where[] = {
      [&](int x, int y) { return MaxChannel(b, x, y) < 0.55; },  // came
      [&](int x, int y) { return MaxChannel(b, x, y) > 0.7; },   // clear
      [&](int x, int y) { return MaxChannel(g, x, y) < 0.55; },  // painted
      [&](int x, int y) { return MaxChannel(g, x, y) > 0.7; },   // lit
  };
  size_t k = 2;
  for (const Case& c : cases) {
    const Render& r = renders[k++];
    ASSERT_EQ(r.image.w, 100) << c.decl;
    EXPECT_EQ(r.warnings, 0) << c.decl << "\n" << r.log;
    const auto& w = where[c.where];
    const double before = MeanWhere(c.glass_only ? g : b, w, c.ch), after = MeanWhere(r.image, w, c.ch);
    std::printf("%s: channel %d %.3f -> %.3f\n", c.decl, c.ch, before, after);
    ASSERT_GE(before, 0) << c.decl << ": no pixels to compare";
    if (c.min_change > 0)
      EXPECT_GT(after - before, c.min_change) << c.decl;
    else
      EXPECT_LT(after - before, c.min_change) << c.decl;
  }
}

// With copper foil the lines painted into the layers are solder: bright
// tin-lead where lead is near black, in the same front light.
TEST(IncOverrides, FoilPaintsSolderNotLead) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  const std::string lead = ScratchDir("paint_lead"), foil = ScratchDir("paint_foil");
  const std::string args = "--name Ov --size 200x300 --cell 50 --came 8 --glass-amount 1 --formats inc,png --px-per-mm 1";
  Generate(lead, args);
  Generate(foil, args + " --joining foil");
  EXPECT_NE(glassgen_test::Slurp(foil + "/Ov.inc").find("#declare Ov_Lead_Color = SG_C_Solder;"), std::string::npos);
  EXPECT_NE(glassgen_test::Slurp(lead + "/Ov.inc").find("#declare Ov_Lead_Color = SG_C_Lead;"), std::string::npos);
  const Render l = RenderPov(lead, "paint", OverrideScene("", true), "-A +W100 +H150");
  const Render f = RenderPov(foil, "paint", OverrideScene("", true), "-A +W100 +H150");
  ASSERT_EQ(l.image.w, 100) << l.log;
  ASSERT_EQ(f.image.w, 100) << f.log;
  EXPECT_EQ(l.warnings + f.warnings, 0) << l.log << f.log;
  // The same cells (same seed, no nudge for inc,png): the painted lines sit on the same pixels.
  const auto painted = [&](int x, int y) { return MaxChannel(l.image, x, y) < 0.55; };
  const double in_lead = MeanWhere(l.image, painted, 3), in_foil = MeanWhere(f.image, painted, 3);
  ASSERT_GE(in_lead, 0) << "no painted lines";
  EXPECT_GT(in_foil - in_lead, 0.2) << in_lead << " -> " << in_foil;
}

// A window on a surface of revolution (Win_On_Surface), backlit by a white
// disc filling the surface's rim, seen from above against black: with the
// glass and came both opaque black, any light seen is a leak through the
// mesh. With clear glass the came must show as a dark network over the lit
// pieces. Two cameras: straight down and at 35 degrees.
struct SurfaceCase {
  const char* name;
  const char* window;   // glassgen window arguments
  const char* surface;  // SG_Revolution(...) in metres
  double rim_y, rim_a, rim_b;  // rim height and half axes (x, z)
};

std::string SurfaceScene(const SurfaceCase& c, bool clear_glass, bool oblique) {
  char rim[256];
  std::snprintf(rim, sizeof rim, "disc { 0, y, 1 scale <%g, 1, %g> translate y * %g\n", c.rim_a * 0.999, c.rim_b * 0.999,
                c.rim_y - 1e-4);
  const double r = std::max(c.rim_a, c.rim_b) * 1.1;
  char cam[256];
  if (oblique)
    std::snprintf(cam, sizeof cam, "camera { orthographic location <0, %g, %g> look_at <0, %g, 0> right %g * x up %g * y }\n",
                  c.rim_y + 2 * std::sin(0.61), -2 * std::cos(0.61), c.rim_y, 2 * r, 2 * r);
  else
    std::snprintf(cam, sizeof cam, "camera { orthographic location <0, 2, 0> sky z look_at 0 right %g * x up %g * z }\n", 2 * r,
                  2 * r);
  return std::string("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n") +
         "#declare Win_Came_Texture = texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 } }\n" +
         (clear_glass ? "#declare Win_Texture = texture { pigment { rgbt 1 } finish { ambient 0 diffuse 0 } }\n"
                      : "#declare Win_Texture = texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 } }\n") +
         "#include \"stainedglass.inc\"\n#include \"glass_surfaces.inc\"\n#include \"Win.inc\"\n" + cam +
         "background { rgb 0 }\n"
         "object { Win_On_Surface(" + c.surface + ") }\n" + rim +
         "  pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } no_shadow }\n";
}

class CameOnSurface : public ::testing::TestWithParam<SurfaceCase> {};

TEST_P(CameOnSurface, ShowsItsCameAndLeaksNoLightThroughTheJoints) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  const SurfaceCase& c = GetParam();
  const std::string dir = ScratchDir(std::string("surface_") + c.name);
  Generate(dir, std::string("--name Win ") + c.window + " --formats inc");
  const std::string opts = "+W96 +H96 +A0.0 +AM2 +R2";
  // The four renders side by side: dark and lit, top and oblique.
  const std::vector<Render> renders =
      RenderPovs(dir, {{"dark_top", SurfaceScene(c, false, false)}, {"lit_top", SurfaceScene(c, true, false)},
                       {"dark_oblique", SurfaceScene(c, false, true)}, {"lit_oblique", SurfaceScene(c, true, true)}},
                 opts);
  for (bool oblique : {false, true}) {
    SCOPED_TRACE(oblique ? "oblique view" : "top view");
    const std::string tag = oblique ? "_oblique" : "_top";
    const Render& dark = renders[oblique ? 2 : 0];
    const Render& lit = renders[oblique ? 3 : 1];
    ASSERT_EQ(dark.image.w, 96);
    ASSERT_EQ(lit.image.w, 96);
    EXPECT_EQ(dark.warnings + lit.warnings, 0) << dark.log << lit.log;
    int leaks = 0, bright = 0;
    float worst = 0;
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x) {
        const float d = MaxChannel(dark.image, x, y);
        worst = std::max(worst, d);
        leaks += d > 1.5f / 255;
        bright += MaxChannel(lit.image, x, y) > 0.5f;
      }
    // Came with clear glass: dark pixels between the lit pieces, in (nearly)
    // every row and column the lit surface spans.
    auto spans = [&](bool by_row, int& lines, int& crossed, int& inside, int& dark_inside) {
      for (int a = 0; a < 96; ++a) {
        int first = -1, last = -1;
        for (int b = 0; b < 96; ++b)
          if ((by_row ? MaxChannel(lit.image, b, a) : MaxChannel(lit.image, a, b)) > 0.5f) last = b, first = first < 0 ? b : first;
        if (last - first < 8) continue;
        ++lines;
        int dark_here = 0;
        for (int b = first; b <= last; ++b) dark_here += (by_row ? MaxChannel(lit.image, b, a) : MaxChannel(lit.image, a, b)) < 0.3f;
        crossed += dark_here > 0;
        inside += last - first + 1, dark_inside += dark_here;
      }
    };
    int rows = 0, rows_crossed = 0, cols = 0, cols_crossed = 0, inside = 0, dark_inside = 0, i2 = 0, d2 = 0;
    spans(true, rows, rows_crossed, inside, dark_inside);
    spans(false, cols, cols_crossed, i2, d2);
    const double came_share = inside ? double(dark_inside) / inside : 0;
    std::printf("%s%s: %d leaking pixels (brightest %.4f); clear glass: %d lit pixels, came in %d of %d rows, %d of %d "
                "columns, %.0f%% of the surface\n",
                c.name, tag.c_str(), leaks, worst, bright, rows_crossed, rows, cols_crossed, cols, 100 * came_share);
    EXPECT_EQ(leaks, 0) << "light through the came or between came and glass";
    EXPECT_GT(bright, 0.15 * 96 * 96) << "the clear glass should show the backlight";
    EXPECT_GE(rows_crossed, 0.8 * rows) << "came lines should cross the rows of the lit surface";
    EXPECT_GE(cols_crossed, 0.8 * cols) << "came lines should cross the columns of the lit surface";
    EXPECT_GT(came_share, 0.05);
    EXPECT_LT(came_share, 0.6);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Surfaces, CameOnSurface,
    ::testing::Values(
        SurfaceCase{"sphere_cap", "--outline rose --size 560 --cell 45 --came 10 --seed 2",
                    "SG_Revolution(SG_Profile_Ellipsoid(0.25, radians(70), 48), 0.25, 0.25)", 0.25 * 0.34202,
                    0.25 * 0.93969, 0.25 * 0.93969},
        SurfaceCase{"cone_band", "--outline rose --size 600 --cell 45 --came 10 --seed 3",
                    "SG_Revolution(SG_Profile_Cone(0.06, 0, 0.2, -0.2, 40), 1, 1)", -0.2, 0.2, 0.2},
        SurfaceCase{"turtle_dome", "--outline rose --size 1400 --cell 80x96 --came 24 --seed 7",
                    "SG_Revolution(SG_Profile_Dome(0.3, 0.42, 64), 0.5, 0.39)", 0, 0.5, 0.39}),
    [](const ::testing::TestParamInfo<SurfaceCase>& i) { return std::string(i.param.name); });

// README's first render and "A window in your own scene": its glassgen
// command and its scene, exactly as printed, render without warnings and
// show the coloured glass.
TEST(Readme, TheTenLineSceneRenders) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  const std::string readme = Slurp(kSource + "/README.md");
  const size_t first = readme.find("## Install and first render"), sec = readme.find("## A window in your own scene");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(sec, std::string::npos);
  const std::string kCmd = "\nglassgen window ";
  const size_t cmd = readme.find(kCmd, first), cmd_end = readme.find('\n', cmd + 1);
  const size_t code = readme.find("```pov\n", sec), code_end = readme.find("```\n", code + 7);
  ASSERT_LT(cmd, sec) << "no glassgen command in the README's first render";
  ASSERT_NE(code, std::string::npos);
  const std::string args = readme.substr(cmd + kCmd.size(), cmd_end - cmd - kCmd.size());
  const std::string scene = readme.substr(code + 7, code_end - code - 7);
  const std::string dir = ScratchDir("readme_scene");
  Generate(dir, args + " --max-screen-px 160");
  Render r = RenderPov(dir, "scene", scene, "+W160 +H120");
  ASSERT_EQ(r.image.w, 160) << r.log;
  EXPECT_EQ(r.warnings, 0) << r.log;
  int coloured = 0;
  for (int y = 0; y < r.image.h; ++y)
    for (int x = 0; x < r.image.w; ++x) {
      auto c = r.image.Rgb(x, y);
      const float mx = std::max({c[0], c[1], c[2]}), mn = std::min({c[0], c[1], c[2]});
      coloured += mx > 0.3f && mx - mn > 0.25f * mx;
    }
  std::printf("README scene: %d of %d pixels coloured glass or its light\n", coloured, 160 * 120);
  EXPECT_GT(coloured, 0.003 * 160 * 120);  // the rest of the scene is grey
}

}  // namespace
