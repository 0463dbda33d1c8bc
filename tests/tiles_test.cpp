// Tiled and animated renders (scripts/render_tiles.sh, scripts/animate.sh,
// bin/stitch) on the small scene tests/data/tiles_scene.pov, at thumbnail
// sizes. The reference is always a single POV-Ray render made here with the
// same ini and switches, independently of the job folder the scripts build.
//   - 2x2 tiles through GNU parallel equal the single render exactly (odd
//     size, so tiles are uneven), in size, format and metadata too;
//   - with radiosity, +RFO/+RFI tiles stay within a stated bound of it
//     (and much closer than tiles that each run their own pretrace);
//   - a killed tile is retried by parallel; a tile that stays failed makes
//     the stitch fail with a message naming it; re-runs skip finished tiles;
//   - ssh: the same job over ssh to an sshd started on a loopback port
//     (skipped with a message when sshd is not installed);
//   - Slurm: the generated job script and submit script (no Slurm here):
//     their content, a run of every array task by hand, and the sbatch
//     dependency chain recorded by a stand-in sbatch;
//   - animation: frames follow the clock and equal single renders.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "image/png_file.h"
#include "support/support.h"

namespace {

const std::string kSource = GLASSGEN_SOURCE_DIR;
const std::string kBinDir = std::string(GLASSGEN_BIN).substr(0, std::string(GLASSGEN_BIN).rfind('/'));
const std::string kBuild = kBinDir.substr(0, kBinDir.rfind('/'));
const std::string kScene = kSource + "/tests/data/tiles_scene.pov";

using Result = glassgen_test::RunResult;
using glassgen_test::Exists;
using glassgen_test::Image;
using glassgen_test::ReadImage;
using glassgen_test::Shell;
using glassgen_test::Slurp;
std::string Q(const std::string& s) { return glassgen_test::Quote(s); }

// A TCP port free on the loopback interface right now.
int FreeLoopbackPort() {
  int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 0;
  if (bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  close(s);
  return port;
}

// The PNG chunks of a file: type, and the data of the header chunks.
std::vector<std::string> PngChunks(const std::string& path) {
  std::string d = Slurp(path);
  std::vector<std::string> out;
  for (size_t i = 8; i + 12 <= d.size();) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(d.data() + i);
    size_t n = (size_t(b[0]) << 24) | (size_t(b[1]) << 16) | (size_t(b[2]) << 8) | b[3];
    std::string type = d.substr(i + 4, 4);
    bool keep_data = type == "IHDR" || type == "gAMA" || type == "sRGB" || type == "sBIT" || type == "oFFs";
    out.push_back(keep_data ? type + ":" + d.substr(i + 8, n) : type);
    i += 12 + n;
  }
  return out;
}

// Largest and mean per-pixel channel difference, and the largest within
// `band` pixels of the inner tile edges of a cols x rows split.
struct Diff {
  double max = 0, mean = 0, border_max = 0;
  long differing = 0, over2 = 0;  // pixels differing at all, by more than 2/255
};
Diff Compare(const Image& a, const Image& b, int cols, int rows, int band = 2) {
  Diff d;
  std::vector<int> xs, ys;
  for (int c = 1; c < cols; ++c) xs.push_back(c * a.w / cols);
  for (int r = 1; r < rows; ++r) ys.push_back(r * a.h / rows);
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x) {
      double m = 0;
      for (int c = 0; c < a.nc; ++c) {
        size_t k = (size_t(y) * a.w + x) * a.nc + c;
        m = std::max(m, double(std::fabs(a.px[k] - b.px[k])));
      }
      bool edge = false;
      for (int e : xs) edge |= x >= e - band && x < e + band;
      for (int e : ys) edge |= y >= e - band && y < e + band;
      d.max = std::max(d.max, m), d.mean += m, d.differing += m > 0, d.over2 += m > 2.5 / 255;
      if (edge) d.border_max = std::max(d.border_max, m);
    }
  d.mean /= double(a.w) * a.h;
  return d;
}

std::string Str(const Diff& d) {
  char s[200];
  std::snprintf(s, sizeof s,
                "max %.4f (%.0f/255), mean %.6f, border max %.4f (%.0f/255), %ld pixels differ, %ld by over 2/255",
                d.max, d.max * 255, d.mean, d.border_max, d.border_max * 255, d.differing, d.over2);
  return s;
}

// A process started beside the test's own work: waited for by Finish, or
// at the latest when it goes out of scope (a failed ASSERT returns early).
struct Beside {
  glassgen_test::Child child;
  ~Beside() {
    if (child.pid > 0) glassgen_test::Wait(child);
  }
  Result Finish() { return glassgen_test::Wait(child); }
};

class TilesTest : public ::testing::Test {
 protected:
  std::string dir, assets, ini;

  void SetUp() override {
    dir = glassgen_test::ScratchDir("tiles_test");
    ASSERT_FALSE(dir.empty());
    assets = dir + "/assets";
    ASSERT_EQ(mkdir(assets.c_str(), 0755), 0);
    WriteMap(assets + "/tiles_map.png");
    // The test's own ini, so the scripts' defaults (presets) do not matter.
    ini = dir + "/test.ini";
    WriteIni(1);
  }
  // Anti-aliasing as the presets do it: method 1 (the preview preset's,
  // which compares neighbouring pixels) or 2 (adaptive, the final preset's).
  void WriteIni(int method) {
    std::ofstream(ini) << "; tiles_test\nAntialias=On\nAntialias_Threshold=0.3\nSampling_Method=" << method
                       << "\nQuality=9\n";
  }
  void TearDown() override {
    if (!HasFailure()) {
      glassgen_test::RemoveTree(dir);
    } else {
      std::printf("kept %s for inspection\n", dir.c_str());
    }
  }

