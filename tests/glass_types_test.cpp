// pov/glass_types.inc: each glass type and surface rendered at thumbnail
// size, and the property that defines it measured in the image:
//  - textured cathedral surfaces bend a straight line seen through them
//    (smooth glass keeps it straight); seedy glass shows separate bubbles;
//  - opalescent glass hides a checkerboard behind it and glows its colour;
//  - streaky and wispy glass run along the grain angle;
//  - mottled glass has round spots, no direction;
//  - iridescent glass colours its highlight.
// One orthographic 50 x 50 mm piece at z = 0 seen from -z, per render.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/support.h"

namespace {

using glassgen_test::Image;

const std::string kSource = GLASSGEN_SOURCE_DIR;
constexpr int kPx = 160;          // render size; the view is 60 mm wide
constexpr double kPxPerMm = kPx / 60.0;

// The backgrounds a piece is seen against.
const char* kLine =  // a vertical black line 4 mm wide on a white emitting wall 40 mm behind
    "plane { -z, -40 pigment { gradient x color_map { [0 rgb 0] [0.04 rgb 0] [0.04 rgb 1] [1 rgb 1] }\n"
    "  scale 100 translate -2 * x } finish { ambient 0 diffuse 0 emission 1 } }\n";
const char* kChecker =  // a checkerboard 60 mm behind, lit by a light between it and the glass
    "plane { -z, -60 pigment { checker rgb 1, rgb 0.05 scale 5 } finish { ambient 0 diffuse 1 } }\n"
    "light_source { <0, 0, 30>, rgb 1.2 }\n";
const char* kBacklight =  // the sun far behind, a bright sky only near +z
    "sky_sphere { pigment { function { pow(max(0, z), 8) } color_map { [0 rgb 0] [1 rgb 1.2] } } }\n"
    "light_source { <0, 0, 300>, rgb 1 }\n";
const char* kFrontLight =  // a lamp close in front, nothing behind
    "light_source { <0, 0, -40>, rgb 1 }\n"
    "sky_sphere { pigment { function { max(0, -z) } color_map { [0 rgb 0] [1 rgb 1] } } }\n";

struct Probe {
  std::string name, type, surface, background;
  double grain = 0;
  std::string color = "<0.8, 0.3, 0.2>";  // C1, linear
};

// Renders every probe at once (POV-Ray mostly waits on its own timers in
// small renders) and returns the images in the probes' order.
std::vector<Image> RenderProbes(const std::string& dir, const std::vector<Probe>& probes) {
  std::vector<std::string> cmds;
  for (const auto& p : probes) {
    const std::string pov =
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1.0 max_trace_level 10 }\n"
        "#include \"glass_types.inc\"\n"
        "camera { orthographic location <0, 0, -100> look_at <0, 0, 0> right x * 60 up y * 60 }\n"
        "#declare P = array[4] { <-25, -25>, <25, -25>, <25, 25>, <-25, 25> };\n"
        "object { SG_Glass_Piece(P, \"" + p.type + "\", \"" + p.surface + "\", " + p.color + ", <1, 1, 1>, " +
        std::to_string(p.grain) + ") }\n" + p.background;
    EXPECT_TRUE(glassgen_test::WriteFile(dir + "/" + p.name + ".pov", pov));
    cmds.push_back("cd '" + dir + "' && povray +I" + p.name + ".pov +O" + p.name + ".png +W" + std::to_string(kPx) +
                   " +H" + std::to_string(kPx) + " -A -D +FN File_Gamma=sRGB +WT1 +L" + kSource +
                   "/pov +L/usr/share/povray-3.7/include");
  }
  const auto runs = glassgen_test::ShellAll(cmds);
  std::vector<Image> out;
  for (size_t k = 0; k < probes.size(); ++k) {
    EXPECT_EQ(runs[k].code, 0) << probes[k].name << ": " << runs[k].out;
    // POV-Ray 3.7 notes two-sided diffuse (opal glass) as an experimental
    // feature; any other warning fails.
    std::string log = runs[k].out;
    for (size_t w = log.find("Warning:"); w != std::string::npos; w = log.find("Warning:", w + 1))
      EXPECT_LT(log.find("experimental feature(s):\n backside illumination.", w), w + 80)
          << probes[k].name << ": " << log.substr(w, 200);
    out.push_back(glassgen_test::ReadImage(dir + "/" + probes[k].name + ".png"));
    EXPECT_EQ(out.back().w, kPx) << probes[k].name;
  }
  return out;
}

