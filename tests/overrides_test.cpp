// --override N=GLASS and --design NAME.json: a piece's glass changed on the
// command line reaches every output, NAME.json records it, and a design run
// again gives the same files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "support/support.h"

namespace {

using glassgen_test::Glassgen;
using glassgen_test::Scratch;
using glassgen_test::Slurp;

const std::vector<std::string> kWindow = {"--size", "300x400", "--cell", "45", "--jitter", "0.8", "--seed", "7"};

std::vector<std::string> WindowArgs(const std::string& out, std::vector<std::string> extra) {
  std::vector<std::string> a = {"window", "--out", out, "--formats", "json,svg,bom,dxf,inc,png"};
  a.insert(a.end(), kWindow.begin(), kWindow.end());
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The cell ids of piece `n` in NAME.json.
std::vector<nlohmann::json> CellsOfPiece(const nlohmann::json& j, int n) {
  std::vector<nlohmann::json> cells;
  for (const auto& c : j["cells"])
    if (c["piece"].get<int>() == n) cells.push_back(c);
  return cells;
}

// The fill of piece n's colour paths: the SVG's colours layer draws each
// cell of a piece; the cut layer names the piece (cut-N).
bool SvgHasColour(const std::string& svg, const std::string& hex) { return svg.find("fill=\"" + hex + "\"") != std::string::npos; }

TEST(Overrides, OnePieceGlassReachesJsonSvgBomAndMaps) {
  Scratch dir("overrides");
  ASSERT_EQ(Glassgen(WindowArgs(dir / "a", {})).code, 0);
  ASSERT_EQ(Glassgen(WindowArgs(dir / "b", {"--override", "4=#123456", "--override", "9=B1"})).code, 0);
  const auto a = nlohmann::json::parse(Slurp(dir / "a/Window.json"));
  const auto b = nlohmann::json::parse(Slurp(dir / "b/Window.json"));
  EXPECT_EQ(b["overrides"].dump(), R"([{"glass":"#123456","piece":4},{"glass":"B1","piece":9}])");
  ASSERT_FALSE(CellsOfPiece(b, 4).empty());
  for (const auto& c : CellsOfPiece(b, 4)) EXPECT_EQ(c["color"], "#123456");
  for (const auto& c : CellsOfPiece(b, 9)) EXPECT_EQ(c["code"], "B1");
  // Every other cell is as it was.
  int changed = 0;
  for (size_t k = 0; k < a["cells"].size(); ++k)
    changed += a["cells"][k]["color"] != b["cells"][k]["color"];
  EXPECT_LE(changed, static_cast<int>(CellsOfPiece(b, 4).size() + CellsOfPiece(b, 9).size()));
  EXPECT_FALSE(SvgHasColour(Slurp(dir / "a/Window.svg"), "#123456"));
  EXPECT_TRUE(SvgHasColour(Slurp(dir / "b/Window.svg"), "#123456"));
  EXPECT_NE(Slurp(dir / "b/Window_bom.csv").find("#123456,1,"), std::string::npos) << Slurp(dir / "b/Window_bom.csv");
  EXPECT_NE(Slurp(dir / "a/Window_color.png"), Slurp(dir / "b/Window_color.png"));
}

TEST(Overrides, DesignRunsTheRecordedWindowAgain) {
  Scratch dir("design");
  ASSERT_EQ(Glassgen(WindowArgs(dir / "a", {"--override", "3=R1"})).code, 0);
  const auto a = nlohmann::json::parse(Slurp(dir / "a/Window.json"));
  EXPECT_EQ(a["args"].dump(), R"(["--size","300x400","--cell","45","--jitter","0.8","--seed","7"])");
  // The design alone, from another folder: byte-identical files.
  ASSERT_EQ(Glassgen({"window", "--design", dir / "a/Window.json", "--out", dir / "b", "--formats",
                      "json,svg,bom,dxf,inc,png"}).code, 0);
  for (const char* f : {"Window.json", "Window.svg", "Window_bom.csv", "Window.dxf", "Window_color.png"})
    EXPECT_EQ(Slurp(dir / "a" + "/" + f), Slurp(dir / "b" + "/" + f)) << f;
  // Flags after it win.
  ASSERT_EQ(Glassgen({"window", "--design", dir / "a/Window.json", "--seed", "8", "--out", dir / "c"}).code, 0);
  const auto c = nlohmann::json::parse(Slurp(dir / "c/Window.json"));
  EXPECT_EQ(c["lattice"]["seed"], 8);
  EXPECT_EQ(c["overrides"], a["overrides"]);
}

TEST(Overrides, BadOverridesAndDesignsNameTheFlag) {
  Scratch dir("bad-overrides");
  struct Case {
    std::vector<std::string> extra;
    std::string message;
  } cases[] = {
      {{"--override", "4"}, "--override: '4' is not PIECE=GLASS"},
      {{"--override", "x=R1"}, "--override"},
      {{"--override", "0=R1"}, "--override: piece 0 must be at least 1"},
      {{"--override", "9999=R1"}, "--override: piece 9999: the window has"},
      {{"--override", "2=NOPE"}, "--override: piece 2: palette medieval has no glass 'NOPE'"},
      {{"--design", dir / "missing.json"}, "--design " + (dir / "missing.json") + ": cannot open"},
  };
  for (const auto& c : cases) {
    const auto r = Glassgen(WindowArgs(dir / "out", c.extra));
    EXPECT_EQ(r.code, 2) << c.message;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(glassgen_test::Exists(dir / "out/Window.json")) << c.message;
  }
}

// RunCommand with its files in memory gives the bytes the command writes.
TEST(Overrides, InMemoryRunGivesTheFilesOnDisk) {
  Scratch dir("memory");
  std::ostringstream out, err;
  glassgen::FileBytes files;
  auto args = [&](const std::string& out_dir) {
    std::vector<std::string> a = {"window", "--out", out_dir, "--formats", "json,svg,bom,pdf,png,inc,dxf", "--print", "a4"};
    a.insert(a.end(), kWindow.begin(), kWindow.end());
    return a;
  };
  // The same --out (NAME.inc's header names it), not created by the memory run.
  ASSERT_EQ(glassgen::RunCommand(args(dir / "disk"), out, err, &files), 0) << err.str();
  EXPECT_FALSE(glassgen_test::Exists(dir / "disk"));
  ASSERT_EQ(Glassgen(args(dir / "disk")).code, 0);
  const auto disk = glassgen_test::TakeSnapshot(dir / "disk");
  EXPECT_EQ(files.size(), disk.size());
  EXPECT_TRUE(files.count("Window_pattern.pdf"));
  for (const auto& [name, bytes] : disk) {
    ASSERT_TRUE(files.count(name)) << name;
    EXPECT_EQ(files[name], bytes) << name;
  }
}

}  // namespace