  // The leaded-pane image map the scene reads: a generated asset that must
  // travel with the job. 4x4 coloured cells with dark lead lines. Written
  // with glassgen's own PNG writer (zlib alone), so that a tiles test maps
  // OpenImageIO only when it reads something other than a PNG.
  static void WriteMap(const std::string& path) {
    glassgen::PngImage map;
    map.width = map.height = 32, map.channels = 3;
    map.row = [](int y, uint8_t* row) {
      for (int x = 0; x < 32; ++x) {
        bool lead = x % 8 == 0 || y % 8 == 0;
        int cell = (x / 8) + 4 * (y / 8);
        row[3 * x + 0] = static_cast<uint8_t>(lead ? 20 : (cell * 53) % 256);
        row[3 * x + 1] = static_cast<uint8_t>(lead ? 20 : (cell * 97 + 60) % 256);
        row[3 * x + 2] = static_cast<uint8_t>(lead ? 20 : (cell * 31 + 120) % 256);
      }
    };
    std::string error;
    ASSERT_TRUE(glassgen::WritePngFile(path, map, glassgen::PngEncoding{}, &error)) << error;
  }

  // One plain POV-Ray render of the whole frame: the reference.
  std::string SingleCmd(int w, int h, const std::string& extra, const std::string& name) const {
    return "cd " + Q(assets) + " && povray " + Q(ini) + " +I" + Q(kScene) + " +O" + Q(dir + "/" + name) + " +W" +
           std::to_string(w) + " +H" + std::to_string(h) + " -D +WT1 " + extra;
  }
  Image Single(int w, int h, const std::string& extra, const std::string& name) {
    Result r = Shell(SingleCmd(w, h, extra, name));
    EXPECT_EQ(r.code, 0) << r.out;
    return ReadImage(dir + "/" + name);
  }
  // The reference started beside the tiled job (a thumbnail render is mostly
  // POV-Ray waiting on its timers, so the two overlap), then waited for.
  static Beside Start(const std::string& script) {
    glassgen_test::RunOptions o;
    o.merge_stderr = true;
    return Beside{glassgen_test::Spawn({"/bin/bash", "-c", script}, o)};
  }
  Beside StartSingle(int w, int h, const std::string& extra, const std::string& name) const {
    return Start(SingleCmd(w, h, extra, name));
  }
  Image FinishSingle(Beside& single, const std::string& name) {
    Result r = single.Finish();
    EXPECT_EQ(r.code, 0) << r.out;
    return ReadImage(dir + "/" + name);
  }

  // scripts/render_tiles.sh on the test scene; `args` adds options.
  // PATH=... for Tiles(): a stand-in `povray` that dies of SIGKILL on the
  // first attempt of tile NAME (and leaves dir/killed-NAME), then runs the
  // real one; the scripts carry no test hook.
  std::string KillFirstAttemptOf(const std::string& name) {
    const std::string bin = dir + "/killbin";
    mkdir(bin.c_str(), 0755);
    std::ofstream(bin + "/povray") << "#!/bin/bash\n"
                                   << "for a in \"$@\"; do case $a in +O*/." << name << ".partial.png)\n"
                                   << "  mkdir " << Q(dir + "/killed-" + name) << " 2>/dev/null && kill -KILL $$ ;;\n"
                                   << "esac; done\nexec /usr/bin/povray \"$@\"\n";
    chmod((bin + "/povray").c_str(), 0755);
    return "PATH=" + Q(bin) + ":\"$PATH\"";
  }

  std::string TilesCmd(const std::string& jobdir, const std::string& out, const std::string& args,
                       const std::string& env = "") const {
    return env + " STITCH=" + Q(kBinDir + "/stitch") + " " + Q(kSource + "/scripts/render_tiles.sh") + " --pov " +
           Q(kScene) + " --assets " + Q(assets) + " --ini " + Q(ini) + " --build " + Q(kBuild) + " --jobdir " +
           Q(jobdir) + " --out " + Q(out) + " " + args;
  }
  Result Tiles(const std::string& jobdir, const std::string& out, const std::string& args,
            const std::string& env = "") {
    return Shell(TilesCmd(jobdir, out, args, env));
  }
};

// ---- exact tiling without radiosity