// Pixels of the piece, 3 mm in from its edges (the piece spans 5..55 mm).
constexpr int kLo = static_cast<int>(8 * kPxPerMm), kHi = static_cast<int>(52 * kPxPerMm);

double Luma(const Image& im, int x, int y) {
  auto c = im.Rgb(x, y);
  return 0.2126 * glassgen_test::SrgbToLinear(c[0]) + 0.7152 * glassgen_test::SrgbToLinear(c[1]) +
         0.0722 * glassgen_test::SrgbToLinear(c[2]);
}

// The line's centre in each row (darkness-weighted column over the piece's
// width), and their standard deviation in pixels: 0 for a straight line.
double LineWander(const Image& im) {
  std::vector<double> centre;
  for (int y = kLo; y < kHi; ++y) {
    double w = 0, wx = 0;
    for (int x = kLo; x < kHi; ++x) {
      double d = std::max(0.0, 0.5 - Luma(im, x, y));
      w += d, wx += d * x;
    }
    if (w > 0) centre.push_back(wx / w);
  }
  if (centre.size() < 2) return 1e9;
  double mean = 0, var = 0;
  for (double c : centre) mean += c;
  mean /= static_cast<double>(centre.size());
  for (double c : centre) var += (c - mean) * (c - mean);
  return std::sqrt(var / static_cast<double>(centre.size()));
}

// Dark spots away from the line (columns 20 mm or more off its centre):
// their number and the fraction of that area they cover.
struct Spots {
  int count = 0;
  double coverage = 0;
};
Spots DarkSpots(const Image& im) {
  std::vector<int> mark(static_cast<size_t>(kPx) * kPx, 0);
  auto idx = [](int x, int y) { return static_cast<size_t>(y) * kPx + x; };
  auto dark = [&](int x, int y) { return std::abs(x - kPx / 2) >= 20 * kPxPerMm * 0.5 && Luma(im, x, y) < 0.45; };
  Spots s;
  int area = 0, covered = 0;
  for (int y = kLo; y < kHi; ++y)
    for (int x = kLo; x < kHi; ++x) {
      if (std::abs(x - kPx / 2) < 20 * kPxPerMm * 0.5) continue;
      ++area;
      if (!dark(x, y)) continue;
      ++covered;
      if (mark[idx(x, y)]) continue;
      ++s.count;  // flood the spot
      std::vector<std::pair<int, int>> stack{{x, y}};
      mark[idx(x, y)] = 1;
      while (!stack.empty()) {
        auto [u, v] = stack.back();
        stack.pop_back();
        for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          int a = u + du, b = v + dv;
          if (a < kLo || a >= kHi || b < kLo || b >= kHi || mark[idx(a, b)] || !dark(a, b)) continue;
          mark[idx(a, b)] = 1;
          stack.push_back({a, b});
        }
      }
    }
  s.coverage = static_cast<double>(covered) / area;
  return s;
}

// The direction the image varies least along (structure tensor of the luma
// over the piece), degrees in [0, 180) counter-clockwise from +x with y up,
// and its coherence (0: no direction, 1: pure stripes).
struct Orientation {
  double angle = 0, coherence = 0;
};
Orientation Grain(const Image& im) {
  double sxx = 0, syy = 0, sxy = 0;
  for (int y = kLo; y < kHi; ++y)
    for (int x = kLo; x < kHi; ++x) {
      double gx = Luma(im, x + 1, y) - Luma(im, x - 1, y);
      double gy = Luma(im, x, y - 1) - Luma(im, x, y + 1);  // rows run down; y up
      sxx += gx * gx, syy += gy * gy, sxy += gx * gy;
    }
  const double gradient = 0.5 * std::atan2(2 * sxy, sxx - syy) * 180 / M_PI;  // the dominant gradient
  Orientation o;
  o.angle = std::fmod(gradient + 90 + 360, 180.0);
  o.coherence = std::sqrt((sxx - syy) * (sxx - syy) + 4 * sxy * sxy) / (sxx + syy + 1e-12);
  return o;
}

