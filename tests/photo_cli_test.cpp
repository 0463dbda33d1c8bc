// `glassgen window --sites photo` end to end: every kind of picture gives a
// window that verify agrees with (half-plane clipping, independent of the
// CGAL cells), with no cuttability flag; same bytes for the same seed
// whatever --threads; photo colours, --glasses and --distinct-neighbors.
// Pictures are written here with OpenImageIO (glassgen_test::WriteImage).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <set>

#include "support/support.h"

namespace {

const std::string kBin = GLASSGEN_BIN;
using glassgen_test::Stored;

void WritePicture(const std::string& path, int w, int h, int nch, Stored type,
                const std::function<float(int, int, int)>& px) {
  ASSERT_TRUE(glassgen_test::WriteImage(path, w, h, nch, type, px)) << path;
}

struct Picture {
  const char* name;
  int w, h, nch;
  Stored type;
  std::function<float(int, int, int)> px;
};

std::vector<Picture> Pictures() {
  return {
      {"flat.png", 64, 48, 3, Stored::kUint8, [](int, int, int c) { return c == 1 ? 0.6f : 0.3f; }},
      {"edge.png", 80, 60, 3, Stored::kUint8, [](int x, int, int c) { return x < 37 ? (c == 0 ? 0.9f : 0.1f) : 0.2f; }},
      // 8x8 squares of 10 px: on a 400 mm window of 80 px each square is 50 mm, the default --cell.
      {"checker.png", 80, 60, 3, Stored::kUint8, [](int x, int y, int) { return ((x / 10 + y / 10) % 2) ? 1.0f : 0.0f; }},
      {"one.png", 1, 1, 3, Stored::kUint8, [](int, int, int c) { return 0.2f + 0.3f * c; }},
      {"deep.tif", 40, 30, 3, Stored::kUint16, [](int x, int y, int c) { return (x * 7 + y * 3 + c * 11) % 40 / 40.0f; }},
      {"grey.png", 60, 45, 1, Stored::kUint8, [](int x, int y, int) { return (x + y) / 105.0f; }},
      {"alpha.png", 60, 45, 4, Stored::kUint8, [](int x, int y, int c) { return c == 3 ? (x < 30 ? 1.0f : 0.2f) : (y < 20 ? 0.8f : 0.1f); }},
  };
}

class PhotoCli : public ::testing::Test {
 protected:
  static std::string dir;
  static void SetUpTestSuite() {
    dir = glassgen_test::ScratchDir("photo_cli");
    for (const Picture& p : Pictures()) WritePicture(dir + "/" + p.name, p.w, p.h, p.nch, p.type, p.px);
  }
  static glassgen_test::RunResult Window(const std::string& out, const std::string& args) {
    return glassgen_test::Shell(kBin + " window --sites photo --size 400x300 --pieces 80 --out '" + dir + "/" + out + "' " + args);
  }
  static nlohmann::json Json(const std::string& path) { return nlohmann::json::parse(glassgen_test::Slurp(path)); }
};
std::string PhotoCli::dir;

TEST_F(PhotoCli, EveryPictureVerifiesAndIsCuttable) {
  for (const Picture& p : Pictures()) {
    SCOPED_TRACE(p.name);
    const std::string out = std::string("v_") + p.name;
    glassgen_test::RunResult r = Window(out, std::string("--photo '") + dir + "/" + p.name + "' --colors photo --formats json,bom");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("0 pieces flagged for cutting"), std::string::npos) << r.out;
    const auto j = Json(dir + "/" + out + "/Window.json");
    EXPECT_EQ(j["lattice"]["mode"], "sites");
    EXPECT_EQ(j["lattice"]["sites"].size(), 80u);
    EXPECT_EQ(j["cells"].size(), 80u);
    const auto& c = j["cuttability"];
    EXPECT_EQ(c["small"].get<int>() + c["narrow"].get<int>() + c["acute"].get<int>() + c["short_edges"].get<int>(), 0)
        << c.dump();
    glassgen_test::RunResult v = glassgen_test::Shell(kBin + " verify '" + dir + "/" + out + "/Window.json'");
    EXPECT_EQ(v.code, 0) << v.out;
    EXPECT_NE(v.out.find("80 cells compared, 0 missing, 0 neighbour-set mismatches, 0 vertex-count mismatches"),
              std::string::npos)
        << v.out;
  }
}

TEST_F(PhotoCli, SameBytesWhateverTheThreads) {
  const std::string args = "--photo '" + dir + "/edge.png' --colors photo --glasses 3 --formats json,png,svg --seed 5 ";
  ASSERT_EQ(Window("t1", args + "--threads 1").code, 0);
  ASSERT_EQ(Window("t2", args + "--threads 2").code, 0);
  ASSERT_EQ(Window("t2b", args + "--threads 2").code, 0);
  for (const char* f : {"Window.json", "Window.svg", "Window_color.png", "Window_id.png"}) {
    const std::string a = glassgen_test::Slurp(dir + "/t1/" + f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, glassgen_test::Slurp(dir + "/t2/" + f)) << f;
    EXPECT_EQ(a, glassgen_test::Slurp(dir + "/t2b/" + f)) << f;
  }
  ASSERT_EQ(Window("s6", "--photo '" + dir + "/edge.png' --seed 6").code, 0);
  EXPECT_NE(glassgen_test::Slurp(dir + "/t1/Window.json"), glassgen_test::Slurp(dir + "/s6/Window.json"));
}

TEST_F(PhotoCli, GlassesQuantiseAndNeighboursStayDistinct) {
  glassgen_test::RunResult r = Window("g", "--photo '" + dir + "/deep.tif' --colors photo --glasses 5 --distinct-neighbors --formats json,bom");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = Json(dir + "/g/Window.json");
  std::set<std::string> codes;
  for (const auto& c : j["cells"]) codes.insert(c["code"].get<std::string>());
  EXPECT_LE(codes.size(), 5u);
  EXPECT_GE(codes.size(), 4u);
  for (const auto& c : j["cells"])
    for (int nb : c["neighbors"]) EXPECT_NE(c["code"], j["cells"][nb]["code"]) << c["id"] << " " << nb;
  // The bill of materials lists the glasses, one line each.
  std::string bom = glassgen_test::Slurp(dir + "/g/Window_bom.csv");
  int lines = 0;
  for (const std::string& code : codes) lines += bom.find("\nglass," + code + ",") != std::string::npos;
  EXPECT_EQ(lines, static_cast<int>(codes.size())) << bom;
}

TEST_F(PhotoCli, DefaultPieceCountComesFromTheCell) {
  glassgen_test::RunResult r = glassgen_test::Shell(kBin + " window --sites photo --photo '" + dir + "/edge.png' --size 400x300 --cell 40 --out '" +
                        dir + "/d'");
  ASSERT_EQ(r.code, 0) << r.out;
  // 400 x 300 / 40^2 = 75.
  EXPECT_EQ(Json(dir + "/d/Window.json")["cells"].size(), 75u);
}

}  // namespace
