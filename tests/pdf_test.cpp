// NAME_pattern.pdf, one PDF to print, through real readers:
// pdfinfo for page sizes and counts, pdftotext for what a page says, and
// pdftoppm rasters to measure the 50 mm test square (its outer edge, with
// sub-pixel coverage) on every page, to find cut-line ink on every pattern
// page and to check that nothing is printed inside the square.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "support/support.h"

namespace {

using glassgen_test::Exists;
using glassgen_test::Image;
using glassgen_test::Scratch;
using glassgen_test::Slurp;

constexpr double kMmPerPt = 25.4 / 72;
const char* kPane = "window --name Pane --size 300x400 --cell 50 --seed 4 --came-style none";
const char* kLancet = "window --name Lancet --outline lancet --size 400x1200 --cell 50 --seed 2 --came-style none";

glassgen_test::RunResult RunGlassgen(const std::string& args) {
  return glassgen_test::Glassgen(glassgen_test::Words(args));
}

std::string Out(const std::string& cmd) {
  glassgen_test::RunOptions o;
  o.merge_stderr = true;
  return glassgen_test::Shell(cmd, o).out;
}

struct PageSize {
  double w, h;  // mm
};
// pdfinfo's "Page N size: W x H pts" for every page.
std::vector<PageSize> Pages(const std::string& pdf) {
  const std::string info = Out("pdfinfo -f 1 -l 9999 " + glassgen_test::Quote(pdf));
  std::vector<PageSize> pages;
  std::regex re("Page +[0-9]+ size: +([0-9.]+) x ([0-9.]+) pts");
  for (auto it = std::sregex_iterator(info.begin(), info.end(), re); it != std::sregex_iterator(); ++it)
    pages.push_back({std::stod((*it)[1].str()) * kMmPerPt, std::stod((*it)[2].str()) * kMmPerPt});
  return pages;
}

std::string PageText(const std::string& pdf, int page) {
  const std::string n = std::to_string(page);
  return Out("pdftotext -layout -f " + n + " -l " + n + " " + glassgen_test::Quote(pdf) + " -");
}

// Page `page` at `dpi`, optionally only the pixel rectangle (x, y, w, h) at that resolution.
Image Raster(const std::string& pdf, int page, double dpi, const std::string& dir, int x = 0, int y = 0, int w = 0,
             int h = 0) {
  const std::string n = std::to_string(page), out = dir + "/raster";
  // Thin lines (the 0.025 mm cut hairlines) as solid 1-pixel lines, as a printer draws them.
  std::string cmd = "pdftoppm -png -singlefile -thinlinemode solid -r " + std::to_string(dpi) + " -f " + n + " -l " + n;
  if (w > 0)
    cmd += " -x " + std::to_string(x) + " -y " + std::to_string(y) + " -W " + std::to_string(w) + " -H " +
           std::to_string(h);
  cmd += " " + glassgen_test::Quote(pdf) + " " + out;
  EXPECT_EQ(glassgen_test::Shell(cmd).code, 0) << cmd;
  return glassgen_test::ReadImage(out + ".png");
}

// Ink of the test square's pure blue (0, 0, 255) blended with white (r == g,
// b full): 0 (none) .. 1 (full); legend swatches and other inks give 0.
double Blue(const Image& im, int x, int y) {
  auto c = im.Rgb(x, y);
  if (c[2] < 0.97f || std::fabs(c[0] - c[1]) > 0.04f) return 0;
  return std::clamp(1.0 - 0.5 * (c[0] + c[1]), 0.0, 1.0);
}
// The red (255, 0, 0) hairline of a cut template, over white or blended
// with the black lead beside it (g == b: not orange, not magenta).
bool CutRed(const Image& im, int x, int y) {
  auto c = im.Rgb(x, y);
  return c[0] - std::max(c[1], c[2]) > 0.1f && std::fabs(c[1] - c[2]) < 0.04f;
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool ok() const { return x1 >= x0; }
};
Box BlueBox(const Image& im, double threshold) {
  Box b;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x)
      if (Blue(im, x, y) > threshold) b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
  return b;
}

