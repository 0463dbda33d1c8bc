// Every fuzz input worth keeping runs in the ordinary suite: the committed
// seed corpus (generator/fuzz/corpus/TARGET/) and what fuzz runs found
// (generator/fuzz/regressions/TARGET/, named after what they caught), through
// the same checks the libFuzzer targets make (generator/fuzz/fuzz_checks.h).
#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "../generator/fuzz/fuzz_checks.h"
#include "support/support.h"

namespace {

std::vector<std::string> FilesIn(const std::string& dir) {
  std::vector<std::string> files;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n != "." && n != ".." && n != "README.md") files.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Bytes(const std::string& path) { return glassgen_test::Slurp(path); }

using Check = std::string (*)(const uint8_t*, size_t);

std::vector<std::string> Inputs(const std::string& target) {
  std::vector<std::string> files;
  for (const char* kind : {"corpus", "regressions"})
    for (const auto& f : FilesIn(std::string(GLASSGEN_SOURCE_DIR) + "/generator/fuzz/" + kind + "/" + target))
      files.push_back(f);
  return files;
}

size_t RunAll(const std::string& target, Check check) {
  size_t count = 0;
  for (const auto& f : Inputs(target)) {
    std::string b = Bytes(f);
    EXPECT_EQ(check(reinterpret_cast<const uint8_t*>(b.data()), b.size()), "") << f;
    ++count;
  }
  return count;
}

TEST(FuzzRegression, Options) { EXPECT_GE(RunAll("options", glassgen::fuzz::CheckOptions), 10u); }

// The options inputs run in one process: DryRun's answer to each (exit code
// and messages) must not depend on the inputs run before it, so the corpus
// runs forwards and backwards with the same answers.
std::map<std::string, std::string> DryRunAnswers(const std::vector<std::string>& files) {
  std::map<std::string, std::string> answers;
  for (const auto& f : files) {
    std::string b = Bytes(f);
    std::vector<std::string> args;
    if (!glassgen::fuzz::OptionArgs(reinterpret_cast<const uint8_t*>(b.data()), b.size(), args)) continue;
    std::string messages;
    const int code = glassgen::detail::DryRun(args, &messages);
    answers[f] = std::to_string(code) + " " + messages;
  }
  return answers;
}

TEST(FuzzRegression, OptionsAnswersDoNotDependOnOrder) {
  std::vector<std::string> files = Inputs("options");
  const auto forwards = DryRunAnswers(files);
  std::reverse(files.begin(), files.end());
  const auto backwards = DryRunAnswers(files);
  EXPECT_GE(forwards.size(), 10u);
  for (const auto& [f, answer] : forwards) EXPECT_EQ(backwards.at(f), answer) << f;
}

TEST(FuzzRegression, Palette) { EXPECT_GE(RunAll("palette", glassgen::fuzz::CheckPalette), 5u); }
TEST(FuzzRegression, Layout) { EXPECT_GE(RunAll("layout", glassgen::fuzz::CheckLayout), 5u); }
TEST(FuzzRegression, Cells) { EXPECT_GE(RunAll("cells", glassgen::fuzz::CheckCells), 10u); }

// The checks are not vacuous: inputs that must be refused are, and a
// window that must compute does.
// Each invariant check fails on an input broken in its way: a check that
// cannot fail would pass every fuzz run.
TEST(FuzzChecks, AcceptedOptionsThatBreakAnInvariantAreCaught) {
  using glassgen::fuzz::CheckParsedOptions;
  std::string messages;
  glassgen::WindowOptions o;
  ASSERT_EQ(glassgen::detail::DryRun({"window", "--size", "300x200", "--cell", "40"}, &messages, &o), 0) << messages;
  EXPECT_EQ(CheckParsedOptions(o.core), "");
  auto broken = [&](auto edit) {
    glassgen::CoreOptions c = o.core;
    edit(c);
    return CheckParsedOptions(c);
  };
  EXPECT_EQ(broken([](auto& c) { c.width = -1; }), "accepted a bad --size");
  EXPECT_EQ(broken([](auto& c) { c.cell_h = 0; }), "accepted a bad --cell");
  EXPECT_EQ(broken([](auto& c) { c.jitter = 1.5; }), "accepted a bad --jitter");
  EXPECT_EQ(broken([](auto& c) { c.came.heart = -1; }), "accepted a bad came size");
  EXPECT_EQ(broken([](auto& c) { c.came.face = 40; }), "accepted a came wider than the cells");
  EXPECT_EQ(broken([](auto& c) { c.max_cells = 10; }), "accepted a window over the cell budget");
  EXPECT_EQ(broken([](auto& c) { c.name = "nave"; }), "accepted a bad --name");
  EXPECT_EQ(broken([](auto& c) { c.name = "Na-ve"; }), "accepted --name with '-'");
}

TEST(FuzzChecks, PalettesThatBreakAnInvariantAreCaught) {
  using glassgen::fuzz::CheckPaletteInvariants;
  glassgen::Palette p;
  p.entries = {{"A1", 0xff0000, 1, "red"}, {"B1", 0x0000ff, 0.5, "blue"}};
  EXPECT_EQ(CheckPaletteInvariants(p), "");
  glassgen::Palette q = p;
  q.entries[1].density = 2;
  EXPECT_EQ(CheckPaletteInvariants(q), "density out of range");
  q = p, q.entries[0].code = "";
  EXPECT_EQ(CheckPaletteInvariants(q), "bad code length");
  q = p, q.vary = -0.1;
  EXPECT_EQ(CheckPaletteInvariants(q), "vary out of range");
  q = p, q.entries.clear();
  EXPECT_EQ(CheckPaletteInvariants(q), "entry count out of range");
}

TEST(FuzzChecks, CellsThatBreakAnInvariantAreCaught) {
  using glassgen::fuzz::CheckCellInvariants;
  glassgen::Lattice l;
  l.cell_w = l.cell_h = 50, l.jitter = 0;
  const glassgen::Layout good =
      glassgen::ComputeCells(glassgen::MakeOutline(glassgen::OutlineKind::Rect, 200, 150, 0.1), l);
  ASSERT_EQ(good.subdivision.sites.size(), 12u);  // 4 x 3 lattice cells
  EXPECT_EQ(CheckCellInvariants(good, ""), "");
  auto broken = [&](auto edit) {
    glassgen::Layout b = good;
    edit(b.subdivision);
    return CheckCellInvariants(b, "");
  };
  // A vertex of cell 0 moved far out of the window.
  EXPECT_NE(broken([](auto& s) { s.vertices[static_cast<size_t>(s.ring[0])] = {1e6, 1e6}; }), "");
  // Cell 0's first edge claims a neighbour that does not claim it back.
  EXPECT_NE(broken([](auto& s) { s.across[0] = 11; }).find("neighbour"), std::string::npos);
  // An area that no longer sums with the others to the window's.
  EXPECT_NE(broken([](auto& s) { s.areas[3] *= 2; }).find("cell areas sum"), std::string::npos);
  // Cell 0 turned clockwise.
  EXPECT_NE(broken([](auto& s) {
              std::reverse(s.ring.begin() + s.ring_begin[0], s.ring.begin() + s.ring_begin[1]);
            }).find("counter-clockwise"),
            std::string::npos);
}

}  // namespace