double AngleBetween(double a, double b) {  // of two directions, degrees in [0, 90]
  double d = std::fmod(std::fabs(a - b), 180.0);
  return std::min(d, 180 - d);
}

struct Stats {
  double mean[3] = {0, 0, 0};
  double luma_sd = 0;
};
Stats PieceStats(const Image& im) {
  Stats s;
  double n = 0, l1 = 0, l2 = 0;
  for (int y = kLo; y < kHi; ++y)
    for (int x = kLo; x < kHi; ++x) {
      auto c = im.Rgb(x, y);
      for (int k = 0; k < 3; ++k) s.mean[k] += glassgen_test::SrgbToLinear(c[static_cast<size_t>(k)]);
      double l = Luma(im, x, y);
      l1 += l, l2 += l * l, ++n;
    }
  for (double& m : s.mean) m /= n;
  s.luma_sd = std::sqrt(std::max(0.0, l2 / n - (l1 / n) * (l1 / n)));
  return s;
}

// The checkerboard seen through the piece: mean luma over the pixels on one
// colour of its 5 mm squares minus the other's (pixels within 0.6 mm of a
// square's edge left out).
double CheckerContrast(const Image& im) {
  double sum[2] = {0, 0}, n[2] = {0, 0};
  for (int y = kLo; y < kHi; ++y)
    for (int x = kLo; x < kHi; ++x) {
      const double X = (x + 0.5) / kPxPerMm - 30, Y = 30 - (y + 0.5) / kPxPerMm;
      const double fx = X / 5 - std::floor(X / 5), fy = Y / 5 - std::floor(Y / 5);
      if (std::min({fx, 1 - fx, fy, 1 - fy}) < 0.12) continue;
      const int parity = static_cast<int>(std::floor(X / 5) + std::floor(Y / 5)) & 1;
      sum[parity] += Luma(im, x, y), n[parity] += 1;
    }
  return std::fabs(sum[0] / n[0] - sum[1] / n[1]);
}

bool HavePovray() { return glassgen_test::Shell("command -v povray").code == 0; }

TEST(GlassTypes, TexturedCathedralBendsAStraightLineSmoothDoesNot) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  glassgen_test::Scratch scratch("glass_types_line");
  // Rippled at 45 degrees: its ridges cross the line slantwise, so their
  // sideways tilt moves it (ridges along the line would shift it whole).
  // Near-clear glass, so the white wall stays white through it.
  const std::string clear = "<0.9, 0.9, 0.9>";
  std::vector<Probe> probes = {{"smooth", "cathedral", "smooth", kLine, 0, clear},
                               {"hammered", "cathedral", "hammered", kLine, 0, clear},
                               {"seedy", "cathedral", "seedy", kLine, 0, clear},
                               {"rippled", "cathedral", "rippled", kLine, 45, clear},
                               {"granite", "cathedral", "granite", kLine, 0, clear},
                               {"gluechip", "cathedral", "glue-chip", kLine, 0, clear}};
  const auto im = RenderProbes(scratch.path(), probes);
  std::vector<double> wander;
  for (size_t k = 0; k < probes.size(); ++k) {
    wander.push_back(LineWander(im[k]));
    std::printf("glass types: line through %-9s wanders %.2f px (sd of its centre per row)\n", probes[k].name.c_str(),
                wander.back());
  }
  EXPECT_LT(wander[0], 0.1) << "smooth glass keeps the line straight";
  EXPECT_GT(wander[1], 1.0) << "hammered";
  EXPECT_GT(wander[3], 0.8) << "rippled";
  EXPECT_GT(wander[4], 0.5) << "granite";
  EXPECT_GT(wander[5], 1.0) << "glue-chip";
  // Seedy: the line stays mostly straight, but separate bubbles show on the
  // white (dark rims where they refract the view out of the light), few
  // and small: not a texture over the whole piece.
  const Spots seedy = DarkSpots(im[2]), smooth = DarkSpots(im[0]), hammered = DarkSpots(im[1]);
  std::printf("glass types: dark spots off the line: seedy %d (%.1f%% of the area), smooth %d, hammered %d (%.1f%%)\n",
              seedy.count, 100 * seedy.coverage, smooth.count, hammered.count, 100 * hammered.coverage);
  EXPECT_GE(seedy.count, 10);
  EXPECT_LT(seedy.coverage, 0.1);
  EXPECT_EQ(smooth.count, 0);
}