// Outer extent of the frame along a scan line, in pixels: the first and last
// inked pixels count by their coverage (an edge pixel with coverage c starts
// the ink 1 - c into it).
double Extent(const std::vector<double>& ink) {
  size_t a = 0, b = ink.size();
  while (a < ink.size() && ink[a] < 0.02) ++a;
  while (b > a && ink[b - 1] < 0.02) --b;
  if (a >= b) return 0;
  return static_cast<double>(b - a) - (1 - ink[a]) - (1 - ink[b - 1]);
}

struct Square {
  bool found = false;
  double w = 0, h = 0;    // mm, outer edges
  int ink_inside = 0;     // non-white pixels more than 1 mm inside the frame
  double x_mm = 0, y_mm = 0;  // top-left on the page
};

constexpr double kCoarseDpi = 50;

// Finds the square on the page's coarse raster, then measures it on a 300 dpi crop.
Square MeasureSquare(const std::string& pdf, int page, const Image& coarse_raster, const std::string& dir) {
  Square s;
  const double coarse = kCoarseDpi, fine = 300;
  const Box c = BlueBox(coarse_raster, 0.3);
  if (!c.ok()) return s;
  const double k = fine / coarse;
  const int x = static_cast<int>((c.x0 - 3) * k), y = static_cast<int>((c.y0 - 3) * k);
  const Image im = Raster(pdf, page, fine, dir, x, y, static_cast<int>((c.x1 - c.x0 + 7) * k),
                          static_cast<int>((c.y1 - c.y0 + 7) * k));
  const Box b = BlueBox(im, 0.3);
  if (!b.ok()) return s;
  s.found = true;
  const double mm = 25.4 / fine;
  std::vector<double> ws, hs;
  for (double f : {0.2, 0.35, 0.5, 0.65, 0.8}) {
    std::vector<double> row, col;
    const int yy = b.y0 + static_cast<int>(f * (b.y1 - b.y0)), xx = b.x0 + static_cast<int>(f * (b.x1 - b.x0));
    for (int i = 0; i < im.w; ++i) row.push_back(Blue(im, i, yy));
    for (int j = 0; j < im.h; ++j) col.push_back(Blue(im, xx, j));
    ws.push_back(Extent(row) * mm), hs.push_back(Extent(col) * mm);
  }
  std::sort(ws.begin(), ws.end()), std::sort(hs.begin(), hs.end());
  s.w = ws[2], s.h = hs[2];
  const int inset = static_cast<int>(1 / mm);
  for (int j = b.y0 + inset; j <= b.y1 - inset; ++j)
    for (int i = b.x0 + inset; i <= b.x1 - inset; ++i) {
      auto p = im.Rgb(i, j);
      if (std::min({p[0], p[1], p[2]}) < 0.9f) ++s.ink_inside;
    }
  s.x_mm = (x + b.x0) * mm, s.y_mm = (y + b.y0) * mm;
  return s;
}

int CutInk(const Image& im) {
  int n = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) n += CutRed(im, x, y);
  return n;
}

// The page map's highlight of the page in hand (#fff0a0).
bool HasMapHighlight(const Image& im) {
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      auto c = im.Rgb(x, y);
      if (c[0] > 0.97f && std::fabs(c[1] - 0xf0 / 255.f) < 0.03f && std::fabs(c[2] - 0xa0 / 255.f) < 0.05f) return true;
    }
  return false;
}

struct PaperCase {
  const char* paper;
  double w, h;  // mm
};
void PrintTo(const PaperCase& c, std::ostream* os) { *os << "--print " << c.paper; }