TEST_F(TilesTest, TwoByTwoThroughParallelEqualsSingleRender) {
  const int w = 99, h = 73;  // odd: tiles of 64/35 x 32/41 pixels (edges on the 32-pixel block grid)
  // The reference and the job with 2 threads per tile (checked at the end)
  // run beside the first job: three independent renders.
  Beside single = StartSingle(w, h, "", "single.png");
  Beside job2 = Start(TilesCmd(dir + "/job2", dir + "/threads.png", "--size 99x73 --tiles 2x2 --threads 2 --jobs 1"));
  Result r = Tiles(dir + "/job", dir + "/tiled.png", "--size 99x73 --tiles 2x2");
  Result threads = job2.Finish();
  Image ref = FinishSingle(single, "single.png");
  ASSERT_EQ(ref.w, w);
  ASSERT_EQ(r.code, 0) << r.out;
  Image t = ReadImage(dir + "/tiled.png");
  ASSERT_EQ(t.w, w);
  ASSERT_EQ(t.h, h);
  ASSERT_EQ(t.nc, ref.nc);
  EXPECT_EQ(t.format, ref.format);
  EXPECT_TRUE(t.px == ref.px) << "2x2 tiles differ from the single render: " << Str(Compare(t, ref, 2, 2));
  // Metadata of a single render (as OpenImageIO reads it): same names, same
  // values except the render time.
  const auto tiled_meta = glassgen_test::ReadImageWithMetadata(dir + "/tiled.png").meta;
  const auto single_meta = glassgen_test::ReadImageWithMetadata(dir + "/single.png").meta;
  EXPECT_FALSE(single_meta.empty());
  for (const auto& [n, value] : single_meta) {
    auto q = tiled_meta.find(n);
    ASSERT_NE(q, tiled_meta.end()) << "stitched image lacks " << n;
    if (n != "DateTime" && n != "Comment") {
      EXPECT_EQ(q->second, value) << n;
    }
  }
  EXPECT_EQ(tiled_meta.size(), single_meta.size());
  // ... and the same PNG chunks as POV-Ray writes (gAMA, sRGB intent, sBIT, ...).
  std::vector<std::string> tc = PngChunks(dir + "/tiled.png"), rc = PngChunks(dir + "/single.png");
  tc.erase(std::unique(tc.begin(), tc.end()), tc.end());  // IDAT chunk counts may differ
  rc.erase(std::unique(rc.begin(), rc.end()), rc.end());
  EXPECT_EQ(tc, rc);
  // The same tiles stitched again give the same bytes.
  Result again = Shell(Q(kBinDir + "/stitch") + " -q --manifest " + Q(dir + "/job/manifest.txt") + " -o " +
                       Q(dir + "/again.png"));
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_EQ(Slurp(dir + "/again.png"), Slurp(dir + "/tiled.png"));
  // Four tiles ran, each its own window: tiles are partial renders, black
  // outside (so the stitch must have taken each tile's own window).
  Image r0c0 = ReadImage(dir + "/job/out/r0c0.png");
  ASSERT_EQ(r0c0.w, w);
  EXPECT_EQ(r0c0.px[(size_t(h - 1) * w + (w - 1)) * 3 + 0] + r0c0.px[(size_t(h - 1) * w + (w - 1)) * 3 + 1], 0);
  std::string timing = Slurp(dir + "/job/timing.txt");
  EXPECT_NE(timing.find("tiles_rendered_now 4"), std::string::npos) << timing;
  EXPECT_NE(timing.find("radiosity off"), std::string::npos) << timing;
  std::printf("timing (99x73, 2x2, this machine):\n%s", timing.c_str());
  // Threads per tile change nothing (a new job: the settings differ).
  ASSERT_EQ(threads.code, 0) << threads.out;
  EXPECT_TRUE(ReadImage(dir + "/threads.png").px == ref.px);
}

TEST_F(TilesTest, ReRunKeepsFinishedTilesAndRendersOnlyMissingOnes) {
  ASSERT_EQ(Tiles(dir + "/job", dir + "/a.png", "--size 64x64 --tiles 2x2").code, 0);
  struct stat before{};
  ASSERT_EQ(stat((dir + "/job/out/r0c0.png").c_str(), &before), 0);
  Result again = Tiles(dir + "/job", dir + "/b.png", "--size 64x64 --tiles 2x2");
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("all 4 tiles already rendered"), std::string::npos) << again.out;
  ASSERT_EQ(std::remove((dir + "/job/out/r1c1.png").c_str()), 0);
  Result third = Tiles(dir + "/job", dir + "/c.png", "--size 64x64 --tiles 2x2");
  ASSERT_EQ(third.code, 0) << third.out;
  EXPECT_NE(third.out.find("1 of 4 tiles"), std::string::npos) << third.out;
  struct stat after{};
  ASSERT_EQ(stat((dir + "/job/out/r0c0.png").c_str(), &after), 0);
  EXPECT_EQ(before.st_mtim.tv_nsec, after.st_mtim.tv_nsec);
  EXPECT_EQ(before.st_mtime, after.st_mtime);
  EXPECT_EQ(Slurp(dir + "/job/out/r0c0.attempts"), "1\n");
  EXPECT_TRUE(ReadImage(dir + "/a.png").px == ReadImage(dir + "/c.png").px);
  // A changed setting is a new job: everything is rendered again.
  Result changed = Tiles(dir + "/job", dir + "/d.png", "--size 64x64 --tiles 2x2 --povray-opts +A0.1");
  ASSERT_EQ(changed.code, 0) << changed.out;
  EXPECT_NE(changed.out.find("4 of 4 tiles"), std::string::npos) << changed.out;
}

// ---- failures

TEST_F(TilesTest, KilledTileIsRetriedByParallel) {
  WriteIni(2);
  Beside single = StartSingle(64, 64, "", "single.png");
  Result r = Tiles(dir + "/job", dir + "/tiled.png", "--size 64x64 --tiles 2x2 --retries 3",
                KillFirstAttemptOf("r0c1"));
  Image ref = FinishSingle(single, "single.png");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(Exists(dir + "/killed-r0c1")) << "the stand-in povray did not kill the tile";
  EXPECT_EQ(Slurp(dir + "/job/out/r0c1.attempts"), "2\n");
  std::string history = Slurp(dir + "/job/out/r0c1.history");
  EXPECT_NE(history.find("attempt 1 host"), std::string::npos) << history;
  EXPECT_NE(history.find("exit 137"), std::string::npos) << history;  // SIGKILL
  EXPECT_NE(history.find("attempt 2 host"), std::string::npos) << history;
  EXPECT_EQ(Slurp(dir + "/job/out/r0c0.attempts"), "1\n");
  EXPECT_TRUE(ReadImage(dir + "/tiled.png").px == ref.px);
}

TEST_F(TilesTest, TileThatStaysFailedFailsTheStitchNamingIt) {
  // One attempt only: the killed tile is not retried, the stitch must refuse.
  Result r = Tiles(dir + "/job", dir + "/tiled.png", "--size 64x64 --tiles 2x2 --retries 1",
                KillFirstAttemptOf("r1c0"));
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_NE(r.out.find("glassgen: stitch: missing tile(s): r1c0 ("), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("r0c0 ("), std::string::npos) << r.out;
  EXPECT_FALSE(Exists(dir + "/tiled.png")) << "no output on failure";
  // The stitch tool alone, on the finished job with two tiles removed.
  ASSERT_EQ(Tiles(dir + "/job", dir + "/tiled.png", "--size 64x64 --tiles 2x2").code, 0);
  ASSERT_EQ(std::remove((dir + "/job/out/r0c1.png").c_str()), 0);
  ASSERT_EQ(std::remove((dir + "/job/out/r1c1.png").c_str()), 0);
  Result s = Shell(Q(kBinDir + "/stitch") + " --manifest " + Q(dir + "/job/manifest.txt") + " -o " +
                Q(dir + "/again.png"));
  EXPECT_EQ(s.code, 4) << s.out;
  EXPECT_NE(s.out.find("missing tile(s): r0c1 (" + dir + "/job/out/r0c1.png), r1c1 ("), std::string::npos)
      << s.out;
  EXPECT_FALSE(Exists(dir + "/again.png"));
}