TEST(GlassTypes, CathedralPassesItsColourThroughBothFaces) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  glassgen_test::Scratch scratch("glass_types_colour");
  const auto im = RenderProbes(scratch.path(), {{"amber", "cathedral", "smooth", kLine, 0, "<0.9, 0.5, 0.2>"}});
  // Light through the piece on the white wall, away from the line.
  auto c = im[0].Rgb(kHi - 4, kPx / 2);
  const double want[3] = {0.9, 0.5, 0.2};
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(glassgen_test::SrgbToLinear(c[static_cast<size_t>(k)]), want[k], 0.01) << "channel " << k;
}

TEST(GlassTypes, OpalescentHidesTheViewAndGlowsItsColour) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  glassgen_test::Scratch scratch("glass_types_opal");
  std::vector<Probe> probes = {{"cathedral", "cathedral", "smooth", kChecker},
                               {"opalescent", "opalescent", "smooth", kChecker}};
  const auto im = RenderProbes(scratch.path(), probes);
  const Stats opal = PieceStats(im[1]);
  const double seen = CheckerContrast(im[0]), hidden = CheckerContrast(im[1]);
  std::printf("glass types: checkerboard contrast through cathedral %.4f, opalescent %.4f; "
              "opalescent mean rgb %.3f %.3f %.3f\n",
              seen, hidden, opal.mean[0], opal.mean[1], opal.mean[2]);
  EXPECT_GT(seen, 0.1) << "the checkerboard shows through cathedral glass";
  EXPECT_LT(hidden, 0.05 * seen) << "opalescent glass hides it";
  // It glows: bright, and in its own colour (red over green over blue, as
  // <0.8, 0.3, 0.2>).
  EXPECT_GT(opal.mean[0], 0.3);
  EXPECT_GT(opal.mean[0], 1.8 * opal.mean[1]);
  EXPECT_GT(opal.mean[1], opal.mean[2]);
}

TEST(GlassTypes, StreakyAndWispyRunAlongTheGrain) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  glassgen_test::Scratch scratch("glass_types_grain");
  std::vector<Probe> probes;
  for (const char* type : {"streaky", "wispy"})
    for (double grain : {30.0, 120.0})
      probes.push_back({std::string(type) + "_" + std::to_string(static_cast<int>(grain)), type, "smooth", kBacklight, grain});
  probes.push_back({"mottled", "mottled", "smooth", kBacklight, 30});
  const auto im = RenderProbes(scratch.path(), probes);
  for (size_t k = 0; k + 1 < probes.size(); ++k) {
    const Orientation o = Grain(im[k]);
    std::printf("glass types: %-11s grain %5.1f deg measured %5.1f deg, coherence %.2f\n", probes[k].name.c_str(),
                probes[k].grain, o.angle, o.coherence);
    EXPECT_LT(AngleBetween(o.angle, probes[k].grain), 8) << probes[k].name;
    EXPECT_GT(o.coherence, 0.5) << probes[k].name;
  }
  // Mottled: spots with contrast and no direction.
  const Orientation mo = Grain(im.back());
  const Stats ms = PieceStats(im.back());
  std::printf("glass types: mottled coherence %.2f, luma sd %.3f\n", mo.coherence, ms.luma_sd);
  EXPECT_LT(mo.coherence, 0.25);
  EXPECT_GT(ms.luma_sd, 0.03);
}