// Every check of a tiled PDF; returns the number of legend pages.
int CheckTiled(const std::string& pdf, const PaperCase& paper, const std::string& dir) {
  const auto pages = Pages(pdf);
  EXPECT_GE(pages.size(), 2u);
  int legend = 0;
  for (size_t k = 0; k < pages.size(); ++k) {
    const int n = static_cast<int>(k) + 1;
    SCOPED_TRACE("page " + std::to_string(n));
    // The plan may turn the paper (fewer pages); all pages alike.
    EXPECT_NEAR(std::min(pages[k].w, pages[k].h), paper.w, 0.05);
    EXPECT_NEAR(std::max(pages[k].w, pages[k].h), paper.h, 0.05);
    EXPECT_EQ(pages[k].w, pages[0].w);
    const Image im = Raster(pdf, n, kCoarseDpi, dir);
    const Square sq = MeasureSquare(pdf, n, im, dir);
    EXPECT_TRUE(sq.found);
    EXPECT_NEAR(sq.w, 50.0, 0.1);
    EXPECT_NEAR(sq.h, 50.0, 0.1);
    EXPECT_EQ(sq.ink_inside, 0) << "nothing printed inside the square";
    EXPECT_GE(sq.x_mm, 9.9) << "inside the printable area";
    EXPECT_LE(sq.y_mm + 50, pages[k].h - 9.9);
    EXPECT_LE(sq.x_mm + 50, pages[k].w - 9.9);
    std::printf("  %s page %d: square %.3f x %.3f mm\n", paper.paper, n, sq.w, sq.h);
    const std::string text = PageText(pdf, n);
    const bool is_legend = text.find("legend and bill of materials") != std::string::npos;
    if (is_legend) {  // (its red glass swatches would count as cut ink)
      ++legend;
      continue;
    }
    EXPECT_EQ(legend, 0) << "legend pages come last";
    EXPECT_GT(CutInk(im), 5) << "every pattern page has cut lines";
    EXPECT_EQ(text.find(" pcs, "), std::string::npos) << "no legend fragment on a pattern page";
    if (n == 1) {
      EXPECT_TRUE(HasMapHighlight(im)) << "page map on the first page";
    }
  }
  EXPECT_GE(legend, 1);
  return legend;
}

int SvgPages(const std::string& dir, const std::string& name) {
  int n = 0;
  for (char buf[64]; std::snprintf(buf, sizeof buf, "/%s_page_%02d.svg", name.c_str(), n + 1), Exists(dir + buf);) ++n;
  return n;
}

