// Scenes: every scenes/*.pov with a .windows file renders through
// scenes/render.sh at draft thumbnail size (exit 0, no POV-Ray warnings, an
// image that is neither black nor flat), and checks on the pictures that
// could fail: coloured sunlight on the church floor (several distinct hues
// in the sun patch), lead lines across the church's lancet, many distinct
// cell colours on the turtle's shell.
//
// Renders go to a private build folder per process (bin/glassgen is a link
// to the binary under test), so `make test` never touches build/renders and
// parallel ctest runs do not share files. ctest runs each test in its own
// process, so each scene is one test: it renders once and checks all.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "support/support.h"

namespace fs = std::filesystem;

namespace {

const std::string kSource = GLASSGEN_SOURCE_DIR;
const char* kThumb = "160x120";

using glassgen_test::Image;
using glassgen_test::ReadImage;

struct Hsv { float h, s, v; };  // h in degrees
Hsv ToHsv(const std::array<float, 3>& c) {
  float mx = std::max({c[0], c[1], c[2]}), mn = std::min({c[0], c[1], c[2]});
  Hsv o{0, mx > 0 ? (mx - mn) / mx : 0, mx};
  float d = mx - mn;
  if (d <= 0) return o;
  if (mx == c[0]) o.h = 60 * std::fmod((c[1] - c[2]) / d + 6, 6.0f);
  else if (mx == c[1]) o.h = 60 * ((c[2] - c[0]) / d + 2);
  else o.h = 60 * ((c[0] - c[1]) / d + 4);
  return o;
}

using glassgen_test::Slurp;

// A private build folder: bin/glassgen links to the binary under test;
// removed when the last test ended.
const fs::path& TestBuild() {
  static fs::path dir = [] {
    fs::path d = glassgen_test::ScratchDir("scenes_test");
    fs::create_directories(d / "bin");
    fs::create_symlink(fs::absolute(GLASSGEN_BIN), d / "bin" / "glassgen");
    return d;
  }();
  return dir;
}

class CleanupBuild : public ::testing::Environment {
 public:
  void TearDown() override { glassgen_test::RemoveTree(TestBuild().string()); }
};
[[maybe_unused]] ::testing::Environment* const kCleanup = ::testing::AddGlobalTestEnvironment(new CleanupBuild);

struct RenderResult {
  int rc = -1;
  std::string output;  // render.sh's stdout + stderr
  std::string log;     // POV-Ray's log
  Image image;
};

// scenes/render.sh SCENE at QUALITY=draft SIZE=kThumb; cached per scene.
const RenderResult& RenderScene(const std::string& scene) {
  static std::map<std::string, RenderResult> cache;
  auto it = cache.find(scene);
  if (it != cache.end()) return it->second;
  RenderResult r;
  const fs::path b = TestBuild();
  glassgen_test::RunOptions o;
  o.cwd = kSource, o.merge_stderr = true, o.env = {"QUALITY=draft", std::string("SIZE=") + kThumb, "BUILD=" + b.string()};
  auto run = glassgen_test::Run({"scenes/render.sh", scene}, o);
  r.rc = run.code;
  r.output = run.out;
  r.log = Slurp((b / "scenes" / scene / (scene + ".log")).string());
  r.image = ReadImage((b / "renders" / (scene + "_draft.png")).string());
  return cache[scene] = r;
}

// More renders of an already generated scene, draft, kThumb, each with its
// POV-Ray options (camera Declare=View=N, clock, ...): TAG -> options, and
// TAG names the files. They run side by side (glassgen_test::ShellAll).
struct Extra {
  Image image;
  std::string log;
};
std::map<std::string, Extra> RenderWith(const std::string& scene, const std::map<std::string, std::string>& opts) {
  const fs::path wd = TestBuild() / "scenes" / scene;
  std::vector<std::string> cmds;
  for (const auto& [tag, o] : opts)
    cmds.push_back(glassgen_test::PovrayCommand({wd.string(), kSource + "/scenes/" + scene + ".pov", tag + ".png",
                                                 glassgen_test::Quote(kSource + "/scenes/quality/draft.ini") +
                                                     " +W160 +H120 " + o,
                                                 {kSource + "/scenes"}}) +
                   " >" + glassgen_test::Quote((wd / (tag + ".log")).string()) + " 2>&1");
  const auto runs = glassgen_test::ShellAll(cmds);
  std::map<std::string, Extra> out;
  size_t k = 0;
  for (const auto& [tag, o] : opts) {
    const std::string lg = (wd / (tag + ".log")).string();
    EXPECT_EQ(runs[k++].code, 0) << scene << " " << tag << ": povray failed, see " << lg;
    out[tag] = {ReadImage((wd / (tag + ".png")).string()), Slurp(lg)};
  }
  return out;
}

// POV-Ray's warnings but its note that two-sided diffuse (the opal glasses
// of pov/glass_types.inc) is an experimental feature of 3.7.
int CountWarnings(const std::string& log) {
  int n = 0;
  for (size_t p = log.find("Warning:"); p != std::string::npos; p = log.find("Warning:", p + 1))
    n += log.find("experimental feature(s):\n backside illumination.", p) > p + 80;
  return n;
}

// Every scene `make scenes` renders: scenes/NAME.pov with a NAME.windows.
std::vector<std::string> Scenes() {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(kSource + "/scenes"))
    if (e.path().extension() == ".windows" && fs::exists(kSource + "/scenes/" + e.path().stem().string() + ".pov"))
      v.push_back(e.path().stem().string());
  std::sort(v.begin(), v.end());
  return v;
}