TEST_F(TilesTest, StitchRejectsBadManifests) {
  std::ofstream(dir + "/overlap.txt") << "size 10 10\ntile a a.png 0 0 6 10\ntile b b.png 5 0 10 10\n";
  Result o = Shell(Q(kBinDir + "/stitch") + " --manifest " + Q(dir + "/overlap.txt"));
  EXPECT_EQ(o.code, 2) << o.out;
  EXPECT_NE(o.out.find("covered by 2 tiles"), std::string::npos) << o.out;
  std::ofstream(dir + "/gap.txt") << "size 10 10\ntile a a.png 0 0 5 10\n";
  Result g = Shell(Q(kBinDir + "/stitch") + " --manifest " + Q(dir + "/gap.txt"));
  EXPECT_EQ(g.code, 2) << g.out;
  EXPECT_NE(g.out.find("covered by 0 tiles"), std::string::npos) << g.out;
  Result bad = Tiles(dir + "/job", dir + "/x.png", "--size 64x48 --tiles 40x2");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("glassgen: TILES: 40x2"), std::string::npos) << bad.out;
}

// ---- the two stitch paths: PNGs with libpng (bin/stitch), others with OpenImageIO (bin/stitch_oiio)

// No background, so that +UA gives clear and partly clear pixels
// (tiles_scene.pov's sky covers every pixel with alpha 1).
const char kAlphaScene[] =
    "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
    "camera { location <0, 1.2, -5> look_at <0, 0.8, 0> angle 50 }\nlight_source { <6, 9, -8>, rgb 1 }\n"
    "sphere { <-0.8, 0.9, 0>, 0.9 pigment { rgbt <1, 0.3, 0.2, 0.5> } }\n"
    "sphere { <0.9, 0.8, 0.5>, 0.8 pigment { checker rgb <0.2, 0.6, 1> rgb 1 scale 0.3 } }\n";

TEST_F(TilesTest, StitchCopiesPngTilesWithoutOpenImageIOAndOtherFormatsThroughIt) {
  // bin/stitch does not map OpenImageIO (~0.45 s of CPU at every start); stitch_oiio does.
  Result ldd = Shell("ldd " + Q(kBinDir + "/stitch")), ldd_oiio = Shell("ldd " + Q(kBinDir + "/stitch_oiio"));
  ASSERT_EQ(ldd.code, 0) << ldd.out;
  EXPECT_EQ(ldd.out.find("libOpenImageIO"), std::string::npos) << ldd.out;
  EXPECT_NE(ldd.out.find("libpng"), std::string::npos) << ldd.out;
  EXPECT_NE(ldd_oiio.out.find("libOpenImageIO"), std::string::npos) << ldd_oiio.out;
  // 16-bit RGBA tiles (+UA +FN16); references: the same single render, and
  // one at 8 bits (a REF of another depth: most pixels differ a little).
  const std::string scene = dir + "/alpha.pov";
  std::ofstream(scene) << kAlphaScene;
  auto single = [&](const std::string& opts, const std::string& name) {
    return Start("cd " + Q(assets) + " && povray " + Q(ini) + " +I" + Q(scene) + " +O" + Q(dir + "/" + name) +
                 " +W64 +H64 -D +WT1 " + opts);
  };
  Beside ref16 = single("+UA +FN16", "ref16.png"), ref8 = single("+UA", "ref8.png");
  Result r = Tiles(dir + "/job", dir + "/tiled.png",
                   "--pov " + Q(scene) + " --size 64x64 --tiles 2x2 --povray-opts " + Q("+UA +FN16"));
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_EQ(ref16.Finish().code, 0);
  ASSERT_EQ(ref8.Finish().code, 0);
  Image t = ReadImage(dir + "/tiled.png"), ref = ReadImage(dir + "/ref16.png");
  ASSERT_EQ(t.nc, 4);
  EXPECT_EQ(t.format, "uint16");
  EXPECT_TRUE(t.px == ref.px) << Str(Compare(t, ref, 2, 2));
  long clear = 0, partial = 0;
  for (size_t k = 3; k < ref.px.size(); k += 4) clear += ref.px[k] == 0, partial += ref.px[k] > 0 && ref.px[k] < 1;
  EXPECT_GT(clear, 0);
  EXPECT_GT(partial, 0);
  auto chunks = [](const std::string& path) {
    std::vector<std::string> c = PngChunks(path);
    c.erase(std::unique(c.begin(), c.end()), c.end());
    return c;
  };
  EXPECT_EQ(chunks(dir + "/tiled.png"), chunks(dir + "/ref16.png"));
  // The OpenImageIO path on the same tiles: the same samples as stored
  // (a one-tile job of it, compared by --diff, sees colour under alpha 0).
  const std::string manifest = Q(dir + "/job/manifest.txt");
  ASSERT_EQ(Shell(Q(kBinDir + "/stitch_oiio") + " -q --manifest " + manifest + " -o " + Q(dir + "/oiio.png")).code, 0);
  EXPECT_TRUE(ReadImage(dir + "/oiio.png").px == t.px);
  auto one_tile = [&](const std::string& image) {
    std::ofstream(dir + "/one.txt") << "size 64 64\ntile all " << image << " 0 0 64 64\n";
    return Q(dir + "/one.txt");
  };
  const std::string same = "diff max=0.000000 mean=0.000000 border_max=0.000000 differing=0\n";
  EXPECT_EQ(Shell(Q(kBinDir + "/stitch") + " -q --manifest " + one_tile("oiio.png") + " --diff " +
                  Q(dir + "/tiled.png")).out, same);
  EXPECT_EQ(Shell(Q(kBinDir + "/stitch") + " -q --manifest " + one_tile("tiled.png") + " --diff " +
                  Q(dir + "/ref16.png")).out, same);
  // --diff prints the same numbers on both paths.
  Result d = Shell(Q(kBinDir + "/stitch") + " -q --manifest " + manifest + " --diff " + Q(dir + "/ref8.png"));
  Result d_oiio = Shell(Q(kBinDir + "/stitch_oiio") + " -q --manifest " + manifest + " --diff " + Q(dir + "/ref8.png"));
  ASSERT_EQ(d.code, 0) << d.out;
  EXPECT_EQ(d.out, d_oiio.out);
  EXPECT_EQ(d.out.find("differing=0\n"), std::string::npos) << d.out;
  // OpenEXR, out and in, runs through stitch_oiio: half floats.
  ASSERT_EQ(Shell(Q(kBinDir + "/stitch") + " -q --manifest " + manifest + " -o " + Q(dir + "/tiled.exr")).code, 0);
  Image e = ReadImage(dir + "/tiled.exr");
  ASSERT_EQ(e.w, 64);
  EXPECT_EQ(e.format, "half");
  EXPECT_LT(Compare(e, t, 2, 2).max, 1e-3);
  Result exr = Shell(Q(kBinDir + "/stitch") + " -q --manifest " + one_tile("tiled.exr") + " --diff " +
                     Q(dir + "/tiled.png"));
  ASSERT_EQ(exr.code, 0) << exr.out;
  double max = 1;
  ASSERT_EQ(std::sscanf(exr.out.c_str(), "diff max=%lf", &max), 1) << exr.out;
  EXPECT_LT(max, 1e-3) << exr.out;
}

