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
#include <string>
#include <vector>

#include "support/support.h"

namespace {

using glassgen_test::ScratchDir;
using glassgen_test::Shell;
using glassgen_test::Slurp;

const std::string kSource = GLASSGEN_SOURCE_DIR;

bool HavePovray() { return Shell("command -v povray").code == 0; }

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

// Renders DIR/NAME.pov (written from `pov`) in DIR with the library path.
Render RenderPov(const std::string& dir, const std::string& name, const std::string& pov, const std::string& opts) {
  {
    std::FILE* f = std::fopen((dir + "/" + name + ".pov").c_str(), "w");
    std::fputs(pov.c_str(), f);
    std::fclose(f);
  }
  auto r = Shell("cd '" + dir + "' && povray +I" + name + ".pov +O" + name + ".png -D +FN " + opts + " +L" +
                        kSource + "/pov +L/usr/share/povray-3.7/include");
  Render out;
  out.log = r.out;
  EXPECT_EQ(r.code, 0) << r.out;
  for (size_t p = r.out.find("Warning:"); p != std::string::npos; p = r.out.find("Warning:", p + 1)) ++out.warnings;
  out.image = glassgen_test::ReadImage(dir + "/" + name + ".png");
  return out;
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

}  // namespace
