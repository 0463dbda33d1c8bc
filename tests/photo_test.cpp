// Photo input and site placement (photo/): reading any format OIIO reads,
// framing, CIELAB, and sites whose pieces follow the picture. Test images
// are written here with OIIO; nothing big is committed.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "cells/delaunay.h"
#include "color/palette.h"
#include "geom/outline.h"
#include "design/nudge.h"
#include "photo/image.h"
#include "photo/placement.h"
#include "support/support.h"
#include "util/error.h"

namespace glassgen {
namespace {

using glassgen_test::Stored;

void WritePicture(const std::string& path, int w, int h, int nch, Stored type,
                const std::function<float(int, int, int)>& px) {
  ASSERT_TRUE(glassgen_test::WriteImage(path, w, h, nch, type, px)) << path;
}

class PhotoTest : public ::testing::Test {
 protected:
  static std::string dir;
  static void SetUpTestSuite() { dir = glassgen_test::ScratchDir("photo"); }
};
std::string PhotoTest::dir;

TEST_F(PhotoTest, ReadsEightBitSrgbAsLinearLight) {
  const std::string p = dir + "/rgb8.png";
  WritePicture(p, 3, 2, 3, Stored::kUint8, [](int x, int, int c) { return c == 0 ? x / 2.0f : 0.5f; });
  Photo ph = ReadPhoto("--photo", p);
  ASSERT_EQ(ph.width, 3);
  ASSERT_EQ(ph.height, 2);
  EXPECT_NEAR(ph.At(2, 0)[0], 1.0, 1e-6);
  EXPECT_NEAR(ph.At(0, 1)[0], 0.0, 1e-6);
  // sRGB 128/255 is 21.6% linear light.
  EXPECT_NEAR(ph.At(1, 1)[1], SrgbToLinear(128 / 255.0), 1e-4);
}

TEST_F(PhotoTest, ReadsSixteenBitGreyAndOneByOne) {
  const std::string p = dir + "/grey16.tif";
  WritePicture(p, 1, 1, 1, Stored::kUint16, [](int, int, int) { return 0.25f; });
  Photo ph = ReadPhoto("--photo", p);
  ASSERT_EQ(ph.width, 1);
  auto c = ph.At(0, 0);
  EXPECT_NEAR(c[0], SrgbToLinear(0.25), 1e-4);
  EXPECT_EQ(c[0], c[1]);
  EXPECT_EQ(c[1], c[2]);
}

TEST_F(PhotoTest, TransparentPixelsAreClearGlass) {
  const std::string p = dir + "/alpha.png";
  // Left half opaque red, right half fully transparent (colour black).
  WritePicture(p, 4, 1, 4, Stored::kUint8, [](int x, int, int c) {
    if (c == 3) return x < 2 ? 1.0f : 0.0f;
    return x < 2 && c == 0 ? 1.0f : 0.0f;
  });
  Photo ph = ReadPhoto("--photo", p);
  EXPECT_NEAR(ph.At(0, 0)[0], 1, 1e-6);
  EXPECT_NEAR(ph.At(0, 0)[1], 0, 1e-6);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(ph.At(3, 0)[c], 1, 1e-6);
}

TEST_F(PhotoTest, BadFilesNameTheFlagAndTheFile) {
  const std::string missing = dir + "/nope.png", empty = dir + "/empty.png", text = dir + "/text.png";
  glassgen_test::Shell("touch '" + empty + "' && echo hello > '" + text + "'");
  for (const std::string& p : {missing, empty, text}) {
    try {
      ReadPhoto("--photo", p);
      ADD_FAILURE() << p << " was read";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--photo: " + p + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(PhotoFrame, CoverCropsCentredAndFocusMovesTheCrop) {
  // A 200x100 photo into a 100x100 mm box: the box sees the middle 100 px.
  PhotoFrame f = MakeFrame(200, 100, 100, 100, Framing{});
  EXPECT_NEAR(f.U(0), 50, 1e-9);
  EXPECT_NEAR(f.U(100), 150, 1e-9);
  EXPECT_NEAR(f.V(100), 0, 1e-9);  // top of the box is the photo's first row
  EXPECT_NEAR(f.V(0), 100, 1e-9);
  Framing left{Fit::Cover, 0, 0.5};
  EXPECT_NEAR(MakeFrame(200, 100, 100, 100, left).U(0), 0, 1e-9);
  Framing right{Fit::Cover, 1, 0.5};
  EXPECT_NEAR(MakeFrame(200, 100, 100, 100, right).U(100), 200, 1e-9);
}

TEST(PhotoFrame, ContainPadsAndStretchFills) {
  Framing contain{Fit::Contain, 0.5, 0.5};
  PhotoFrame c = MakeFrame(200, 100, 100, 100, contain);
  EXPECT_NEAR(c.U(0), 0, 1e-9);
  EXPECT_NEAR(c.U(100), 200, 1e-9);
  EXPECT_NEAR(c.V(75), 0, 1e-9);  // the photo spans y in [25, 75] mm
  EXPECT_NEAR(c.V(25), 100, 1e-9);
  Framing stretch{Fit::Stretch, 0.5, 0.5};
  PhotoFrame s = MakeFrame(200, 100, 100, 400, stretch);
  EXPECT_NEAR(s.U(100), 200, 1e-9);
  EXPECT_NEAR(s.V(0), 100, 1e-9);
  EXPECT_THROW(ParseFit("fill"), InputError);
  double x, y;
  EXPECT_THROW(ParseFocus("0.5,1.5", &x, &y), InputError);
  ParseFocus("0.25,0.75", &x, &y);
  EXPECT_EQ(x, 0.25);
  EXPECT_EQ(y, 0.75);
}

TEST(PhotoLab, RoundTripsAndKnowsWhite) {
  auto white = LinearToLab({1, 1, 1});
  EXPECT_NEAR(white[0], 100, 1e-3);
  EXPECT_NEAR(white[1], 0, 1e-2);
  EXPECT_NEAR(white[2], 0, 1e-2);
  for (std::array<float, 3> c : {std::array<float, 3>{0.2f, 0.5f, 0.9f}, {0.01f, 0.0f, 0.3f}, {0.7f, 0.7f, 0.1f}}) {
    auto back = LabToLinear({LinearToLab(c)[0], LinearToLab(c)[1], LinearToLab(c)[2]});
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], c[k], 1e-4);
  }
}

// Three coloured half-planes: x < 40 red; x >= 40 split by the line
// y = 0.5 x + 10 into green below and blue above (window mm = pixels),
// each darkening to the left.
Photo HalfPlanes(int w, int h) {
  Photo p;
  p.width = w, p.height = h;
  p.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double x = u + 0.5, y = h - (v + 0.5);
      std::array<float, 3> c = x < 40 ? std::array<float, 3>{0.8f, 0.05f, 0.05f}
                               : y < 0.5 * x + 10 ? std::array<float, 3>{0.05f, 0.6f, 0.1f}
                                                  : std::array<float, 3>{0.05f, 0.1f, 0.7f};
      // A gentle ramp inside each half-plane: flat pieces cannot be exact.
      for (float& k : c) k *= static_cast<float>(0.5 + 0.5 * x / w);
      std::copy(c.begin(), c.end(), &p.rgb[(static_cast<size_t>(v) * w + u) * 3]);
    }
  return p;
}

// Distance from x to the boundary of the Voronoi cell holding it.
double BoundaryDistance(const SiteDelaunay& dt, Vec2 x) {
  const int i = dt.Nearest(x, 0);
  const Vec2 p = dt.sites()[size_t(i)];
  double best = INFINITY;
  for (const int* q = dt.NeighborsBegin(i); q != dt.NeighborsEnd(i); ++q) {
    const Vec2 s = dt.sites()[size_t(*q)];
    best = std::min(best, (Dot(x - s, x - s) - Dot(x - p, x - p)) / (2 * Length(s - p)));
  }
  return best;
}

struct HalfPlaneRun {
  std::vector<Vec2> sites;
  double error;  // mean squared Lab error per pixel
  double p95;    // 95th percentile of the distance from the true edges to a piece boundary, mm
};

HalfPlaneRun PlaceOnHalfPlanes(int pieces) {
  const int w = 120, h = 90;
  const Photo ph = HalfPlanes(w, h);
  const Outline ol = MakeOutline(OutlineKind::Rect, w, h, 0.1);
  const LabImage img = MakeLabImage(ph, MakeFrame(w, h, w, h, Framing{}), w, h, 1e9, 0);
  PlacementOptions o;
  o.pieces = pieces;
  o.iterations = 150;
  HalfPlaneRun r;
  r.sites = PlaceSites(img, ol.polygon, o);
  r.error = FitFlatColors(img, ol.polygon, r.sites).error / (w * h);
  const SiteDelaunay dt(r.sites, ol.polygon);
  std::vector<double> d;
  for (double t = 0.5; t < h; t += 0.5) d.push_back(BoundaryDistance(dt, {40, t}));
  for (double x = 40.5; x < w; x += 0.5) {
    const double y = 0.5 * x + 10;
    if (y < h) d.push_back(BoundaryDistance(dt, {x, y}));
  }
  std::sort(d.begin(), d.end());
  r.p95 = d[d.size() * 95 / 100];
  return r;
}

TEST(PhotoPlacement, BoundariesLieOnTheEdgesAndErrorFallsWithPieces) {
  const HalfPlaneRun a = PlaceOnHalfPlanes(30), b = PlaceOnHalfPlanes(120), c = PlaceOnHalfPlanes(400);
  // Tolerance: 95% of the edges' length within half a pixel (= 0.5 mm here) of a piece boundary.
  EXPECT_LT(a.p95, 0.5);
  EXPECT_LT(b.p95, 0.5);
  EXPECT_LT(c.p95, 0.5);
  EXPECT_GT(a.error, b.error);
  EXPECT_GT(b.error, c.error);
  std::printf("half-planes: error %.4g / %.4g / %.4g, p95 %.3f / %.3f / %.3f mm\n", a.error, b.error, c.error, a.p95,
              b.p95, c.p95);
}

TEST(PhotoPlacement, SameSeedSameSitesOtherSeedOtherSites) {
  const HalfPlaneRun a = PlaceOnHalfPlanes(60), b = PlaceOnHalfPlanes(60);
  ASSERT_EQ(a.sites.size(), b.sites.size());
  for (size_t k = 0; k < a.sites.size(); ++k) EXPECT_TRUE(a.sites[k] == b.sites[k]) << k;
  const Outline ol = MakeOutline(OutlineKind::Rect, 100, 100, 0.1);
  auto s1 = InitialSites(ol.polygon, 50, 0, 1), s2 = InitialSites(ol.polygon, 50, 0, 2);
  EXPECT_FALSE(s1[0] == s2[0]);
  for (Vec2 p : s1) EXPECT_TRUE(ContainsConvex(ol.polygon, p));
}

TEST(PhotoPlacement, FlatPictureKeepsEveryPieceAndTheSpacing) {
  Photo ph;
  ph.width = ph.height = 1;
  ph.rgb = {0.3f, 0.3f, 0.3f};
  const Outline ol = MakeOutline(OutlineKind::Arch, 400, 600, 0.1);
  const LabImage img = MakeLabImage(ph, MakeFrame(1, 1, 400, 600, Framing{}), 400, 600, 1 << 16, 64 * 100);
  PlacementOptions o;
  o.pieces = 100;
  o.min_spacing = 25;
  o.border_margin = 5;
  const std::vector<Vec2> s = PlaceSites(img, ol.polygon, o);
  ASSERT_EQ(s.size(), 100u);
  const SiteDelaunay dt(s, ol.polygon);
  double closest = INFINITY;
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_TRUE(ContainsConvex(ol.polygon, s[i])) << i;
    for (const int* q = dt.NeighborsBegin(int(i)); q != dt.NeighborsEnd(int(i)); ++q)
      closest = std::min(closest, Length(s[i] - s[size_t(*q)]));
  }
  EXPECT_GT(closest, 0.9 * o.min_spacing);
}

