// Same options give byte-identical files: every format the binary
// knows (taken from its own --formats error message, so formats that later
// stages add are covered without editing this test), run twice with
// --threads 2 and once with --threads 1, in the same output folder (the
// folder is part of no file, but keeping it fixed keeps the test honest).
// Also: the command line recorded in NAME.inc stays one comment line
// whatever bytes the arguments hold.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/support.h"

namespace {

using glassgen_test::Snapshot;

std::string HelpText() {
  auto r = glassgen_test::Glassgen({"window", "--help"});
  return r.out;
}

struct Config {
  const char* name;
  std::vector<std::string> args;
};
// gtest prints a parameter with PrintTo in failure messages (not its bytes).
void PrintTo(const Config& c, std::ostream* os) { *os << c.name; }

// Thumbnail-sized windows that still exercise every outline and the lead;
// rect and rose_origin have cells large enough for --fix-small auto to nudge
// (dozens of sites move), the nudge being most of each run's CPU time.
const Config kConfigs[] = {
    {"rect", {"--size", "240x300", "--cell", "30", "--seed", "7"}},
    {"arch_jitter", {"--outline", "arch", "--size", "240x480", "--cell", "25", "--jitter", "0.7", "--seed", "3"}},
    {"rose_origin", {"--outline", "rose", "--size", "220", "--cell", "28", "--origin", "123456789,-987654321"}},
    {"lancet_nolead", {"--outline", "lancet", "--size", "200x500", "--cell", "22", "--came", "0"}},
};

class Determinism : public ::testing::TestWithParam<Config> {};

TEST_P(Determinism, ByteIdenticalAcrossRunsAndThreads) {
  const Config& c = GetParam();
  const auto formats = glassgen_test::GlassgenFormats();
  ASSERT_FALSE(formats.empty()) << "could not read the format list";
  std::string list;
  for (const auto& f : formats) list += (list.empty() ? "" : ",") + f;
  const std::string help = HelpText();

  const std::string d = glassgen_test::ScratchDir("det");
  std::vector<std::string> base = {"window", "--name", "Det", "--out", d + "/out", "--formats", list};
  base.insert(base.end(), c.args.begin(), c.args.end());
  if (help.find("--max-screen-px ") != std::string::npos) {  // keep image layers at thumbnail size
    base.push_back("--max-screen-px");
    base.push_back("160");
  }

  std::vector<Snapshot> runs;
  for (const char* threads : {"2", "1", "2"}) {
    auto args = base;
    args.push_back("--threads");
    args.push_back(threads);
    glassgen_test::RemoveTree(d + "/out");
    auto r = glassgen_test::Glassgen(args, {d, 300});
    ASSERT_EQ(r.code, 0) << glassgen_test::Join(args) << "\n" << r.err;
    runs.push_back(glassgen_test::TakeSnapshot(d + "/out"));
  }
  // Every format wrote something named after it (Det.json, Det.inc, Det_color.png, ...).
  for (const auto& f : formats) {
    bool found = false;
    for (const auto& [path, bytes] : runs[0])
      if (path.find(f) != std::string::npos && !bytes.empty()) found = true;
    EXPECT_TRUE(found) << c.name << ": --formats " << f << " wrote no non-empty file named after it";
  }
  for (const auto& [path, bytes] : runs[0]) EXPECT_EQ(path.rfind(".glassgen-tmp", 0), std::string::npos) << path;
  for (size_t k = 1; k < runs.size(); ++k) {
    EXPECT_EQ(glassgen_test::DiffSnapshots(runs[0], runs[k]), "")
        << c.name << ": run " << k << " (threads " << (k == 1 ? "1" : "2") << ") differs from run 0 (threads 2)";
  }
  glassgen_test::RemoveTree(d);
}

INSTANTIATE_TEST_SUITE_P(Windows, Determinism, ::testing::ValuesIn(kConfigs),
                         [](const ::testing::TestParamInfo<Config>& i) { return std::string(i.param.name); });

// The seed is an input of the pattern, not an offset: different seeds give
// different files (so the byte-identity above is not trivially true).
TEST(Determinism, DifferentSeedsDiffer) {
  const std::string d = glassgen_test::ScratchDir("seed");
  std::string json[2];
  for (int s = 0; s < 2; ++s) {
    auto r = glassgen_test::Glassgen({"window", "--size", "200x200", "--cell", "25", "--seed", s ? "2" : "1", "--out",
                                 d + "/s" + std::to_string(s), "-q"}, {d});
    ASSERT_EQ(r.code, 0) << r.err;
    json[s] = glassgen_test::Slurp(d + "/s" + std::to_string(s) + "/Window.json");
  }
  EXPECT_NE(json[0], json[1]);
  glassgen_test::RemoveTree(d);
}

// NAME.inc records the command line in a // comment: a CR or LF in an
// argument (here the output folder's name) would end the comment and let the
// rest run as SDL. It must stay on its one line, escaped.
TEST(IncludeHeader, CommandLineCannotSmuggleSdl) {
  const std::string d = glassgen_test::ScratchDir("sdl");
  const std::string out = d + "/x\r#declare Evil = 1;\n#debug \"pwned\"";
  auto r = glassgen_test::Glassgen({"window", "--formats", "inc", "--size", "200x200", "--cell", "40", "--out", out, "-q"}, {d});
  ASSERT_EQ(r.code, 0) << r.err;
  std::string inc = glassgen_test::Slurp(out + "/Window.inc");
  ASSERT_FALSE(inc.empty());
  EXPECT_EQ(inc.find('\r'), std::string::npos);
  std::stringstream ss(inc);
  std::string line;
  while (std::getline(ss, line)) {
    if (line.find("Evil") == std::string::npos && line.find("pwned") == std::string::npos) continue;
    EXPECT_EQ(line.rfind("// Command: ", 0), 0u) << "argument bytes escaped the comment: " << line;
  }
  glassgen_test::RemoveTree(d);
}

}  // namespace