TEST(PdfPrint, PaneOnA4) {
  Scratch dir("pdf");
  // --fix-small none: the hashed sites, so piece 17 is on page 1 as counted below.
  auto r = RunGlassgen(std::string(kPane) + " --formats pdf --print a4 --fix-small none --out " + dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string pdf = dir / "Pane_pattern.pdf";
  ASSERT_TRUE(Exists(pdf));
  EXPECT_EQ(SvgPages(dir.path(), "Pane"), 0) << "pdf alone: no page SVGs";
  EXPECT_EQ(CheckTiled(pdf, {"a4", 210, 297}, dir.path()), 1);
  // 300 x 400 mm on 190 x 219 mm tiles overlapping 15 mm: 2 x 2, then the legend.
  EXPECT_EQ(Pages(pdf).size(), 5u);
  // Vector, not a picture: the piece numbers are text.
  EXPECT_NE(PageText(pdf, 1).find("17"), std::string::npos);
  EXPECT_EQ(Out("pdfimages -list " + glassgen_test::Quote(pdf) + " | tail -n +3 | wc -l"), "0\n");
}

class PdfLancet : public ::testing::TestWithParam<PaperCase> {};

// A 400 x 1200 lancet: no empty tiles and no legend fragments.
TEST_P(PdfLancet, EveryPageHasCutLinesAndASquare) {
  const PaperCase paper = GetParam();
  Scratch dir("pdf");
  auto r = RunGlassgen(std::string(kLancet) + " --formats pdf,svg --print " + paper.paper + " --out " + dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string pdf = dir / "Lancet_pattern.pdf";
  const int legend = CheckTiled(pdf, paper, dir.path());
  const int pages = static_cast<int>(Pages(pdf).size());
  std::printf("  %s: %d pages (%d legend)\n", paper.paper, pages, legend);
  // Before the print plan: letter 18 pages (3 of them legend fragments without
  // a cut line), A4 15 (the last a cut-off legend fragment). Now letter 20
  // tiles (the test square's footer costs a row) and A4 14 (landscape), each
  // plus one whole legend page.
  EXPECT_LE(pages, std::string(paper.paper) == "a4" ? 15 : 21);
  EXPECT_EQ(legend, 1);
  // The SVG pages follow the same plan.
  EXPECT_EQ(SvgPages(dir.path(), "Lancet"), pages);
  for (int k = 1; k <= pages; ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "/Lancet_page_%02d.svg", k);
    const std::string svg = Slurp(dir.path() + buf);
    EXPECT_EQ(svg.find("<path id=\"cut-") != std::string::npos, k <= pages - legend) << buf;
    EXPECT_NE(svg.find("id=\"test-square\""), std::string::npos) << buf;
  }
}

INSTANTIATE_TEST_SUITE_P(Papers, PdfLancet,
                         ::testing::Values(PaperCase{"letter", 215.9, 279.4}, PaperCase{"a4", 210, 297}),
                         [](const auto& info) { return std::string(info.param.paper); });

TEST(PdfPrint, WholePatternOnOnePage) {
  Scratch dir("pdf");
  auto r = RunGlassgen(std::string(kPane) + " --formats pdf --out " + dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string pdf = dir / "Pane_pattern.pdf";
  const auto pages = Pages(pdf);
  ASSERT_EQ(pages.size(), 1u);
  // The pattern (300 x 400) plus 10 mm margins; below it the square and the legend.
  EXPECT_NEAR(pages[0].w, 300 + 20, 0.05);
  EXPECT_GT(pages[0].h, 400 + 20 + 58);
  EXPECT_LT(pages[0].h, 400 + 20 + 58 + 80);
  const Image im = Raster(pdf, 1, kCoarseDpi, dir.path());
  const Square sq = MeasureSquare(pdf, 1, im, dir.path());
  ASSERT_TRUE(sq.found);
  EXPECT_NEAR(sq.w, 50.0, 0.1);
  EXPECT_NEAR(sq.h, 50.0, 0.1);
  EXPECT_EQ(sq.ink_inside, 0);
  EXPECT_GT(sq.y_mm, 10 + 400) << "below the pattern, not on it";
  std::printf("  1:1 page %.1f x %.1f mm: square %.3f x %.3f mm\n", pages[0].w, pages[0].h, sq.w, sq.h);
  EXPECT_GT(CutInk(im), 200);
  EXPECT_NE(PageText(pdf, 1).find(" pcs, "), std::string::npos) << "the legend";
}

TEST(PdfPrint, SameBytesForAnyThreadCount) {
  Scratch dir("pdf");
  std::string bytes[3];
  for (int k = 0; k < 3; ++k) {
    const std::string out = dir / ("t" + std::to_string(k));
    auto r = RunGlassgen(std::string(kPane) + " --formats pdf --print letter --threads " + std::to_string(1 + k % 2) +
                 " --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    bytes[k] = Slurp(out + "/Pane_pattern.pdf");
  }
  ASSERT_FALSE(bytes[0].empty());
  EXPECT_EQ(bytes[0], bytes[1]) << "--threads 1 vs 2";
  EXPECT_EQ(bytes[0], bytes[2]) << "two runs";
}

TEST(PdfPrint, BadPaperNamesTheFlagAndWritesNothing) {
  Scratch dir("pdf");
  const std::string out = dir / "out";
  for (const char* bad : {" --formats pdf --print a5", " --formats pdf,pfd --print a4"}) {
    auto r = RunGlassgen(std::string(kPane) + bad + " --out " + out);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(std::string(bad).find("a5") != std::string::npos ? "--print" : "--formats"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(Exists(out)) << bad;
  }
}

}  // namespace