using glassgen_test::HavePovray;

// View 2 looks straight down at the sun patch of the near lancet: the lit
// floor must show several distinct hues (the floor's own marble is beige
// and dull red; blues, greens and yellows can only come through the glass).
void CheckChurchSunPatch(const Image& im, const std::string& log) {
  SCOPED_TRACE("church: sun patch on the floor (View=2)");
  ASSERT_EQ(im.w, 160);
  EXPECT_EQ(CountWarnings(log), 0) << log;
  std::array<int, 12> bins{};  // 30-degree hue bins of lit, coloured pixels
  int lit = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      Hsv c = ToHsv(im.Rgb(x, y));
      if (c.v < 0.25 || c.s < 0.25) continue;
      ++lit;
      ++bins[static_cast<int>(c.h / 30) % 12];
    }
  int distinct = 0, cool = 0;
  for (int k = 0; k < 12; ++k)
    if (bins[k] >= 0.02 * lit) {
      ++distinct;
      if (k >= 3 && k <= 9) ++cool;  // 90-300 degrees: greens, cyans, blues, violets
    }
  std::printf("church floor: %d lit coloured pixels of %d, %d hue bins >= 2%% (%d cool)\n", lit, im.w * im.h,
              distinct, cool);
  EXPECT_GT(lit, 0.15 * im.w * im.h) << "too little coloured light on the floor";
  EXPECT_GE(distinct, 5) << "hue bins with >= 2% of the lit floor: " << distinct;
  EXPECT_GE(cool, 2) << "no green/blue light from the windows on the floor";
}

// View 1 is a close-up of the near lancet: lead came must cross it as dark
// lines (in many rows and columns), between bright coloured glass.
void CheckChurchLeadLines(const Image& im, const std::string& log) {
  SCOPED_TRACE("church: lead lines on the near lancet (View=1)");
  ASSERT_EQ(im.w, 160);
  EXPECT_EQ(CountWarnings(log), 0) << log;
  // The glass fills the middle of the frame.
  const int x0 = im.w * 3 / 10, x1 = im.w * 7 / 10, y0 = im.h / 10, y1 = im.h * 9 / 10;
  int dark = 0, glass = 0, total = 0;
  std::set<int> rows, cols;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      Hsv c = ToHsv(im.Rgb(x, y));
      ++total;
      if (c.v < 0.12) {
        ++dark;
        rows.insert(y), cols.insert(x);
      } else if (c.v > 0.3 && c.s > 0.3) {
        ++glass;
      }
    }
  std::printf("church lancet: %d glass, %d lead pixels of %d; lead in %zu of %d rows, %zu of %d columns\n", glass,
              dark, total, rows.size(), y1 - y0, cols.size(), x1 - x0);
  EXPECT_GT(glass, 0.3 * total) << "coloured glass pixels: " << glass << " of " << total;
  EXPECT_GT(dark, 0.03 * total) << "lead pixels: " << dark << " of " << total;
  EXPECT_LT(dark, 0.45 * total) << "lead pixels: " << dark << " of " << total;
  EXPECT_GT(rows.size(), 0.6 * (y1 - y0)) << "lead lines reach only " << rows.size() << " rows";
  EXPECT_GT(cols.size(), 0.6 * (x1 - x0)) << "lead lines reach only " << cols.size() << " columns";
}

// Two frames of `make animate SCENE=church` (+K: the sun's place in its
// day) against the same view at night (the sun below the horizon): the
// frames differ only where the sun falls in one of them, and are the same
// everywhere else (draft: no radiosity, so an unlit pixel cannot change).
void CheckChurchDayFrames(const Extra& fa, const Extra& fb, const Extra& fn) {
  SCOPED_TRACE("church: two animation frames against night");
  const Image &a = fa.image, &b = fb.image, &night = fn.image;
  const std::string &la = fa.log, &lb = fb.log, &ln = fn.log;
  ASSERT_EQ(a.w, 160);
  ASSERT_EQ(b.w, 160);
  ASSERT_EQ(night.w, 160);
  EXPECT_EQ(CountWarnings(la) + CountWarnings(lb) + CountWarnings(ln), 0) << la << lb << ln;
  auto differ = [](const Image& p, const Image& q, int x, int y) {
    auto c = p.Rgb(x, y), d = q.Rgb(x, y);
    for (int k = 0; k < 3; ++k)
      if (std::fabs(c[k] - d[k]) > 1.5f / 255) return true;
    return false;
  };
  int changed = 0, changed_in_sun = 0, shade = 0, shade_same = 0;
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x) {
      const bool sun = differ(a, night, x, y) || differ(b, night, x, y);
      const bool ch = differ(a, b, x, y);
      changed += ch;
      changed_in_sun += ch && sun;
      shade += !sun;
      shade_same += !sun && !ch;
    }
  std::printf("church frames: %d pixels changed (%d of them sunlit in a frame); %d never sunlit, %d of them unchanged\n",
              changed, changed_in_sun, shade, shade_same);
  EXPECT_GT(changed, 0.03 * a.w * a.h) << "the frames barely differ: " << changed << " pixels";
  EXPECT_EQ(changed_in_sun, changed) << "pixels changed where no sun falls";
  EXPECT_GT(shade, 0.2 * a.w * a.h) << "the sun lights almost everything?";
  EXPECT_EQ(shade_same, shade);
}

