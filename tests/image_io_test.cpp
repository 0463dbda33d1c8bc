// Image reading is loaded on first use (image/image_io.h) and PNGs are written
// by our own writer (image/png_file.h): json and PNG runs do not map OpenImageIO,
// and OpenImageIO reads the PNGs back with the same pixels and tags; the
// first read loads the library.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <sys/stat.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support/png_read.h"
#include "support/support.h"
#include "image/image_io.h"
#include "image/png_file.h"

namespace {

using glassgen_test::Slurp;
using glassgen_test::RemoveTree;
using glassgen_test::RunResult;

// Runs glassgen with the dynamic loader listing what it loads (LD_DEBUG=libs
// writes "calling init: /path/lib.so" to stderr for every library).
RunResult RunWithLoaderLog(const std::vector<std::string>& args, const std::string& dir) {
  glassgen_test::RunOptions o(dir);
  o.env = {"LD_DEBUG=libs"};
  return glassgen_test::Glassgen(args, o);
}

bool Loaded(const RunResult& r, const std::string& lib) {
  return r.err.find("calling init: ") != std::string::npos && r.err.find(lib) != std::string::npos;
}

// First in the file: no other test of this process has loaded the library yet.
TEST(ImageIo, FirstReadLoadsTheLibraryAndPixelsRoundTrip) {
  EXPECT_FALSE(glassgen::ImageLibraryLoaded());
  const std::string root = glassgen_test::ScratchDir("imageio");
  std::vector<uint16_t> px(37 * 11);
  for (size_t k = 0; k < px.size(); ++k) px[k] = static_cast<uint16_t>(k * 977);
  std::string error;
  const glassgen::PngImage img{37, 11, 1, 16, [&](int y, uint8_t* row) {
                                  for (int x = 0; x < 37; ++x) {
                                    const uint16_t v = px[static_cast<size_t>(y) * 37 + x];
                                    row[2 * x] = static_cast<uint8_t>(v >> 8), row[2 * x + 1] = static_cast<uint8_t>(v);
                                  }
                                }, "Linear"};
  ASSERT_TRUE(glassgen::WritePngFile(root + "/a.png", img, glassgen::PngEncoding{}, &error)) << error;
  EXPECT_FALSE(glassgen::ImageLibraryLoaded());
  glassgen::ImageInfo info;
  std::vector<float> back;
  ASSERT_TRUE(glassgen::ReadImagePixels(root + "/a.png", &info, &back, &error)) << error;
  EXPECT_TRUE(glassgen::ImageLibraryLoaded());
  ASSERT_EQ(back.size(), px.size());
  EXPECT_EQ(info.color_space, "Linear");
  for (size_t k = 0; k < px.size(); ++k) ASSERT_EQ(static_cast<int>(back[k] * 65535 + 0.5f), px[k]) << k;
  EXPECT_FALSE(glassgen::ReadImageInfo(root + "/missing.png", &info, &error));
  EXPECT_FALSE(error.empty());
  RemoveTree(root);
}

TEST(ImageIo, JsonRunDoesNotLoadOpenImageIo) {
  const std::string root = glassgen_test::ScratchDir("imageio"), dir = root + "/out";
  ASSERT_EQ(mkdir(dir.c_str(), 0755), 0);
  RunResult r = RunWithLoaderLog({"window", "--size", "100x100", "--cell", "50", "--formats", "json", "--out", dir}, dir);
  ASSERT_EQ(r.code, 0) << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
  EXPECT_TRUE(Loaded(r, "libstdc++")) << "LD_DEBUG=libs gave no loader log";
  EXPECT_FALSE(Loaded(r, "libOpenImageIO")) << "a json-only run mapped OpenImageIO";
  EXPECT_FALSE(Loaded(r, "libglassgen_image"));
  EXPECT_FALSE(Slurp(dir + "/Window.json").empty());
  RemoveTree(root);
}

TEST(ImageIo, PngRunWritesPngsOpenImageIoReads) {
  const std::string root = glassgen_test::ScratchDir("imageio"), dir = root + "/out";
  ASSERT_EQ(mkdir(dir.c_str(), 0755), 0);
  RunResult r = RunWithLoaderLog(
      {"window", "--size", "200x300", "--cell", "50", "--formats", "png,json", "--px-per-mm", "0.5", "--out", dir}, dir);
  ASSERT_EQ(r.code, 0) << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
  EXPECT_FALSE(Loaded(r, "libOpenImageIO")) << "writing PNGs mapped OpenImageIO";
  for (const char* layer : {"color", "filter", "lead", "id"}) {
    glassgen::ImageInfo info;
    std::string error;
    ASSERT_TRUE(glassgen::ReadImageInfo(dir + "/Window_" + layer + ".png", &info, &error)) << layer << ": " << error;
    EXPECT_EQ(info.width, 100) << layer;
    EXPECT_EQ(info.height, 150) << layer;
  }
  RemoveTree(root);
}

// The run-length deflate (image/deflate_rle.h) under libpng's inflate: runs
// of every length around the 3..258 match limits, noise, rows that start in
// the middle of a run, several Huffman blocks (> 128K symbols), a short
// literal/length tree, each filter and sample layout, and a 1x1 image.
TEST(ImageIo, PngWriterRoundTripsRunsNoiseBlocksAndFilters) {
  const std::string root = glassgen_test::ScratchDir("pngrle");
  // max_run 40: no run reaches the long length codes, so the literal/length
  // tree is cut short (HLIT < 286) and the distance lengths follow early.
  struct Case { int w, h, channels, bits; size_t max_run; };
  for (const Case c : {Case{701, 389, 1, 8, 600}, Case{233, 211, 3, 8, 600}, Case{157, 149, 1, 16, 600},
                       Case{301, 97, 1, 8, 40}, Case{1, 1, 1, 8, 600}}) {
    const size_t row = static_cast<size_t>(c.w) * c.channels * (c.bits / 8), n = row * c.h;
    std::vector<uint8_t> bytes(n);
    uint64_t state = 0x9E3779B97F4A7C15ull;
    for (size_t k = 0; k < n;) {  // alternate noise and runs of 1..max_run equal bytes
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const size_t len = std::min<size_t>(n - k, 1 + (state >> 33) % c.max_run);
      const bool noise = (state >> 20) & 1;
      for (size_t i = 0; i < len; ++i, ++k)
        bytes[k] = static_cast<uint8_t>(noise ? (state >> (8 * (i % 7))) + i * 131 : state >> 40);
    }
    for (glassgen::PngFilter f : {glassgen::PngFilter::kNone, glassgen::PngFilter::kSub, glassgen::PngFilter::kUp}) {
      const std::string path = root + "/t.png";
      const glassgen::PngImage img{c.w, c.h, c.channels, c.bits, [&](int y, uint8_t* out) {
                                     std::copy(bytes.begin() + y * row, bytes.begin() + (y + 1) * row, out);
                                   }, "Linear"};
      std::string error;
      ASSERT_TRUE(glassgen::WritePngFile(path, img, glassgen::PngEncoding{f}, &error)) << error;
      glassgen_test::Image back;
      glassgen_test::ReadPngFile(path, &back);
      ASSERT_TRUE(back.ok()) << back.error << " " << c.w << "x" << c.h << " filter " << static_cast<int>(f);
      const std::vector<int> ints = back.Ints();
      ASSERT_EQ(ints.size(), n * 8 / c.bits);
      for (size_t k = 0; k < ints.size(); ++k) {
        const int want = c.bits == 8 ? bytes[k] : bytes[2 * k] << 8 | bytes[2 * k + 1];
        ASSERT_EQ(ints[k], want) << c.w << "x" << c.h << " filter " << static_cast<int>(f) << " at " << k;
      }
    }
  }
  RemoveTree(root);
}

}  // namespace
