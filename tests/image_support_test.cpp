// tests/support's image reading: PNGs are read with libpng (support/png_read.h)
// so that tests which only look at rendered PNGs never map OpenImageIO; here
// ReadImage and OpenImageIO read the same files, which must give the same
// pixels (with alpha ReadImage itself uses OpenImageIO: it premultiplies). The
// files: every kind of PNG the suite reads (8- and 16-bit, grey, grey +
// alpha, RGB, RGBA, as OpenImageIO writes them), and PNGs that POV-Ray and
// gnuplot wrote (the bench results in the repository).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/png_read.h"
#include "support/support.h"

namespace {

using glassgen_test::Image;
using glassgen_test::Stored;

void ExpectSameAsOpenImageIo(const std::string& path) {
  SCOPED_TRACE(path);
  ASSERT_TRUE(glassgen_test::IsPngFile(path));
  const Image png = glassgen_test::ReadImage(path), oiio = glassgen_test::ReadImageWithMetadata(path);
  ASSERT_TRUE(png.ok()) << png.error;
  ASSERT_TRUE(oiio.ok()) << oiio.error;
  EXPECT_EQ(png.w, oiio.w);
  EXPECT_EQ(png.h, oiio.h);
  EXPECT_EQ(png.nc, oiio.nc);
  EXPECT_EQ(png.format, oiio.format);
  ASSERT_EQ(png.px.size(), oiio.px.size());
  EXPECT_EQ(png.Ints(), oiio.Ints());
  float worst = 0;
  for (size_t k = 0; k < png.px.size(); ++k) worst = std::max(worst, std::fabs(png.px[k] - oiio.px[k]));
  EXPECT_LE(worst, 1e-7f) << "the same stored value as a different float";
}

TEST(ImageSupport, PngReaderGivesWhatOpenImageIoGives) {
  glassgen_test::Scratch dir("image_support");
  const auto ramp = [](int x, int y, int c) { return ((x * 37 + y * 11 + c * 101) % 256) / 255.0f; };
  for (int nc : {1, 2, 3, 4})
    for (Stored type : {Stored::kUint8, Stored::kUint16}) {
      const std::string path = dir / ("c" + std::to_string(nc) + (type == Stored::kUint16 ? "_16" : "_8") + ".png");
      ASSERT_TRUE(glassgen_test::WriteImage(path, 23, 17, nc, type, ramp)) << path;
      ExpectSameAsOpenImageIo(path);
    }
  for (const char* f : {"pane_reference.png", "pane_draft_small.png", "cells_throughput.png", "crackle_flat.png"})
    ExpectSameAsOpenImageIo(std::string(GLASSGEN_SOURCE_DIR) + "/generator/bench/results/" + f);
}

TEST(ImageSupport, BadFilesSayWhy) {
  glassgen_test::Scratch dir("image_support_bad");
  ASSERT_TRUE(glassgen_test::WriteFile(dir / "cut.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16)));
  const Image cut = glassgen_test::ReadImage(dir / "cut.png");
  EXPECT_FALSE(cut.ok());
  EXPECT_NE(cut.error.find("cut.png"), std::string::npos) << cut.error;
  const Image missing = glassgen_test::ReadImage(dir / "missing.png");
  EXPECT_FALSE(missing.ok());
  EXPECT_FALSE(missing.error.empty());
}

}  // namespace