// The shell fills x 20-70%, y 20-60% of the turtle's draft render: count distinct
// glass colours there (6 levels per channel) that cover at least 0.4% each.
void CheckTurtleShell(const Image& im) {
  SCOPED_TRACE("turtle: cell colours on the shell");
  ASSERT_EQ(im.w, 160);
  const int x0 = im.w * 2 / 10, x1 = im.w * 7 / 10, y0 = im.h * 2 / 10, y1 = im.h * 6 / 10;
  std::map<int, int> bins;
  std::set<int> hues;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      auto c = im.Rgb(x, y);
      Hsv h = ToHsv(c);
      if (h.s < 0.3 || h.v < 0.15) continue;
      ++n;
      int key = 0;
      for (int k = 0; k < 3; ++k) key = key * 6 + std::min(5, static_cast<int>(c[k] * 6));
      ++bins[key];
    }
  int distinct = 0;
  std::map<int, int> hue_count;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      Hsv h = ToHsv(im.Rgb(x, y));
      if (h.s >= 0.3 && h.v >= 0.15) ++hue_count[static_cast<int>(h.h / 30) % 12];
    }
  for (auto& [k, c] : bins)
    if (c >= 0.004 * (x1 - x0) * (y1 - y0)) ++distinct;
  for (auto& [k, c] : hue_count)
    if (c >= 0.01 * n) hues.insert(k);
  std::printf("turtle shell: %d coloured pixels of %d, %d colours >= 0.4%%, %zu hue bins >= 1%%\n", n,
              (x1 - x0) * (y1 - y0), distinct, hues.size());
  EXPECT_GT(n, 0.3 * (x1 - x0) * (y1 - y0)) << "too few coloured pixels on the shell: " << n;
  EXPECT_GE(distinct, 12) << "distinct colours on the shell: " << distinct;
  EXPECT_GE(hues.size(), 5u) << "distinct hues on the shell: " << hues.size();
}

}  // namespace

class SceneRender : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneRender, RendersAtDraftThumbnailWithoutWarningsNotBlackNotFlat) {
  if (!HavePovray()) GTEST_SKIP() << "povray not installed";
  const std::string scene = GetParam();
  const RenderResult& r = RenderScene(scene);
  ASSERT_EQ(r.rc, 0) << scene << ": render.sh failed:\n" << r.output;
  EXPECT_EQ(CountWarnings(r.log), 0) << scene << ": POV-Ray warnings:\n" << r.log;
  ASSERT_EQ(r.image.w, 160) << scene << ": no 160x120 render";
  ASSERT_EQ(r.image.h, 120);
  double sum = 0, sum2 = 0;
  const size_t n = static_cast<size_t>(r.image.w) * r.image.h;
  for (int y = 0; y < r.image.h; ++y)
    for (int x = 0; x < r.image.w; ++x) {
      auto c = r.image.Rgb(x, y);
      double l = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
      sum += l, sum2 += l * l;
    }
  double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  std::printf("%s: mean luminance %.3f, sd %.3f\n", scene.c_str(), mean, sd);
  EXPECT_GT(mean, 0.08) << scene << ": too dark (mean " << mean << ")";
  EXPECT_LT(mean, 0.92) << scene << ": washed out (mean " << mean << ")";
  EXPECT_GT(sd, 0.05) << scene << ": flat image (sd " << sd << ")";
  if (scene == "church") {
    auto v = RenderWith("church", {{"view2", "Declare=View=2"}, {"view1", "Declare=View=1"}, {"frame_a", "+K0.2"},
                                   {"frame_b", "+K0.6"}, {"night", "Declare=Day=-0.5"}});
    CheckChurchSunPatch(v["view2"].image, v["view2"].log);
    CheckChurchLeadLines(v["view1"].image, v["view1"].log);
    CheckChurchDayFrames(v["frame_a"], v["frame_b"], v["night"]);
  } else if (scene == "turtle") {
    CheckTurtleShell(r.image);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneRender, ::testing::ValuesIn(Scenes()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

