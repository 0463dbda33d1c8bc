// NAME_Texture in POV-Ray: a small orthographic, backlit pane rendered from
// the generated NAME.inc and layers shows each cell's colour at its centroid
// and lead on the cell edges.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "geom/geometry.h"
#include "color/palette.h"
#include "support/support.h"

namespace glassgen {
namespace {

using glassgen_test::Slurp;

double InsideDistance(const Polygon& poly, Vec2 p) {
  double d = 1e300;
  for (size_t k = 0; k < poly.size(); ++k) {
    Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    d = std::min(d, Cross(b - a, p - a) / Length(b - a));
  }
  return d;
}

TEST(TextureRender, BacklitPaneShowsCellColoursAndLead) {
  glassgen_test::Scratch scratch("texture_render");
  const std::string dir = scratch.path();
  // 120 x 90 mm, rendered at 2 px/mm; flat glass (no glass look) so the
  // expected colour follows from the cell colour and density alone.
  const std::string gen = std::string(GLASSGEN_BIN) +
                          " window -q --name Tp --size 120x90 --cell 22 --seed 4 --came 3 --border-came 4 "
                          "--came-style painted --glass-amount 0 --px-per-mm 4 --formats json,png,inc --out " + dir;
  ASSERT_EQ(glassgen_test::Shell(gen).code, 0) << gen;
  const int W = 240, H = 180;
  std::ofstream pov(dir + "/pane.pov");
  pov << "#version 3.7;\n"
         "global_settings { assumed_gamma 1.0 }\n"
         "#include \"Tp.inc\"\n"
         "camera { orthographic location <60, 45, -100> look_at <60, 45, 0> right x * 120 up y * 90 }\n"
         "// The pane: one surface, glass facing -z (towards the camera).\n"
         "polygon { 5, <0, 0>, <Tp_Width, 0>, <Tp_Width, Tp_Height>, <0, Tp_Height>, <0, 0> texture { Tp_Texture } }\n"
         "// Backlight: a white emitting wall behind the pane; no light sources.\n"
         "plane { -z, -50 pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } }\n"
         "background { rgb 0 }\n";
  pov.close();
  const std::string render =
      glassgen_test::PovrayCommand({dir, "pane.pov", "pane.png",
                                    "+W" + std::to_string(W) + " +H" + std::to_string(H) + " -A +FN File_Gamma=sRGB +WT2", {}}) +
      " > povray.log 2>&1";
  ASSERT_EQ(glassgen_test::Shell(render).code, 0) << Slurp(dir + "/povray.log");
  const glassgen_test::Image img = glassgen_test::ReadImage(dir + "/pane.png");
  ASSERT_EQ(img.w, W);
  ASSERT_EQ(img.h, H);
  auto pixel = [&](Vec2 mm, int k) {  // 8-bit value of the pixel whose area holds the point (mm, y up)
    int c = std::clamp(static_cast<int>(mm.x * 2), 0, W - 1), r = std::clamp(static_cast<int>((90 - mm.y) * 2), 0, H - 1);
    return static_cast<int>(std::lround(img.At(c, r, k) * 255));
  };

  auto j = nlohmann::json::parse(Slurp(dir + "/Tp.json"));
  Polygon outline;
  for (const auto& v : j.at("window").at("polygon")) outline.push_back({v.at(0).get<double>(), v.at(1).get<double>()});
  int checked = 0, worst = 0;
  for (const auto& cell : j.at("cells")) {
    Polygon poly;
    for (const auto& v : cell.at("polygon")) poly.push_back({v.at(0).get<double>(), v.at(1).get<double>()});
    // Area centroid.
    double a = 0, cx = 0, cy = 0;
    for (size_t k = 0; k < poly.size(); ++k) {
      Vec2 p = poly[k], q = poly[(k + 1) % poly.size()];
      double cr = Cross(p, q);
      a += cr, cx += (p.x + q.x) * cr, cy += (p.y + q.y) * cr;
    }
    Vec2 c{cx / (3 * a), cy / (3 * a)};
    // At least 2 px (1 mm) from the cell border, and clear of the lead and
    // the pixel's own extent (half a pixel diagonal).
    if (InsideDistance(poly, c) < 1.0 + 1.5 + 0.36) continue;
    if (InsideDistance(outline, c) < 4 + 1.0 + 0.36) continue;  // under or near the border came
    // Expected: the filter layer blends clear glass rgbf <1,1,1,0.96> with
    // the cell colour C at filter 1 by the density rho; light through is
    // rgb * filter (transmit 0), with the backlight at 1.
    const uint32_t srgb = static_cast<uint32_t>(std::stoul(cell.at("color").get<std::string>().substr(1), nullptr, 16));
    const double rho = std::round(cell.at("density").get<double>() * 255) / 255;  // 8-bit filter layer
    double lin[3];
    UnpackLinear(srgb, lin);
    for (int k = 0; k < 3; ++k) {
      const double light = ((1 - rho) + rho * lin[k]) * ((1 - rho) * 0.96 + rho);
      const int want = static_cast<int>(std::lround(LinearToSrgb(light) * 255));
      const int got = pixel(c, k);
      worst = std::max(worst, std::abs(got - want));
      EXPECT_LE(std::abs(got - want), 3) << "cell " << cell.at("id") << " channel " << k << " colour "
                                         << cell.at("color") << " density " << rho;
    }
    ++checked;
  }
  std::printf("texture render: %d cell centroids checked, largest channel error %d / 255 (tolerance 3)\n", checked, worst);
  EXPECT_GE(checked, 10);
  // Lead: the midpoint of every interior edge at least 4 mm long is dark.
  int edges = 0, dark = 0;
  for (const auto& cell : j.at("cells")) {
    const auto& P = cell.at("polygon");
    const auto& E = cell.at("edge_neighbors");
    for (size_t k = 0; k < P.size(); ++k) {
      if (E.at(k).get<int>() < 0) continue;
      Vec2 p{P[k][0].get<double>(), P[k][1].get<double>()}, q{P[(k + 1) % P.size()][0].get<double>(), P[(k + 1) % P.size()][1].get<double>()};
      if (Length(q - p) < 4) continue;
      Vec2 m = 0.5 * (p + q);
      ++edges;
      int bright = std::max({pixel(m, 0), pixel(m, 1), pixel(m, 2)});
      dark += bright <= 20;
      EXPECT_LE(bright, 20) << "edge midpoint " << m.x << "," << m.y;
    }
  }
  std::printf("texture render: %d of %d interior edge midpoints are lead-dark\n", dark, edges);
  EXPECT_GE(edges, 20);
}

}  // namespace
}  // namespace glassgen
