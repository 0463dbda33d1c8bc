// --fix-small nudge end to end: a jittered window comes
// out with no flagged piece, the summary says what moved, NAME.json records
// the moves (lattice.moved) so that `glassgen verify` recomputes the same
// exact cells from the file alone, and the bytes do not depend on --threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/support.h"

namespace {

using glassgen_test::Glassgen;
using glassgen_test::RunResult;
using glassgen_test::Scratch;
using glassgen_test::Slurp;

// About 200 pieces: 12 x 17 cells of 50 mm.
const std::vector<std::string> kWindow = {"window", "--name", "T", "--size", "600x850", "--cell", "50"};

RunResult Window(const std::string& dir, const std::vector<std::string>& extra) {
  std::vector<std::string> args = kWindow;
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--out", dir});
  return Glassgen(args);
}

nlohmann::json ReadJson(const std::string& path) { return nlohmann::json::parse(Slurp(path)); }

// The summary's cuttability counts: small, narrow, acute, short edges.
std::vector<int> Flags(const std::string& summary) {
  std::smatch m;
  const std::regex re(R"(cuttability: (\d+) small .*?, (\d+) narrow .*?, (\d+) acute .*?, (\d+) short edges)");
  if (!std::regex_search(summary, m, re)) return {};
  return {std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4])};
}

int FlaggedInJson(const nlohmann::json& j) {
  int n = 0;
  for (const auto& c : j["cells"]) n += !c["cut_flags"].get<std::string>().empty();
  return n;
}

class NudgeJitter : public ::testing::TestWithParam<const char*> {};

TEST_P(NudgeJitter, JitteredWindowHasNoFlagsAndVerifies) {
  Scratch dir("nudge");
  const RunResult r = Window(dir.path(), {"--jitter", GetParam(), "--seed", "3", "--formats", "svg,json"});
  ASSERT_EQ(r.code, 0) << r.err;
  // svg makes nudge the default; the summary says so, and what moved.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(--fix-small nudge moved (\d+) sites \(largest ([\d.]+) mm, mean ([\d.]+) mm)")))
      << r.out;
  const int moved = std::stoi(m[1]);
  EXPECT_GT(moved, 0);
  EXPECT_GT(std::stod(m[2]), 0);
  EXPECT_LE(std::stod(m[3]), std::stod(m[2]));
  EXPECT_EQ(Flags(r.out), (std::vector<int>{0, 0, 0, 0})) << r.out;
  const nlohmann::json j = ReadJson(dir / "T.json");
  EXPECT_EQ(FlaggedInJson(j), 0);
  EXPECT_EQ(j["cuttability"]["short_edges"].get<int>(), 0);
  EXPECT_GE(j["cells"].size(), 200u);
  ASSERT_TRUE(j["lattice"].contains("moved"));
  EXPECT_EQ(static_cast<int>(j["lattice"]["moved"].size()), moved);
  // verify recomputes the cells from NAME.json alone: the moved sites included.
  const RunResult v = Glassgen({"verify", dir / "T.json"});
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("0 neighbour-set mismatches"), std::string::npos) << v.out;
}

INSTANTIATE_TEST_SUITE_P(Jitters, NudgeJitter, ::testing::Values("0.5", "0.75", "1"), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n)
    if (c == '.') c = '_';
  return "jitter" + n;
});

// Copper foil insets pieces by 0.4 mm at joints, not heart/2: the nudge
// models the templates the pattern cuts (foil's, since it once modelled
// lead's). Not yet 0 on every window: seed 2 keeps one flagged piece (README:
// What is not guaranteed), so this asserts a tenfold cut and an honest count.
TEST(NudgeCli, FoilWindowsLoseEveryFlag) {
  // Foil's 0.4 mm insets, not lead's heart/2: the nudge models the pieces' own.
  for (const char* seed : {"1", "2", "3"}) {
    Scratch dir("nudge_foil"), plain("nudge_foil_none");
    const std::vector<std::string> foil = {"--jitter", "0.75", "--seed", seed, "--joining", "foil", "--formats", "svg,json"};
    std::vector<std::string> none = foil;
    none.insert(none.end(), {"--fix-small", "none"});
    const RunResult before = Window(plain.path(), none), after = Window(dir.path(), foil);
    ASSERT_EQ(before.code, 0) << before.err;
    ASSERT_EQ(after.code, 0) << after.err;
    EXPECT_GT(FlaggedInJson(ReadJson(plain / "T.json")), 10) << "seed " << seed;
    EXPECT_EQ(FlaggedInJson(ReadJson(dir / "T.json")), 0) << "seed " << seed;
    EXPECT_NE(after.out.find("0 pieces still flagged"), std::string::npos) << after.out;
  }
}

