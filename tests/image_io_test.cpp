// Image reading is loaded on first use (image/image_io.h), PNGs are read on
// libpng (image/png_read.h) and written by our own writer (image/png_file.h):
// json and PNG runs do not map OpenImageIO, and OpenImageIO reads the PNGs
// back with the same pixels and tags; the first non-PNG read loads the library.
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
  // A PNG is read on libpng: still no OpenImageIO.
  ASSERT_TRUE(glassgen::ReadImagePixels(root + "/a.png", &info, &back, &error)) << error;
  EXPECT_FALSE(glassgen::ImageLibraryLoaded());
  ASSERT_EQ(back.size(), px.size());
  EXPECT_EQ(info.color_space, "Linear");
  for (size_t k = 0; k < px.size(); ++k) ASSERT_EQ(static_cast<int>(back[k] * 65535 + 0.5f), px[k]) << k;
  // The same samples as a 16-bit PGM: the first other format loads the library.
  std::string pgm = "P5 37 11 65535\n";
  for (uint16_t v : px) pgm += static_cast<char>(v >> 8), pgm += static_cast<char>(v & 0xff);
  ASSERT_TRUE(glassgen_test::WriteFile(root + "/a.pgm", pgm));
  ASSERT_TRUE(glassgen::ReadImagePixels(root + "/a.pgm", &info, &back, &error)) << error;
  EXPECT_TRUE(glassgen::ImageLibraryLoaded());
  ASSERT_EQ(back.size(), px.size());
  // (OpenImageIO's PNM reader scales by maxval in its own rounding.)
  for (size_t k = 0; k < px.size(); ++k) ASSERT_NEAR(back[k] * 65535, px[k], 1.01) << k;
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
// literal/length tree, each filter and sample layout (grey, grey + alpha,
// RGB, RGBA; 8 and 16 bit), and a 1x1 image.
TEST(ImageIo, PngWriterRoundTripsRunsNoiseBlocksAndFilters) {
  const std::string root = glassgen_test::ScratchDir("pngrle");
  // max_run 40: no run reaches the long length codes, so the literal/length
  // tree is cut short (HLIT < 286) and the distance lengths follow early.
  struct Case { int w, h, channels, bits; size_t max_run; };
  for (const Case c : {Case{701, 389, 1, 8, 600}, Case{233, 211, 3, 8, 600}, Case{157, 149, 1, 16, 600},
                       Case{301, 97, 1, 8, 40}, Case{1, 1, 1, 8, 600}, Case{97, 61, 2, 8, 600},
                       Case{89, 53, 4, 16, 600}}) {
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

// PNGs are read on libpng, not OpenImageIO (image/png_read.h), with what
// OpenImageIO gives: every colour type and depth, palettes with and without
// tRNS, each colour-space tag. Alpha is handed unassociated, OpenImageIO
// premultiplies: opaque pixels and the alpha channel itself must agree.
TEST(ImageIo, PngReaderGivesWhatOpenImageIoGives) {
  const std::string root = glassgen_test::ScratchDir("pngread");
  // type depth tags name: PNGs written by Python's zlib, 37 x 9 pixels of every sample value.
  const std::string script = R"PY(
import struct, sys, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
W, H = 37, 9
def png(name, ctype, depth, extra=b'', plte=None, trns=None):
    ch = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[ctype]
    rows = b''
    for y in range(H):
        bits = []
        for x in range(W):
            for c in range(ch):
                v = (x * 7 + y * 13 + c * 29) * (2347 if depth == 16 else 1) % (1 << depth)
                if ctype in (4, 6) and c == ch - 1 and x % 3 == 0: v = (1 << depth) - 1  # opaque
                bits.append(v if ctype != 3 else (x + y) % len(plte))
        if depth >= 8:
            rows += b'\0' + b''.join(v.to_bytes(depth // 8, 'big') for v in bits)
        else:
            acc, n, out = 0, 0, b''
            for v in bits:
                acc, n = (acc << depth) | v, n + depth
                if n == 8: out, acc, n = out + bytes([acc]), 0, 0
            if n: out += bytes([acc << (8 - n)])
            rows += b'\0' + out
    body = chunk(b'IHDR', struct.pack('>IIBBBBB', W, H, depth, ctype, 0, 0, 0)) + extra
    if plte: body += chunk(b'PLTE', b''.join(bytes(c) for c in plte))
    if trns: body += chunk(b'tRNS', trns)
    body += chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b'')
    open(sys.argv[1] + '/' + name + '.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + body)
pal = [(i * 37 % 256, i * 91 % 256, i * 53 % 256) for i in range(11)]
png('rgb8', 2, 8); png('rgb16', 2, 16); png('grey8', 0, 8); png('grey16', 0, 16); png('grey1', 0, 1)
png('grey4', 0, 4); png('ga8', 4, 8); png('rgba8', 6, 8); png('rgba16', 6, 16)
png('pal', 3, 8, plte=pal); png('pal4', 3, 4, plte=pal); png('paltrns', 3, 8, plte=pal, trns=bytes([255, 0, 128, 255, 255]))
png('lin', 2, 8, extra=chunk(b'gAMA', struct.pack('>I', 100000)))
png('g22', 2, 8, extra=chunk(b'gAMA', struct.pack('>I', 45455)))
png('g18', 2, 8, extra=chunk(b'gAMA', struct.pack('>I', 55556)))
png('srgb', 2, 8, extra=chunk(b'sRGB', b'\0') + chunk(b'gAMA', struct.pack('>I', 45455)))
png('text', 2, 8, extra=chunk(b'gAMA', struct.pack('>I', 100000)) + chunk(b'tEXt', b'oiio:ColorSpace\0Linear'))
)PY";
  ASSERT_TRUE(glassgen_test::WriteFile(root + "/make.py", script));
  ASSERT_EQ(glassgen_test::Shell("/usr/bin/python3 " + root + "/make.py " + root).code, 0);
  for (const char* name : {"rgb8", "rgb16", "grey8", "grey16", "grey1", "grey4", "ga8", "rgba8", "rgba16", "pal", "pal4",
                           "paltrns", "lin", "g22", "g18", "srgb", "text"}) {
    SCOPED_TRACE(name);
    const std::string path = root + "/" + name + ".png";
    glassgen::ImageInfo ours, theirs;
    std::vector<float> a, b;
    std::string error;
    ASSERT_TRUE(glassgen::ReadImagePixels(path, &ours, &a, &error)) << error;
    ASSERT_TRUE(glassgen::detail::ReadWithOpenImageIo(path, &theirs, &b, &error)) << error;
    EXPECT_EQ(ours.width, theirs.width);
    EXPECT_EQ(ours.height, theirs.height);
    ASSERT_EQ(ours.channels, theirs.channels);
    EXPECT_EQ(ours.alpha_channel, theirs.alpha_channel);
    EXPECT_EQ(ours.color_space, theirs.color_space);
    EXPECT_TRUE(ours.unassociated_alpha);
    ASSERT_EQ(a.size(), b.size());
    const int nc = ours.channels, alpha = ours.alpha_channel;
    int opaque = 0;
    for (size_t p = 0; p < a.size() / nc; ++p) {
      if (alpha >= 0 && a[p * nc + alpha] != 1.0f) {
        ASSERT_EQ(a[p * nc + alpha], b[p * nc + alpha]) << "alpha at pixel " << p;
        continue;
      }
      ++opaque;
      for (int c = 0; c < nc; ++c) ASSERT_EQ(a[p * nc + c], b[p * nc + c]) << "pixel " << p << " channel " << c;
    }
    EXPECT_GT(opaque, 0);
  }
  std::string error;
  glassgen::ImageInfo info;
  ASSERT_TRUE(glassgen_test::WriteFile(root + "/cut.png", Slurp(root + "/rgb8.png").substr(0, 60)));
  std::vector<float> px;
  EXPECT_FALSE(glassgen::ReadImagePixels(root + "/cut.png", &info, &px, &error)) << "a truncated PNG";
  EXPECT_FALSE(error.empty());
}

}  // namespace