// ---- radiosity: one pretrace (+RFO), every tile loads it (+RFI)

TEST_F(TilesTest, RadiosityTilesShareOnePretraceWithinBound) {
  const int w = 128, h = 96;
  Beside single = StartSingle(w, h, "Declare=Radiosity=1", "single.png");
  // --threads 1: the pretrace on one thread like the reference (POV-Ray's
  // radiosity samples depend on the thread count; see the next test).
  Result r = Tiles(dir + "/job", dir + "/tiled.png",
                   "--size 128x96 --tiles 2x2 --threads 1 --povray-opts Declare=Radiosity=1");
  Image ref = FinishSingle(single, "single.png");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(Slurp(dir + "/job/timing.txt").find("radiosity on"), std::string::npos) << "probe missed radiosity";
  EXPECT_TRUE(Exists(dir + "/job/bundle/radiosity.rca"));
  EXPECT_NE(Slurp(dir + "/job/jobs.txt").find("+RFI +RFradiosity.rca"), std::string::npos);
  Image t = ReadImage(dir + "/tiled.png");
  ASSERT_EQ(t.w, w);
  Diff shared = Compare(t, ref, 2, 2);
  // Tiles that each run their own pretrace, for comparison.
  Result n = Tiles(dir + "/naive", dir + "/naive.png",
                "--size 128x96 --tiles 2x2 --threads 1 --radiosity off --povray-opts Declare=Radiosity=1");
  ASSERT_EQ(n.code, 0) << n.out;
  Diff naive = Compare(ReadImage(dir + "/naive.png"), ref, 2, 2);
  std::printf("radiosity, 128x96, 2x2 tiles vs single render:\n  +RFO/+RFI: %s\n  own pretraces: %s\n",
              Str(shared).c_str(), Str(naive).c_str());
  // The stated bound (docs/tiles.md): across tile borders at most 3/255; mean
  // under 0.001; under 0.5% of the pixels off by more than 2/255 (measured:
  // border 1/255, mean 0.0003, 0.2%). A few isolated pixels elsewhere can
  // differ more: a slightly different radiosity value flips the adaptive
  // anti-aliasing decision on the distant checker floor.
  EXPECT_LE(shared.border_max, 3.0 / 255 + 1e-6) << Str(shared);
  EXPECT_LT(shared.mean, 0.001) << Str(shared);
  EXPECT_LT(shared.over2, long(0.005 * w * h)) << Str(shared);
  EXPECT_LT(shared.mean * 3, naive.mean) << "shared samples should beat per-tile pretraces: " << Str(shared)
                                         << " vs " << Str(naive);
}

// The pretrace runs alone before the tiles: on every core unless --threads
// (THREADS) says otherwise; the tiles keep one thread each.
TEST_F(TilesTest, PretraceUsesEveryCoreOrThreads) {
  const std::string cores = Shell("nproc").out.substr(0, Shell("nproc").out.find('\n'));
  const std::vector<std::string> variants = {"", "3"};
  std::vector<std::string> jobs;  // the two jobs side by side
  for (const std::string& threads : variants)
    jobs.push_back(TilesCmd(dir + "/job" + threads, dir + "/tiled" + threads + ".png",
                            "--size 64x64 --tiles 2x2 --povray-opts Declare=Radiosity=1" +
                                (threads.empty() ? "" : " --threads " + threads)));
  const std::vector<Result> runs = glassgen_test::ShellAll(jobs);
  for (size_t k = 0; k < variants.size(); ++k) {
    const std::string& threads = variants[k];
    const std::string job = dir + "/job" + threads;
    const Result& r = runs[k];
    ASSERT_EQ(r.code, 0) << r.out;
    const std::string want = "using " + (threads.empty() ? cores : threads) + " thread(s)";
    EXPECT_NE(Slurp(job + "/pretrace.log").find(want), std::string::npos) << want << "\n" << Slurp(job + "/pretrace.log");
    EXPECT_NE(Slurp(job + "/bundle/job.ini").find("Work_Threads=" + (threads.empty() ? "1" : threads)),
              std::string::npos);
  }
}

