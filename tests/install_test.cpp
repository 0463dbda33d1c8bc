// make install's layout, used as a user would: `cmake --install` (what make
// install runs) into a scratch prefix; the installed glassgen, run from a
// folder outside the build, writes a window and its PDF (its plugin found
// in PREFIX/lib/glassgen); plain `povray scene.pov` in that folder, with
// only the README's Library_Path line added to a povray.ini, finds
// stainedglass.inc and renders the window.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "support/support.h"

namespace {

using glassgen_test::Exists;
using glassgen_test::Quote;
using glassgen_test::Scratch;
using glassgen_test::Shell;
using glassgen_test::Slurp;

// The build folder: GLASSGEN_BIN is BUILD/bin/glassgen.
std::string BuildDir() {
  std::string bin = GLASSGEN_BIN;
  bin = bin.substr(0, bin.rfind('/'));
  return bin.substr(0, bin.rfind('/'));
}

const char* kScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
#include "stainedglass.inc"
#include "Nave.inc"
#declare Pos = <0, 0, 0>;
object { SG_Place_Metres(Nave, Nave_Width, Nave_Height, Pos) }
object { SG_Backlight(2, 2, 1, 1.5) translate Pos + <0, 0.225, 0> }
camera { location <0, 0.225, -0.45> look_at <0, 0.225, 0> }
)";

TEST(Install, RendersAGeneratedWindowFromAnotherFolder) {
  Scratch s("install");
  const std::string prefix = s / "prefix", home = s / "home", work = s / "scene";
  auto inst = Shell("cmake --install " + Quote(BuildDir()) + " --prefix " + Quote(prefix));
  ASSERT_EQ(inst.code, 0) << inst.out;
  for (const char* f : {"bin/glassgen", "lib/glassgen/libglassgen_image.so", "lib/glassgen/libglassgen_pdf.so",
                        "share/glassgen/pov/stainedglass.inc", "share/glassgen/pov/glass_surfaces.inc",
                        "share/glassgen/pov/glass_types.inc"})
    EXPECT_TRUE(Exists(prefix + "/" + f)) << f << " not installed";

  // A user's povray.ini: the system one, and the one line the README gives.
  ASSERT_EQ(Shell("mkdir -p " + Quote(home + "/.povray/3.7") + " " + Quote(work)).code, 0);
  ASSERT_TRUE(glassgen_test::WriteFile(home + "/.povray/3.7/povray.ini",
                                       "Include_Ini=/etc/povray/3.7/povray.ini\nLibrary_Path=" + prefix +
                                           "/share/glassgen/pov\n"));
  ASSERT_TRUE(glassgen_test::WriteFile(work + "/scene.pov", kScene));
  // No variable points at the build: the plugins must be found from the prefix.
  const std::string env = "cd " + Quote(work) + " && env -u GLASSGEN_IMAGE_LIB -u GLASSGEN_PDF_LIB HOME=" +
                          Quote(home) + " ";
  auto gen = Shell(env + Quote(prefix + "/bin/glassgen") +
                   " window --name Nave --outline arch --size 300x450 --cell 60 --formats png,inc,pdf"
                   " --max-screen-px 120 -q");
  ASSERT_EQ(gen.code, 0) << gen.out;
  EXPECT_TRUE(Exists(work + "/Nave_pattern.pdf")) << "the installed glassgen wrote no PDF: " << gen.out;

  auto pov = Shell(env + "povray scene.pov +W64 +H48 -D -A +FN +Oscene.png");
  ASSERT_EQ(pov.code, 0) << pov.out;
  const glassgen_test::Image im = glassgen_test::ReadImage(work + "/scene.png");
  ASSERT_TRUE(im.ok()) << im.error;
  // The backlit glass fills the middle: lit, and coloured (not one grey).
  double sum = 0, spread = 0;
  for (int y = 12; y < 36; ++y)
    for (int x = 24; x < 40; ++x) {
      const auto c = im.Rgb(x, y);
      sum += c[0] + c[1] + c[2];
      spread += std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]});
    }
  const double n = 24.0 * 16.0;
  EXPECT_GT(sum / (3 * n), 0.1) << "the window's middle is dark: " << work << "/scene.png";
  EXPECT_GT(spread / n, 0.05) << "the window's middle has no colour: " << work << "/scene.png";
}

}  // namespace