TEST(PhotoNudge, FlaggedSitesMoveUntilNoneIsLeft) {
  // A crowded corner: five sites within 10 mm make small, narrow pieces.
  const Outline ol = MakeOutline(OutlineKind::Rect, 300, 300, 0.1);
  std::vector<Vec2> s = InitialSites(ol.polygon, 60, 20, 7);
  for (int k = 0; k < 5; ++k) s[size_t(k)] = {150 + 2.0 * k, 150 + 1.5 * (k % 2)};
  NudgeOptions o;
  auto flagged = [&](const std::vector<Vec2>& sites) {
    const SiteDelaunay dt(sites, ol.polygon);
    std::vector<int> bad;
    for (int k = 0; k < int(sites.size()); ++k) {
      std::vector<int> near;
      for (int j = 0; j < int(sites.size()); ++j) near.push_back(j);
      if (LocalViolation(ol, sites, k, near, o) > 0) bad.push_back(k);
    }
    return bad;
  };
  ASSERT_FALSE(flagged(s).empty());
  const NudgeResult r = NudgeSites(ol, s, o, flagged);
  EXPECT_EQ(r.flagged_left, 0u);
  EXPECT_TRUE(flagged(s).empty());
  EXPECT_GT(r.max_shift, 0);
}

}  // namespace
}  // namespace glassgen