// ---- ssh: parallel --sshlogin against an sshd on a loopback port

class SshTilesTest : public TilesTest {
 protected:
  pid_t sshd = 0;
  std::string cfg;

  void TearDown() override {
    if (!cfg.empty()) Shell("ssh -F " + Q(cfg) + " -O exit glassgen-loopback");
    if (sshd > 0) kill(sshd, SIGTERM);
    TilesTest::TearDown();
  }
};

TEST_F(SshTilesTest, TilesOverSshToLocalhostEqualSingleRender) {
  if (!Exists("/usr/sbin/sshd")) GTEST_SKIP() << "sshd is not installed (apt-get install openssh-server): ssh run skipped";
  if (Shell("command -v rsync").code != 0) GTEST_SKIP() << "rsync is not installed: parallel --basefile needs it";
  if (geteuid() != 0 && !Exists("/run/sshd"))
    GTEST_SKIP() << "sshd needs /run/sshd, which only root can create: ssh run skipped";
  int port = FreeLoopbackPort();
  ASSERT_GT(port, 0);
  std::string s = dir + "/ssh";
  ASSERT_EQ(mkdir(s.c_str(), 0700), 0);
  Result keys = Shell("{ [ -d /run/sshd ] || mkdir -p -m 0755 /run/sshd; } && ssh-keygen -q -t ed25519 -N '' -f " + Q(s + "/host_key") +
                   " && ssh-keygen -q -t ed25519 -N '' -f " + Q(s + "/user_key") + " && cp " +
                   Q(s + "/user_key.pub") + " " + Q(s + "/authorized_keys"));
  ASSERT_EQ(keys.code, 0) << keys.out;
  std::ofstream(s + "/sshd_config") << "ListenAddress 127.0.0.1\nPort " << port << "\nHostKey " << s
                                    << "/host_key\nAuthorizedKeysFile " << s << "/authorized_keys\nPidFile " << s
                                    << "/sshd.pid\nPasswordAuthentication no\nKbdInteractiveAuthentication no\n"
                                       "UsePAM no\nStrictModes no\nPermitRootLogin prohibit-password\n";
  cfg = s + "/ssh_config";
  std::ofstream(cfg) << "Host glassgen-loopback\n  HostName 127.0.0.1\n  Port " << port << "\n  User "
                     << (getenv("USER") ? getenv("USER") : "root") << "\n  IdentityFile " << s
                     << "/user_key\n  IdentitiesOnly yes\n  StrictHostKeyChecking no\n"
                        "  UserKnownHostsFile /dev/null\n  LogLevel ERROR\n  BatchMode yes\n"
                        "  KexAlgorithms curve25519-sha256\n  ControlMaster auto\n  ControlPath "
                     << s << "/cm-%C\n  ControlPersist 20\n";
  Result start = Shell("/usr/sbin/sshd -D -e -f " + Q(s + "/sshd_config") + " > " + Q(s + "/sshd.log") +
                    " 2>&1 & echo $!");
  sshd = std::atoi(start.out.c_str());
  ASSERT_GT(sshd, 0) << start.out;
  Beside single = StartSingle(64, 48, "", "single.png");  // the reference, while sshd comes up
  Result up = Shell("for i in $(seq 50); do ssh -F " + Q(cfg) + " glassgen-loopback true && exit 0; sleep 0.1; done; exit 1");
  if (up.code != 0) GTEST_SKIP() << "sshd did not accept a loopback login (" << up.out << Slurp(s + "/sshd.log") << ")";
  Image ref = FinishSingle(single, "single.png");
  Result r = Tiles(dir + "/job", dir + "/tiled.png",
                "--size 64x48 --tiles 2x1 --hosts glassgen-loopback --ssh " + Q("ssh -F " + cfg) +
                    " --remote-dir " + Q(dir + "/remote"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(ReadImage(dir + "/tiled.png").px == ref.px);
  std::string joblog = Slurp(dir + "/job/joblog");
  EXPECT_NE(joblog.find("glassgen-loopback"), std::string::npos) << joblog;
  EXPECT_NE(Slurp(s + "/sshd.log").find("Accepted publickey"), std::string::npos);
  EXPECT_FALSE(Exists(dir + "/remote")) << "the remote work folder should be removed after success";
}

// ---- Slurm: the generated scripts (no Slurm on this machine)

TEST_F(TilesTest, SlurmJobScriptsRenderEveryTileAndChainTheSteps) {
  Beside single = StartSingle(64, 64, "", "single.png");
  // A job folder whose path has a space, | and & (sed "s|...|" broke on them).
  std::string job = dir + "/job |&x";
  Result r = Tiles(job, dir + "/tiled.png", "--size 64x64 --tiles 2x2 --engine slurm --jobs 3 --retries 4 --dry-run");
  ASSERT_EQ(r.code, 0) << r.out;
  std::string script = Slurp(job + "/slurm_job.sh");
  for (const char* want : {"#SBATCH --requeue", "scontrol requeue", "-lt \"$RETRIES\" ]", "--stage \"$1\"",
                           "./job.sh \"$name\"", "source ./slurm_job.env"})
    EXPECT_NE(script.find(want), std::string::npos) << want << "\n" << script;
  std::string env = Slurp(job + "/slurm_job.env");
  EXPECT_NE(env.find("RETRIES=4"), std::string::npos) << env;
  EXPECT_NE(env.find("JOBDIR=" + glassgen_test::Shell("printf %q " + Q(job)).out), std::string::npos) << env;
  std::string submit = Slurp(job + "/submit.sh");
  EXPECT_NE(submit.find("--cpus-per-task=1"), std::string::npos) << submit;
  EXPECT_NE(submit.find("--array=0-3%3 ./slurm_job.sh task"), std::string::npos) << submit;
  EXPECT_NE(submit.find("afterany:$arr"), std::string::npos) << submit;
  EXPECT_EQ(submit.find("slurm_job.sh pretrace"), std::string::npos) << "no radiosity, no pretrace step\n" << submit;
  EXPECT_FALSE(Exists(dir + "/tiled.png"));

  // submit.sh with a stand-in sbatch that records its arguments.
  std::string fake = dir + "/fakebin";
  ASSERT_EQ(mkdir(fake.c_str(), 0755), 0);
  std::ofstream(fake + "/sbatch") << "#!/bin/bash\nn=$(( $(wc -l < " << dir << "/sbatch.log 2>/dev/null || echo 0) + 100 ))\n"
                                  << "echo \"$n $*\" >> " << dir << "/sbatch.log\necho $n\n";
  chmod((fake + "/sbatch").c_str(), 0755);
  Result sub = Shell("PATH=" + Q(fake) + ":$PATH " + Q(job + "/submit.sh"));
  ASSERT_EQ(sub.code, 0) << sub.out;
  std::string log = Slurp(dir + "/sbatch.log");
  // Each step gets the job folder as one argument, whatever its characters.
  const std::string common = "--parsable --chdir=" + job + " --output=" + job + "/slurm/%x-%A_%a.out --cpus-per-task=1";
  EXPECT_NE(log.find("100 " + common + " --job-name=glassgen-tiles_scene --array=0-3%3 ./slurm_job.sh task"),
            std::string::npos) << log;
  EXPECT_NE(log.find("101 " + common + " --dependency=afterany:100 --job-name=glassgen-tiles_scene-finish ./slurm_job.sh finish"),
            std::string::npos) << log;

  // Every array task by hand, side by side as Slurm would run them, then the finish step.
  std::vector<std::string> tasks;
  for (int k = 0; k < 4; ++k)
    tasks.push_back("cd " + Q(job) + " && SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " SLURM_ARRAY_JOB_ID=1 bash slurm_job.sh task");
  for (const Result& t : glassgen_test::ShellAll(tasks)) ASSERT_EQ(t.code, 0) << t.out;
  Result fin = Shell("cd " + Q(job) + " && STITCH=" + Q(kBinDir + "/stitch") + " bash slurm_job.sh finish");
  Image ref = FinishSingle(single, "single.png");
  ASSERT_EQ(fin.code, 0) << fin.out;
  EXPECT_TRUE(ReadImage(dir + "/tiled.png").px == ref.px);

  // With radiosity the pretrace comes first and the array waits for it.
  Result rad = Tiles(dir + "/radjob", dir + "/rad.png",
                  "--size 64x64 --tiles 2x2 --engine slurm --dry-run --povray-opts Declare=Radiosity=1");
  ASSERT_EQ(rad.code, 0) << rad.out;
  std::string rsub = Slurp(dir + "/radjob/submit.sh");
  EXPECT_NE(rsub.find("./slurm_job.sh pretrace"), std::string::npos) << rsub;
  EXPECT_NE(rsub.find("dep=\"--dependency=afterok:$pre\""), std::string::npos) << rsub;
}

// ---- Slurm for real: a private single-node cluster (munged, slurmctld,
// slurmd on loopback ports), when Slurm is installed.

class SlurmClusterTest : public TilesTest {
 protected:
  std::string conf, sd;
  void TearDown() override {
    for (const char* pidfile : {"/slurmd.pid", "/slurmctld.pid", "/munge/munged.pid"}) {
      int pid = std::atoi(Slurp(sd + pidfile).c_str());
      if (pid > 0) kill(pid, SIGTERM);
    }
    TilesTest::TearDown();
  }
};

TEST_F(SlurmClusterTest, SlurmArrayOnALocalClusterEqualsSingleRender) {
  for (const char* b : {"/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/sbin/munged", "/usr/bin/sbatch"})
    if (!Exists(b)) GTEST_SKIP() << b << " is not installed (apt-get install slurm-wlm): real Slurm run skipped";
  if (!Exists("/etc/munge/munge.key")) GTEST_SKIP() << "no /etc/munge/munge.key: real Slurm run skipped";
  if (geteuid() != 0) GTEST_SKIP() << "the private Slurm cluster runs its daemons as root: real Slurm run skipped";
  sd = dir + "/slurm";
  ASSERT_EQ(Shell("mkdir -p " + Q(sd + "/state") + " " + Q(sd + "/spool") + " " + Q(sd + "/munge")).code, 0);
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  std::string node = std::string(host).substr(0, std::string(host).find('.'));
  int ctl = FreeLoopbackPort(), slurmd = FreeLoopbackPort();
  conf = sd + "/slurm.conf";
  std::ofstream(conf) << "ClusterName=glassgentest\nSlurmctldHost=" << node << "(127.0.0.1)\nSlurmctldPort=" << ctl
                      << "\nSlurmdPort=" << slurmd << "\nAuthType=auth/munge\nAuthInfo=socket=" << sd
                      << "/munge/munge.sock\nCredType=cred/munge\nSlurmUser=root\nSlurmdUser=root\n"
                      << "StateSaveLocation=" << sd << "/state\nSlurmdSpoolDir=" << sd << "/spool\n"
                      << "SlurmctldPidFile=" << sd << "/slurmctld.pid\nSlurmdPidFile=" << sd << "/slurmd.pid\n"
                      << "SlurmctldLogFile=" << sd << "/slurmctld.log\nSlurmdLogFile=" << sd << "/slurmd.log\n"
                      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                      << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
                      << "SchedulerType=sched/builtin\nSelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
                      << "ReturnToService=2\nMpiDefault=none\nNodeName=" << node
                      << " NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\nPartitionName=test Nodes=" << node
                      << " Default=YES MaxTime=INFINITE State=UP\n";
  std::string env = "SLURM_CONF=" + Q(conf);
  Beside single = StartSingle(64, 64, "", "single.png");  // the reference, while the cluster comes up
  Result up = Shell("/usr/sbin/munged --socket=" + Q(sd + "/munge/munge.sock") + " --pid-file=" +
                    Q(sd + "/munge/munged.pid") + " --log-file=" + Q(sd + "/munge/munged.log") + " --seed-file=" +
                    Q(sd + "/munge/seed") + " --key-file=/etc/munge/munge.key --force && " + env +
                    " /usr/sbin/slurmctld -c && " + env + " /usr/sbin/slurmd && for i in $(seq 100); do " + env +
                    " sinfo -h -o %T 2>/dev/null | grep -q idle && exit 0; sleep 0.2; done; exit 1");
  if (up.code != 0)
    GTEST_SKIP() << "the private Slurm cluster did not come up: " << up.out << Slurp(sd + "/slurmctld.log");
  Image ref = FinishSingle(single, "single.png");
  Result r = Tiles(dir + "/job", dir + "/tiled.png", "--size 64x64 --tiles 2x2 --engine slurm --wait", env);
  ASSERT_EQ(r.code, 0) << r.out << Slurp(sd + "/slurmctld.log");
  EXPECT_NE(r.out.find("submitted: array"), std::string::npos) << r.out;
  EXPECT_TRUE(ReadImage(dir + "/tiled.png").px == ref.px);
  EXPECT_EQ(Slurp(dir + "/job/out/r1c1.attempts"), "1\n");
}

// ---- animation

TEST_F(TilesTest, AnimationFramesFollowTheClock) {
  std::string out = dir + "/frames";
  Beside k1 = StartSingle(48, 36, "+K1", "k1.png"), k05 = StartSingle(48, 36, "+K0.5", "k05.png");
  Result r = Shell("STITCH=unused " + Q(kSource + "/scripts/animate.sh") + " --pov " + Q(kScene) + " --assets " +
                Q(assets) + " --ini " + Q(ini) + " --build " + Q(kBuild) + " --jobdir " + Q(dir + "/job") +
                " --out-dir " + Q(out) + " --size 48x36 --frames 3");
  ASSERT_EQ(r.code, 0) << r.out;
  Image f0 = ReadImage(out + "/tiles_scene_0000.png"), f2 = ReadImage(out + "/tiles_scene_0002.png");
  ASSERT_EQ(f0.w, 48);
  EXPECT_FALSE(f0.px == f2.px) << "the sun should move between frames";
  EXPECT_TRUE(f2.px == FinishSingle(k1, "k1.png").px) << "last frame is clock = 1";
  EXPECT_TRUE(ReadImage(out + "/tiles_scene_0001.png").px == FinishSingle(k05, "k05.png").px);
  Image sheet = ReadImage(out + "/tiles_scene_sheet.png");
  EXPECT_GT(sheet.w, 3 * 48);
  // The video and the GIF next to the frames' folder, read back: 3 frames of 48x36.
  const std::string stem = dir + "/tiles_scene_preview";
  Result probe = Shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                       "stream=codec_name,width,height,nb_read_frames -of default=noprint_wrappers=1 " + Q(stem + ".mp4"));
  for (const char* want : {"codec_name=h264", "width=48", "height=36", "nb_read_frames=3"})
    EXPECT_NE(probe.out.find(want), std::string::npos) << want << "\n" << probe.out;
  Image gif = ReadImage(stem + ".gif");
  EXPECT_EQ(gif.w, 48) << "the GIF (OIIO reads its first frame)";
  EXPECT_EQ(gif.h, 36);
  std::ofstream(dir + "/job/out/f0001.png").close();  // an empty frame counts as missing
  std::remove((dir + "/job/out/f0001.png").c_str());
  Result a = Shell(Q(kSource + "/scripts/animate.sh") + " --jobdir " + Q(dir + "/job") + " --stage finish");
  EXPECT_EQ(a.code, 4) << a.out;
  EXPECT_NE(a.out.find("missing frame(s): f0001"), std::string::npos) << a.out;
}

}  // namespace

namespace {

// The Makefile's targets and variables are the contract (README): each
// target hands its variables to the script it runs (make -n prints the
// command without running it).
TEST(MakefileContract, TargetsPassTheirVariablesToTheScripts) {
  struct Case { const char* target; const char* vars; std::vector<std::string> want; };
  const Case cases[] = {
      {"scene", "SCENE=church QUALITY=draft SIZE=64x48 THREADS=3", {"QUALITY=draft", "SIZE=64x48", "THREADS=3",
                                                                     "scenes/render.sh church"}},
      {"render-tiles", "SCENE=turtle QUALITY=final TILES=3x2 ENGINE=slurm HOSTS=a,b THREADS=2",
       {"QUALITY=final", "TILES=3x2", "ENGINE=slurm", "HOSTS=a,b", "THREADS=2", "scripts/render_tiles.sh turtle"}},
      {"animate", "SCENE=church FRAMES=7 THREADS=2 ENGINE=parallel",
       {"FRAMES=7", "THREADS=2", "ENGINE=parallel", "scripts/animate.sh church"}},
  };
  for (const Case& c : cases) {
    auto r = glassgen_test::Shell("make -n -s -C " + glassgen_test::Quote(GLASSGEN_SOURCE_DIR) + " " + c.target + " " +
                                  c.vars);
    ASSERT_EQ(r.code, 0) << c.target << "\n" << r.out;
    for (const auto& w : c.want) EXPECT_NE(r.out.find(w), std::string::npos) << c.target << ": " << w << "\n" << r.out;
  }
}

}  // namespace