TEST(GlassTypes, IridescentColoursItsHighlight) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  glassgen_test::Scratch scratch("glass_types_irid");
  // Clear glass, so the highlight's colour is the film's alone.
  std::vector<Probe> probes = {{"cathedral", "cathedral", "smooth", kFrontLight, 0, "<1, 1, 1>"},
                               {"iridescent", "iridescent", "smooth", kFrontLight, 0, "<1, 1, 1>"}};
  const auto im = RenderProbes(scratch.path(), probes);
  auto chroma = [](const Image& i, int x, int y) {  // spread of the linear channels over their mean
    auto c = i.Rgb(x, y);
    double r = glassgen_test::SrgbToLinear(c[0]), g = glassgen_test::SrgbToLinear(c[1]), b = glassgen_test::SrgbToLinear(c[2]);
    double m = (r + g + b) / 3 + 1e-9;
    return (std::max({r, g, b}) - std::min({r, g, b})) / m;
  };
  const int c = kPx / 2, e = kLo + 2;
  const double plain_c = chroma(im[0], c, c), irid_c = chroma(im[1], c, c), irid_e = chroma(im[1], e, e);
  std::printf("glass types: highlight chroma clear %.3f, iridescent %.3f at the centre, %.3f at a corner\n", plain_c,
              irid_c, irid_e);
  EXPECT_LT(plain_c, 0.02) << "clear glass reflects the white lamp white";
  EXPECT_GT(irid_c, 0.15) << "the film colours it";
}

// A generated window of one streaky glass rendered as real glass
// (NAME_Real, each piece in its own glass): the streaks follow --grain.
TEST(GlassTypes, GeneratedWindowsStreaksFollowGrain) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  glassgen_test::Scratch scratch("glass_types_window");
  const std::string dir = scratch.path();
  ASSERT_TRUE(glassgen_test::WriteFile(dir + "/streaky.csv", "code,name,type,color,color2\nS1,streak,streaky,#a8201a,#e39a2b\n"));
  std::vector<std::string> cmds;
  for (int grain : {30, 120}) {
    const std::string name = "Gs" + std::to_string(grain), sub = dir + "/" + name;
    const auto gen = glassgen_test::Shell(std::string(GLASSGEN_BIN) + " window -q --name " + name +
                                          " --size 200x200 --cell 400 --jitter 0 --catalog '" + dir +
                                          "/streaky.csv' --grain " + std::to_string(grain) +
                                          " --came-style painted --formats inc,png,json --px-per-mm 1 --out '" + sub + "'");
    ASSERT_EQ(gen.code, 0) << gen.out;
    ASSERT_TRUE(glassgen_test::WriteFile(
        sub + "/w.pov", "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n#include \"" + name +
                            ".inc\"\n"
                            "camera { orthographic location <100, 100, -300> look_at <100, 100, 0> right x * 120 up y * 120 }\n"
                            "object { " + name + "_Real() }\n" + kBacklight));
    cmds.push_back("cd '" + sub + "' && povray +Iw.pov +Ow.png +W" + std::to_string(kPx) + " +H" + std::to_string(kPx) +
                   " -A -D +FN File_Gamma=sRGB +WT1 +L" + kSource + "/pov +L/usr/share/povray-3.7/include");
  }
  const auto runs = glassgen_test::ShellAll(cmds);
  int k = 0;
  for (int grain : {30, 120}) {
    ASSERT_EQ(runs[static_cast<size_t>(k)].code, 0) << runs[static_cast<size_t>(k)].out;
    ++k;
    const Image im = glassgen_test::ReadImage(dir + "/Gs" + std::to_string(grain) + "/w.png");
    ASSERT_EQ(im.w, kPx);
    const Orientation o = Grain(im);
    std::printf("glass types: generated window, --grain %d: streaks at %.1f deg, coherence %.2f\n", grain, o.angle,
                o.coherence);
    EXPECT_LT(AngleBetween(o.angle, grain), 8);
    EXPECT_GT(o.coherence, 0.5);
  }
}

}  // namespace