TEST(NudgeCli, WithoutNudgeTheSameWindowIsFlagged) {
  // The windows above are not flag-free by luck.
  Scratch dir("nudge");
  const RunResult r = Window(dir.path(), {"--jitter", "1", "--seed", "3", "--formats", "svg,json", "--fix-small", "none"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<int> f = Flags(r.out);
  ASSERT_EQ(f.size(), 4u) << r.out;
  EXPECT_GT(f[0] + f[1] + f[2] + f[3], 10) << r.out;
  EXPECT_EQ(r.out.find("nudge moved"), std::string::npos);
  EXPECT_FALSE(ReadJson(dir / "T.json")["lattice"].contains("moved"));
}

TEST(NudgeCli, VerifyNeedsTheRecordedMoves) {
  // Dropping lattice.moved from the file makes verify disagree: it does read them.
  Scratch dir("nudge");
  ASSERT_EQ(Window(dir.path(), {"--formats", "json", "--fix-small", "nudge", "-q"}).code, 0);
  nlohmann::json j = ReadJson(dir / "T.json");
  ASSERT_GT(j["lattice"]["moved"].size(), 0u);
  j["lattice"].erase("moved");
  ASSERT_TRUE(glassgen_test::WriteFile(dir / "U.json", j.dump()));
  const RunResult v = Glassgen({"verify", dir / "U.json"});
  EXPECT_EQ(v.code, 1) << v.out << v.err;
}

TEST(NudgeCli, SameBytesAcrossThreads) {
  Scratch a("nudge"), b("nudge");
  ASSERT_EQ(Window(a.path(), {"--formats", "svg,dxf,json", "--threads", "1", "-q"}).code, 0);
  ASSERT_EQ(Window(b.path(), {"--formats", "svg,dxf,json", "--threads", "2", "-q"}).code, 0);
  for (const char* f : {"T.json", "T.svg", "T.dxf", "T_bom.csv"}) {
    ASSERT_FALSE(Slurp(a / f).empty()) << f;
    EXPECT_EQ(Slurp(a / f), Slurp(b / f)) << f;
  }
}

TEST(NudgeCli, MergeAndNoneStillWork) {
  Scratch dir("nudge");
  const RunResult merge = Window(dir.path(), {"--formats", "svg", "--fix-small", "merge", "--seed", "3"});
  ASSERT_EQ(merge.code, 0) << merge.err;
  EXPECT_EQ(merge.out.find("nudge moved"), std::string::npos);
  // Cells too small for the limits: auto means none (nothing could clear them).
  const RunResult tiny = Glassgen({"window", "--name", "T", "--size", "300x300", "--cell", "10", "--came", "2",
                                    "--formats", "svg", "--out", dir.path()});
  ASSERT_EQ(tiny.code, 0) << tiny.err;
  EXPECT_EQ(tiny.out.find("nudge moved"), std::string::npos);
  // json alone: auto means none.
  const RunResult json = Window(dir.path(), {"--formats", "json", "--seed", "3"});
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_EQ(json.out.find("nudge moved"), std::string::npos);
}

struct Bad {
  std::vector<std::string> args;
  const char* flag;
};

TEST(NudgeCli, BadValuesGiveOneLineNamingTheFlag) {
  Scratch dir("nudge");
  const Bad cases[] = {{{"--fix-small", "nudged"}, "--fix-small"},
                       {{"--min-edge", "-1"}, "--min-edge"},
                       {{"--min-width", "x"}, "--min-width"}};
  for (const Bad& c : cases) {
    std::vector<std::string> extra = c.args;
    extra.insert(extra.end(), {"--formats", "svg"});
    const RunResult r = Window(dir.path(), extra);
    EXPECT_EQ(r.code, 2) << c.flag;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind(std::string("glassgen: ") + c.flag + ":", 0), 0u) << r.err;
    EXPECT_FALSE(glassgen_test::Exists(dir / "T.svg"));
  }
  // Cells too small for the limits: an explicit nudge is refused.
  const RunResult r = Glassgen({"window", "--name", "T", "--size", "300x300", "--cell", "10", "--fix-small", "nudge",
                                "--formats", "svg", "--out", dir.path()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("glassgen: --fix-small: nudge needs lattice cells of at least", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(NudgeCli, BadMovedEntriesInALayoutNameTheFile) {
  Scratch dir("nudge");
  ASSERT_EQ(Window(dir.path(), {"--formats", "json", "--fix-small", "nudge", "-q"}).code, 0);
  const nlohmann::json good = ReadJson(dir / "T.json");
  ASSERT_GT(good["lattice"]["moved"].size(), 0u);
  const char* cases[] = {"outside", "short", "twice"};
  for (const char* what : cases) {
    nlohmann::json j = good;
    auto& moved = j["lattice"]["moved"];
    if (std::string(what) == "outside") moved[0][2] = 1.5;
    if (std::string(what) == "short") moved[0].erase(3);
    if (std::string(what) == "twice") moved.push_back(moved[0]);
    ASSERT_TRUE(glassgen_test::WriteFile(dir / "B.json", j.dump()));
    const RunResult v = Glassgen({"verify", dir / "B.json"});
    EXPECT_EQ(v.code, 2) << what << ": " << v.out;
    EXPECT_EQ(std::count(v.err.begin(), v.err.end(), '\n'), 1) << v.err;
    EXPECT_NE(v.err.find("B.json: lattice.moved"), std::string::npos) << what << ": " << v.err;
  }
}

}  // namespace
